#include "compute_dissipation/compute_dissipation.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "fix_property_global.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "neigh_list.h"
#include "pair_gran.h"
#include "update.h"

#include "core/arg_error.h"
#include "core/friction_law.h"
#include "core/timestep_guard.h"

using namespace LAMMPS_NS;

namespace {

// Columns of the global vector: c_ID[1..kN] are time means over the samples,
// c_ID[kN+1..2kN] the sample standard deviations of the same quantities (in
// time), then the extras below. Units: those of the LIGGGHTS `units`.
enum Col {
  kMu7 = 0,       // shear stress / sigma_yy, Eq. 7 stress of this sample (inner slab of the layer)
  kMu6,           // Eq. 6 (= Eq. 4) with all the work of the contact forces on the relative motion:
                  // Gamma_n + sliding -F_t.v_t + tangential damping + sticking-spring work (kStickPower)
  kMu6Paper,      // Eq. 6 with the paper's sliding form |F_t||v_t|
  kMuN,           // Eq. 9, mu_n
  kMuS,           // Eq. 9, mu_s with |F_t||v_t|
  kMuSActual,     // mu_s with -F_t.v_t
  kZ,             // 2 N_c / N_p
  kPhi,           // solid fraction: volume of the group's grains / layer volume A h
  kI,             // gammadot d / sqrt(sigma_yy / rho), gammadot from the velocity profile
  kGammadot,      // shear rate of the layer, (v_x top - v_x bottom) / h of the wall grains in
                  // contact; the profile slope when the group touches no walls [1/time]
  kGnNorm,        // <Gamma_n> / Gamma~
  kGsNorm,        // <Gamma_s> / Gamma~ (|F_t||v_t|, summed over sliding contacts, / N_c of all)
  kGammaTilde,    // pi d^2 sigma_yy^{3/2} / (3 sqrt(rho)) [energy/time]
  kZphiOverI,     // Z phi / I
  kSlidingFrac,   // sliding contacts / N_c
  kSigmaYY,       // Eq. 7, > 0 compressive [force/area]
  kSigmaYX,       // Eq. 7 shear stress -sigma_yx sgn(gammadot), > 0 in the sense of shearing [force/area]
  kDissTotal,     // sum of Gamma_n + (-F_t.v_t) + tangential damping [energy/time]
  kGammadotWall,  // from fix pressure/wall (f_ID[10]); 0 without `wall`
  kDissPaper,     // sum of Gamma_n + |F_t||v_t| [energy/time]
  kGammaT,        // tangential damping power (sticking contacts) [energy/time]
  kNc,            // contacts counted
  kGammaNSum,     // sum of Gamma_n [energy/time]
  kGammaSSum,     // sum of |F_t||v_t| over sliding contacts [energy/time]
  kGammaSActSum,  // sum of -F_t.v_t over sliding contacts [energy/time]
  kLayerH,        // layer height h: between the mean heights of the wall grains touching the group [length]
  kKinetic,       // kinetic energy of the group (translation + rotation) [energy]
  kElastic,       // normal elastic (Hertz) energy of the counted contacts, 0.4 F_n^el deltan [energy]
  kGammadotProfile,  // least-squares slope of v_x(y) over the group's grains [1/time]
  kStickPower,    // sum over sticking contacts of -(F_t spring) . v_t [energy/time] (see contact_power.h)
  kNumCols
};
// Extras after the 2 kNumCols mean/std columns.
enum Extra {
  kCorrLhs = 0,  // relative covariance cov(gammadot, sigma_yx) / (mean gammadot mean sigma_yx)
  kCorrRhs,      // relative covariance cov(N_c, <Gamma_c>) / (mean N_c mean <Gamma_c>)
  kSamples,      // number of samples so far
  kTimeShare,    // wall time in sample() / wall time since the first sample
  kMu7OfMeans,   // mean sigma_yx / mean sigma_yy (the paper's mu)
  kMu6OfMeans,   // Eq. 6 from time means (the paper's use): mean contact work /
                 // (mean sigma_yy * mean |gammadot| V); per sample this equals (Z phi / I) <Gamma_c> / Gamma~
  kLastKinetic,  // kinetic energy of the group at the last sample [energy]
  kLastElastic,  // elastic contact energy at the last sample [energy]
  kDetached,     // fraction of samples in which the group touched a wall not at all (rapid
                 // flow): that wall's layer bound and speed came from its rigid motion
  kNumExtras
};

// Per-sample sums reduced over ranks.
enum Sum {
  sNc = 0, sSliding, sGn, sGsPaper, sGsActual, sGt,
  sLF,                 // 9 values: sum l_a f_b, a,b in x,y,z (row a, column b)
  sTopYF = sLF + 9,    // sum over top-wall contacts of y of the wall grain
  sTopF,               // number of top-wall contacts
  sBotYF, sBotF,
  sElastic,            // Hertz normal elastic energy 0.4 F_el deltan
  sTopVF, sBotVF,      // sums of vx of the wall grain over top / bottom wall contacts
  sStick,              // sticking spring power
  sNumSums
};
static_assert(sNumSums <= 32, "ComputeDissipation::force_sums_ is too small");
enum GrainSum { gN = 0, gVs, gMass, gY, gVx, gYY, gYVx, gKE,
                gTopN, gTopY, gTopVx, gBotN, gBotY, gBotVx,  // all wall grains: count, sums of y, vx
                gNumSums };

}  // namespace

