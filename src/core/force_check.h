// The opt-in force check of compute dissipation (keyword check_forces): the
// contact forces it re-evaluates, summed per grain, against the engine's own
// per-grain forces of the same force pass, engine-independent.
//
// The adapter fills, per atom tag t (0-based), ours[3t..3t+2] (the sum of the
// re-evaluated pair contacts' forces on the grain, of its counted wall
// contacts, and of gravity) and engine[3t..] (the engine's force on it when
// the compute samples), and checked[t] = 1 for the grains compared; the three
// arrays are summed over the MPI ranks first (each contact is stored on one
// rank, each grain is local on one).
#pragma once

#include <vector>

namespace friction {

// Largest |ours - engine| allowed, relative to the largest |engine| of the
// checked grains: the re-evaluation is the engine's own arithmetic (1e-14 is
// typical), so anything beyond round-off is a law or setting not modelled.
inline constexpr double kForceCheckTolerance = 1e-9;

struct ForceCheck {
  long checked = 0;         // grains compared
  double scale = 0.0;       // the largest |engine force| of them [force]
  double worst = 0.0;       // the largest |ours - engine| / scale
  long worst_tag = -1;      // its grain's tag (1-based), -1 if none
  double ours[3] = {0, 0, 0}, engine[3] = {0, 0, 0};  // that grain's forces
  bool passed() const { return worst <= kForceCheckTolerance; }
};

// scale_floor: the scale is at least this (e.g. the largest contact force:
// grains at rest have net forces near 0, and round-off is that of the
// contact forces they sum)
ForceCheck compare_forces(const std::vector<double>& ours, const std::vector<double>& engine,
                          const std::vector<double>& checked, double scale_floor = 0.0);

}  // namespace friction
