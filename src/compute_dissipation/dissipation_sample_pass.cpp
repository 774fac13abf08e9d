// compute dissipation: one sample. Data movement only: the contact pass in
// the force pass's state (post_force), then at the end of the step the grain
// passes, the reductions over ranks and the core's sample functions
// (src/core/dissipation_sample.h), whose formulas this file does not repeat.
#include <mpi.h>

#include <cmath>
#include <cstring>
#include <string>

#include "atom.h"
#include "domain.h"
#include "fix.h"
#include "update.h"

#include "compute_dissipation/compute_dissipation.h"
#include "core/arg_error.h"
#include "core/dissipation_profile.h"

using namespace LAMMPS_NS;

namespace {

// Stage 1 as a flat array for one MPI reduction.
constexpr int kGrainFields = 8, kWallFields = 3;
constexpr int kStage1Size = kGrainFields + 4 * kWallFields + 3 + friction::GranWallSums::kSize;

void pack(const friction::SampleInput& in, double* out) {
  const friction::GrainSums& g = in.grains;
  const double grains[kGrainFields] = {g.n, g.solid_volume, g.mass, g.y, g.vx, g.yy, g.yvx, g.kinetic};
  std::memcpy(out, grains, sizeof(grains));
  double* w = out + kGrainFields;
  for (const friction::WallSums* s : {&in.top_grains, &in.bottom_grains, &in.top_contacts, &in.bottom_contacts}) {
    w[0] = s->count;
    w[1] = s->y_sum;
    w[2] = s->vx_sum;
    w += kWallFields;
  }
  w[0] = in.n_contacts;
  w[1] = in.n_sliding;
  w[2] = in.elastic;
  in.gran_walls.to_array(w + 3);
}

friction::SampleInput unpack(const double* in) {
  friction::SampleInput s;
  friction::GrainSums& g = s.grains;
  g.n = in[0], g.solid_volume = in[1], g.mass = in[2], g.y = in[3], g.vx = in[4], g.yy = in[5], g.yvx = in[6];
  g.kinetic = in[7];
  const double* w = in + kGrainFields;
  for (friction::WallSums* t : {&s.top_grains, &s.bottom_grains, &s.top_contacts, &s.bottom_contacts}) {
    *t = {w[0], w[1], w[2]};
    w += kWallFields;
  }
  s.n_contacts = w[0];
  s.n_sliding = w[1];
  s.elastic = w[2];
  s.gran_walls = friction::GranWallSums::from_array(w + 3);
  return s;
}

// Stage 2 layout: contact rates, the slab's and the layer's sum l f, the
// kinetic bins (all grains, slab grains), the profile's raw sums.
constexpr int kRates = 5, kTensor = 9;
constexpr int kKinOffset = kRates + 2 * kTensor;
constexpr int kMom = friction::MomentumSums::kSize;

// The per-atom arrays a sample reads (one place that knows the engines' names).
struct AtomView {
  double **x, **v, **omega, *radius, *rmass;
  int* mask;
  int nlocal;
  explicit AtomView(const Atom* a)
      : x(a->x), v(a->v), omega(a->omega), radius(a->radius), rmass(a->rmass), mask(a->mask), nlocal(a->nlocal) {}
};

}  // namespace

bool ComputeDissipation::is_sample_step(bigint step) const {
  return step >= args_.start && (step - args_.start) % args_.every == 0;
}

void ComputeDissipation::sample_forces() {
  const double t0 = MPI_Wtime();
  if (first_sample_wall_ < 0) first_sample_wall_ = t0;
  stored_.clear();
  // ---- contacts: each once, from the engine's loop
  ContactTally t;
  contact_pass(t);
  force_pass_ = friction::SampleInput();
  force_pass_.n_contacts = t.n_contacts;
  force_pass_.n_sliding = t.n_sliding;
  force_pass_.elastic = elastic_factor_ * t.elastic;
  force_pass_.top_contacts = {t.wall_n[0], t.wall_y[0], t.wall_vx[0]};
  force_pass_.bottom_contacts = {t.wall_n[1], t.wall_y[1], t.wall_vx[1]};
  if (has_gran_walls()) save_half_step();  // the engine's wall contacts are taken at the end of the step
  sample_time_ += MPI_Wtime() - t0;
  pending_ = true;
}