ComputeDissipation::ComputeDissipation(LAMMPS* lmp, int& iarg, int narg, char** arg)
    : Compute(lmp, iarg, narg, arg) {
  std::vector<std::string> tokens(arg + iarg, arg + narg);
  iarg = narg;
  try {
    args_ = friction::parse_dissipation_args(tokens);
  } catch (const friction::ArgError& e) {
    fail(e.what());
  }
  vector_flag = 1;
  update_on_run_end_ = true;  // LIGGGHTS: readable between runs (print, variables)
  size_vector = 2 * kNumCols + kNumExtras;
  extvector = 0;
  vector = new double[size_vector]();
  stats_.resize(kNumCols);
  last_.assign(kNumCols, 0.0);

  // The sampler fix: post_force of sample steps calls sample().
  sampler_id_ = std::string(id) + "_SAMPLER";
  std::string group_name = group->names[igroup];
  const char* fixarg[4] = {sampler_id_.c_str(), group_name.c_str(), "dissipation/sampler", id};
  modify->add_fix(4, const_cast<char**>(fixarg));
}

ComputeDissipation::~ComputeDissipation() {
  if (modify && modify->find_fix(sampler_id_.c_str()) >= 0) modify->delete_fix(sampler_id_.c_str());
  delete[] vector;
}

void ComputeDissipation::fail(const std::string& msg) const {
  static std::string message;  // outlives this frame: LIGGGHTS may print it while exiting
  message = "compute dissipation: " + msg;
  error->all(FLERR, message.c_str());
  throw;  // not reached
}

Fix* ComputeDissipation::find_wall_fix() const {
  if (args_.wall_fix.empty()) return nullptr;
  const int k = modify->find_fix(args_.wall_fix.c_str());
  if (k < 0) fail("keyword 'wall': fix '" + args_.wall_fix + "' does not exist");
  Fix* f = modify->fix[k];
  if (std::strcmp(f->style, "pressure/wall") != 0 || !f->vector_flag || f->size_vector < 10)
    fail("keyword 'wall': fix '" + args_.wall_fix + "' is not a fix pressure/wall");
  return f;
}

void ComputeDissipation::read_contact_params() {
  ntypes_ = atom->ntypes;
  params_.assign(ntypes_ * ntypes_, friction::HertzHistoryParams{});
  const char* names[5] = {"kn", "kt", "gamman", "gammat", "coefficientFriction"};
  FixPropertyGlobal* props[5];
  for (int k = 0; k < 5; ++k) {
    Fix* f = modify->find_fix_property(names[k], "property/global", "peratomtypepair", ntypes_, ntypes_,
                                       "compute dissipation", false);
    if (!f) fail(std::string("no fix property/global ") + names[k] + " peratomtypepair (needed by the contact law)");
    props[k] = static_cast<FixPropertyGlobal*>(f);
  }
  for (int a = 0; a < ntypes_; ++a)
    for (int b = 0; b < ntypes_; ++b) {
      friction::HertzHistoryParams& p = params_[a * ntypes_ + b];
      p.k_n = props[0]->compute_array(a, b);
      p.k_t = props[1]->compute_array(a, b);
      p.gamma_n = props[2]->compute_array(a, b);
      p.gamma_t = props[3]->compute_array(a, b);
      p.mu = props[4]->compute_array(a, b);
      p.tangential_damping = args_.tangential_damping;
      p.limit_force = args_.limit_force;
      p.nktv2p = force->nktv2p;
    }
}

