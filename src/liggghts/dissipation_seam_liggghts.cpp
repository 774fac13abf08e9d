// compute dissipation on LIGGGHTS 3.8: its seam (engine_seam.h,
// dissipation_seam_liggghts.h), what is LIGGGHTS' own; the shared part is
// src/compute_dissipation/.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "domain.h"
#include "fix.h"
#include "fix_gravity.h"
#include "fix_mesh_surface.h"
#include "fix_property_atom.h"
#include "fix_property_global.h"
#include "force.h"
#include "modify.h"
#include "fix_wall_gran.h"
#include "pair_gran.h"

#include "compute_dissipation/compute_dissipation.h"
#include "liggghts/contact_model_settings_liggghts.h"
#include "liggghts/dissipation_seam_liggghts.h"
#include "liggghts/ledger_liggghts.h"
#include "compute_dissipation/contact_loop.h"
#include "compute_dissipation/fix_dissipation_sampler.h"
#include "core/contact_law.h"
#include "core/contact_power.h"

using namespace LAMMPS_NS;

namespace {

// The LIGGGHTS 3.8 model names of each kind (the *_MODEL(...) lines of its
// normal_model_*.h, tangential_model_*.h, cohesion_model_*.h,
// rolling_model_*.h, surface_model_*.h headers), to name the one a pair style uses.
struct ModelKind {
  const char* kind;  // PairGran::contact_match's model type
  const char* keyword;  // pair_style keyword
  int shift;            // bit offset of its id in the style's hashcode (contact_models.h)
  std::vector<const char*> names;
};
const ModelKind kKinds[] = {
    {"normal", "model", 0,
     {"hertz/stiffness", "hertz", "hooke", "hooke/stiffness", "hooke/hysteresis", "edinburgh", "edinburgh/stiffness",
      "luding", "thornton_ning", "off"}},
    {"tangential", "tangential", 6, {"history", "no_history", "tan_luding", "off"}},
    {"cohesion", "cohesion", 12, {"off", "sjkr", "sjkr2", "easo/capillary/viscous", "washino/capillary/viscous"}},
    {"rolling_friction", "rolling_friction", 18, {"off", "cdt", "epsd", "epsd2", "epsd3", "luding"}},
    {"surface", "surface", 24, {"default", "multicontact", "superquadric"}},
};
const std::string kSupportedWallLaws =
    "model hertz | hertz/stiffness | hooke | hooke/stiffness | hooke/hysteresis, tangential history | no_history, "
    "cohesion off | sjkr | sjkr2, rolling_friction off | cdt | epsd | epsd2 | epsd3, surface default";
const std::string kSupportedLaws = "supported: pair_style gran " + kSupportedWallLaws;

// The model of kind k that a pair style or a fix wall/gran uses (their contact_match).
template <class Styled>
std::string model_of(Styled* styled, const ModelKind& k) {
  for (const char* name : k.names)
    if (styled->contact_match(k.kind, name)) return name;
  if constexpr (std::is_same_v<Styled, PairGran>)
    return "with id " + std::to_string(static_cast<int>((styled->hashcode() >> k.shift) & 63));
  else
    return "(not a LIGGGHTS 3.8 name)";
}

// The law of a pair style or a wall into *law (coefficients unset): `found`,
// every model it uses as its keywords ("model hertz tangential history ...");
// `bad`, the ones not supported (empty if none); `tangential`, its tangential model.
struct LawFound {
  friction::ContactLaw law;
  std::string found, bad, tangential;
};
template <class Styled>
LawFound law_of(Styled* styled) {
  LawFound r;
  std::string names[5];
  for (int k = 0; k < 5; ++k) {
    names[k] = model_of(styled, kKinds[k]);
    r.found += std::string(k ? " " : "") + kKinds[k].keyword + " " + names[k];
  }
  if (!friction::normal_law_from_name(names[0].c_str(), &r.law.normal)) r.bad += ", model " + names[0];
  if (!friction::tangential_law_from_name(names[1].c_str(), &r.law.tangential)) r.bad += ", tangential " + names[1];
  for (int k = 2; k < 5; ++k) {  // cohesion, rolling_friction, surface (default only)
    const bool ok = k == 2   ? friction::cohesion_law_from_name(names[k].c_str(), &r.law.cohesion)
                    : k == 3 ? friction::rolling_law_from_name(names[k].c_str(), &r.law.rolling)
                             : names[k] == kKinds[k].names[0];
    if (!ok) r.bad += std::string(", ") + kKinds[k].keyword + " " + names[k];
  }
  if (!r.bad.empty()) r.bad = r.bad.substr(2);
  r.tangential = names[1];
  return r;
}

// The history values per contact the law keeps, in the order LIGGGHTS'
// contact model constructs its models (contact_models.h): hooke/hysteresis's
// deltaMax (1), tangential history's shear (3), epsd2's stored torque (3).
int normal_values(const friction::ContactLaw& law) {
  return law.normal == friction::NormalLaw::kHookeHysteresis ? 1 : 0;
}
int shear_values(const friction::ContactLaw& law) { return law.tangential == friction::TangentialLaw::kHistory ? 3 : 0; }
int history_values(const friction::ContactLaw& law) {
  return normal_values(law) + shear_values(law) + friction::rolling_history_values(law.rolling);
}

// Where the models keep their history values, as the models say (the
// settings' offsets; the generic model and the whitelisted ones alike), into
// *layout; "" or why that is not the layout above. Without readable settings
// (their problem set) the layout is the expected one if the law keeps only
// the shear, else it is a problem.
std::string history_layout_of(const friction::ContactLaw& law, const friction_liggghts::ContactModelSettings& s,
                              LAMMPS_NS::HistoryLayout* layout) {
  *layout = LAMMPS_NS::HistoryLayout();
  const int n = normal_values(law), sh = shear_values(law), r = friction::rolling_history_values(law.rolling);
  const bool read = s.problem.empty();
  if (!read && (n > 0 || r > 0)) return "the settings of the contact model could not be read (" + s.problem + ")";
  auto check = [&](int expected, int model_says, const std::string& what) -> std::string {
    if (model_says == expected) return "";
    return "unexpected contact history layout (" + what + " at offset " + std::to_string(model_says) + ", expected " +
           std::to_string(expected) + ")";
  };
  std::string problem;
  if (n > 0) {
    layout->normal = 0;
    problem = check(0, s.normal_history_offset, "model hooke/hysteresis keeps deltaMax");
  }
  if (sh > 0 && problem.empty()) {
    layout->shear = n;
    if (read) problem = check(n, s.shear_history_offset, "tangential history keeps its shear");
  }
  if (r > 0 && problem.empty()) {
    layout->roll = n + sh;
    problem = check(n + sh, s.rolling_history_offset,
                    std::string("rolling_friction ") + friction::rolling_law_name(law.rolling) + " keeps its torque");
  }
  return problem;
}


// The law's coefficients per type pair, (i-1)*ntypes + (j-1), from the fix
// property/global entries the pair style (or a wall) reads; fail(msg) names a missing one.
template <class Fail>
std::vector<friction::ContactLaw> type_pair_laws(Modify* modify, Force* force, int nt, const friction::ContactLaw& law,
                                                 const Fail& fail, bool domain_2d) {
  std::vector<friction::ContactLaw> params(nt * nt, law);
  const bool stiffness = friction::stiffness_law(law.normal);
  const std::string model = std::string("model ") + friction::normal_law_name(law.normal);
  auto find = [&](const char* name, const char* kind, int n1, int n2) {
    Fix* f = modify->find_fix_property(name, "property/global", kind, n1, n2, "compute dissipation", false);
    if (!f) fail(std::string("no fix property/global ") + name + " " + kind + " (needed by the contact law, " + model + ")");
    return static_cast<FixPropertyGlobal*>(f);
  };
  FixPropertyGlobal* mu = find("coefficientFriction", "peratomtypepair", nt, nt);
  FixPropertyGlobal* cohesion = law.cohesion == friction::CohesionLaw::kOff
                                    ? nullptr
                                    : find("cohesionEnergyDensity", "peratomtypepair", nt, nt);
  FixPropertyGlobal* mu_r = law.rolling == friction::RollingLaw::kOff
                                ? nullptr
                                : find("coefficientRollingFriction", "peratomtypepair", nt, nt);
  // the epsd models' dashpot and epsd3's stiffness factor
  const bool dashpot = law.rolling == friction::RollingLaw::kEpsd || law.rolling == friction::RollingLaw::kEpsd3;
  FixPropertyGlobal* roll_visc = dashpot ? find("coefficientRollingViscousDamping", "peratomtypepair", nt, nt) : nullptr;
  const double roll_stiffness = law.rolling == friction::RollingLaw::kEpsd3
                                    ? find("rollingStiffness", "scalar", 0, 0)->compute_scalar()
                                    : 0.0;
  FixPropertyGlobal* pair_props[4] = {nullptr, nullptr, nullptr, nullptr};  // kn kt gamman gammat
  FixPropertyGlobal *youngs = nullptr, *poisson = nullptr, *restitution = nullptr;
  double char_vel = 0.0;
  if (stiffness) {
    const char* names[4] = {"kn", "kt", "gamman", "gammat"};
    for (int k = 0; k < 4; ++k) pair_props[k] = find(names[k], "peratomtypepair", nt, nt);
  } else {
    youngs = find("youngsModulus", "peratomtype", nt, 0);
    poisson = find("poissonsRatio", "peratomtype", nt, 0);
    restitution = find("coefficientRestitution", "peratomtypepair", nt, nt);
    if (law.normal == friction::NormalLaw::kHooke || law.normal == friction::NormalLaw::kHookeHysteresis)
      char_vel = find("characteristicVelocity", "scalar", 0, 0)->compute_scalar();
  }
  // hooke/hysteresis's k2Max / kn, kc / kn, phi_f
  FixPropertyGlobal* hysteresis[3] = {nullptr, nullptr, nullptr};
  if (law.normal == friction::NormalLaw::kHookeHysteresis) {
    const char* names[3] = {"coefficientMaxElasticStiffness", "coefficientAdhesionStiffness",
                            "coefficientPlasticityDepth"};
    for (int k = 0; k < 3; ++k) hysteresis[k] = find(names[k], "peratomtypepair", nt, nt);
  }
  for (int a = 0; a < nt; ++a)
    for (int b = 0; b < nt; ++b) {
      friction::ContactLaw& p = params[a * nt + b];
      p.mu = mu->compute_array(a, b);
      p.mu_r = mu_r ? mu_r->compute_array(a, b) : 0.0;
      p.roll_visc = roll_visc ? roll_visc->compute_array(a, b) : 0.0;
      p.roll_stiffness = roll_stiffness;
      p.roll_inertia_factor = domain_2d ? 1.5 : 1.4;
      p.cohesion_k = cohesion ? cohesion->compute_array(a, b) : 0.0;
      if (hysteresis[0]) {
        p.k2max_ratio = hysteresis[0]->compute_array(a, b);
        p.kc_ratio = hysteresis[1]->compute_array(a, b);
        p.phi_f = hysteresis[2]->compute_array(a, b);
      }
      if (stiffness) {
        p.k_n = pair_props[0]->compute_array(a, b);
        p.k_t = pair_props[1]->compute_array(a, b);
        p.gamma_n = pair_props[2]->compute_array(a, b);
        p.gamma_t = pair_props[3]->compute_array(a, b);
      } else {
        const double ya = youngs->compute_vector(a), yb = youngs->compute_vector(b);
        const double na = poisson->compute_vector(a), nb = poisson->compute_vector(b);
        const double r = restitution->compute_array(a, b);
        p.y_eff = friction::effective_youngs_modulus(ya, na, yb, nb);
        p.g_eff = friction::effective_shear_modulus(ya, na, yb, nb);
        p.beta = friction::restitution_beta(r);
        p.log_e = std::log(r);
        p.char_vel = char_vel;
      }
      p.nktv2p = force->nktv2p;
    }
  return params;
}

// The settings compute dissipation models, tangential_damping and limitForce,
// from the model's own (into law); "" if every other setting that changes the
// force is off, else which one is on.
using friction_liggghts::ContactModelSettings;
using friction_liggghts::read_model_settings;
std::string apply_model_settings(const ContactModelSettings& s, friction::ContactLaw& law) {
  for (const char* name : {"viscous", "ktToKnUser", "absolute_damping", "disableNormalWhenBonded",
                           "disableTangentialWhenBonded", "computeElasticPotential", "computeDissipatedEnergy"})
    if (s.on(name)) return std::string("its setting ") + name + " is on, which compute dissipation does not model";
  law.tangential_damping = s.on("tangential_damping");
  law.limit_force = s.on("limitForce");
  law.torsion_torque = s.on("torsionTorque");
  law.tangential_reduce = s.on("tangential_reduce");
  // hooke/hysteresis registers hooke's limitForce but does not use it
  if (law.normal == friction::NormalLaw::kHookeHysteresis) law.limit_force = false;
  return "";
}

}  // namespace

