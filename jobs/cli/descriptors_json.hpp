// The descriptors a simulation measured, as `benthic simulate --json` and `benthic replay --json`
// print them: the snapshot times and image size, then every descriptor of the table
// (engine/world/descriptors.hpp) by its name.
#pragma once

#include <nlohmann/json.hpp>

#include "engine/core/world_params.hpp"
#include "engine/world/descriptors.hpp"

namespace benthic {

nlohmann::ordered_json descriptors_json(const DescriptorParams& params,
                                        const Descriptors& measured);

}  // namespace benthic
