#include "contact_law.h"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace friction {

// surface_model_default.h: the normal relative velocity vn = vr . en and the
// slip of the contact point, vtr = vt - delta x wr with vt = vr - vn en (wr:
// the spins' part, (cri w_i + crj w_j) / r), into out with en and the overlap.
inline void surface_kinematics(ContactForcePass& out, const double vr[3], const double en[3], const double del[3],
                               const double wr[3], double deltan) {
  const double vn = vr[0] * en[0] + vr[1] * en[1] + vr[2] * en[2];
  const double vt1 = vr[0] - vn * en[0];
  const double vt2 = vr[1] - vn * en[1];
  const double vt3 = vr[2] - vn * en[2];
  out.vtr[0] = vt1 - (del[2] * wr[1] - del[1] * wr[2]);
  out.vtr[1] = vt2 - (del[0] * wr[2] - del[2] * wr[0]);
  out.vtr[2] = vt3 - (del[1] * wr[0] - del[0] * wr[1]);
  out.en[0] = en[0];
  out.en[1] = en[1];
  out.en[2] = en[2];
  out.deltan = deltan;
  out.vn = vn;
}

// The law's forces from the contact's kinematics (out.deltan, out.vn,
// out.vtr, set by the caller): the normal model's coefficients, Fn, the
// tangential model. Shared by the sphere-sphere and the wall kernels; the
// statements keep LIGGGHTS' order (scalar locals: the compiler keeps them in
// registers).
// The cohesion model's force and energy into out (before law_forces: with
// tangential_reduce its force enters the Coulomb caps). rj < 0: a wall. One
// switch per contact, on a model every contact of a run shares.
inline void cohesion_forces(ContactForcePass& out, double r, double ri, double rj, const ContactLaw& p) {
  CohesionForce f;
  const bool wall = rj < 0.0;
  switch (p.cohesion) {
    case CohesionLaw::kOff: break;
    case CohesionLaw::kSjkr: f = wall ? sjkr_wall(r, ri, p.cohesion_k) : sjkr_pair(r, ri, rj, p.cohesion_k); break;
    case CohesionLaw::kSjkr2:
      f = wall ? sjkr2_wall(r, ri, p.cohesion_k) : sjkr2_pair(r, ri, rj, p.cohesion_k);
      break;
  }
  out.fn_cohesion = f.fn;
  out.cohesion_energy = f.energy;
}

template <NormalLaw N, TangentialLaw T>
inline void law_forces(ContactForcePass& out, const double shear[3], double normal_history, double reff, double meff,
                       const ContactLaw& p, double sliding_eps) {
  const double deltan = out.deltan, vn = out.vn;
  NormalCoefficients k;
  if constexpr (N == NormalLaw::kHertzStiffness)
    k = hertz_stiffness_coefficients(p.k_n, p.k_t, p.gamma_n, p.gamma_t, p.tangential_damping, p.nktv2p, reff, meff,
                                     deltan);
  else if constexpr (N == NormalLaw::kHertz)
    k = hertz_coefficients(p.y_eff, p.g_eff, p.beta, p.tangential_damping, p.nktv2p, reff, meff, deltan);
  else if constexpr (N == NormalLaw::kHooke)
    k = hooke_coefficients(p.y_eff, p.log_e, p.char_vel, p.tangential_damping, p.nktv2p, reff, meff);
  else if constexpr (N == NormalLaw::kHookeHysteresis)
    k = hooke_hysteresis_coefficients(p.y_eff, p.log_e, p.char_vel, p.tangential_damping, p.nktv2p, reff, meff);
  else
    k = hooke_stiffness_coefficients(p.k_n, p.k_t, p.gamma_n, p.gamma_t, p.tangential_damping, p.nktv2p, meff);
  const double fn_damping = -k.gamman * vn;
  double fn_contact;
  if constexpr (N == NormalLaw::kHookeHysteresis) {
    // the hysteretic force; the header has no limitForce
    const HysteresisForce h =
        hysteresis_force(k.kn, deltan, normal_history, reff, p.k2max_ratio, p.kc_ratio, p.phi_f);
    fn_contact = h.f;
    out.hysteresis_energy = h.energy;
    out.plastic_slope = h.plastic_slope;
  } else {
    fn_contact = k.kn * deltan;
  }
  double fn = fn_damping + fn_contact;
  out.force_limited = N != NormalLaw::kHookeHysteresis && p.limit_force && fn < 0.0;
  if (out.force_limited) fn = 0.0;

  // the tangential model, whose Coulomb cap reads the normal force with the
  // cohesion's when tangential_reduce is on (LIGGGHTS' sidata.Fn)
  const double fn_cap = p.tangential_reduce ? fn + out.fn_cohesion : fn;
  if constexpr (T == TangentialLaw::kHistory)
    out.sliding = history_tangential_force(shear, out.vtr, k.kt, k.gammat, p.mu, fn_cap, sliding_eps, out.f_t);
  else
    out.sliding = no_history_tangential_force(out.vtr, k.gammat, p.mu, fn_cap, out.f_t);

  // Viscous part as applied; taken directly (not fn - fn_contact) to avoid the
  // cancellation against the much larger elastic part of stiff grains.
  out.fn_viscous = out.force_limited ? -fn_contact : fn_damping;
  out.kn = k.kn;
  out.kt = k.kt;
  out.gamman = k.gamman;
  out.gammat = k.gammat;
  out.fn = fn;
  out.fn_elastic = fn_contact;
}

