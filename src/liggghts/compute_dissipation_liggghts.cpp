// compute dissipation on LIGGGHTS 3.8: what is LIGGGHTS' own (the shared part
// is src/compute_dissipation/). The law is the pair style's, `pair_style gran
// model M tangential T` (M: hertz/stiffness, hertz, hooke, hooke/stiffness; T:
// history, no_history), per type pair from fix property/global
// (src/core/contact_law.h); LIGGGHTS refuses newton on for it.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "fix.h"
#include "fix_gravity.h"
#include "fix_property_global.h"
#include "force.h"
#include "modify.h"
#include "pair_gran.h"

#include "compute_dissipation/compute_dissipation.h"
#include "compute_dissipation/contact_loop.h"
#include "compute_dissipation/fix_dissipation_sampler.h"
#include "core/contact_law.h"
#include "core/contact_power.h"

using namespace LAMMPS_NS;

struct ComputeDissipation::EngineState {
  PairGran* pair = nullptr;
  friction::ContactLaw law;          // the pair style's models (read_law), coefficients unset
  bool shear_history = true;         // tangential history: read the stored shear
  friction::ContactKernel kernel = nullptr;  // the force pass of law's models, chosen once per run
  int ntypes = 0;
  std::vector<friction::ContactLaw> params;  // per type pair, (i-1)*ntypes + (j-1)
};

void ComputeDissipation::engine_construct(int& iarg, int narg, char** arg) {
  std::vector<std::string> tokens(arg + iarg, arg + narg);
  iarg = narg;
  update_on_run_end_ = true;  // LIGGGHTS: readable between runs (print, variables)
  construct(tokens, friction::DissipationEngine::kLiggghts);
}

namespace {

// The LIGGGHTS 3.8 model names of each kind (the *_MODEL(...) lines of its
// normal_model_*.h, tangential_model_*.h, cohesion_model_*.h,
// rolling_model_*.h, surface_model_*.h headers), to name the one a pair style uses.
struct ModelKind {
  const char* kind;     // PairGran::contact_match's model type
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
const char* kSupportedLaws =
    "supported: pair_style gran model hertz | hertz/stiffness | hooke | hooke/stiffness, tangential history | "
    "no_history, without cohesion and rolling_friction, surface default";

std::string model_of(PairGran* pair, const ModelKind& k) {
  for (const char* name : k.names)
    if (pair->contact_match(k.kind, name)) return name;
  return "with id " + std::to_string(static_cast<int>((pair->hashcode() >> k.shift) & 63));
}

// The pair style's models into *law (coefficients unset): "" or the ERROR
// message naming the unsupported ones.
std::string read_law(PairGran* pair, friction::ContactLaw* law) {
  std::string found, bad;
  std::string names[5];
  for (int k = 0; k < 5; ++k) {
    names[k] = model_of(pair, kKinds[k]);
    found += std::string(k ? " " : "") + kKinds[k].keyword + " " + names[k];
  }
  *law = friction::ContactLaw();
  if (!friction::normal_law_from_name(names[0].c_str(), &law->normal)) bad += ", model " + names[0];
  if (!friction::tangential_law_from_name(names[1].c_str(), &law->tangential)) bad += ", tangential " + names[1];
  for (int k = 2; k < 5; ++k)
    if (names[k] != kKinds[k].names[0]) bad += std::string(", ") + kKinds[k].keyword + " " + names[k];
  if (!bad.empty())
    return "the pair style's contact law is not supported: " + bad.substr(2) + " (pair_style gran " + found + "); " +
           kSupportedLaws;
  const int expected = law->tangential == friction::TangentialLaw::kHistory ? 3 : 0;
  if (pair->dnum_pair() != expected)
    return "unexpected contact history layout (" + std::to_string(pair->dnum_pair()) + " values per contact, expected " +
           std::to_string(expected) + " of tangential " + names[1] +
           "): options such as computeElasticPotential are not supported";
  return "";
}

}  // namespace

void ComputeDissipation::init_contact_law() {
  if (!force->pair) fail(std::string("no pair style is defined; ") + kSupportedLaws);
  auto* pair = dynamic_cast<PairGran*>(force->pair);
  if (!pair || std::strcmp(force->pair_style, "gran") != 0)
    fail(std::string("pair style '") + force->pair_style + "' is not supported; " + kSupportedLaws);
  engine_ = std::make_shared<EngineState>();
  EngineState& e = *engine_;
  e.pair = pair;
  const std::string why = read_law(pair, &e.law);
  if (!why.empty()) fail(why);
  const friction::ContactLaw& law = e.law;
  e.shear_history = law.tangential == friction::TangentialLaw::kHistory;
  e.kernel = friction::contact_kernel(law);
  elastic_factor_ = friction::elastic_energy_factor(law.normal);
  law_name_ = std::string("model ") + friction::normal_law_name(law.normal);
  if (pair->freeze_group_bit() || pair->fr_pair())
    fail("fix freeze or rigid bodies change the contact law's effective mass; not supported");

  // the law's coefficients of every type pair, from fix property/global
  e.ntypes = atom->ntypes;
  const int nt = e.ntypes;
  e.params.assign(nt * nt, law);
  const bool stiffness = friction::stiffness_law(law.normal);
  auto find = [&](const char* name, const char* kind, int n1, int n2) {
    Fix* f = modify->find_fix_property(name, "property/global", kind, n1, n2, "compute dissipation", false);
    if (!f) fail(std::string("no fix property/global ") + name + " " + kind + " (needed by the contact law, " + law_name_ + ")");
    return static_cast<FixPropertyGlobal*>(f);
  };
  FixPropertyGlobal* mu = find("coefficientFriction", "peratomtypepair", nt, nt);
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
    if (law.normal == friction::NormalLaw::kHooke) char_vel = find("characteristicVelocity", "scalar", 0, 0)->compute_scalar();
  }
  // for the time-step advice: the stiffest type pair, largest k_n (stiffness laws) or Y* (hertz, hooke)
  stiffest_pair_ = friction::CollisionSetup();
  stiffest_pair_.law = law.normal;
  double stiffest = 0.0;
  for (int a = 0; a < nt; ++a)
    for (int b = 0; b < nt; ++b) {
      friction::ContactLaw& p = e.params[a * nt + b];
      p.mu = mu->compute_array(a, b);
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
      p.tangential_damping = args_.tangential_damping;
      p.limit_force = args_.limit_force;
      p.nktv2p = force->nktv2p;
      stiffest = std::max(stiffest, (stiffness ? p.k_n : p.y_eff) / p.nktv2p);
      stiffest_pair_.char_vel = p.char_vel;
    }
  (stiffness ? stiffest_pair_.k_n : stiffest_pair_.y_eff) = stiffest;
}

