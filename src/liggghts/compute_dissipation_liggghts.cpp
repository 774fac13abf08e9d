// compute dissipation on LIGGGHTS 3.8: what is LIGGGHTS' own (the shared part
// is src/compute_dissipation/). The law is `pair_style gran model
// hertz/stiffness tangential history`, per type pair from fix property/global
// (src/core/hertz_history_contact.h); LIGGGHTS refuses newton on for it.
#include <algorithm>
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
#include "core/contact_power.h"
#include "core/hertz_history_contact.h"

using namespace LAMMPS_NS;

struct ComputeDissipation::EngineState {
  PairGran* pair = nullptr;
  int ntypes = 0;
  std::vector<friction::HertzHistoryParams> params;  // per type pair, (i-1)*ntypes + (j-1)
};

void ComputeDissipation::engine_construct(int& iarg, int narg, char** arg) {
  std::vector<std::string> tokens(arg + iarg, arg + narg);
  iarg = narg;
  update_on_run_end_ = true;  // LIGGGHTS: readable between runs (print, variables)
  construct(tokens, friction::DissipationEngine::kLiggghts);
}

void ComputeDissipation::init_contact_law() {
  if (!force->pair) fail("no pair style is defined; needs pair_style gran model hertz/stiffness tangential history");
  auto* pair = dynamic_cast<PairGran*>(force->pair);
  if (!pair || std::strcmp(force->pair_style, "gran") != 0)
    fail(std::string("pair style '") + force->pair_style +
         "' is not supported; needs pair_style gran model hertz/stiffness tangential history");
  if (!pair->contact_match("normal", "hertz/stiffness") || !pair->contact_match("tangential", "history") ||
      !pair->contact_match("cohesion", "off") || !pair->contact_match("rolling_friction", "off") ||
      !pair->contact_match("surface", "default"))
    fail("the pair style's contact law is not supported; needs pair_style gran model hertz/stiffness "
         "tangential history (no cohesion, no rolling friction, default surface)");
  if (pair->dnum_pair() != 3)
    fail("unexpected contact history layout (" + std::to_string(pair->dnum_pair()) +
         " values per contact, expected the 3 of tangential history)");
  if (pair->freeze_group_bit() || pair->fr_pair())
    fail("fix freeze or rigid bodies change the contact law's effective mass; not supported");
  // the law of every type pair, from fix property/global
  engine_ = std::make_shared<EngineState>();
  EngineState& e = *engine_;
  e.pair = pair;
  e.ntypes = atom->ntypes;
  e.params.assign(e.ntypes * e.ntypes, friction::HertzHistoryParams{});
  const char* names[5] = {"kn", "kt", "gamman", "gammat", "coefficientFriction"};
  FixPropertyGlobal* props[5];
  for (int k = 0; k < 5; ++k) {
    Fix* f = modify->find_fix_property(names[k], "property/global", "peratomtypepair", e.ntypes, e.ntypes,
                                       "compute dissipation", false);
    if (!f) fail(std::string("no fix property/global ") + names[k] + " peratomtypepair (needed by the contact law)");
    props[k] = static_cast<FixPropertyGlobal*>(f);
  }
  stiffest_kn_ = 0.0;
  for (int a = 0; a < e.ntypes; ++a)
    for (int b = 0; b < e.ntypes; ++b) {
      friction::HertzHistoryParams& p = e.params[a * e.ntypes + b];
      p.k_n = props[0]->compute_array(a, b);
      p.k_t = props[1]->compute_array(a, b);
      p.gamma_n = props[2]->compute_array(a, b);
      p.gamma_t = props[3]->compute_array(a, b);
      p.mu = props[4]->compute_array(a, b);
      p.tangential_damping = args_.tangential_damping;
      p.limit_force = args_.limit_force;
      p.nktv2p = force->nktv2p;
      stiffest_kn_ = std::max(stiffest_kn_, p.k_n / p.nktv2p);
    }
}

void ComputeDissipation::contact_pass(ContactTally& tally) {
  // newton off, LIGGGHTS' only setting for this law: a pair (i, ghost j) is listed on both ranks
  PairGran* pair = engine_->pair;
  NeighList* hist = pair->listgranhistory;
  const int* type = atom->type;
  const int nt = engine_->ntypes;
  const friction::HertzHistoryParams* params = engine_->params.data();
  visit_contacts(tally, pair->list, hist ? hist->firstdouble : nullptr, pair->dnum(), true,
                 [type, nt, params](const friction::HertzContactInput& in, int i, int j, friction::ContactForces* f) {
                   const friction::HertzForcePass c =
                       friction::hertz_history_force_pass(in, params[(type[i] - 1) * nt + type[j] - 1]);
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