// The rolling model's torque into out.roll (after law_forces: it reads Fn,
// kn deltan and kt). One switch per contact on the rolling model, which every
// contact of a run shares (a branch the processor predicts).
// r_inertia: the epsd models' 1.4 (1.5 in 2D) m r^2 of the contact (see
// contact_rolling.h), computed by the caller only for them.
inline void rolling_forces(ContactForcePass& out, const double wr[3], const double history[3], double reff,
                           double r_inertia, const ContactLaw& p, double limit_eps) {
  out.has_roll = p.rolling != RollingLaw::kOff;
  switch (p.rolling) {
    case RollingLaw::kOff: out.roll = RollingTorque(); return;
    case RollingLaw::kCdt:
      // (LIGGGHTS' kn deltan: fn_elastic, but for hooke/hysteresis's hysteretic force)
      out.roll = cdt_rolling_torque(wr, out.en, reff, out.kn * out.deltan, p.mu_r, p.torsion_torque);
      return;
    case RollingLaw::kEpsd2: {
      const double fn_cap = p.tangential_reduce ? out.fn + out.fn_cohesion : out.fn;  // sidata.Fn
      out.roll = epsd2_rolling_torque(history, reff, fn_cap, out.kt, p.mu_r, limit_eps);
      return;
    }
    case RollingLaw::kEpsd:
    case RollingLaw::kEpsd3: {
      const double fn_cap = p.tangential_reduce ? out.fn + out.fn_cohesion : out.fn;  // sidata.Fn
      const double kr_factor = p.rolling == RollingLaw::kEpsd ? 2.25 : p.roll_stiffness;
      out.roll = epsd_rolling_torque(history, wr, out.en, reff, fn_cap, out.kn, p.mu_r, kr_factor, p.roll_visc,
                                     r_inertia, p.torsion_torque, limit_eps);
      return;
    }
  }
}

// The epsd models' rotational inertia of a contact (rolling_model_epsd*.h)
inline bool has_dashpot(const ContactLaw& p) {
  return p.rolling == RollingLaw::kEpsd || p.rolling == RollingLaw::kEpsd3;
}
inline double pair_rolling_inertia(const ContactInput& in, const ContactLaw& p) {
  if (!has_dashpot(p)) return 0.0;
  const double a = in.mi * in.radi * in.radi, b = in.mj * in.radj * in.radj;
  return p.roll_inertia_factor * a * b / (a + b);
}
inline double wall_rolling_inertia(const WallContactInput& in, const ContactLaw& p) {
  return has_dashpot(p) ? p.roll_inertia_factor * in.mi * in.radi * in.radi : 0.0;
}