void ComputeDissipation::gather_grains(friction::SampleInput& in) const {
  const AtomView a(atom);
  double **x = a.x, **v = a.v, **omega = a.omega, *radius = a.radius, *rmass = a.rmass;
  int* mask = a.mask;
  const int nlocal = a.nlocal;
  friction::GrainSums g;
  friction::WallSums top, bottom;
  for (int i = 0; i < nlocal; ++i) {
    // wall grains (all of them, touching or not): count, sums of y and vx
    friction::WallSums* wall = (mask[i] & wall_top_bit_) ? &top : (mask[i] & wall_bottom_bit_) ? &bottom : nullptr;
    if (wall) {
      wall->count += 1.0;
      wall->y_sum += x[i][1];
      wall->vx_sum += v[i][0];
    }
    if (!(mask[i] & groupbit)) continue;
    const double r = radius[i], m = rmass[i], y = x[i][1];
    g.n += 1.0;
    g.solid_volume += friction::sphere_volume(r);
    g.mass += m;
    g.y += y;
    g.vx += v[i][0];
    g.yy += y * y;
    g.yvx += y * v[i][0];
    g.kinetic += friction::grain_kinetic_energy(m, r, v[i], omega[i]);
  }
  in.grains = g;
  in.top_grains = top;
  in.bottom_grains = bottom;
}

void ComputeDissipation::gather_second_stage(const friction::SampleGeometry& g, std::vector<double>& buf) const {
  const AtomView a(atom);
  double **x = a.x, **v = a.v, **omega = a.omega, *radius = a.radius, *rmass = a.rmass;
  int* mask = a.mask;
  const int nlocal = a.nlocal;
  const int nkin = g.kinetic_bins.n, nprof = args_.profile_bins;
  const int prof_offset = kKinOffset + 2 * nkin * kMom;
  buf.assign(prof_offset + nprof * friction::kNumRawFields, 0.0);
  const friction::BinGrid prof_grid{g.layer.lo, g.layer.hi, nprof > 0 ? nprof : 1};
  // ---- contacts: rates with the full-step velocities (the sampler fix has just
  // sent v(t+dt), omega(t+dt) to the ghosts), stresses over the slab and the layer
  double gn = 0.0, gs_paper = 0.0, gs_actual = 0.0, gt = 0.0, stick = 0.0;
  // sum w l_a f_b (row a, column b) over the slab, and what the layer adds near
  // the walls (most contacts lie inside the slab, where both weights are 1)
  double sl[kTensor] = {}, ly_extra[kTensor] = {};
  const bool fractions = layer_.kind != friction::LayerKind::kBox;
  for (const StoredContact& sc : stored_) {
    const friction::ContactRates r = friction::contact_rates(sc.forces, v[sc.i], v[sc.j], omega[sc.i], omega[sc.j]);
    gn += r.gamma_n;
    gs_paper += r.gamma_s_paper;
    gs_actual += r.gamma_s_actual;
    gt += r.gamma_t_damp;
    stick += r.sticking_spring_power;
    const double yi = x[sc.i][1], yj = yi - sc.delta[1];
    // most contacts lie wholly inside the slab (weight 1, as branch_fraction gives)
    const bool inside = yi >= g.slab.lo && yi <= g.slab.hi && yj >= g.slab.lo && yj <= g.slab.hi;
    const double ws = (fractions && !inside) ? friction::branch_fraction(yi, yj, g.slab.lo, g.slab.hi) : 1.0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) sl[3 * a + b] += (ws * sc.delta[a]) * sc.f[b];
    if (ws != 1.0) {  // near a wall: the layer's weight differs
      const double dw = friction::branch_fraction(yi, yj, g.layer.lo, g.layer.hi) - ws;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) ly_extra[3 * a + b] += (dw * sc.delta[a]) * sc.f[b];
    }
    if (nprof > 0) {
      double* prof = buf.data() + prof_offset;
      friction::contact_bin_weights(prof_grid, yi, yj, [&](int bin, double w_true, double w_norm) {
        double* p = prof + bin * friction::kNumRawFields;
        p[friction::kRawLfYY] += (w_true * sc.delta[1]) * sc.f[1];
        p[friction::kRawLfYX] += (w_true * sc.delta[1]) * sc.f[0];
        p[friction::kRawContacts] += w_norm;
        p[friction::kRawGammaN] += w_norm * r.gamma_n;
        p[friction::kRawGammaS] += w_norm * r.gamma_s_actual;
        p[friction::kRawGammaT] += w_norm * r.gamma_t_damp;
        p[friction::kRawStick] += w_norm * r.sticking_spring_power;
      });
    }
  }
  const double rates[kRates] = {gn, gs_paper, gs_actual, gt, stick};
  std::memcpy(buf.data(), rates, sizeof(rates));
  std::memcpy(buf.data() + kRates, sl, sizeof(sl));
  for (int k = 0; k < kTensor; ++k) buf[kRates + kTensor + k] = sl[k] + ly_extra[k];
  // ---- the group's grains: momentum sums per kinetic bin (all, and the slab's:
  // all but the few near the walls)
  std::vector<friction::MomentumSums>& all = kin_all_;
  std::vector<friction::MomentumSums>& edge = kin_edge_;
  std::vector<friction::MomentumSums>& prof_mom = prof_mom_;
  all.assign(nkin, friction::MomentumSums());
  edge.assign(nkin, friction::MomentumSums());
  prof_mom.assign(nprof, friction::MomentumSums());
  const friction::BinIndex kin_index(g.kinetic_bins);
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double y = x[i][1];
    const int b = kin_index(y);
    all[b].add(rmass[i], v[i]);
    if (!(y >= g.slab.lo && y <= g.slab.hi)) edge[b].add(rmass[i], v[i]);
    if (nprof > 0) {
      const int pb = prof_grid.index(y);
      double* p = buf.data() + prof_offset + pb * friction::kNumRawFields;
      p[friction::kRawGrains] += 1.0;
      p[friction::kRawSolidVolume] += friction::sphere_volume(radius[i]);
      prof_mom[pb].add(rmass[i], v[i]);
    }
  }
  for (int b = 0; b < nkin; ++b) {
    all[b].to_array(buf.data() + kKinOffset + b * kMom);
    friction::MomentumSums slab = all[b];
    slab.subtract(edge[b]);
    slab.to_array(buf.data() + kKinOffset + (nkin + b) * kMom);
  }
  for (int b = 0; b < nprof; ++b)
    prof_mom[b].to_array(buf.data() + prof_offset + b * friction::kNumRawFields + friction::kRawMomentum);
}

