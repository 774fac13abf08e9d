// The kinetic (streaming) stress of a group of grains, engine-independent:
//
//   sigma^k_ab = (1/V) sum_i m_i v'_ia v'_ib,   v'_i = v_i - u(y_i)
//
// compressive-positive like the contact stress sum l f / V (it is the
// kinetic part of LAMMPS' pressure tensor), so that the total stress is
// (sum l f + sum m v' v') / V. u(y) is the mean velocity profile, defined
// sample by sample as the mass-weighted mean velocity of the grains in each
// bin of a BinGrid across the layer (layer_geometry.h; bins about one grain
// diameter high, bins_of_diameter). Rotations do not enter: a grain's spin
// transports no linear momentum across a plane, so it is not part of the
// momentum flux whose balance the stress expresses.
//
// Sums are accumulated per bin from the grains (MomentumSums), reduced over
// MPI ranks by the adapter, and turned into fluctuation sums here:
//   sum m (v - u)(v - u) = S - u P^T - P u^T + M u u^T,  u = P_bin / M_bin,
// where (M, P, S) are the mass, momentum and sum of m v v of the grains
// counted (all of the bin's, or a part of them, such as those in the slab).
#pragma once

namespace friction {

// Symmetric-tensor component order of MomentumSums::s and of the outputs.
enum Sym : int { kXX = 0, kYY, kZZ, kXY, kXZ, kYZ, kNumSym };

struct MomentumSums {
  double m = 0.0;                     // sum m [mass]
  double p[3] = {0, 0, 0};            // sum m v [mass length/time]
  double s[kNumSym] = {0, 0, 0, 0, 0, 0};  // sum m v_a v_b [energy]
  static constexpr int kSize = 1 + 3 + kNumSym;  // doubles, for MPI reductions

  void add(double mass, const double v[3]) {
    m += mass;
    const double px = mass * v[0], py = mass * v[1], pz = mass * v[2];
    p[0] += px;
    p[1] += py;
    p[2] += pz;
    s[kXX] += px * v[0];
    s[kYY] += py * v[1];
    s[kZZ] += pz * v[2];
    s[kXY] += px * v[1];
    s[kXZ] += px * v[2];
    s[kYZ] += py * v[2];
  }
  void subtract(const MomentumSums& o) {  // the sums of the grains of *this not in o (o a subset)
    m -= o.m;
    for (int a = 0; a < 3; ++a) p[a] -= o.p[a];
    for (int k = 0; k < kNumSym; ++k) s[k] -= o.s[k];
  }
  void to_array(double* out) const;  // kSize doubles
  static MomentumSums from_array(const double* in);
};

// sum m v'_a v'_b over the grains in `part`, with v' relative to the mean
// velocity of the grains in `bin` (part is a subset of bin, or bin itself).
// All zeros when the bin has no mass. [energy]
void fluctuation_sums(const MomentumSums& part, const MomentumSums& bin, double out[kNumSym]);

// Kinetic energy of a solid sphere, translation + rotation (I = 0.4 m r^2) [energy].
inline double grain_kinetic_energy(double m, double r, const double v[3], const double w[3]) {
  return 0.5 * m * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) +
         0.5 * 0.4 * m * r * r * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
}

// The 3x3 tensor of a symmetric sum divided by a volume (0 if volume <= 0).
void symmetric_tensor(const double sym[kNumSym], double volume, double out[3][3]);

}  // namespace friction
