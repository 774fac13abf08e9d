#include "dissipation_sample.h"

#include <cmath>

#include "arg_error.h"
#include "contact_rates_split.h"

namespace friction {

void GranWallSums::to_array(double* out) const {
  const double v[kSize] = {n_contacts, n_sliding, elastic,  gamma_n,  gamma_s_paper, gamma_s_actual, gamma_t,
                           stick,      power_in,  force[0], force[1], force[2],      gamma_r,        roll_spring,
                           cohesive,   gamma_p,   gamma_r_visc,  gamma_tw,       gamma_tw_visc,  twist_spring,
                           n_entries,  entry,     gamma_jkr};
  for (int k = 0; k < kSize; ++k) out[k] = v[k];
}

void GranWallSums::add_contact(const ContactForcePass& c, const ContactForces& forces, const ContactRates& r,
                               double elastic_factor, const double v_wall[3], double* grain_force_torque,
                               int grain) {
  if (sink) sink->wall_contact(grain, r);
  n_contacts += 1.0;
  n_sliding += c.sliding ? 1.0 : 0.0;
  elastic += elastic_factor * c.fn_elastic * c.deltan + c.cohesion_energy + c.hysteresis_energy;
  cohesive += c.cohesion_energy;
  gamma_n += r.gamma_n;
  gamma_s_paper += r.gamma_s_paper;
  gamma_s_actual += r.gamma_s_actual;
  gamma_t += r.gamma_t_damp;
  stick += r.sticking_spring_power;
  gamma_r += r.gamma_r;
  gamma_p += r.gamma_p;
  gamma_r_visc += r.gamma_r_visc;
  roll_spring += r.roll_spring_power;
  gamma_tw += r.gamma_tw;
  gamma_tw_visc += r.gamma_tw_visc;
  twist_spring += r.twist_spring_power;
  power_in += wall_power_input(c, v_wall);
  double f[3];
  total_force(c, f);
  for (int k = 0; k < 3; ++k) force[k] += f[k];
  if (grain_force_torque) {
    double torque[3], none[3];
    contact_torques(forces, torque, none);
    for (int k = 0; k < 3; ++k) {
      grain_force_torque[k] += f[k];
      grain_force_torque[3 + k] += torque[k];
    }
  }
}

GranWallSums GranWallSums::from_array(const double* in) {
  GranWallSums s;
  s.n_contacts = in[0], s.n_sliding = in[1], s.elastic = in[2], s.gamma_n = in[3], s.gamma_s_paper = in[4];
  s.gamma_s_actual = in[5], s.gamma_t = in[6], s.stick = in[7], s.power_in = in[8];
  s.force[0] = in[9], s.force[1] = in[10], s.force[2] = in[11];
  s.gamma_r = in[12], s.roll_spring = in[13], s.cohesive = in[14], s.gamma_p = in[15];
  s.gamma_r_visc = in[16];
  s.gamma_tw = in[17], s.gamma_tw_visc = in[18], s.twist_spring = in[19];
  s.n_entries = in[20], s.entry = in[21], s.gamma_jkr = in[22];
  return s;
}

SampleGeometry sample_geometry(const SampleInput& in, const LayerSpec& spec, const Interval& box_y, double area,
                               LayerMemory& memory) {
  SampleGeometry g;
  g.area = area;
  g.layer = spec.kind == LayerKind::kFixed ? spec.fixed : box_y;
  const bool walls = spec.kind == LayerKind::kWalls;
  if (walls) {
    if (!(in.top_grains.count > 0.0 && in.bottom_grains.count > 0.0))
      throw ArgError("wall", "a wall group has no grains");
    const WallBound top = wall_bound(in.top_contacts, in.top_grains, memory.top_offset);
    const WallBound bottom = wall_bound(in.bottom_contacts, in.bottom_grains, memory.bottom_offset);
    g.layer = {bottom.y, top.y};
    g.v_top = top.vx;
    g.v_bottom = bottom.vx;
    g.detached = !(top.touched && bottom.touched);
    g.top_touched = top.touched;
    g.bottom_touched = bottom.touched;
    if (!(g.layer.hi > g.layer.lo)) throw ArgError("wall", "the top wall is not above the bottom wall");
  }
  const double h = g.layer.length();
  g.volume = area * h;
  g.d = mean_diameter(in.grains.solid_volume, in.grains.n);
  g.slab = inner_slab(g.layer, g.d, walls);
  g.walls = walls;
  g.shear_rate = walls ? (g.v_top - g.v_bottom) / h : 0.0;  // without walls: set_profile_slope() in stage 2
  g.kinetic_bins = {g.layer.lo, g.layer.hi, bins_of_diameter(h, g.d)};
  return g;
}

SampleValues sample_values(const SampleInput& in, const SampleGeometry& g, const ContactSums& c,
                           const std::vector<MomentumSums>& kin_all, const std::vector<MomentumSums>& kin_slab,
                           double gammadot_wall) {
  using namespace diss;
  FrictionSample fs;
  fs.n_grains = in.grains.n;
  fs.n_contacts = in.n_contacts;
  fs.n_sliding = in.n_sliding;
  fs.sum_gamma_n = c.gamma_n;
  fs.sum_gamma_s_paper = c.gamma_s_paper;
  fs.sum_gamma_s_actual = c.gamma_s_actual;
  fs.sum_gamma_t_damp = c.gamma_t;
  fs.sum_stick_power = c.stick;
  fs.sum_gamma_r = c.gamma_r;
  fs.sum_roll_spring_power = c.roll_spring;
  fs.sum_gamma_p = c.gamma_p;
  fs.sum_gamma_r_visc = c.gamma_r_visc;
  fs.sum_gamma_tw = c.gamma_tw;
  fs.sum_gamma_tw_visc = c.gamma_tw_visc;
  fs.sum_twist_spring_power = c.twist_spring;
  fs.sum_gamma_jkr = in.pulloff;
  fs.solid_volume = in.grains.solid_volume;
  fs.volume = g.volume;
  // friction_quantities divides by the layer volume: the slab's sums scaled to it
  // (the slab average of the contact stress)
  const double slab_to_layer = g.layer.length() / g.slab.length();
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) fs.branch_force[a][b] = c.slab_lf[a][b] * slab_to_layer;
  fs.shear_rate = g.shear_rate;
  fs.density = in.grains.mass / in.grains.solid_volume;
  // kinetic stress of the slab's grains, relative to their bins' mean velocities
  double fluct[kNumSym] = {0, 0, 0, 0, 0, 0}, slab_mass = 0.0;
  for (std::size_t b = 0; b < kin_all.size() && b < kin_slab.size(); ++b) {
    double part[kNumSym];
    fluctuation_sums(kin_slab[b], kin_all[b], part);
    for (int k = 0; k < kNumSym; ++k) fluct[k] += part[k];
    slab_mass += kin_slab[b].m;
  }
  symmetric_tensor(fluct, g.area * g.slab.length(), fs.kinetic_stress);
  const FrictionQuantities fq = friction_quantities(fs);