void ComputeDissipation::init() {
  if (group->count(igroup) == 0) fail("group '" + std::string(group->names[igroup]) + "' has no atoms");
  if (!force->pair) fail("no pair style is defined; needs pair_style gran model hertz/stiffness tangential history");
  pair_ = dynamic_cast<PairGran*>(force->pair);
  if (!pair_ || std::strcmp(force->pair_style, "gran") != 0)
    fail(std::string("pair style '") + force->pair_style +
         "' is not supported; needs pair_style gran model hertz/stiffness tangential history");
  if (!pair_->contact_match("normal", "hertz/stiffness") || !pair_->contact_match("tangential", "history") ||
      !pair_->contact_match("cohesion", "off") || !pair_->contact_match("rolling_friction", "off") ||
      !pair_->contact_match("surface", "default"))
    fail("the pair style's contact law is not supported; needs pair_style gran model hertz/stiffness "
         "tangential history (no cohesion, no rolling friction, default surface)");
  if (pair_->dnum_pair() != 3)
    fail("unexpected contact history layout (" + std::to_string(pair_->dnum_pair()) +
         " values per contact, expected the 3 of tangential history)");
  if (!atom->radius || !atom->rmass || !atom->omega) fail("needs atom_style granular/sphere");
  if (pair_->freeze_group_bit() || pair_->fr_pair())
    fail("fix freeze or rigid bodies change the contact law's effective mass; not supported");
  if (modify->find_fix(sampler_id_.c_str()) < 0)
    fail("its internal fix " + sampler_id_ + " was removed (unfix); re-create the compute");
  read_contact_params();
  // the wall fix and its groups, once per run (fixes cannot change during a run)
  wall_ = find_wall_fix();
  wall_top_bit_ = wall_bottom_bit_ = 0;
  if (wall_) {
    int dim = 0;
    wall_top_bit_ = *static_cast<int*>(wall_->extract("top_groupbit", dim));
    wall_bottom_bit_ = *static_cast<int*>(wall_->extract("bottom_groupbit", dim));
  }
}

