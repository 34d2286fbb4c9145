// The vector types of the engine: Eigen's fixed-size double vectors and quaternions.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace benthic {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;

}  // namespace benthic