void ComputeDissipation::finish_sample() {
  if (!pending_) return;
  pending_ = false;
  const double t0 = MPI_Wtime();
  // ---- stage 1: the force pass's sums and the grains, reduced
  friction::SampleInput local = force_pass_;
  gather_grains(local);
  if (has_gran_walls()) gather_gran_walls(local.gran_walls);
  double l1[kStage1Size], g1[kStage1Size];
  pack(local, l1);
  MPI_Allreduce(l1, g1, kStage1Size, MPI_DOUBLE, MPI_SUM, world);
  const friction::SampleInput in = unpack(g1);
  friction::SampleGeometry geo;
  try {
    geo = friction::sample_geometry(in, layer_, {domain->boxlo[1], domain->boxhi[1]},
                                    domain->xprd * domain->zprd, stats_.memory);
  } catch (const friction::ArgError& e) {
    fail(e.what());
  }
  // ---- stage 2: rates, stresses, kinetic and profile bins, reduced
  std::vector<double>& l2 = stage2_local_;
  std::vector<double>& g2 = stage2_global_;
  gather_second_stage(geo, l2);
  g2.resize(l2.size());
  MPI_Allreduce(l2.data(), g2.data(), static_cast<int>(l2.size()), MPI_DOUBLE, MPI_SUM, world);
  friction::ContactSums c;
  c.gamma_n = g2[0], c.gamma_s_paper = g2[1], c.gamma_s_actual = g2[2], c.gamma_t = g2[3], c.stick = g2[4];
  std::memcpy(c.slab_lf, g2.data() + kRates, sizeof(c.slab_lf));
  std::memcpy(c.layer_lf, g2.data() + kRates + kTensor, sizeof(c.layer_lf));
  const int nkin = geo.kinetic_bins.n;
  std::vector<friction::MomentumSums> all(nkin), slab(nkin);
  for (int b = 0; b < nkin; ++b) {
    all[b] = friction::MomentumSums::from_array(g2.data() + kKinOffset + b * kMom);
    slab[b] = friction::MomentumSums::from_array(g2.data() + kKinOffset + (nkin + b) * kMom);
  }
  const double gammadot_wall = wall_ ? wall_->compute_vector(friction::wall::kShearRate) : 0.0;
  const friction::SampleValues values = friction::sample_values(in, geo, c, all, slab, gammadot_wall);
  for (int k = 0; k < friction::diss::kNumSample; ++k)
    if (!std::isfinite(values.column[k]))
      fail("non-finite result in column " + std::to_string(k + 1) + " (" + friction::diss::kSampleInfo[k].key +
           ") at step " + std::to_string(update->ntimestep) + ": numerical blow-up (check the timestep)");
  stats_.add(values, geo.detached);
  run_samples_ += 1;
  run_phi_sum_ += values.column[friction::diss::kPhi];
  run_top_touched_ += geo.top_touched ? 1 : 0;
  run_bottom_touched_ += geo.bottom_touched ? 1 : 0;
  if (args_.profile_bins > 0) {
    stats_.profile.add_sample(g2.data() + kKinOffset + 2 * nkin * kMom, geo);
    stats_.profile.columns(array);  // current at every step (the sampler marks it so)
  }
  sample_time_ += MPI_Wtime() - t0;
}