DissipationSeam::Law LiggghtsDissipationSeam::init_contact_law(const friction::DissipationArgs& args,
                                                               const Messages& m) {
  const auto& fail = m.fail;
  if (!force->pair) fail(std::string("no pair style is defined; ") + kSupportedLaws);
  auto* pair = dynamic_cast<PairGran*>(force->pair);
  if (!pair || std::strcmp(force->pair_style, "gran") != 0)
    fail(std::string("pair style '") + force->pair_style + "' is not supported; " + kSupportedLaws);
  pair_ = pair;
  const LawFound f = law_of(pair);
  if (!f.bad.empty())
    fail("the pair style's contact law is not supported: " + f.bad + " (pair_style gran " + f.found + "); " +
         kSupportedLaws);
  law_ = f.law;
  const std::string pair_name = "pair_style gran " + f.found;
  const ContactModelSettings settings = read_model_settings(pair);
  if (settings.problem.empty()) {
    const std::string why = apply_model_settings(settings, law_);
    if (!why.empty()) fail("the pair style's contact law is not supported: " + why + " (" + pair_name + ")");
    // the compute's keywords of the same names, when given, must agree with what the pair style does
    for (const auto& k : {std::make_pair("tangential_damping", std::make_pair(args.tangential_damping_given,
                                                                                 args.tangential_damping)),
                          std::make_pair("limitForce", std::make_pair(args.limit_force_given, args.limit_force))})
      if (k.second.first && k.second.second != settings.on(k.first))
        fail(std::string("keyword '") + k.first + "': '" + (k.second.second ? "on" : "off") + "' but the pair style has " +
             k.first + " " + (settings.on(k.first) ? "on" : "off") + " (" + pair_name + "); the compute reads it "
             "from the pair style on LIGGGHTS 3.8: drop the keyword or make them agree");
  } else {
    if (law_.rolling != friction::RollingLaw::kOff || law_.cohesion != friction::CohesionLaw::kOff ||
        law_.normal == friction::NormalLaw::kHookeHysteresis)
      fail("the settings of the pair style's contact model could not be read (" + settings.problem + "), and with "
           "rolling resistance, cohesion or hooke/hysteresis (torsionTorque, tangential_reduce, the history's "
           "layout) they are needed (" + pair_name + ")");
    law_.tangential_damping = args.tangential_damping;
    law_.limit_force = args.limit_force;
    m.warn("the settings of the pair style's contact model could not be read (" + settings.problem + "): keywords "
           "tangential_damping " + (args.tangential_damping ? "on" : "off") + " and limitForce " +
           (args.limit_force ? "on" : "off") + " of this compute are used, and the forces it re-evaluates are "
           "right only if they are the pair style's");
  }
  const friction::ContactLaw& law = law_;
  const int expected = history_values(law);
  if (pair->dnum_pair() != expected)
    fail("unexpected contact history layout (" + std::to_string(pair->dnum_pair()) + " values per contact, expected " +
         std::to_string(expected) + " of tangential " + f.tangential +
         "): options such as computeElasticPotential are not supported");
  const std::string layout_problem = history_layout_of(law, settings, &history_);
  if (!layout_problem.empty()) fail(layout_problem + " (" + pair_name + ")");
  kernel_ = friction::contact_kernel(law);
  Law out;
  out.elastic_factor = friction::elastic_energy_factor(law.normal);
  out.name = std::string("model ") + friction::normal_law_name(law.normal);
  if (pair->freeze_group_bit() || pair->fr_pair()) {
    std::string which;  // the fixes the pair style took them from, by ID and style
    for (int k = 0; k < modify->nfix; ++k) {
      const Fix* fx = modify->fix[k];
      if (std::strcmp(fx->style, "freeze") == 0 || fx->rigid_flag || (pair->fr_pair() && fx == (const Fix*)pair->fr_pair()))
        which += std::string(which.empty() ? "" : ", ") + "fix " + fx->id + " (" + fx->style + ")";
    }
    fail((which.empty() ? std::string("fix freeze or rigid bodies") : which) +
         ": frozen grains and rigid bodies change the contact law's effective mass; not supported");
  }
  ntypes_ = atom->ntypes;
  params_ = type_pair_laws(modify, force, ntypes_, law, fail, domain->dimension == 2);
  // for the time-step advice: the stiffest type pair, largest k_n (stiffness laws) or Y* (hertz, hooke)
  const bool stiffness = friction::stiffness_law(law.normal);
  out.stiffest_pair.law = law.normal;
  double stiffest = 0.0;
  for (const friction::ContactLaw& p : params_) {
    stiffest = std::max(stiffest, (stiffness ? p.k_n : p.y_eff) / p.nktv2p);
    out.stiffest_pair.char_vel = p.char_vel;
  }
  (stiffness ? out.stiffest_pair.k_n : out.stiffest_pair.y_eff) = stiffest;
  return out;
}