// The kernel of one combination of models. The law is a template argument,
// so each instantiation has no law test in its arithmetic.
template <NormalLaw N, TangentialLaw T, bool X>
ContactForcePass law_force_pass(const ContactInput& in, const ContactLaw& p, double sliding_eps) {
  ContactForcePass out;
  // pair_gran_base.h
  const double delx = in.delta[0], dely = in.delta[1], delz = in.delta[2];
  const double rsq = delx * delx + dely * dely + delz * delz;
  const double radsum = in.radi + in.radj;
  if (!(rsq < radsum * radsum)) return out;
  out.in_contact = true;
  const double r = std::sqrt(rsq);
  const double rinv = 1.0 / r;
  const double enx = delx * rinv, eny = dely * rinv, enz = delz * rinv;
  const double meff = in.mi * in.mj / (in.mi + in.mj);

  // surface_model_default.h
  const double en[3] = {enx, eny, enz};
  const double vr[3] = {in.v_i[0] - in.v_j[0], in.v_i[1] - in.v_j[1], in.v_i[2] - in.v_j[2]};
  const double deltan = radsum - r;
  const double cri = in.radi - 0.5 * deltan;
  const double crj = in.radj - 0.5 * deltan;
  const double wr[3] = {(cri * in.omega_i[0] + crj * in.omega_j[0]) * rinv,
                        (cri * in.omega_i[1] + crj * in.omega_j[1]) * rinv,
                        (cri * in.omega_i[2] + crj * in.omega_j[2]) * rinv};
  surface_kinematics(out, vr, en, in.delta, wr, deltan);

  // the cohesion, normal and tangential models
  const double reff = in.radi * in.radj / (in.radi + in.radj);
  if constexpr (X) cohesion_forces(out, r, in.radi, in.radj, p);
  law_forces<N, T>(out, in.shear, in.normal_history, reff, meff, p, sliding_eps);
  if constexpr (X) {  // the rolling model sees the spins' difference
    const double w_rel[3] = {in.omega_i[0] - in.omega_j[0], in.omega_i[1] - in.omega_j[1],
                             in.omega_i[2] - in.omega_j[2]};
    rolling_forces(out, w_rel, in.roll_history, reff, pair_rolling_inertia(in, p), p, sliding_eps);
  }
  return out;
}

// The wall kernel: fix_wall_gran_base.h (Granular::compute_force) and the wall
// branches of surface_model_default.h and the normal models.
template <NormalLaw N, TangentialLaw T, bool X>
ContactForcePass wall_law_force_pass(const WallContactInput& in, const ContactLaw& p, double sliding_eps) {
  ContactForcePass out;
  if (!(in.overlap >= 0.0)) return out;  // the wall's intersectflag: distance - radius <= 0
  out.in_contact = true;
  // Granular::compute_force: r from the overlap, en along delta
  const double r = in.radi - in.overlap;
  const double rinv = 1.0 / r;
  const double enx = in.delta[0] * rinv, eny = in.delta[1] * rinv, enz = in.delta[2] * rinv;

  // surface_model_default.h, the wall moving at v_wall; radsum = radi
  const double en[3] = {enx, eny, enz};
  const double vr[3] = {in.v_i[0] - in.v_wall[0], in.v_i[1] - in.v_wall[1], in.v_i[2] - in.v_wall[2]};
  const double deltan = in.radi - r;
  const double cr = in.radi - 0.5 * in.overlap;  // the wall branch takes the overlap as passed
  const double wr[3] = {cr * in.omega_i[0] * rinv, cr * in.omega_i[1] * rinv, cr * in.omega_i[2] * rinv};
  surface_kinematics(out, vr, en, in.delta, wr, deltan);

  // the wall branches of the models: reff = radi, meff = the grain's mass;
  // the rolling model sees the surface model's wr
  if constexpr (X) cohesion_forces(out, r, in.radi, -1.0, p);
  law_forces<N, T>(out, in.shear, in.normal_history, in.radi, in.mi, p, sliding_eps);
  if constexpr (X) rolling_forces(out, wr, in.roll_history, in.radi, wall_rolling_inertia(in, p), p, sliding_eps);
  return out;
}

