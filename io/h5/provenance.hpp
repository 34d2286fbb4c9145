// Who made a stored file (DESIGN.md, "HDF5"): the program's version, the host, the number of
// MPI ranks and the creation time, written as attributes of the file's root. These are the only
// values, with timings, that differ between two runs of the same job.
#pragma once

#include <string>

#include "io/h5/object.hpp"

namespace benthic::h5 {

struct Provenance {
  std::string program_version;  // BENTHIC_VERSION
  std::string host;             // gethostname()
  int ranks = 1;                // MPI processes taking part
  std::string created;          // UTC, ISO 8601: "2024-05-01T12:00:00Z"
  friend bool operator==(const Provenance&, const Provenance&) = default;
};

// This process's provenance: its host, the current time.
Provenance current_provenance(std::string program_version, int ranks);

// The current UTC time, ISO 8601 to the second.
std::string utc_now();

// Attributes program_version, host, ranks, created.
void write_provenance(const Object& object, const Provenance& provenance);
Provenance read_provenance(const Object& object);

// The attribute names write_provenance uses (what a comparison of two files leaves out).
bool is_provenance_attribute(const std::string& name);

}  // namespace benthic::h5
