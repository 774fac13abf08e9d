#include "sample_sums.h"

#include <cstring>

namespace friction {

// ---- stage 1

void add_wall_grain(SampleInput& in, int side, double y, double vx) {
  WallSums& w = side == 0 ? in.top_grains : in.bottom_grains;
  w.count += 1.0;
  w.y_sum += y;
  w.vx_sum += vx;
}

void add_group_grain(SampleInput& in, double mass, double radius, const double v[3], const double omega[3]) {
  GrainSums& g = in.grains;
  g.n += 1.0;
  g.solid_volume += sphere_volume(radius);
  g.mass += mass;
  g.kinetic += grain_kinetic_energy(mass, radius, v, omega);
}

namespace {
constexpr int kGrainFields = 4, kWallFields = 3, kTallyFields = 7;
}

int stage1_size() { return kGrainFields + 4 * kWallFields + kTallyFields + GranWallSums::kSize; }

void stage1_to_array(const SampleInput& in, double* out) {
  const GrainSums& g = in.grains;
  const double grains[kGrainFields] = {g.n, g.solid_volume, g.mass, g.kinetic};
  std::memcpy(out, grains, sizeof(grains));
  double* w = out + kGrainFields;
  for (const WallSums* s : {&in.top_grains, &in.bottom_grains, &in.top_contacts, &in.bottom_contacts}) {
    w[0] = s->count;
    w[1] = s->y_sum;
    w[2] = s->vx_sum;
    w += kWallFields;
  }
  w[0] = in.n_contacts;
  w[1] = in.n_sliding;
  w[2] = in.elastic;
  w[3] = in.n_roll_limit;
  w[4] = in.roll_elastic;
  w[5] = in.cohesive;
  w[6] = in.pulloff;
  in.gran_walls.to_array(w + kTallyFields);
}

SampleInput stage1_from_array(const double* in) {
  SampleInput s;
  GrainSums& g = s.grains;
  g.n = in[0], g.solid_volume = in[1], g.mass = in[2], g.kinetic = in[3];
  const double* w = in + kGrainFields;
  for (WallSums* t : {&s.top_grains, &s.bottom_grains, &s.top_contacts, &s.bottom_contacts}) {
    *t = {w[0], w[1], w[2]};
    w += kWallFields;
  }
  s.n_contacts = w[0];
  s.n_sliding = w[1];
  s.elastic = w[2];
  s.n_roll_limit = w[3];
  s.roll_elastic = w[4];
  s.cohesive = w[5];
  s.pulloff = w[6];
  s.gran_walls = GranWallSums::from_array(w + kTallyFields);
  return s;
}

// ---- stage 2

double SlopeSums::slope() const {
  if (!(n > 0.0)) return 0.0;
  const double y_mid = y / n;
  const double y_var = yy / n - y_mid * y_mid;
  return y_var > 0 ? (yvx / n - y_mid * vx / n) / y_var : 0.0;
}

namespace {
constexpr int kTensor = 9, kSlopeFields = 5;
constexpr int kMom = MomentumSums::kSize;
}  // namespace

SecondStageSums::SecondStageSums(const SampleGeometry& g, bool fractions, int profile_bins)
    : g_(g),
      fractions_(fractions),
      nprof_(profile_bins > 0 ? profile_bins : 0),
      prof_grid_{g.layer.lo, g.layer.hi, profile_bins > 0 ? profile_bins : 1},
      kin_index_(g.kinetic_bins),
      kin_all_(g.kinetic_bins.n),
      kin_edge_(g.kinetic_bins.n),
      profile_(static_cast<std::size_t>(nprof_) * kNumRawFields, 0.0) {}

void SecondStageSums::add_contact(const ContactRates& r, double y_i, const double delta[3], const double f[3]) {
  rates_[0] += r.gamma_n;
  rates_[1] += r.gamma_s_paper;
  rates_[2] += r.gamma_s_actual;
  rates_[3] += r.gamma_t_damp;
  rates_[4] += r.sticking_spring_power;
  rates_[5] += r.gamma_r;
  rates_[6] += r.roll_spring_power;
  rates_[7] += r.gamma_p;
  rates_[8] += r.gamma_r_visc;
  rates_[9] += r.gamma_tw;
  rates_[10] += r.gamma_tw_visc;
  rates_[11] += r.twist_spring_power;
  const double y_j = y_i - delta[1];
  const StressWeights w = stress_weights(g_, fractions_, y_i, y_j);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) slab_lf_[3 * a + b] += (w.slab * delta[a]) * f[b];
  if (w.slab != 1.0) {  // near a wall: the layer's weight differs
    const double dw = w.layer - w.slab;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) layer_extra_[3 * a + b] += (dw * delta[a]) * f[b];
  }
  if (nprof_ == 0) return;
  contact_bin_weights(prof_grid_, y_i, y_j, [&](int bin, double w_true, double w_norm) {
    double* p = profile_.data() + bin * kNumRawFields;
    p[kRawLfYY] += (w_true * delta[1]) * f[1];
    p[kRawLfYX] += (w_true * delta[1]) * f[0];
    p[kRawContacts] += w_norm;
    p[kRawGammaN] += w_norm * r.gamma_n;
    p[kRawGammaS] += w_norm * r.gamma_s_actual;
    p[kRawGammaT] += w_norm * r.gamma_t_damp;
    p[kRawStick] += w_norm * r.sticking_spring_power;
  });
}