void ComputeDissipation::check_timestep() {
  // smallest grains, lowest density (shortest contacts), stiffest type pair
  double lo[2] = {1e300, 1e300}, vmax_local = 0.0;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; ++i) {
    const double r = atom->radius[i];
    if (!(r > 0.0)) continue;
    lo[0] = std::min(lo[0], r);
    lo[1] = std::min(lo[1], atom->rmass[i] / (4.0 / 3.0 * M_PI * r * r * r));
    if (atom->mask[i] & groupbit)
      vmax_local = std::max(vmax_local, std::sqrt(atom->v[i][0] * atom->v[i][0] + atom->v[i][1] * atom->v[i][1] +
                                                  atom->v[i][2] * atom->v[i][2]));
  }
  double g[2], vmax_group = 0.0;
  MPI_Allreduce(lo, g, 2, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(&vmax_local, &vmax_group, 1, MPI_DOUBLE, MPI_MAX, world);
  double kn = 0.0;
  for (const friction::HertzHistoryParams& p : params_) kn = std::max(kn, p.k_n / p.nktv2p);
  // impact speeds: sqrt(P/rho) (the wall's set pressure) and the walls' relative
  // speed 2|vx|, an upper bound of relative grain speeds in the layer; without a
  // wall fix, twice the fastest grain of the group
  double v_p = 0.0, v_max = 2.0 * vmax_group;
  if (wall_) {
    v_p = std::sqrt(std::max(0.0, wall_->compute_vector(1)) / g[1]);
    v_max = std::max(v_p, 2.0 * std::fabs(wall_->compute_vector(8)));
  }
  if (!(v_max > 0.0) || !(kn > 0.0) || g[0] >= 1e300) return;  // nothing moves yet: no velocity scale
  friction::TimestepAdvice a;
  try {
    a = friction::timestep_advice(2.0 * g[0], g[1], kn, v_p, v_max, update->dt);
  } catch (const friction::ArgError& e) {
    return;  // degenerate state (e.g. dt = 0): nothing to advise
  }
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "compute dissipation: dt %.4g = t_c/%.1f, t_c %.4g the Hertz collision time of the smallest grains "
                "(d %.4g, k_n %.4g) at the fastest expected impact %.4g; recommended dt <= %.4g (t_c/20)",
                update->dt, a.t_c_fast / update->dt, a.t_c_fast, 2.0 * g[0], kn, v_max, a.recommended_dt);
  if (comm->me == 0) {
    if (screen) std::fprintf(screen, "%s\n", buf);
    if (logfile) std::fprintf(logfile, "%s\n", buf);
  }
  if (a.unstable) {
    std::snprintf(buf, sizeof(buf),
                  "the timestep (command 'timestep') %.4g is beyond the stability of velocity Verlet for this "
                  "contact law: above 0.3 t_c = %.4g at the pressure velocity %.4g collisions create energy; use "
                  "dt <= %.4g", update->dt, a.stability_dt, v_p, a.recommended_dt);
    fail(buf);
  }
  if (a.coarse) {
    std::snprintf(buf, sizeof(buf),
                  "compute dissipation: the timestep %.4g is coarser than t_c/10 = %.4g at the fastest expected "
                  "impact: binary-collision restitution is off by more than 0.01 (README, time-step guard)",
                  update->dt, a.accuracy_dt);
    error->warning(FLERR, buf);
  }
}

bool ComputeDissipation::is_sample_step(bigint step) const {
  return step >= args_.start && (step - args_.start) % args_.every == 0;
}

