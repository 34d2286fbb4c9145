// Job files: TOML -> JobParams with every error reported at once (job_file.cpp), and the
// resolved job written back as TOML or JSON (job_writing.cpp).
//
// A value comes from, in increasing precedence: the preset's defaults (`preset = "paper"` or
// `"original-2016"` at the top of the file, or `--set preset=...`; paper when absent), the job
// file, and the command line's `--set section.key=value` (the value is TOML; strings and enum
// names may be left unquoted). Every key remembers which of the three it came from.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/job/job_errors.hpp"
#include "io/job/job_params.hpp"

namespace benthic {

// Where a key's value came from. `preset` means the chosen preset's default, whether or not the
// preset changes that key (docs/job-file.md lists both presets' defaults).
enum class Origin { preset, file, command_line };
inline constexpr EnumNames<Origin, 3> enum_names(Origin) {
  return {
      {{"preset", Origin::preset}, {"file", Origin::file}, {"command line", Origin::command_line}}};
}

// The top-level `preset` key, documented like the visited ones.
inline constexpr ParamInfo preset_key_info{
    "preset", "the named set of defaults the job starts from (SPEC.md): paper or original-2016"};

// Origin of every key, by its dotted name ("evolution.population"; "preset" for the preset).
using Origins = std::map<std::string, Origin>;

struct ResolvedJob {
  JobParams params;
  Origins origins;
  std::string source;  // the job file's path, as given
};

// Reads, resolves and validates a job. Throws JobFileError listing every problem: TOML syntax,
// unknown sections and keys (with the closest valid name), wrong types, ranges, list lengths, enum
// values, the preset's name, then JobParams::validate()'s cross-field checks.
ResolvedJob load_job(const std::filesystem::path& path,
                     const std::vector<std::string>& overrides = {});
// The same, from TOML text; `source` names it in messages.
ResolvedJob parse_job(std::string_view toml_text, const std::string& source,
                      const std::vector<std::string>& overrides = {});

// The dotted name of every key, in the order of the visitor, "preset" first.
std::vector<std::string> job_keys();

// Every parameter of every section, `preset = ...` at the top; with origins, each line ends in a
// comment naming its origin. Reading the text back gives identical JobParams.
std::string job_to_toml(const JobParams& params);
std::string job_to_toml(const ResolvedJob& job);

// The key of the stored job's model revision (JobParams::model_revision; absent: revision 1).
inline constexpr const char* kModelRevisionKey = "model_revision";

// {"model_revision": N, "preset": ..., "world": {...}, ...}: the values only, as stored beside
// results.
nlohmann::ordered_json job_to_json_value(const JobParams& params);
std::string job_to_json(const JobParams& params);
// {"job": <job_to_json_value>, "origins": <the same shape, each value its origin>}.
nlohmann::ordered_json job_to_json_value(const ResolvedJob& job);
// Reads job_to_json's text back, with the job file's checks; `source` names it in messages.
JobParams job_from_json(std::string_view json_text, const std::string& source = "JSON");

}  // namespace benthic
