// One sample of compute dissipation, engine-independent: from the sums an
// engine adapter gathers (and reduces over MPI ranks) to the values of the
// per-sample columns (dissipation_columns.def). Two stages, because the
// layer's bounds decide how the second stage's sums are weighted:
//
//   1. force pass + a pass over the grains  -> SampleInput
//      sample_geometry(): the layer, the slab, the mean diameter, the shear
//      rate, the bins of the kinetic stress's velocity profile
//   2. a pass over the stored contacts (rates, stresses weighted by
//      branch_fraction over the slab and over the layer) and one over the
//      group's grains (MomentumSums per kinetic bin)  -> ContactSums, bins
//      sample_values(): the columns, through friction_quantities().
//
// The adapter only moves data; every formula is here or in the modules it
// calls (layer_geometry.h, kinetic_stress.h, friction_law.h).
#pragma once

#include <vector>

#include "columns.h"
#include "contact_power.h"
#include "friction_law.h"
#include "kinetic_stress.h"
#include "layer_geometry.h"

namespace friction {

// Sums over the group's grains [SI-consistent units].
struct GrainSums {
  double n = 0.0;             // grains
  double solid_volume = 0.0;  // sum 4/3 pi r^3
  double mass = 0.0;
  double kinetic = 0.0;       // translational + rotational kinetic energy
};

// Sums over the group's contacts with `fix wall/gran` walls (primitive and
// mesh), rates with the full-step velocities relative to the wall's velocity
// at the contact (contact_power.h: wall_contact_forces, wall_power_input).
// Kept apart from the pair style's contacts: they enter the wg_* columns only.
class WallContactSink;  // contact_rates_split.h

struct GranWallSums {
  double n_contacts = 0.0, n_sliding = 0.0;
  double elastic = 0.0;  // the wall laws' elastic energy [energy]
  double gamma_n = 0.0, gamma_s_paper = 0.0, gamma_s_actual = 0.0, gamma_t = 0.0, stick = 0.0;
  double power_in = 0.0;  // sum F . v_wall [energy/time]
  double force[3] = {0.0, 0.0, 0.0};  // sum of the walls' forces on the grains [force]
  double gamma_r = 0.0, roll_spring = 0.0;  // the wall laws' rolling resistance (contact_power.h) [energy/time]
  double cohesive = 0.0;  // the cohesion's potential energy (in elastic too) [energy]
  double gamma_p = 0.0;   // hooke/hysteresis's plastic loss (contact_power.h) [energy/time]
  double gamma_r_visc = 0.0;  // the epsd models' rolling dashpot [energy/time]
  double gamma_tw = 0.0, gamma_tw_visc = 0.0, twist_spring = 0.0;  // the twisting torques' (contact_power.h)
  // contacts that formed with the grain already inside the wall (its centre
  // on the wall's outside a step before: LAMMPS fix wall/gran/region, whose
  // wall acts on the inside only), found every step since the last sample:
  // their count, and their stored energy at formation over the time since
  // it, the energy they put in without any work [-], [energy/time]
  double n_entries = 0.0, entry = 0.0;
  // LAMMPS fix wall/gran granular jkr: the stored energy of the wall contacts
  // that broke since the last sample, over the time since it [energy/time]
  double gamma_jkr = 0.0;
  static constexpr int kSize = 23;
  // Not summed (not in the flat form): if set, add_contact hands it each
  // contact's grain and rates (compute dissipation/atom and /local).
  WallContactSink* sink = nullptr;
  // One wall contact (in_contact) into the sums: its force pass c, forces
  // and full-step rates r, the law's elastic factor (0 when the force pass
  // gives the stored energy), the wall's velocity at the contact; its force
  // and torque on the grain added to grain_force_torque[0..5] if not null;
  // `grain`, the grain's local index, for the sink.
  void add_contact(const ContactForcePass& c, const ContactForces& forces, const ContactRates& r,
                   double elastic_factor, const double v_wall[3], double* grain_force_torque, int grain = -1);
  void to_array(double* out) const;
  static GranWallSums from_array(const double* in);
};

// Stage 1: what the force pass and the first grain pass give (reduced).
struct SampleInput {
  GrainSums grains;
  WallSums top_grains, bottom_grains;      // all grains of each wall (count, sum y, sum v_x)
  WallSums top_contacts, bottom_contacts;  // per contact of the group with that wall's grains
  double n_contacts = 0.0, n_sliding = 0.0;
  double elastic = 0.0;  // stored energy of the counted contacts: the law's spring + the cohesion's [energy]
  double cohesive = 0.0;  // the cohesion's potential energy, <= 0 (contact_cohesion.h) [energy]
  double n_roll_limit = 0.0;  // contacts whose rolling torque is at its limit
  double roll_elastic = 0.0;  // stored energy of their rolling springs (rolling_spring_energy) [energy]
  GranWallSums gran_walls;  // contacts with fix wall/gran walls
  // LAMMPS pair_style granular's jkr: the stored energy of the contacts that
  // broke at pull-off since the last sample, per unit time [energy/time]
  double pulloff = 0.0;
};

// Persists between samples (and through restart files): the offset of the
// touching wall grains' mean height from each wall's mean (wall_bound()).
struct LayerMemory {
  double top_offset = 0.0, bottom_offset = 0.0;
};

struct SampleGeometry {
  Interval layer;          // [y_lo, y_hi]: the walls' bounds, or the box without walls
  Interval slab;           // inner_slab() of the layer
  double area = 0.0;       // x z of the box [length^2]
  double volume = 0.0;     // area h
  double d = 0.0;          // mean_diameter() of the group
  double v_top = 0.0, v_bottom = 0.0;  // walls' x velocities (0 without walls)
  bool detached = false;   // a wall touched no grain of the group
  bool top_touched = false, bottom_touched = false;
  bool walls = false;      // the layer is bounded by walls of grains
  double shear_rate = 0.0;        // (v_top - v_bottom) / h between walls, else the profile slope
  double gammadot_profile = 0.0;  // least-squares slope of v_x(y) over the group's grains (stage 2)
  BinGrid kinetic_bins;    // the velocity profile the kinetic stress subtracts
  // Stage 2's slope of v_x(y) (sample_sums.h): gammadot_profile, and the
  // shear rate where no walls give one.
  void set_profile_slope(double slope) {
    gammadot_profile = slope;
    if (!walls) shear_rate = slope;
  }
};

// Where the layer comes from: the box (no keyword; V is the whole box), fixed
// bounds (keyword `layer`: no wall grains, so the slab is the layer and the
// shear rate is the profile's slope), or walls of grains (`wall`,
// `wall_groups`: bounds where the group touches them, the inner slab, the
// walls' velocity difference over h).
enum class LayerKind { kBox, kFixed, kWalls };
struct LayerSpec {
  LayerKind kind = LayerKind::kBox;
  Interval fixed;  // kFixed
};

// Throws ArgError("wall", ...) when a wall group has no grains or the top
// wall is not above the bottom wall. `box_y`: the box's y extent.
SampleGeometry sample_geometry(const SampleInput& in, const LayerSpec& spec, const Interval& box_y, double area,
                               LayerMemory& memory);

// Stage 2 sums over the stored contacts (rates with the full-step velocities).
struct ContactSums {
  double gamma_n = 0.0, gamma_s_paper = 0.0, gamma_s_actual = 0.0, gamma_t = 0.0, stick = 0.0;
  double gamma_r = 0.0, roll_spring = 0.0;  // rolling: Gamma_r, the springs' work
  double gamma_p = 0.0;  // hooke/hysteresis: Gamma_p
  double gamma_r_visc = 0.0;  // epsd, epsd3: the rolling dashpot's dissipation
  double gamma_tw = 0.0, gamma_tw_visc = 0.0, twist_spring = 0.0;  // twisting: at the limit, dashpot, spring
  double slab_lf[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};   // sum w_slab l_a f_b
  double layer_lf[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};  // sum w_layer l_a f_b
};

// Weights of one contact whose branch vector runs from y_i to y_j: its
// fraction inside the slab and inside the layer (branch_fraction; 1 and 1
// without `fractions`, for the box, where a periodic y would make fractions
// meaningless). A contact wholly inside the slab, most of them, has 1 and 1
// without a division.
struct StressWeights {
  double slab = 1.0, layer = 1.0;
};
inline StressWeights stress_weights(const SampleGeometry& g, bool fractions, double y_i, double y_j) {
  StressWeights w;
  const bool inside = y_i >= g.slab.lo && y_i <= g.slab.hi && y_j >= g.slab.lo && y_j <= g.slab.hi;
  if (fractions && !inside) {
    w.slab = branch_fraction(y_i, y_j, g.slab.lo, g.slab.hi);
    w.layer = branch_fraction(y_i, y_j, g.layer.lo, g.layer.hi);
  }
  return w;
}

struct SampleValues {
  double column[diss::kNumSample] = {};
  double contact_work = 0.0;  // all contact work: total dissipation + the springs' (sticking, rolling) work
  double gdot_v = 0.0;        // |gammadot| V
  FrictionQuantities quantities;
};

// `kin_all[b]`, `kin_slab[b]`: MomentumSums of the group's grains in kinetic
// bin b, all of them and those whose centre is in the slab.
// `gammadot_wall`: fix pressure/wall's shear rate (0 without `wall`).
SampleValues sample_values(const SampleInput& in, const SampleGeometry& g, const ContactSums& c,
                           const std::vector<MomentumSums>& kin_all, const std::vector<MomentumSums>& kin_slab,
                           double gammadot_wall);

}  // namespace friction
