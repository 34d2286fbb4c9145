#include "jobs/cli/descriptors_json.hpp"

namespace benthic {

nlohmann::ordered_json descriptors_json(const DescriptorParams& params,
                                        const Descriptors& measured) {
  nlohmann::ordered_json j{{"snapshot_times", params.snapshot_times},
                           {"image_size", params.image_size}};
  for (const DescriptorShape& shape : descriptor_shapes())
    if (shape.descriptor != Descriptor::none) j[std::string(shape.name)] = shape.values(measured);
  return j;
}

}  // namespace benthic
