// The job-file reader: the TOML text of `benthic validate JOB.toml` (with and without a --set),
// and the JSON text a stored job is read back from.
#include <string>
#include <string_view>

#include "io/job/job_errors.hpp"
#include "io/job/job_file.hpp"
#include "tests/fuzz/fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    benthic::parse_job(text, "fuzz.toml");
  } catch (const benthic::JobFileError&) {
  }
  try {
    // The text as one --set value (its first line), as the command line reads it.
    const std::string line(text.substr(0, text.find('\n')));
    benthic::parse_job("", "fuzz.toml", {"evolution.population=" + line, line});
  } catch (const benthic::JobFileError&) {
  }
  try {
    benthic::job_from_json(text, "fuzz.json");
  } catch (const benthic::JobFileError&) {
  }
  return 0;
}
