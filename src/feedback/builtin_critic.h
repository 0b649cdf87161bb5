// The built-in state critic: writes the reflection schema from privileged simulator state
// recorded during the episode (no VLM). It maps the episode to the taxonomy with a few readable
// rules on hand/object/goal distances, finger opening, grasp and contacts, cites the steps where
// the decisive change happened, and says it came from the built-in critic. Optional noise (a
// wrong code or wrong frames with probability p) emulates an unreliable small VLM.
#pragma once

#include <cstdint>

#include "core/bounds.h"
#include "feedback/episode_record.h"
#include "feedback/reflection.h"

namespace lagea::feedback {

struct CriticConfig {
  double near_m = 0.05;
  double closed_opening = 0.8;
  double moved_m = 0.02;
  double on_course_m = 0.05;
  int approach_window = 10;
  double side_approach_deg = 60;
  double noise = 0.0;

  template <typename V>
  void visit(V& v) {
    v("near_m", near_m, "the hand is at the object within this tcp-object distance (m)", above(0));
    v("closed_opening", closed_opening, "finger opening below this counts as closed (1 = open)",
      within(0, 1));
    v("moved_m", moved_m, "object displacement that counts as moved (m)", above(0));
    v("on_course_m", on_course_m, "max goal distance from the object's line of motion (m)",
      above(0));
    v("approach_window", approach_window, "steps before closing that define the approach",
      at_least(1));
    v("side_approach_deg", side_approach_deg, "approach angle off vertical that counts as side",
      within(0, 180));
    v("noise", noise, "probability of a wrong code / wrong frames (emulates a small VLM)",
      within(0, 1));
  }
};

inline constexpr const char* kBuiltinSource = "builtin critic";
inline constexpr const char* kBuiltinModel = "state-critic-1";

// The critic's reflection for `record`; deterministic in (seed, episode). The result always
// passes validate() for the record's limits. LAGEA_CHECKs a non-empty record.
Reflection critique(const EpisodeRecord& record, const CriticConfig& config, uint64_t seed,
                    uint64_t episode);

}  // namespace lagea::feedback