#define FRICTION_KERNELS_WITH(N, X)                                                                            \
  template ContactForcePass law_force_pass<N, TangentialLaw::kHistory, X>(const ContactInput&, const ContactLaw&,  \
                                                                          double);                                 \
  template ContactForcePass law_force_pass<N, TangentialLaw::kNoHistory, X>(const ContactInput&, const ContactLaw&,\
                                                                            double);                               \
  template ContactForcePass wall_law_force_pass<N, TangentialLaw::kHistory, X>(const WallContactInput&,           \
                                                                               const ContactLaw&, double);        \
  template ContactForcePass wall_law_force_pass<N, TangentialLaw::kNoHistory, X>(const WallContactInput&,         \
                                                                                 const ContactLaw&, double);
#define FRICTION_KERNELS_OF(N) FRICTION_KERNELS_WITH(N, true) FRICTION_KERNELS_WITH(N, false)
FRICTION_KERNELS_OF(NormalLaw::kHertzStiffness)
FRICTION_KERNELS_OF(NormalLaw::kHertz)
FRICTION_KERNELS_OF(NormalLaw::kHooke)
FRICTION_KERNELS_OF(NormalLaw::kHookeStiffness)
FRICTION_KERNELS_OF(NormalLaw::kHookeHysteresis)
#undef FRICTION_KERNELS_OF
#undef FRICTION_KERNELS_WITH

namespace {
// The kernels of the sphere-sphere and of the wall contact, by models.
struct PairKernels {
  using Type = ContactKernel;
  template <NormalLaw N, TangentialLaw T, bool X>
  static Type of() { return &law_force_pass<N, T, X>; }
};
struct WallKernels {
  using Type = WallContactKernel;
  template <NormalLaw N, TangentialLaw T, bool X>
  static Type of() { return &wall_law_force_pass<N, T, X>; }
};

// with the cohesion and rolling models (X) only if the law has one
template <class K, NormalLaw N, TangentialLaw T>
typename K::Type kernel_of(bool extras) {
  return extras ? K::template of<N, T, true>() : K::template of<N, T, false>();
}
template <class K, NormalLaw N>
typename K::Type kernel_of(const ContactLaw& p) {
  const bool extras = p.cohesion != CohesionLaw::kOff || p.rolling != RollingLaw::kOff;
  return p.tangential == TangentialLaw::kHistory ? kernel_of<K, N, TangentialLaw::kHistory>(extras)
                                                 : kernel_of<K, N, TangentialLaw::kNoHistory>(extras);
}

template <class K>
typename K::Type kernel_of_law(const ContactLaw& p) {
  switch (p.normal) {
    case NormalLaw::kHertz: return kernel_of<K, NormalLaw::kHertz>(p);
    case NormalLaw::kHooke: return kernel_of<K, NormalLaw::kHooke>(p);
    case NormalLaw::kHookeStiffness: return kernel_of<K, NormalLaw::kHookeStiffness>(p);
    case NormalLaw::kHookeHysteresis: return kernel_of<K, NormalLaw::kHookeHysteresis>(p);
    case NormalLaw::kHertzStiffness: break;
  }
  return kernel_of<K, NormalLaw::kHertzStiffness>(p);
}
}  // namespace

ContactKernel contact_kernel(const ContactLaw& p) { return kernel_of_law<PairKernels>(p); }
WallContactKernel wall_contact_kernel(const ContactLaw& p) { return kernel_of_law<WallKernels>(p); }

namespace {
// The law whose name (name_of) is `name`, among `laws`.
template <class Law, int N>
bool law_from_name(const char* name, const Law (&laws)[N], const char* (*name_of)(Law), Law* law) {
  for (Law l : laws)
    if (std::strcmp(name, name_of(l)) == 0) {
      *law = l;
      return true;
    }
  return false;
}
}  // namespace

