// The job file's [adhesion] section of WorldParams (engine/core/world_params.hpp): each field
// with its unit, job-file key and range. Member defaults are the `paper` preset.
#pragma once

#include "engine/core/param_info.hpp"

namespace benthic {

// [adhesion]: anchored zero-length spring-dampers (SPEC §3.3).
struct AdhesionParams {
  double bond_strength = 0.005;   // k = A_adh * alpha * bond_strength
  double damping_ratio = 0.01;    // c = ratio * 2 sqrt((m_a + m_b) k)
  double max_bond_length = 5.0;   // beyond it, anchors slide toward each other
  double bond_reach = 1.0;        // anchors move inward when hit - reach < depth
  double min_anchor_depth = 8.0;  // anchors never go deeper than this from the centre
  double real_threshold = 0.1;    // a contact with alpha above it is a "real" adhesion (SPEC 4)

  template <class V>
  void visit(V& v) {
    v(ParamInfo{"bond_strength", "stiffness k = A_adh alpha bond_strength", "", 0, 1e3},
      bond_strength);
    v(ParamInfo{"damping_ratio", "damping c = ratio 2 sqrt((m_a + m_b) k)", "", 0, 1e3},
      damping_ratio);
    v(ParamInfo{"max_bond_length", "bond elongation beyond which anchors slide", "length", 0, 1e4},
      max_bond_length);
    v(ParamInfo{"bond_reach", "anchors move inward when the plane hit - reach < depth", "length", 0,
                1e4},
      bond_reach);
    v(ParamInfo{"min_anchor_depth", "smallest distance of an anchor from its cell's centre",
                "length", 0, 1e4},
      min_anchor_depth);
    v(ParamInfo{"real_threshold", "adhesion coefficient above which a contact is a real adhesion",
                "", 0, 1},
      real_threshold);
  }
};

}  // namespace benthic
