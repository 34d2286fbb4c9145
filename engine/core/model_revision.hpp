// The model revision: which rules computed a stored result. A change that alters any result
// (a rule, a constant's meaning, a rounding) raises it; every stored file records the revision
// that made it (in its job), and resume, replay and compare refuse to mix revisions, so that an
// old experiment is never continued or replayed by rules that would give other numbers.
#pragma once

#include <string_view>

namespace benthic {

inline constexpr int kModelRevision = 2;

// What changed at each revision, for the messages that refuse an older file.
//  1: benthic up to 550925c (noise keyed by genome; slid anchors at the plane; tournament ties to
//     the lowest index; 2016 crossover ties by index).
//  2: the 2016 program's rules (SPEC 3.3, 8): noise keyed by birth position, anchors slid to
//     hit - reach, tournament ties to the first drawn, the 2016 daughter membrane and crossover
//     name order under original-2016.
inline constexpr std::string_view model_revision_change(int revision) {
  switch (revision) {
    case 1:
      return "noise keyed by genome, adhesion anchors slid to the plane, ties to the lowest index";
    case 2:
      return "the 2016 program's noise, adhesion-anchor and selection-tie rules (SPEC 3.3, 8)";
    default:
      return "a revision this program does not know";
  }
}

}  // namespace benthic