const char* describe(const ContactLaw& law, char* buf, int size) {
  const bool coh = law.cohesion != CohesionLaw::kOff, roll = law.rolling != RollingLaw::kOff;
  std::snprintf(buf, size, "model %s tangential %s%s%s%s%s", normal_law_name(law.normal),
                tangential_law_name(law.tangential), coh ? " cohesion " : "", coh ? cohesion_law_name(law.cohesion) : "",
                roll ? " rolling_friction " : "", roll ? rolling_law_name(law.rolling) : "");
  return buf;
}

const char* cohesion_law_name(CohesionLaw law) {
  switch (law) {
    case CohesionLaw::kOff: return "off";
    case CohesionLaw::kSjkr: return "sjkr";
    case CohesionLaw::kSjkr2: return "sjkr2";
  }
  return "?";
}

bool cohesion_law_from_name(const char* name, CohesionLaw* law) {
  static const CohesionLaw laws[] = {CohesionLaw::kOff, CohesionLaw::kSjkr, CohesionLaw::kSjkr2};
  return law_from_name(name, laws, cohesion_law_name, law);
}

const char* rolling_law_name(RollingLaw law) {
  switch (law) {
    case RollingLaw::kOff: return "off";
    case RollingLaw::kCdt: return "cdt";
    case RollingLaw::kEpsd2: return "epsd2";
    case RollingLaw::kEpsd: return "epsd";
    case RollingLaw::kEpsd3: return "epsd3";
  }
  return "?";
}

bool rolling_law_from_name(const char* name, RollingLaw* law) {
  static const RollingLaw laws[] = {RollingLaw::kOff, RollingLaw::kCdt, RollingLaw::kEpsd2, RollingLaw::kEpsd,
                                    RollingLaw::kEpsd3};
  return law_from_name(name, laws, rolling_law_name, law);
}

const char* normal_law_name(NormalLaw law) {
  switch (law) {
    case NormalLaw::kHertzStiffness: return "hertz/stiffness";
    case NormalLaw::kHertz: return "hertz";
    case NormalLaw::kHooke: return "hooke";
    case NormalLaw::kHookeStiffness: return "hooke/stiffness";
    case NormalLaw::kHookeHysteresis: return "hooke/hysteresis";
  }
  return "?";
}

bool normal_law_from_name(const char* name, NormalLaw* law) {
  static const NormalLaw laws[] = {NormalLaw::kHertzStiffness, NormalLaw::kHertz, NormalLaw::kHooke,
                                   NormalLaw::kHookeStiffness, NormalLaw::kHookeHysteresis};
  return law_from_name(name, laws, normal_law_name, law);
}

const char* tangential_law_name(TangentialLaw law) {
  return law == TangentialLaw::kHistory ? "history" : "no_history";
}

bool tangential_law_from_name(const char* name, TangentialLaw* law) {
  static const TangentialLaw laws[] = {TangentialLaw::kHistory, TangentialLaw::kNoHistory};
  return law_from_name(name, laws, tangential_law_name, law);
}

// global_properties.cpp of LIGGGHTS 3.8, MODEL_PARAMS::createYeff
double effective_youngs_modulus(double y_i, double nu_i, double y_j, double nu_j) {
  return 1. / ((1. - std::pow(nu_i, 2.)) / y_i + (1. - std::pow(nu_j, 2.)) / y_j);
}

// MODEL_PARAMS::createGeff
double effective_shear_modulus(double y_i, double nu_i, double y_j, double nu_j) {
  return 1. / (2. * (2. - nu_i) * (1. + nu_i) / y_i + 2. * (2. - nu_j) * (1. + nu_j) / y_j);
}

// MODEL_PARAMS::createCoeffRestLog and createBetaEff
double restitution_beta(double e) {
  const double log_e = std::log(e);
  return log_e / std::sqrt(std::pow(log_e, 2.) + std::pow(M_PI, 2.));
}

}  // namespace friction
