// Arguments of `compute ID group dissipation ...`, parsed without LIGGGHTS
// (unit-tested, fuzzable). Syntax (README has the table):
//   [wall FIX_ID] [start N] [every N] [tangential_damping on|off] [limitForce on|off]
//   [profile N]
#pragma once
#include <string>
#include <vector>

namespace friction {

struct DissipationArgs {
  std::string wall_fix;        // ID of a fix pressure/wall; empty: no walls (V = box volume)
  long long start = 0;         // first step that is sampled (steady state), >= 0
  long long every = 100;       // sampling interval [steps], >= 1
  bool tangential_damping = true;  // must match the pair style's setting (LIGGGHTS default on)
  bool limit_force = false;        // must match the pair style's limitForce (LIGGGHTS default off)
  int profile_bins = 0;            // bins of the profile array across the layer; 0: no array
};
inline constexpr int kMaxProfileBins = 10000;

// Throws ArgError naming the offending keyword.
DissipationArgs parse_dissipation_args(const std::vector<std::string>& args);

}  // namespace friction
