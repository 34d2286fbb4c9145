#include "io/h5/provenance.hpp"

#include <unistd.h>

#include <array>
#include <chrono>
#include <ctime>

#include "io/h5/attribute.hpp"

namespace benthic::h5 {

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::array<char, 32> text{};
  std::strftime(text.data(), text.size(), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text.data();
}

Provenance current_provenance(std::string program_version, int ranks) {
  std::array<char, 256> host{};
  if (gethostname(host.data(), host.size() - 1) != 0) host[0] = '\0';
  return {std::move(program_version), host.data(), ranks, utc_now()};
}

void write_provenance(const Object& object, const Provenance& provenance) {
  write_attribute(object, "program_version", provenance.program_version);
  write_attribute(object, "host", provenance.host);
  write_attribute(object, "ranks", static_cast<std::int32_t>(provenance.ranks));
  write_attribute(object, "created", provenance.created);
}

Provenance read_provenance(const Object& object) {
  return {read_attribute<std::string>(object, "program_version"),
          read_attribute<std::string>(object, "host"),
          read_attribute<std::int32_t>(object, "ranks"),
          read_attribute<std::string>(object, "created")};
}

bool is_provenance_attribute(const std::string& name) {
  return name == "program_version" || name == "host" || name == "ranks" || name == "created";
}

}  // namespace benthic::h5
