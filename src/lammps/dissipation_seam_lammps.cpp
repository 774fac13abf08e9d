// compute dissipation on LAMMPS (Debian's 20210929): its seam (engine_seam.h,
// dissipation_seam_lammps.h), what is LAMMPS' own; the shared part is
// src/compute_dissipation/.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "fix.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "modify.h"
#include "pair.h"

#include "compute_dissipation/compute_dissipation.h"
#include "compute_dissipation/contact_loop.h"
#include "lammps/dissipation_seam_lammps.h"
#include "compute_dissipation/fix_dissipation_sampler.h"
#include "core/arg_error.h"
#include "core/lammps_hertz_history.h"

using namespace LAMMPS_NS;

namespace {
constexpr const char* kLaw = "pair_style gran/hertz/history";
constexpr int kHistoryValues = 3;  // gran/hertz/history's values per contact: the shear displacement
}  // namespace

namespace {
// The coefficients are protected and the pair has no extract(): its restart
// settings, written to memory, are kn kt gamman gammat xmu dampflag.
std::string read_settings(Pair* pair, friction::LammpsHertzHistoryParams* out) {
  char* bytes = nullptr;
  std::size_t size = 0;
  FILE* fp = open_memstream(&bytes, &size);
  if (!fp) return "cannot open a memory stream for the pair style's settings";
  pair->write_restart_settings(fp);
  std::fclose(fp);
  std::string why;
  try {
    *out = friction::lammps_params_from_restart_settings(bytes, size);
  } catch (const friction::ArgError& e) {
    why = e.what();
  }
  std::free(bytes);
  return why;
}
}  // namespace

DissipationSeam::Law LammpsDissipationSeam::init_contact_law(const friction::DissipationArgs& args,
                                                             const Messages& m) {
  const auto& fail = m.fail;
  if (!force->pair) fail(std::string("no pair style is defined; needs ") + kLaw);
  if (std::strcmp(force->pair_style, "gran/hertz/history") != 0)
    fail(std::string("pair style '") + force->pair_style + "' is not supported; needs " + kLaw +
         " (not gran/hooke/history, granular or a hybrid style)");
  State& e = state_;
  e = State();
  e.pair = force->pair;
  const std::string why = read_settings(e.pair, &e.params);
  if (!why.empty()) fail(why);
  e.params.limit_damping = args.limit_force;  // not among the settings: declared by keyword limit_damping
  if (args.tangential_damping_given && args.tangential_damping != e.params.tangential_damping())
    fail(std::string("keyword 'tangential_damping': '") + (args.tangential_damping ? "on" : "off") + "' but " +
         kLaw + " has " +
         (e.params.tangential_damping() ? "tangential damping (gammat " + std::to_string(e.params.gammat) + ")"
                                        : std::string("none (dampflag 0 or gammat 0)")) +
         "; on LAMMPS the compute reads it from the pair style: drop the keyword or make them agree");
  for (int k = 0; k < modify->nfix; ++k)
    if (std::strcmp(modify->fix[k]->style, "freeze") == 0 || modify->fix[k]->rigid_flag)
      fail(std::string("fix ") + modify->fix[k]->id + " (" + modify->fix[k]->style + "): frozen grains and rigid "
           "bodies change the contact law's effective mass; not supported");
  for (int k = 0; k < modify->nfix && !e.history; ++k)
    if (std::strcmp(modify->fix[k]->style, "NEIGH_HISTORY") == 0) {
      auto* h = static_cast<FixNeighHistory*>(modify->fix[k]);
      if (h->pair == e.pair) e.history = h;
    }
  if (!e.history) fail(std::string("the contact history of ") + kLaw + " (fix NEIGH_HISTORY) was not found");
  e.newton = force->newton_pair != 0;
  // LAMMPS' Hertz law is LIGGGHTS' hertz/stiffness with one kn (already over nktv2p)
  Law out;
  out.stiffest_pair.law = friction::NormalLaw::kHertzStiffness;
  out.stiffest_pair.k_n = e.params.kn;
  out.name = kLaw;
  out.elastic_factor = friction::elastic_energy_factor(friction::NormalLaw::kHertzStiffness);
  return out;
}

void LammpsDissipationSeam::contact_pass(ContactRecorder& recorder) {
  const State& e = state_;
  const friction::LammpsHertzHistoryParams p = e.params;
  HistoryLayout layout;
  layout.shear = 0;  // pair_style granular's hertz/history: the shear only
  visit_contacts(atom, recorder, e.pair->list, e.history->firstvalue, kHistoryValues, layout, !e.newton,
                 [&p](const friction::ContactInput& in, int, int, friction::ContactForces* f) {
                   const friction::ContactForcePass c = friction::lammps_hertz_history_force_pass(in, p);
                   if (c.in_contact) *f = friction::lammps_contact_forces(in, c);
                   return c;
                 });
}

bool LammpsDissipationSeam::gravity_of(Fix* gravity, double g[3]) const {
  int dim = 0;
  const auto* gvec = static_cast<const double*>(gravity->extract("gvec", dim));  // LAMMPS' fix gravity
  for (int k = 0; gvec && k < 3; ++k) g[k] = gvec[k];
  return gvec != nullptr;
}

int FixDissipationSampler::pack_forward_comm(int n, int* list, double* buf, int pbc_flag, int* pbc) {
  pack_velocities(n, list, buf, pbc_flag, pbc);
  return 6 * n;  // LAMMPS' Comm::forward_comm_fix expects the values packed
}

void FixDissipationSampler::unpack_forward_comm(int n, int first, double* buf) { unpack_velocities(n, first, buf); }

// ---- fix wall/gran walls: LAMMPS' are not counted yet; a WARNING names each one (once)
void LammpsDissipationSeam::find_gran_walls(const friction::DissipationArgs&, const Messages& m) {
  for (int k = 0; k < modify->nfix; ++k) {
    const Fix* f = modify->fix[k];
    if (std::strncmp(f->style, "wall/gran", 9) != 0) continue;
    if (std::find(warned_walls_.begin(), warned_walls_.end(), f->id) != warned_walls_.end()) continue;
    warned_walls_.push_back(f->id);
    m.warn(std::string("contacts with the walls of fix ") + f->id + " (" + f->style +
         ") are not counted on LAMMPS: their dissipation, forces and contacts are missing from every column, and "
         "the energy balance of the group does not close while grains touch them");
  }
}