void LiggghtsDissipationSeam::contact_pass(ContactRecorder& recorder) {
  // newton off, LIGGGHTS' only setting for these laws: a pair (i, ghost j) is listed on both ranks
  PairGran* pair = pair_;
  // the contact history: none with tangential no_history and no model keeping one
  NeighList* hist = history_.any() ? pair->listgranhistory : nullptr;
  const int* type = atom->type;
  const int nt = ntypes_;
  const friction::ContactLaw* params = params_.data();
  const friction::ContactKernel kernel = kernel_;  // the law's force pass, chosen once (init_contact_law)
  visit_contacts(atom, recorder, pair->list, hist ? hist->firstdouble : nullptr, pair->dnum(), history_, true,
                 [type, nt, params, kernel](const friction::ContactInput& in, int i, int j,
                                            friction::ContactForces* f) {
                   const friction::ContactForcePass c =
                       kernel(in, params[(type[i] - 1) * nt + type[j] - 1], friction::kSlidingEps);
                   if (c.in_contact) *f = friction::contact_forces(in, c);
                   return c;
                 });
}

bool LiggghtsDissipationSeam::gravity_of(Fix* gravity, double g[3]) const {
  FixGravity* fg = dynamic_cast<FixGravity*>(gravity);
  if (fg) fg->get_gravity(g);
  return fg != nullptr;
}

