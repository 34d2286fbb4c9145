// Which run of an experiment a stored file belongs to: the attributes run_index, condition, seed
// and descriptor_dimension of its root. A run file and each of its checkpoints carry the same
// ones, so that resume can tell that a checkpoint is the run's (docs/hdf5-schema.md).
#pragma once

#include <cstddef>

#include "evo/run.hpp"
#include "io/h5/object.hpp"

namespace benthic {

struct RunIdentity {
  RunSpec spec;
  std::size_t descriptor_dimension = 0;  // values of every descriptor of the run
};

void write_run_identity(const h5::Object& object, const RunIdentity& identity);
RunIdentity read_run_identity(const h5::Object& object);

}  // namespace benthic