void ComputeDissipation::sample_forces() {
  const double t0 = MPI_Wtime();
  if (first_sample_wall_ < 0) first_sample_wall_ = t0;
  double** x = atom->x;
  double** v = atom->v;
  double** omega = atom->omega;
  double* radius = atom->radius;
  double* rmass = atom->rmass;
  int* mask = atom->mask;
  int* type = atom->type;
  int* tag = atom->tag;
  const int nlocal = atom->nlocal;
  const int top_bit = wall_top_bit_, bottom_bit = wall_bottom_bit_;  // from init(), via Fix::extract
  stored_.clear();
  double* cl = force_sums_;
  for (int k = 0; k < sNumSums; ++k) cl[k] = 0.0;
  // ---- contacts: each once (pair (i, ghost j) is on two ranks: keep tag i < tag j).
  // Sums go to locals: stores through cl could alias x, v and force reloads.
  NeighList* list = pair_->list;
  NeighList* hist = pair_->listgranhistory;
  const int dnum = pair_->dnum();
  double n_contacts = 0.0, n_sliding = 0.0, elastic = 0.0;
  double wall_y[2] = {0.0, 0.0}, wall_vx[2] = {0.0, 0.0}, wall_n[2] = {0.0, 0.0};  // top, bottom
  friction::HertzContactInput in;
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    const int* jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];
    const double* allhist = hist ? hist->firstdouble[i] : nullptr;
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2], radi = radius[i];
    const bool in_i = mask[i] & groupbit;
    const int tag_i = tag[i];
    const friction::HertzHistoryParams* params_i = &params_[(type[i] - 1) * ntypes_];
    for (int jj = 0; jj < jnum; ++jj) {
      const int j = jlist[jj] & NEIGHMASK;
      // most neighbours do not touch: the overlap test comes first
      const double dx = xi - x[j][0], dy = yi - x[j][1], dz = zi - x[j][2];
      const double rsum = radi + radius[j];
      if (dx * dx + dy * dy + dz * dz >= rsum * rsum) continue;
      const bool in_j = mask[j] & groupbit;
      if (!in_i && !in_j) continue;
      if (j >= nlocal && tag[j] < tag_i) continue;
      in.delta[0] = dx;
      in.delta[1] = dy;
      in.delta[2] = dz;
      for (int k = 0; k < 3; ++k) {
        in.v_i[k] = v[i][k];
        in.v_j[k] = v[j][k];
        in.omega_i[k] = omega[i][k];
        in.omega_j[k] = omega[j][k];
        in.shear[k] = allhist ? allhist[dnum * jj + k] : 0.0;
      }
      in.radi = radi;
      in.radj = radius[j];
      in.mi = rmass[i];
      in.mj = rmass[j];
      const friction::HertzForcePass c = friction::hertz_history_force_pass(in, params_i[type[j] - 1]);
      if (!c.in_contact) continue;
      n_contacts += 1.0;
      n_sliding += c.sliding ? 1.0 : 0.0;
      stored_.push_back({i, j, friction::contact_forces(in, c), {dx, dy, dz},
                         {c.fn * c.en[0] + c.f_t[0], c.fn * c.en[1] + c.f_t[1], c.fn * c.en[2] + c.f_t[2]}});
      // Hertz: U_n = integral of k_n sqrt(reff) s^{3/2} ds = 0.4 F_el deltan. (The
      // tangential spring's energy is not a potential; its work is kStickPower.)
      elastic += 0.4 * c.fn_elastic * c.deltan;
      if (in_i != in_j) {
        const int w = in_i ? j : i;  // the partner outside the group
        const int side = (mask[w] & top_bit) ? 0 : (mask[w] & bottom_bit) ? 1 : -1;
        if (side >= 0) {  // a wall contact: where the wall meets the layer (each counts once)
          wall_y[side] += x[w][1];
          wall_vx[side] += v[w][0];
          wall_n[side] += 1.0;
        }
      }
    }
  }
  cl[sNc] = n_contacts;
  cl[sSliding] = n_sliding;
  cl[sElastic] = elastic;
  cl[sTopYF] = wall_y[0];
  cl[sTopVF] = wall_vx[0];
  cl[sTopF] = wall_n[0];
  cl[sBotYF] = wall_y[1];
  cl[sBotVF] = wall_vx[1];
  cl[sBotF] = wall_n[1];
  sample_time_ += MPI_Wtime() - t0;
  pending_ = true;
}

