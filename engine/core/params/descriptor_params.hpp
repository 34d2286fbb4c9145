// The job file's [descriptors] section of WorldParams (engine/core/world_params.hpp): each field
// with its unit, job-file key and range. Member defaults are the `paper` preset.
#pragma once

#include <vector>

#include "engine/core/param_info.hpp"

namespace benthic {

// The Nm2 image projection (SPEC §7).
enum class ImageRule { pca, original_2016 };
inline constexpr EnumNames<ImageRule, 2> enum_names(ImageRule) {
  return {{{"pca", ImageRule::pca}, {"original-2016", ImageRule::original_2016}}};
}

// [descriptors]: the behaviour descriptors Nm0, Nm1, Nm2 (SPEC §7).
struct DescriptorParams {
  std::vector<double> snapshot_times{10.0, 20.0, 50.0, 75.0, 100.0};
  double depth_floor = -1500.0;  // cells below are ignored by depth measurements
  ImageRule image = ImageRule::pca;
  int image_size = 20;         // pixels per side
  double image_width = 540.0;  // world units covered by the image

  template <class V>
  void visit(V& v) {
    v(ParamInfo{"snapshot_times", "times of the 5 Nm1 / Nm2 snapshots", "time", 0, 1e7, 5},
      snapshot_times);
    v(ParamInfo{"depth_floor", "cells below this height are ignored by depth measurements",
                "length", -1e7, 0},
      depth_floor);
    v(ParamInfo{"image", "Nm2 projection: pca (paper) or original-2016"}, image);
    v(ParamInfo{"image_size", "Nm2 image pixels per side", "pixels", 1, 200}, image_size);
    v(ParamInfo{"image_width", "world units covered by an Nm2 image", "length", 1, 1e5},
      image_width);
  }
};

}  // namespace benthic
