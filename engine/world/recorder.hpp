// The recorder hook of an evaluation: receives a frame of every cell every `interval` steps.
// With no recorder attached nothing is copied (the world never builds a frame).
#pragma once

#include <span>

#include "engine/core/ids.hpp"
#include "engine/core/vec.hpp"
#include "engine/world/cell_biology.hpp"

namespace benthic {

// A view of the organism after a step; valid only during the call.
struct Frame {
  int step = 0;
  double clock = 0;
  std::span<const CellId> id;
  std::span<const CellId> parent;
  std::span<const Vec3> position;
  std::span<const double> radius;  // dynamic radius R_d
  std::span<const double> light;
  std::span<const double> nutrient;
  std::span<const CellState> state;
};

class Recorder {
 public:
  virtual ~Recorder() = default;
  // Steps between two frames (the initial state, step 0, is always recorded).
  virtual int interval() const = 0;
  virtual void record(const Frame& frame) = 0;
};

}  // namespace benthic
