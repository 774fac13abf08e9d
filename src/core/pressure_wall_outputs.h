// The outputs of fix pressure/wall from one force pass, engine-independent:
// the walls' stresses, gap, powers, the work of the walls on the grains
// (trapezoid rule over the steps), and the shear rate between the walls.
// Columns: pressure_wall_columns.def. Signs: F(wall) is the force of
// everything else on that wall's grains; a normal stress is > 0 compressive,
// a shear stress > 0 when the top wall moves +x, a power > 0 into the grains.
#pragma once

#include "columns.h"

namespace friction {

// Sums over the wall grains (one rank's, then reduced over all ranks by one
// MPI_Allreduce of the flat form).
struct WallForceSums {
  double top_force[3] = {0, 0, 0};     // force of everything else on the top wall grains [force]
  double bottom_force[3] = {0, 0, 0};  // the same for the bottom wall
  double top_y = 0.0, bottom_y = 0.0;  // sums of the wall grains' y [length]
  double escaped = 0.0;  // other grains beyond the walls' outermost grain centres
  static constexpr int kSize = 9;
  void to_array(double* out) const;
  static WallForceSums from_array(const double* in);
};

// The walls' velocities in this step [length/time].
struct WallMotion {
  double vx_top = 0.0, vx_bottom = 0.0;  // x velocities of the top and the bottom wall
  double vy = 0.0;                       // y velocity of the top (servo) wall
};

// The power of the walls on the grains, -(F(top).V(top) + F(bottom).V(bottom)) [energy/time].
double wall_power(const WallForceSums& s, const WallMotion& m);

// The work of the walls since the fix was defined: the trapezoid rule over
// the steps' powers (the first step after set-up starts it). Kept in restart files.
struct TrapezoidWork {
  double work = 0.0, last_power = 0.0;
  bool have_power = false;
  // This step's power; `accumulate` false at set-up (no step taken).
  void add(double power, double dt, bool accumulate);
};

// Every column: s the reduced sums, the wall grain counts, the box's x z area
// [length^2], the target pressure of this step [force/area], w the work so far.
// The gap is the distance of the walls' centroids; the top wall's centroid is
// returned in *top_centroid, the bottom's in *bottom_centroid.
void pressure_wall_columns(const WallForceSums& s, double top_count, double bottom_count, const WallMotion& m,
                           double area, double pressure, const TrapezoidWork& w, double out[wall::kNumColumns],
                           double* top_centroid, double* bottom_centroid);

}  // namespace friction