void ComputeDissipation::contact_pass(ContactTally& tally) {
  // newton off, LIGGGHTS' only setting for these laws: a pair (i, ghost j) is listed on both ranks
  const EngineState& e = *engine_;
  PairGran* pair = e.pair;
  NeighList* hist = e.shear_history ? pair->listgranhistory : nullptr;  // none: tangential no_history
  const int* type = atom->type;
  const int nt = e.ntypes;
  const friction::ContactLaw* params = e.params.data();
  const friction::ContactKernel kernel = e.kernel;  // the law's force pass, chosen once (init_contact_law)
  visit_contacts(tally, pair->list, hist ? hist->firstdouble : nullptr, pair->dnum(), true,
                 [type, nt, params, kernel](const friction::ContactInput& in, int i, int j,
                                            friction::ContactForces* f) {
                   const friction::ContactForcePass c =
                       kernel(in, params[(type[i] - 1) * nt + type[j] - 1], friction::kSlidingEps);
                   if (c.in_contact) *f = friction::contact_forces(in, c);
                   return c;
                 });
}

bool ComputeDissipation::gravity_of(Fix* gravity, double g[3]) const {
  FixGravity* fg = dynamic_cast<FixGravity*>(gravity);
  if (fg) fg->get_gravity(g);
  return fg != nullptr;
}

int FixDissipationSampler::pack_comm(int n, int* list, double* buf, int pbc_flag, int* pbc) {
  pack_velocities(n, list, buf, pbc_flag, pbc);
  return 6;  // LIGGGHTS' Comm::forward_comm_fix expects the values per atom
}

void FixDissipationSampler::unpack_comm(int n, int first, double* buf) { unpack_velocities(n, first, buf); }