// ---- the energy ledger (ledger_liggghts.h)
std::string LiggghtsDissipationSeam::ledger_problem(const Messages& m) {
  auto* pair = dynamic_cast<PairGran*>(force->pair);
  if (!pair || std::strcmp(force->pair_style, "gran") != 0)
    return std::string("pair style '") + (force->pair_style ? force->pair_style : "none") +
           "' has no energy ledger; the ledger needs " + friction_liggghts::ledger_models_text();
  if (!friction_liggghts::pair_has_ledger(pair)) {
    const LawFound f = law_of(pair);
    return "the pair style's contact model (pair_style gran " + f.found + ") books no energy ledger; the ledger needs " +
           friction_liggghts::ledger_models_text() + " (run by liggghts-friction, which replaces these stock models)";
  }
  const ContactModelSettings settings = read_model_settings(pair);
  if (!settings.problem.empty()) return "the settings of the pair style's contact model could not be read (" + settings.problem + ")";
  if (settings.on("limitForce"))
    return "the pair style has limitForce on, whose clipped normal force the ledger does not book; switch it off";
  for (int k = 0; k < modify->nfix; ++k) {
    const Fix* f = modify->fix[k];
    if (std::strncmp(f->style, "wall/gran", 9) == 0)
      m.warn(std::string("keyword 'ledger': fix ") + f->id + " (" + f->style + ") is not in the ledger: its contacts "
             "keep LIGGGHTS' stock wall models, whose dissipation and work are not booked, so the ledger's residual "
             "holds them");
  }
  return "";
}