  SampleValues out;
  out.quantities = fq;
  out.contact_work = fq.total_dissipation + (c.stick + c.roll_spring + c.twist_spring);
  out.gdot_v = std::fabs(fs.shear_rate) * g.volume;  // (v_top - v_bottom) A between walls
  double* q = out.column;
  // A ratio whose denominator is not positive is undefined in this sample:
  // NaN, left out of that column's statistics (dissipation_statistics.h).
  const double nan = std::nan("");
  auto defined = [nan](bool ok, double x) { return ok ? x : nan; };
  const bool stress = fq.pressure > 0.0 && fs.density > 0.0;  // sigma_yy and rho: I, Gamma~, Eq. 7
  const bool rate = fs.shear_rate != 0.0 && g.volume > 0.0;   // Eq. 4's |gammadot| V
  const bool eq6 = fq.inertial_number > 0.0 && fq.gamma_tilde > 0.0;  // Eq. 6's Z phi / I and Gamma~
  q[kMu7] = defined(fq.pressure > 0.0, fq.mu_stress);
  q[kMu6] = defined(fq.pressure > 0.0 && rate, fq.mu_eq4_work);
  q[kMu6Paper] = defined(eq6, fq.mu_eq6_paper);
  q[kMuN] = defined(eq6, fq.mu_n);
  q[kMuS] = defined(eq6, fq.mu_s_paper);
  q[kMuSActual] = defined(eq6, fq.mu_s_actual);
  q[kZ] = defined(fs.n_grains > 0.0, fq.z);
  q[kPhi] = defined(g.volume > 0.0, fq.phi);
  q[kI] = defined(stress, fq.inertial_number);
  q[kGammadot] = fs.shear_rate;
  q[kGnNorm] = defined(fq.gamma_tilde > 0, fq.mean_gamma_n / fq.gamma_tilde);
  q[kGsNorm] = defined(fq.gamma_tilde > 0, fq.mean_gamma_s_paper / fq.gamma_tilde);
  q[kGammaTilde] = defined(fq.pressure >= 0.0 && fs.density > 0.0, fq.gamma_tilde);
  q[kZphiOverI] = defined(eq6, fq.zphi_over_i);
  q[kSlidingFrac] = defined(in.n_contacts > 0.0, fq.sliding_fraction);
  q[kSigmaYY] = fq.pressure;
  q[kSigmaYX] = fq.shear_stress;
  q[kDissTotal] = fq.total_dissipation;
  q[kGammadotWall] = gammadot_wall;
  q[kDissPaper] = fq.total_dissipation_paper;
  q[kGammaT] = c.gamma_t;
  q[kNc] = in.n_contacts;
  q[kGammaNSum] = c.gamma_n;
  q[kGammaSSum] = c.gamma_s_paper;
  q[kGammaSActSum] = c.gamma_s_actual;
  q[kLayerH] = g.layer.length();
  q[kKinetic] = in.grains.kinetic;
  q[kElastic] = in.elastic;
  q[kGammadotProfile] = g.gammadot_profile;
  q[kStickPower] = c.stick;
  q[kSigmaYYKin] = fq.pressure_kinetic;
  q[kSigmaYXKin] = fq.shear_kinetic;
  q[kSigmaYYTotal] = fq.pressure_total;
  q[kSigmaYXTotal] = fq.shear_total;
  q[kMuTotal] = defined(fq.pressure_total > 0.0, fq.mu_total);
  q[kMu6Total] = defined(fq.pressure_total > 0.0 && rate, fq.mu_eq4_total);
  double layer_sigma[3][3];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) layer_sigma[a][b] = g.volume > 0 ? c.layer_lf[a][b] / g.volume : 0.0;
  q[kSigmaYYLayer] = layer_sigma[1][1];
  q[kSigmaYXLayer] = shear_in_flow_sense(layer_sigma, fs.shear_rate);
  q[kMu7Layer] = defined(layer_sigma[1][1] > 0, q[kSigmaYXLayer] / layer_sigma[1][1]);
  q[kTemperature] = defined(slab_mass > 0, (fluct[kXX] + fluct[kYY] + fluct[kZZ]) / (3.0 * slab_mass));
  const GranWallSums& w = in.gran_walls;
  q[kWgNc] = w.n_contacts;
  q[kWgSlidingFrac] = defined(w.n_contacts > 0, w.n_sliding / w.n_contacts);
  q[kWgDiss] = w.gamma_n + w.gamma_s_actual + w.gamma_t + w.gamma_r + w.gamma_p + w.gamma_r_visc + w.gamma_tw +
               w.gamma_tw_visc + w.gamma_jkr;
  q[kWgGammaNSum] = w.gamma_n;
  q[kWgGammaSSum] = w.gamma_s_paper;
  q[kWgGammaSActSum] = w.gamma_s_actual;
  q[kWgGammaT] = w.gamma_t;
  q[kWgStickPower] = w.stick;
  q[kWgElastic] = w.elastic;
  q[kWgPowerIn] = w.power_in;
  q[kWgFx] = w.force[0];
  q[kWgFy] = w.force[1];
  q[kWgFz] = w.force[2];
  // rolling resistance (appended after layout 1)
  q[kMuR] = defined(eq6, fq.mu_r);
  q[kGammaRSum] = c.gamma_r;
  q[kRollSpringPower] = c.roll_spring;
  q[kRollLimitFrac] = defined(in.n_contacts > 0.0, in.n_roll_limit / in.n_contacts);
  q[kRollElastic] = in.roll_elastic;
  q[kWgGammaRSum] = w.gamma_r;
  q[kWgRollSpringPower] = w.roll_spring;
  q[kCohesiveEnergy] = in.cohesive;
  q[kWgCohesiveEnergy] = w.cohesive;
  // hooke/hysteresis (appended after them)
  q[kMuPlastic] = defined(eq6, fq.mu_plastic);
  q[kGammaPSum] = c.gamma_p;
  q[kWgGammaPSum] = w.gamma_p;
  // the epsd models' rolling dashpot (appended after them)
  q[kGammaRViscSum] = c.gamma_r_visc;
  q[kWgGammaRViscSum] = w.gamma_r_visc;
  // LAMMPS pair_style granular's twisting (appended after them)
  q[kMuTwist] = defined(eq6, fq.mu_twist);
  q[kGammaTwSum] = c.gamma_tw;
  q[kGammaTwViscSum] = c.gamma_tw_visc;
  q[kTwistSpringPower] = c.twist_spring;
  q[kWgGammaTwSum] = w.gamma_tw;
  q[kWgGammaTwViscSum] = w.gamma_tw_visc;
  q[kWgTwistSpringPower] = w.twist_spring;
  // jkr's pull-off losses (appended after them)
  q[kGammaJkrSum] = in.pulloff;
  // wall contacts formed inside the wall (appended after it)
  q[kWgEntryPower] = w.entry;
  q[kWgGammaJkrSum] = w.gamma_jkr;
  return out;
}

}  // namespace friction
