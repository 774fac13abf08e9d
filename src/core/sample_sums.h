// The per-rank sums of one sample of compute dissipation, as objects an engine
// adapter fills from its particle and contact loops and reduces over MPI
// ranks through their flat form (size / to_array / from_array: one
// MPI_Allreduce(SUM) of the array each, no hand-kept offsets), engine-independent.
//
//   stage 1 (before the layer is known): SampleInput (dissipation_sample.h),
//     filled by add_wall_grain / add_group_grain and the force pass's tally;
//   stage 2 (the layer's geometry known): SecondStageSums, filled by
//     add_contact (each stored contact with its full-step rates) and
//     add_grain (each grain of the group).
// Every weight, bin and moment is formed here; the adapter only loops.
#pragma once

#include <vector>

#include "contact_power.h"
#include "dissipation_profile.h"
#include "dissipation_sample.h"
#include "kinetic_stress.h"
#include "layer_geometry.h"

namespace friction {

// ---- stage 1
// A grain of a wall (side 0 top, 1 bottom): its count, height and x velocity.
void add_wall_grain(SampleInput& in, int side, double y, double vx);
// A grain of the group: count, solid volume, mass, kinetic energy
// (translation + rotation, grain_kinetic_energy).
void add_group_grain(SampleInput& in, double mass, double radius, const double v[3], const double omega[3]);
// The flat form of SampleInput for the reduction.
int stage1_size();
void stage1_to_array(const SampleInput& in, double* out);
SampleInput stage1_from_array(const double* in);

// ---- stage 2
// Sums of the least-squares slope of v_x(y) over the group's grains, about
// the height y0 (the layer's middle): raw moments about y = 0 cancel when the
// layer sits far from it.
struct SlopeSums {
  double n = 0.0, y = 0.0, vx = 0.0, yy = 0.0, yvx = 0.0;  // sums of 1, y - y0, v_x, (y - y0)^2, (y - y0) v_x
  double slope() const;  // d v_x / d y; 0 with fewer than two heights
};

class SecondStageSums {
 public:
  // g: the sample's geometry; fractions: weight branch vectors by their part
  // in the slab and the layer (false for the whole box, where a periodic y
  // makes fractions meaningless); profile_bins: 0 for none.
  SecondStageSums(const SampleGeometry& g, bool fractions, int profile_bins);

  // A stored contact: its rates with the full-step velocities, the height of
  // grain i, the branch vector x_i - x_j and the total contact force on i.
  void add_contact(const ContactRates& r, double y_i, const double delta[3], const double f[3]);
  // A grain of the group (centre at height y).
  void add_grain(double y, double mass, double radius, const double v[3]);

  int size() const;
  void to_array(double* out) const;
  void from_array(const double* in);  // the same geometry's reduced array

  // The results, after from_array of the reduced array.
  ContactSums contacts() const;
  const std::vector<MomentumSums>& kinetic_all() const { return kin_all_; }
  std::vector<MomentumSums> kinetic_slab() const;  // all grains but those outside the slab
  const double* profile_raw() const { return profile_.data(); }  // bins x kNumRawFields
  double profile_slope() const { return slope_.slope(); }

 private:
  struct Part {
    double* data;
    std::size_t n;
  };
  std::vector<Part> parts() const;  // the flat form's parts, in order
  SampleGeometry g_;
  bool fractions_;
  int nprof_;
  BinGrid prof_grid_;
  BinIndex kin_index_;
  // gamma_n, gamma_s_paper, gamma_s_actual, gamma_t, stick, gamma_r, roll_spring, gamma_p, gamma_r_visc,
  // gamma_tw, gamma_tw_visc, twist_spring: all of them in the flat form (parts())
  static constexpr int kRates = 12;
  double rates_[kRates] = {};
  // sum w l_a f_b (row a, column b) over the slab, and what the layer adds near
  // the walls (most contacts lie inside the slab, where both weights are 1)
  double slab_lf_[9] = {}, layer_extra_[9] = {};
  SlopeSums slope_;
  std::vector<MomentumSums> kin_all_, kin_edge_;  // per kinetic bin: all grains, those outside the slab
  std::vector<double> profile_;
};

}  // namespace friction