void LiggghtsDissipationSeam::ledger_enable(bool on) {
  friction_liggghts::g_ledger.on = on;
  friction_liggghts::g_ledger.step = friction_liggghts::LedgerStep();
}

void LiggghtsDissipationSeam::ledger_take(double* sums) {
  friction_liggghts::LedgerStep& s = friction_liggghts::g_ledger.step;
  const double v[friction_liggghts::kLedgerStepValues] = {s.gn,       s.gamma_t, s.gs_act, s.gs_paper,       s.stick,
                                                          s.elastic,  s.contacts, s.sliding, s.booked, s.elastic_booked};
  std::copy(v, v + friction_liggghts::kLedgerStepValues, sums);
  s = friction_liggghts::LedgerStep();
}

int FixDissipationSampler::pack_comm(int n, int* list, double* buf, int pbc_flag, int* pbc) {
  pack_velocities(n, list, buf, pbc_flag, pbc);
  return 6;  // LIGGGHTS' Comm::forward_comm_fix expects the values per atom
}

void FixDissipationSampler::unpack_comm(int n, int first, double* buf) { unpack_velocities(n, first, buf); }

// ---- fix wall/gran walls: which count (init); their contacts are gathered in
// dissipation_wall_pass_liggghts.cpp
void LiggghtsDissipationSeam::find_gran_walls(const friction::DissipationArgs& args, const Messages& m) {
  std::vector<GranWall>& walls = gran_walls_;
  walls.clear();
  for (int k = 0; k < modify->nfix; ++k) {
    Fix* f = modify->fix[k];
    if (std::strncmp(f->style, "wall/gran", 9) != 0) continue;
    auto* wall = dynamic_cast<FixWallGran*>(f);
    std::string why;  // why its contacts cannot be counted
    GranWall w{wall, nullptr, {}, 0.0, {}, nullptr, {}};
    if (!wall) {
      why = "not a fix wall/gran of LIGGGHTS 3.8";
    } else {
      const LawFound law = law_of(wall);
      const int expected = law.bad.empty() ? history_values(law.law) : 0;
      // the wall's own settings, read from its model (they may differ from the pair style's)
      friction::ContactLaw wall_law = law.law;
      ContactModelSettings settings;
      if (law.bad.empty()) {
        settings = read_model_settings(wall);
        // first: LIGGGHTS itself crashes on this one in the run's first force pass
        if (settings.problem.empty() &&
            (settings.on("computeElasticPotential") || settings.on("computeDissipatedEnergy")))
          m.fail(std::string("fix ") + wall->id + " (" + wall->style + ") has " +
                 (settings.on("computeElasticPotential") ? "computeElasticPotential" : "computeDissipatedEnergy") +
                 " on: LIGGGHTS 3.8 crashes in FixWallGran::post_force_primitive with computeElasticPotential on a "
                 "wall, and computeDissipatedEnergy needs fix calculate/wall_dissipated_energy, which LIGGGHTS-PUBLIC "
                 "does not ship; switch it off");
      }
      if (!law.bad.empty())
        why = "its contact law is not supported: " + law.bad + " (" + law.found + ")";
      else if (wall->dnum() != expected)
        why = "unexpected contact history layout (" + std::to_string(wall->dnum()) + " values per contact, expected " +
              std::to_string(expected) + " of tangential " + law.tangential +
              "): options such as computeElasticPotential are not supported";
      else if (!wall->is_mesh_wall() && !wall->primitiveWall())
        why = "neither a primitive nor a mesh wall";
      if (why.empty()) {
        if (!settings.problem.empty() &&
            (wall_law.rolling != friction::RollingLaw::kOff || wall_law.cohesion != friction::CohesionLaw::kOff ||
             wall_law.normal == friction::NormalLaw::kHookeHysteresis)) {
          why = "the settings of its contact model could not be read (" + settings.problem + "), and with "
                "rolling resistance, cohesion or hooke/hysteresis (torsionTorque, tangential_reduce, the history's "
                "layout) they are needed";
        } else if (!settings.problem.empty()) {
          wall_law.tangential_damping = args.tangential_damping;
          wall_law.limit_force = args.limit_force;
          m.warn(std::string("the settings of the contact model of fix ") + wall->id + " could not be read (" +
                 settings.problem + "): keywords tangential_damping and limitForce of this compute are used for it");
        } else {
          why = apply_model_settings(settings, wall_law);
        }
      }
      if (why.empty()) {
        w.kernel = friction::wall_contact_kernel(wall_law);
        w.params = type_pair_laws(modify, force, atom->ntypes, wall_law, m.fail, domain->dimension == 2);
        w.elastic_factor = friction::elastic_energy_factor(law.law.normal);
        const std::string layout_problem = history_layout_of(law.law, settings, &w.history);
        if (!layout_problem.empty()) why = layout_problem;
        if (wall->is_mesh_wall()) {
          for (int m = 0; m < wall->n_meshes(); ++m) {
            FixMeshSurface* mesh = wall->mesh_list()[m];
            if (!mesh->contactHistory() || !mesh->hasNeighList()) why = "mesh " + std::string(mesh->id) + " has no contact list";
            w.meshes.push_back({mesh, mesh->atomTypeWall()});
          }
        } else if (expected > 0 && why.empty()) {
          const int h = modify->find_fix(("history_" + std::string(wall->id)).c_str());
          w.primitive_history = h >= 0 ? dynamic_cast<FixPropertyAtom*>(modify->fix[h]) : nullptr;
          if (!w.primitive_history) why = "its contact history (fix history_" + std::string(wall->id) + ") is missing";
        }
        if (why.empty()) why = primitive_wall_state_problem(wall);
      }
    }
    if (why.empty()) {
      walls.push_back(std::move(w));
      continue;
    }
    if (std::find(warned_walls_.begin(), warned_walls_.end(), f->id) != warned_walls_.end()) continue;
    warned_walls_.push_back(f->id);
    m.warn(std::string("contacts with the walls of fix ") + f->id + " (" + f->style + ") are not counted: " + why +
         "; their dissipation, forces and contacts are missing from every column, and the energy balance of the group "
         "does not close while grains touch them (counted: fix wall/gran primitive and mesh walls with " +
         kSupportedWallLaws + ")");
  }
}

void LiggghtsDissipationSeam::save_half_step() {
  const int n = atom->nlocal;
  std::vector<double>& saved = half_step_;
  saved.resize(6 * static_cast<std::size_t>(n));
  double* h = saved.data();
  for (int i = 0; i < n; ++i, h += 6)
    for (int k = 0; k < 3; ++k) {
      h[k] = atom->v[i][k];
      h[3 + k] = atom->omega[i][k];
    }
}

bool LiggghtsDissipationSeam::gran_wall_forces(const Fix* wall, int groupbit, double* per_atom) const {
  for (const GranWall& w : gran_walls_)
    if (w.fix == wall) {
      friction::GranWallSums ignored;
      gather_gran_wall(atom, groupbit, ntypes_, w, half_step_, ignored, per_atom);
      return true;
    }
  return false;
}

void LiggghtsDissipationSeam::gather_gran_walls(int groupbit, friction::GranWallSums& out) const {
  for (const GranWall& w : gran_walls_) gather_gran_wall(atom, groupbit, ntypes_, w, half_step_, out);
}