void ComputeDissipation::finish_sample() {
  if (!pending_) return;
  pending_ = false;
  const double t0 = MPI_Wtime();
  double** x = atom->x;
  double** v = atom->v;
  double** omega = atom->omega;
  double* radius = atom->radius;
  double* rmass = atom->rmass;
  int* mask = atom->mask;
  const int nlocal = atom->nlocal;
  // rates: force-pass forces times full-step velocities (src/core/contact_power.h);
  // the sampler fix has just sent v(t+dt), omega(t+dt) to the ghosts
  double* cl = force_sums_;
  for (const StoredContact& sc : stored_) {
    const friction::ContactRates r = friction::contact_rates(sc.forces, v[sc.i], v[sc.j], omega[sc.i], omega[sc.j]);
    cl[sGn] += r.gamma_n;
    cl[sGsPaper] += r.gamma_s_paper;
    cl[sGsActual] += r.gamma_s_actual;
    cl[sGt] += r.gamma_t_damp;
    cl[sStick] += r.sticking_spring_power;
  }
  double cs[sNumSums];
  // ---- grains of the group: count, volume, velocity profile, kinetic energy
  double gl[gNumSums] = {}, gs[gNumSums];
  for (int i = 0; i < nlocal; ++i) {
    // wall grains (all of them, touching or not): count, sums of y and vx
    const int wall = (mask[i] & wall_top_bit_) ? gTopN : (mask[i] & wall_bottom_bit_) ? gBotN : -1;
    if (wall >= 0) {
      gl[wall] += 1.0;
      gl[wall + 1] += x[i][1];
      gl[wall + 2] += v[i][0];
    }
    if (!(mask[i] & groupbit)) continue;
    const double r = radius[i], m = rmass[i], y = x[i][1];
    gl[gN] += 1.0;
    gl[gVs] += 4.0 / 3.0 * M_PI * r * r * r;
    gl[gMass] += m;
    gl[gY] += y;
    gl[gVx] += v[i][0];
    gl[gYY] += y * y;
    gl[gYVx] += y * v[i][0];
    gl[gKE] += 0.5 * m * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]) +
               0.5 * 0.4 * m * r * r * (omega[i][0] * omega[i][0] + omega[i][1] * omega[i][1] + omega[i][2] * omega[i][2]);
  }
  MPI_Allreduce(gl, gs, gNumSums, MPI_DOUBLE, MPI_SUM, world);
  const double y_mid = gs[gY] / gs[gN];

  MPI_Allreduce(cl, cs, sNumSums, MPI_DOUBLE, MPI_SUM, world);

  // ---- the layer: between the mean heights of the wall grains touching the group
  const double area = domain->xprd * domain->zprd;
  const bool walls = !args_.wall_fix.empty();
  double y_lo = domain->boxlo[1], y_hi = domain->boxhi[1];
  double v_top = 0.0, v_bot = 0.0;
  if (walls) {
    // A wall the group does not touch in this sample (rapid flow, a grain gas
    // near the wall): its bound is its wall grains' mean height plus the offset
    // of the touching grains seen last (the walls move rigidly), its speed the
    // wall's own; with no offset seen yet, the wall grains' mean height.
    if (!(gs[gTopN] > 0.0 && gs[gBotN] > 0.0)) fail("keyword 'wall': a wall group has no grains");
    const bool detached = !(cs[sTopF] > 0.0 && cs[sBotF] > 0.0);
    // one wall: bound and speed from its touching grains (sums y_sum, vx_sum over
    // `count` contacts), else from its rigid motion (its grains' sums from g_n on)
    auto bound = [&](int y_sum, int vx_sum, int count, int g_n, double& offset, double& y, double& vx) {
      const double mean = gs[g_n + 1] / gs[g_n];
      if (cs[count] > 0.0) {
        y = cs[y_sum] / cs[count];
        vx = cs[vx_sum] / cs[count];
        offset = y - mean;
      } else {
        y = mean + offset;
        vx = gs[g_n + 2] / gs[g_n];
      }
    };
    bound(sTopYF, sTopVF, sTopF, gTopN, top_offset_, y_hi, v_top);
    bound(sBotYF, sBotVF, sBotF, gBotN, bot_offset_, y_lo, v_bot);
    detached_.add(detached ? 1.0 : 0.0);
    if (!(y_hi > y_lo)) fail("keyword 'wall': the top wall is not above the bottom wall");
  }
  const double volume = area * (y_hi - y_lo);
  // Eq. 7 over the inner part of the layer, one grain diameter d away from the
  // wall planes: each contact weighted by the fraction of its branch vector's y
  // extent inside the slab (the volume average of the contact stress over the
  // slab, valid for any slab of freely moving grains). The wall grains are
  // driven, not free, so slabs that contain them do not average the stress;
  // by momentum balance the shear stress of the slab is the one the walls feel.
  const double d_grain = std::cbrt(6.0 * gs[gVs] / (M_PI * gs[gN]));
  double s_lo = y_lo, s_hi = y_hi;
  if (walls && y_hi - y_lo > 3.0 * d_grain) {
    s_lo = y_lo + d_grain;
    s_hi = y_hi - d_grain;
  }
  double xx = 0, xy = 0, xz = 0, yx = 0, yy = 0, yz = 0, zx = 0, zy = 0, zz = 0;  // sum w l_a f_b
  for (const StoredContact& sc : stored_) {
    const double yi = x[sc.i][1], yj = yi - sc.delta[1];
    const double a = std::min(yi, yj), b = std::max(yi, yj);
    double w = 1.0;
    if (walls) {
      if (b > a)
        w = std::max(0.0, std::min(b, s_hi) - std::max(a, s_lo)) / (b - a);
      else
        w = (a >= s_lo && a <= s_hi) ? 1.0 : 0.0;
    }
    const double l0 = w * sc.delta[0], l1 = w * sc.delta[1], l2 = w * sc.delta[2];
    const double f0 = sc.f[0], f1 = sc.f[1], f2 = sc.f[2];
    xx += l0 * f0, xy += l0 * f1, xz += l0 * f2;
    yx += l1 * f0, yy += l1 * f1, yz += l1 * f2;
    zx += l2 * f0, zy += l2 * f1, zz += l2 * f2;
  }
  double sl[9] = {xx, xy, xz, yx, yy, yz, zx, zy, zz}, ss[9];
  MPI_Allreduce(sl, ss, 9, MPI_DOUBLE, MPI_SUM, world);
  // friction_law divides by the layer volume: scale the slab sums to it
  const double slab_to_layer = (y_hi - y_lo) / (s_hi - s_lo);
  for (int k = 0; k < 9; ++k) cs[sLF + k] = ss[k] * slab_to_layer;

  // ---- the paper's quantities for this sample (src/core/friction_law.h)
  const double np = gs[gN], nc = cs[sNc];
  const double y_var = gs[gYY] / np - y_mid * y_mid;
  friction::FrictionSample fs;
  fs.n_grains = np;
  fs.n_contacts = nc;
  fs.n_sliding = cs[sSliding];
  fs.sum_gamma_n = cs[sGn];
  fs.sum_gamma_s_paper = cs[sGsPaper];
  fs.sum_gamma_s_actual = cs[sGsActual];
  fs.sum_gamma_t_damp = cs[sGt];
  fs.solid_volume = gs[gVs];
  fs.volume = volume;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) fs.branch_force[a][b] = cs[sLF + 3 * a + b];
  // least-squares slope of v_x(y) over the group's grains; between walls the
  // layer's mean shear rate, which is what the energy balance (Eq. 2) needs
  const double gdot_profile = y_var > 0 ? (gs[gYVx] / np - y_mid * gs[gVx] / np) / y_var : 0.0;
  fs.shear_rate = walls ? (v_top - v_bot) / (y_hi - y_lo) : gdot_profile;
  fs.density = gs[gMass] / gs[gVs];
  const friction::FrictionQuantities fq = friction::friction_quantities(fs);

  std::vector<double>& q = last_;
  q[kMu7] = fq.mu_stress;
  const double contact_work = fq.total_dissipation + cs[sStick];
  const double gdot_v = std::fabs(fs.shear_rate) * volume;  // (v_top - v_bottom) A between walls
  q[kMu6] = (fq.pressure > 0 && gdot_v > 0) ? contact_work / (fq.pressure * gdot_v) : 0.0;
  q[kMu6Paper] = fq.mu_eq6_paper;
  q[kMuN] = fq.mu_n;
  q[kMuS] = fq.mu_s_paper;
  q[kMuSActual] = fq.mu_s_actual;
  q[kZ] = fq.z;
  q[kPhi] = fq.phi;
  q[kI] = fq.inertial_number;
  q[kGammadot] = fs.shear_rate;
  q[kGnNorm] = fq.gamma_tilde > 0 ? fq.mean_gamma_n / fq.gamma_tilde : 0.0;
  q[kGsNorm] = fq.gamma_tilde > 0 ? fq.mean_gamma_s_paper / fq.gamma_tilde : 0.0;
  q[kGammaTilde] = fq.gamma_tilde;
  q[kZphiOverI] = fq.zphi_over_i;
  q[kSlidingFrac] = fq.sliding_fraction;
  q[kSigmaYY] = fq.pressure;
  q[kSigmaYX] = fq.mu_stress * fq.pressure;  // shear stress, > 0 in the sense of shearing
  q[kDissTotal] = fq.total_dissipation;
  q[kGammadotWall] = wall_ ? wall_->compute_vector(9) : 0.0;
  q[kDissPaper] = fq.total_dissipation_paper;
  q[kGammaT] = cs[sGt];
  q[kNc] = nc;
  q[kGammaNSum] = cs[sGn];
  q[kGammaSSum] = cs[sGsPaper];
  q[kGammaSActSum] = cs[sGsActual];
  q[kLayerH] = y_hi - y_lo;
  q[kKinetic] = gs[gKE];
  q[kElastic] = cs[sElastic];
  q[kGammadotProfile] = gdot_profile;
  q[kStickPower] = cs[sStick];
  for (int k = 0; k < kNumCols; ++k) {
    if (!std::isfinite(q[k]))
      fail("non-finite result in column " + std::to_string(k + 1) + " at step " +
           std::to_string(update->ntimestep) + ": numerical blow-up (check the timestep)");
    stats_[k].add(q[k]);
  }
  gdot_v_.add(gdot_v);
  work_.add(contact_work);
  corr_lhs_.add(fs.shear_rate, q[kSigmaYX]);
  corr_rhs_.add(nc, nc > 0 ? fq.total_dissipation / nc : 0.0);
  sample_time_ += MPI_Wtime() - t0;
}

