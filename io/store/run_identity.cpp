#include "io/store/run_identity.hpp"

#include <cstdint>
#include <string>

#include "io/h5/attribute.hpp"

namespace benthic {

void write_run_identity(const h5::Object& object, const RunIdentity& identity) {
  h5::write_attribute(object, "run_index", static_cast<std::uint64_t>(identity.spec.index));
  h5::write_attribute(object, "condition", identity.spec.condition);
  h5::write_attribute(object, "seed", identity.spec.seed);
  h5::write_attribute(object, "descriptor_dimension",
                      static_cast<std::uint64_t>(identity.descriptor_dimension));
}

RunIdentity read_run_identity(const h5::Object& object) {
  RunIdentity identity;
  identity.spec.index = h5::read_attribute<std::uint64_t>(object, "run_index");
  identity.spec.condition = h5::read_attribute<std::string>(object, "condition");
  identity.spec.seed = h5::read_attribute<std::uint64_t>(object, "seed");
  identity.descriptor_dimension = h5::read_attribute<std::uint64_t>(object, "descriptor_dimension");
  return identity;
}

}  // namespace benthic
