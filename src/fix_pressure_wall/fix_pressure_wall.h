// fix pressure/wall: two groups of grains driven as rigid, rough walls for
// constant-pressure simple shear (Hurley & Andrade 2015, Sect. 3.1).
//
//   fix ID group-ID pressure/wall bottom Gb top Gt pressure P [vx V] [shear both|top]
//                                 [mass M] [zeta Z] [values KEY ...]
//
// The bottom wall is fixed in y; the top wall is a piston servo-controlled so
// that the time-averaged y force of the grains on it equals P times the
// periodic x-z area (src/core/pressure_servo.h). In x the walls move at +V
// (top) and -V (bottom) or, with `shear top`, +V and 0. Wall grains keep
// their arrangement (rigid translation), have zero spin and zero z velocity,
// and must not be integrated by any other fix. group-ID is not used (give
// `all`). Output: a global vector, columns in src/core/pressure_wall_columns.def
// (docs/fix-pressure-wall.md).
#pragma once

#include <vector>

#include "fix.h"
#include "core/columns.h"
#include "core/pressure_servo.h"
#include "core/pressure_wall_args.h"
#include "core/pressure_wall_outputs.h"

namespace LAMMPS_NS {

class FixPressureWall : public Fix {
 public:
  FixPressureWall(class LAMMPS* lmp, int narg, char** arg);
  ~FixPressureWall() override = default;

  int setmask() override;
  void init() override;
  void setup(int vflag) override;
  void initial_integrate(int vflag) override;
  void post_force(int vflag) override;
  void final_integrate() override;
  double compute_vector(int n) override;
  void write_restart(FILE* fp) override;
  void restart(char* buf) override;
  // "top_groupbit", "bottom_groupbit" (int, dim 0): the wall groups, for
  // computes that classify wall contacts (compute dissipation's `wall`);
  // "columns" (double, dim 1): every column in pressure_wall_columns.def's
  // order, whatever keyword values publishes (other styles read it by key).
  void* extract(const char* name, int& dim) override;

 private:
  // Sums over the wall grains of this rank, reduced over all ranks.
  friction::WallForceSums reduce_wall_sums() const;
  double evaluate(const friction::NumberOrVariable& v, const char* keyword) const;
  int find_variable(const friction::NumberOrVariable& v, const char* keyword) const;
  void check_other_integrators() const;
  void set_wall_velocities();   // evaluates vx and pressure for this step
  void setup_servo();           // piston parameters from the current pressure
  void check_servo(const friction::ServoParams& p) const;  // ERROR naming zeta or mass if dt cannot resolve it
  void apply_velocities();      // wall grains: v = wall velocity, omega = 0
  void measure(bool accumulate);  // output columns from the last force pass
  void print_output_map();        // the key of each f_ID[n] in the log, at the first init
  [[noreturn]] void fail(const std::string& msg) const;

  friction::PressureWallArgs args_;
  int bottom_bit_ = 0, top_bit_ = 0;
  int pressure_var_ = -1, vx_var_ = -1;
  double top_count_ = 0.0, bottom_count_ = 0.0;
  double min_radius_ = 0.0;
  double top_extent_ = 0.0;  // highest point of the top wall above its centroid
  double top_reach_ = 0.0;   // highest grain centre of the top wall above its centroid
  double bottom_reach_ = 0.0;  // lowest grain centre of the bottom wall below its centroid (> 0)
  double top_centroid_ = 0.0, bottom_centroid_ = 0.0;  // of the last force pass

  double density_ = 0.0;     // mean grain density [mass/length^3], for the dashpot
  double mean_diameter_ = 0.0;  // for the printed pressure time scale [length]
  friction::PistonServo servo_;
  friction::WallForceSums sums_{};  // from the last force pass

  // Wall velocities in x for this step [length/time].
  double vx_top_ = 0.0, vx_bottom_ = 0.0;
  double pressure_ = 0.0;  // target of this step [force/area]

  // Output, refreshed after each force pass (see compute_vector).
  double out_[friction::wall::kNumColumns] = {};
  friction::TrapezoidWork work_;  // the walls' work on the grains [energy]
  std::vector<int> values_at_;    // keyword values: positions in the full layout; empty: all
  bool map_printed_ = false;
  bool initialized_ = false;  // init() ran (`run N pre no` skips it)
  bigint defined_at_ = 0;     // the step the fix was defined at
};

}  // namespace LAMMPS_NS