void ComputeDissipation::compute_vector() {
  invoked_vector = update->ntimestep;
  for (int k = 0; k < kNumCols; ++k) {
    vector[k] = stats_[k].mean();
    vector[kNumCols + k] = stats_[k].stddev();
  }
  double* extra = vector + 2 * kNumCols;
  auto rel_cov = [](const friction::RunningCovariance& c) {
    const double m = c.mean_x() * c.mean_y();
    return m != 0.0 ? c.covariance() / m : 0.0;
  };
  extra[kCorrLhs] = rel_cov(corr_lhs_);
  extra[kCorrRhs] = rel_cov(corr_rhs_);
  extra[kSamples] = stats_[0].count();
  // the same value on every rank (scripts may branch on it): the slowest rank's share
  const double elapsed = first_sample_wall_ >= 0 ? MPI_Wtime() - first_sample_wall_ : 0.0;
  const double share = elapsed > 0 ? sample_time_ / elapsed : 0.0;
  MPI_Allreduce(&share, &extra[kTimeShare], 1, MPI_DOUBLE, MPI_MAX, world);
  const double syy = stats_[kSigmaYY].mean(), syx = stats_[kSigmaYX].mean();
  extra[kMu7OfMeans] = syy > 0 ? syx / syy : 0.0;
  const double den = syy * gdot_v_.mean();
  extra[kMu6OfMeans] = den > 0 ? work_.mean() / den : 0.0;
  extra[kLastKinetic] = last_[kKinetic];
  extra[kLastElastic] = last_[kElastic];
  extra[kDetached] = detached_.mean();
}

