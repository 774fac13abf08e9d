// Arguments of `compute ID group dissipation ...`, parsed without LIGGGHTS
// (unit-tested, fuzzable). Syntax (docs/compute-dissipation.md has the table):
//   [wall FIX_ID | wall_groups BOTTOM TOP | layer YLO YHI] [start N] [every N]
//   [profile N] [impact_velocity V] [tangential_damping on|off]
//   [limitForce on|off] (LIGGGHTS) or [limit_damping on|off] (LAMMPS)
//   [values KEY ...] [profile_values KEY ...] [timestep_check warn|error]
//   [check_forces yes|no] [ledger yes|no]
#pragma once
#include <string>
#include <vector>

namespace friction {

struct DissipationArgs {
  // The layer: at most one of the three.
  std::string wall_fix;        // ID of a fix pressure/wall; empty: none
  std::string wall_bottom, wall_top;  // wall_groups: groups of grains driven as walls (e.g. fix move)
  bool fixed_layer = false;    // layer YLO YHI: fixed bounds in y [length]
  double layer_lo = 0.0, layer_hi = 0.0;
  long long start = 0;         // first step that is sampled (steady state), >= 0
  long long every = 100;       // sampling interval [steps], >= 1
  bool tangential_damping = true;  // must match the pair style's setting (LIGGGHTS default on)
  bool tangential_damping_given = false;  // the keyword was given (LAMMPS checks it against the pair)
  // must match the pair style's limitForce (LIGGGHTS, default off) or limit_damping (LAMMPS, default off)
  bool limit_force = false;
  bool limit_force_given = false;  // the keyword was given (checked against the pair style's)
  int profile_bins = 0;            // bins of the profile array across the layer; 0: no array
  double impact_velocity = 0.0;    // the time-step guard's impact speed [length/time]; 0: from the scene
  // keyword values: the vector's keys in the user's order (output_layout.h); empty: the full layout
  std::vector<std::string> values;
  std::vector<std::string> profile_values;  // keyword profile_values: the array's columns; empty: all
  // keyword timestep_check: a time step beyond velocity Verlet's stability for
  // the law is a WARNING (default) or, with `error`, stops the run
  bool timestep_error = false;
  // keyword check_forces: at the first sample of each run, the re-evaluated
  // contact forces summed per grain against the engine's (force_check.h);
  // an ERROR naming the grain if they differ
  bool check_forces = false;
  // keyword ledger: the every-step energy ledger booked in LIGGGHTS' own force
  // pass by the package's wrapper contact models (cum_* columns,
  // docs/compute-dissipation.md "Energy ledger"); LIGGGHTS only
  bool ledger = false;
  bool has_walls() const { return !wall_fix.empty() || !wall_bottom.empty(); }
};
inline constexpr int kMaxProfileBins = 10000;

// Which engine's pair style the compute reads: the keyword that declares the
// clipping of an attractive normal force is the pair style's own name for it.
enum class DissipationEngine { kLiggghts, kLammps };

// A keyword of the style (a list of keys after `values` ends at one).
bool is_dissipation_keyword(const std::string& s);

// Throws ArgError naming the offending keyword.
DissipationArgs parse_dissipation_args(const std::vector<std::string>& args,
                                       DissipationEngine engine = DissipationEngine::kLiggghts);

}  // namespace friction