void SecondStageSums::add_grain(double y, double mass, double radius, const double v[3]) {
  const int b = kin_index_(y);
  kin_all_[b].add(mass, v);
  if (!(y >= g_.slab.lo && y <= g_.slab.hi)) kin_edge_[b].add(mass, v);
  const double yc = y - 0.5 * (g_.layer.lo + g_.layer.hi);
  slope_.n += 1.0;
  slope_.y += yc;
  slope_.vx += v[0];
  slope_.yy += yc * yc;
  slope_.yvx += yc * v[0];
  if (nprof_ == 0) return;
  double* p = profile_.data() + prof_grid_.index(y) * kNumRawFields;
  p[kRawGrains] += 1.0;
  p[kRawSolidVolume] += sphere_volume(radius);
  MomentumSums m = MomentumSums::from_array(p + kRawMomentum);
  m.add(mass, v);
  m.to_array(p + kRawMomentum);
}

// The parts of the flat form, in order: one list for size, to_array and from_array.
std::vector<SecondStageSums::Part> SecondStageSums::parts() const {
  static_assert(sizeof(SlopeSums) == kSlopeFields * sizeof(double), "SlopeSums: doubles only");
  static_assert(sizeof(MomentumSums) == kMom * sizeof(double), "MomentumSums: doubles only");
  auto* self = const_cast<SecondStageSums*>(this);
  return {{self->rates_, SecondStageSums::kRates},
          {self->slab_lf_, kTensor},
          {self->layer_extra_, kTensor},
          {&self->slope_.n, kSlopeFields},
          {reinterpret_cast<double*>(self->kin_all_.data()), kin_all_.size() * kMom},
          {reinterpret_cast<double*>(self->kin_edge_.data()), kin_edge_.size() * kMom},
          {self->profile_.data(), profile_.size()}};
}

int SecondStageSums::size() const {
  std::size_t n = 0;
  for (const Part& p : parts()) n += p.n;
  return static_cast<int>(n);
}

void SecondStageSums::to_array(double* out) const {
  for (const Part& p : parts()) {
    std::memcpy(out, p.data, p.n * sizeof(double));
    out += p.n;
  }
}

void SecondStageSums::from_array(const double* in) {
  for (const Part& p : parts()) {
    std::memcpy(p.data, in, p.n * sizeof(double));
    in += p.n;
  }
}

ContactSums SecondStageSums::contacts() const {
  ContactSums c;
  c.gamma_n = rates_[0], c.gamma_s_paper = rates_[1], c.gamma_s_actual = rates_[2], c.gamma_t = rates_[3];
  c.stick = rates_[4];
  c.gamma_r = rates_[5];
  c.roll_spring = rates_[6];
  c.gamma_p = rates_[7];
  c.gamma_r_visc = rates_[8];
  c.gamma_tw = rates_[9];
  c.gamma_tw_visc = rates_[10];
  c.twist_spring = rates_[11];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      c.slab_lf[a][b] = slab_lf_[3 * a + b];
      c.layer_lf[a][b] = slab_lf_[3 * a + b] + layer_extra_[3 * a + b];
    }
  return c;
}

std::vector<MomentumSums> SecondStageSums::kinetic_slab() const {
  std::vector<MomentumSums> slab = kin_all_;
  for (std::size_t b = 0; b < slab.size(); ++b) slab[b].subtract(kin_edge_[b]);
  return slab;
}

}  // namespace friction