std::vector<double> ComputeDissipation::statistics() const {
  std::vector<double> out;
  double buf[friction::RunningCovariance::kArraySize];
  for (const friction::RunningStats& st : stats_) {
    st.to_array(buf);
    out.insert(out.end(), buf, buf + friction::RunningStats::kArraySize);
  }
  for (const friction::RunningStats* st : {&gdot_v_, &work_, &detached_}) {
    st->to_array(buf);
    out.insert(out.end(), buf, buf + friction::RunningStats::kArraySize);
  }
  for (const friction::RunningCovariance* c : {&corr_lhs_, &corr_rhs_}) {
    c->to_array(buf);
    out.insert(out.end(), buf, buf + friction::RunningCovariance::kArraySize);
  }
  out.push_back(top_offset_);
  out.push_back(bot_offset_);
  return out;
}

bool ComputeDissipation::restore_statistics(const double* data, int n) {
  if (n != static_cast<int>(statistics().size())) return false;
  constexpr std::size_t ks = friction::RunningStats::kArraySize, kc = friction::RunningCovariance::kArraySize;
  std::vector<friction::RunningStats> stats(kNumCols);
  friction::RunningStats gv, wk, dt;
  friction::RunningCovariance cl, cr;
  const double* p = data;
  for (auto& st : stats) {
    if (!friction::RunningStats::from_array(p, &st)) return false;
    p += ks;
  }
  if (!friction::RunningStats::from_array(p, &gv) || !friction::RunningStats::from_array(p + ks, &wk) ||
      !friction::RunningStats::from_array(p + 2 * ks, &dt))
    return false;
  p += 3 * ks;
  if (!friction::RunningCovariance::from_array(p, &cl) || !friction::RunningCovariance::from_array(p + kc, &cr))
    return false;
  stats_ = stats;
  gdot_v_ = gv;
  work_ = wk;
  corr_lhs_ = cl;
  corr_rhs_ = cr;
  detached_ = dt;
  top_offset_ = p[2 * kc];
  bot_offset_ = p[2 * kc + 1];
  return true;
}
