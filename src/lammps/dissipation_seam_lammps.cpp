// compute dissipation on LAMMPS (Debian's 20210929): its seam (engine_seam.h,
// dissipation_seam_lammps.h), what is LAMMPS' own; the shared part is
// src/compute_dissipation/. The walls are in dissipation_wall_pass_lammps.cpp.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "atom.h"
#include "fix.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "modify.h"
#include "pair.h"
#include "pair_gran_hooke_history.h"
#include "pair_granular.h"
#include "pair_hybrid.h"

#include "compute_dissipation/compute_dissipation.h"
#include "compute_dissipation/contact_loop.h"
#include "lammps/dissipation_seam_lammps.h"
#include "lammps/private_member.h"
#include "compute_dissipation/fix_dissipation_sampler.h"
#include "core/lammps_gran_classic.h"

using namespace LAMMPS_NS;

namespace {
constexpr const char* kLaws =
    "gran/hooke, gran/hooke/history, gran/hertz/history or granular, alone or as the one granular sub-style of "
    "hybrid or hybrid/overlay";
constexpr int kHistoryValues = 3;  // the classic styles' values per contact: the shear displacement

// The protected settings of the classic granular pair styles
// (PairGranHookeHistory, the base of gran/hooke and gran/hertz/history) and of
// pair hybrid: pointers to members formed through a derived class, which C++
// allows ([class.protected]); no object of these classes is ever made.
struct GranPairState : PairGranHookeHistory {
  static constexpr double PairGranHookeHistory::*kKn = &GranPairState::kn;
  static constexpr double PairGranHookeHistory::*kKt = &GranPairState::kt;
  static constexpr double PairGranHookeHistory::*kGamman = &GranPairState::gamman;
  static constexpr double PairGranHookeHistory::*kGammat = &GranPairState::gammat;
  static constexpr double PairGranHookeHistory::*kXmu = &GranPairState::xmu;
  static constexpr int PairGranHookeHistory::*kDampflag = &GranPairState::dampflag;
  static constexpr int PairGranHookeHistory::*kLimitDamping = &GranPairState::limit_damping;
  static constexpr int PairGranHookeHistory::*kFreezeBit = &GranPairState::freeze_group_bit;
  static constexpr int PairGranHookeHistory::*kHistory = &GranPairState::history;
};
struct HybridState : PairHybrid {
  static constexpr int PairHybrid::*kNStyles = &HybridState::nstyles;
  static constexpr Pair** PairHybrid::*kStyles = &HybridState::styles;
  static constexpr char** PairHybrid::*kKeywords = &HybridState::keywords;
  static constexpr int** PairHybrid::*kNMap = &HybridState::nmap;
  static constexpr int*** PairHybrid::*kMap = &HybridState::map;
};

}  // namespace

// PairGranular's private settings (every sub-model array), read through
// lammps/private_member.h
#define FRICTION_GRANULAR_MEMBER(Tag, Type, Member) FRICTION_PRIVATE_MEMBER(Tag, PairGranular, Type, Member)
FRICTION_GRANULAR_MEMBER(GNormalModel, int**, normal_model)
FRICTION_GRANULAR_MEMBER(GDampingModel, int**, damping_model)
FRICTION_GRANULAR_MEMBER(GTangentialModel, int**, tangential_model)
FRICTION_GRANULAR_MEMBER(GRollModel, int**, roll_model)
FRICTION_GRANULAR_MEMBER(GTwistModel, int**, twist_model)
FRICTION_GRANULAR_MEMBER(GLimitDamping, int**, limit_damping)
FRICTION_GRANULAR_MEMBER(GNormalCoeffs, double***, normal_coeffs)
FRICTION_GRANULAR_MEMBER(GTangentialCoeffs, double***, tangential_coeffs)
FRICTION_GRANULAR_MEMBER(GRollCoeffs, double***, roll_coeffs)
FRICTION_GRANULAR_MEMBER(GTwistCoeffs, double***, twist_coeffs)
FRICTION_GRANULAR_MEMBER(GTangentialHistory, int, tangential_history)
FRICTION_GRANULAR_MEMBER(GRollHistory, int, roll_history)
FRICTION_GRANULAR_MEMBER(GTwistHistory, int, twist_history)
FRICTION_GRANULAR_MEMBER(GTangentialIndex, int, tangential_history_index)
FRICTION_GRANULAR_MEMBER(GRollIndex, int, roll_history_index)
FRICTION_GRANULAR_MEMBER(GTwistIndex, int, twist_history_index)
FRICTION_GRANULAR_MEMBER(GSizeHistory, int, size_history)
FRICTION_GRANULAR_MEMBER(GFreezeBit, int, freeze_group_bit)
FRICTION_GRANULAR_MEMBER(GUseHistory, int, use_history)
#undef FRICTION_GRANULAR_MEMBER

namespace {

// pair_style granular's sub-models per type pair, its history layout and
// freeze group into e; "" or why not (a sub-model not counted, named).
template <class State>
std::string read_granular(PairGranular* g, int ntypes, const std::vector<char>& assigned, State& e,
                          std::string* warning) {
  int** normal = g->*get(friction_private::GNormalModel());
  int** damping = g->*get(friction_private::GDampingModel());
  int** tangential = g->*get(friction_private::GTangentialModel());
  int** roll = g->*get(friction_private::GRollModel());
  int** twist = g->*get(friction_private::GTwistModel());
  int** limit = g->*get(friction_private::GLimitDamping());
  double*** nc = g->*get(friction_private::GNormalCoeffs());
  double*** tc = g->*get(friction_private::GTangentialCoeffs());
  double*** rc = g->*get(friction_private::GRollCoeffs());
  double*** wc = g->*get(friction_private::GTwistCoeffs());
  const bool tangential_history = (g->*get(friction_private::GTangentialHistory())) != 0;
  e.ntypes = ntypes;
  e.granular_params.assign(static_cast<std::size_t>(ntypes) * ntypes, friction::GranularParams());
  for (int i = 1; i <= ntypes; ++i)
    for (int j = 1; j <= ntypes; ++j) {
      friction::GranularParams& p = e.granular_params[(i - 1) * ntypes + (j - 1)];
      const std::string pair = "type pair " + std::to_string(i) + " " + std::to_string(j);
      if (!assigned[(i - 1) * ntypes + (j - 1)]) continue;  // a hybrid's `none`: not this style's
      if (normal[i][j] < 0 || normal[i][j] > 4 || damping[i][j] < 0 || damping[i][j] > 3 || tangential[i][j] < 0 ||
          tangential[i][j] > 5 || roll[i][j] < 0 || roll[i][j] > 1 || twist[i][j] < 0 || twist[i][j] > 2)
        return "pair_style granular: the sub-models of " + pair +
               " do not match the LAMMPS 20210929 headers this package was built with";
      p.normal = static_cast<friction::GranularNormal>(normal[i][j]);
      p.damping = static_cast<friction::GranularDamping>(damping[i][j]);
      p.tangential = static_cast<friction::GranularTangential>(tangential[i][j]);
      p.roll = roll[i][j] != 0;
      p.twist = static_cast<friction::GranularTwist>(twist[i][j]);
      p.limit_damping = limit[i][j] != 0;
      for (int k = 0; k < 4; ++k) p.normal_coeffs[k] = nc[i][j][k];
      for (int k = 0; k < 3; ++k) {
        p.tangential_coeffs[k] = tc[i][j][k];
        p.roll_coeffs[k] = rc[i][j][k];
        p.twist_coeffs[k] = wc[i][j][k];
      }
      p.tangential_history = tangential_history;
      // LAMMPS 20210929 mixes a type pair not given by pair_coeff (init_one) but
      // never sets its sub-models: they keep what allocate() left
      const bool unset = i != j && !g->setflag[std::min(i, j)][std::max(i, j)];
      const bool unlike = normal[i][j] != normal[i][i] || damping[i][j] != damping[i][i] ||
                          tangential[i][j] != tangential[i][i] || roll[i][j] != roll[i][i] ||
                          twist[i][j] != twist[i][i];
      const std::string unset_why =
          unset ? pair + " has no pair_coeff: LAMMPS 20210929 mixes its coefficients but runs it with the sub-models "
                         "normal " + std::string(friction::granular_normal_name(p.normal)) + ", tangential " +
                         friction::granular_tangential_name(p.tangential) + " (not those of types " +
                         std::to_string(i) + " and " + std::to_string(j) + "); give pair_coeff " + std::to_string(i) +
                         " " + std::to_string(j) + " explicitly"
                : std::string();
      if (tangential_history && p.tangential == friction::GranularTangential::kLinearNoHistory)
        return "pair_style granular: " +
               (unset ? unset_why
                      : pair + " has tangential linear_nohistory while another type pair has a history model: LAMMPS "
                               "then runs linear_nohistory through its history branch, which is not modelled");
      if (unset && unlike && i < j && warning->empty())
        *warning = "pair_style granular: " + unset_why + "; the compute counts what LAMMPS runs";
    }
  const bool roll_history = (g->*get(friction_private::GRollHistory())) != 0, twist_history = (g->*get(friction_private::GTwistHistory())) != 0;
  e.layout = HistoryLayout();
  if (tangential_history) e.layout.shear = g->*get(friction_private::GTangentialIndex());
  if (roll_history) e.layout.roll = g->*get(friction_private::GRollIndex());
  if (twist_history) e.layout.twist = g->*get(friction_private::GTwistIndex());
  e.history_size = g->*get(friction_private::GSizeHistory());
  e.jkr = false;
  for (std::size_t k = 0; k < e.granular_params.size(); ++k)
    e.jkr |= assigned[k] && e.granular_params[k].normal == friction::GranularNormal::kJkr;
  e.freeze_bit = g->*get(friction_private::GFreezeBit());
  if ((g->*get(friction_private::GUseHistory()) != 0) != (e.layout.any() || e.jkr) || e.history_size < 0 ||
      e.history_size > 16)
    return "pair_style granular: its history layout does not match the LAMMPS 20210929 headers";
  return "";
}

// The granular pair style (a classic style or granular, or the one granular
// sub-style of a hybrid covering every type pair it assigns) and its style
// (granular: *is_granular); "" or why not.
std::string find_gran_pair(Force* force, int ntypes, Pair** pair, friction::LammpsGranStyle* style,
                           std::string* name, bool* is_granular, std::vector<char>* assigned, std::string* note) {
  const std::string top = force->pair_style;
  *is_granular = top == "granular";
  // the type pairs (i-1) ntypes + (j-1) the granular style computes: all, or a hybrid's map
  assigned->assign(static_cast<std::size_t>(ntypes) * ntypes, 1);
  if (*is_granular || friction::lammps_gran_style_from_pair_style(top.c_str(), style)) {
    *pair = force->pair;
    *name = "pair_style " + top;
    return "";
  }
  if (top != "hybrid" && top != "hybrid/overlay")
    return "pair style '" + top + "' is not supported; needs " + kLaws;
  auto* hybrid = static_cast<PairHybrid*>(force->pair);
  const int n = hybrid->*HybridState::kNStyles;
  Pair** styles = hybrid->*HybridState::kStyles;
  char** keywords = hybrid->*HybridState::kKeywords;
  int index = -1;
  std::string others;
  for (int k = 0; k < n; ++k) {
    friction::LammpsGranStyle s;
    const bool granular = std::strcmp(keywords[k], "granular") == 0;
    if ((granular || friction::lammps_gran_style_from_pair_style(keywords[k], &s)) && index < 0) {
      index = k;
      *style = s;
      *is_granular = granular;
    } else {
      others += std::string(others.empty() ? "" : ", ") + "'" + keywords[k] + "'";
    }
  }
  if (index < 0 || !others.empty())
    return "pair style " + top + " with sub-style(s) " + others + ": not supported; needs " + kLaws +
           " (its other sub-styles' forces would not be counted)";
  // every type pair: the granular sub-style or none
  int** nmap = hybrid->*HybridState::kNMap;
  int*** map = hybrid->*HybridState::kMap;
  const auto own = [&](int i, int j) { return nmap[i][j] == 1 && map[i][j][0] == index; };
  for (int i = 1; i <= ntypes; ++i)
    for (int j = i; j <= ntypes; ++j) {
      if (nmap[i][j] > 1 || (nmap[i][j] == 1 && map[i][j][0] != index))
        return "pair style " + top + ": type pair " + std::to_string(i) + " " + std::to_string(j) +
               " has more than the sub-style " + keywords[index] + "; not supported";
      // what the sub-style's neighbour list holds (PairHybrid::init_style's
      // skip lists): its own type pairs, and a pair without a sub-style
      // (unassigned, or `none`) when both its types' own pairs are the
      // sub-style's: LAMMPS 20210929 then keeps it for mixing, `none` or not
      const char on = own(i, j) || (nmap[i][j] == 0 && own(i, i) && own(j, j));
      (*assigned)[(i - 1) * ntypes + (j - 1)] = (*assigned)[(j - 1) * ntypes + (i - 1)] = on;
      if (on && nmap[i][j] == 0 && hybrid->setflag[i][j] && note->empty())
        *note = "pair style " + top + ": type pair " + std::to_string(i) + " " + std::to_string(j) + " is `none`, but "
                "LAMMPS 20210929 keeps it in the neighbour list of the sub-style " + keywords[index] + " (both its "
                "types' own pairs are that sub-style's: PairHybrid::init_style) and computes it; the compute counts "
                "what LAMMPS computes";
    }
  *pair = styles[index];
  *name = "pair_style " + top + " " + keywords[index];
  return "";
}
}  // namespace

DissipationSeam::Law LammpsDissipationSeam::init_contact_law(const friction::DissipationArgs& args,
                                                             const Messages& m) {
  const auto& fail = m.fail;
  if (!force->pair) fail(std::string("no pair style is defined; needs ") + kLaws);
  State& e = state_;
  e = State();
  friction::LammpsGranStyle style = friction::LammpsGranStyle::kHertzHistory;
  std::string name;
  bool is_granular = false;
  std::string note;
  const std::string why = find_gran_pair(force, atom->ntypes, &e.pair, &style, &name, &is_granular, &assigned_, &note);
  if (!why.empty()) fail(why);
  if (!note.empty()) warn_once(m, "hybrid none", note);
  check_rigid_bodies(m);
  if (is_granular) return init_granular(name, args, m);
  auto* gran = dynamic_cast<PairGranHookeHistory*>(e.pair);
  if (!gran) fail(name + ": not a granular pair style of LAMMPS 20210929 (PairGranHookeHistory)");
  friction::LammpsGranParams& p = e.params;
  p.style = style;
  p.kn = gran->*GranPairState::kKn;
  p.kt = gran->*GranPairState::kKt;
  p.gamman = gran->*GranPairState::kGamman;
  p.gammat = gran->*GranPairState::kGammat;
  p.xmu = gran->*GranPairState::kXmu;
  p.dampflag = gran->*GranPairState::kDampflag;
  p.limit_damping = (gran->*GranPairState::kLimitDamping) != 0;
  if ((gran->*GranPairState::kHistory != 0) != p.history() || p.dampflag < 0 || p.dampflag > 1 || !(p.kn >= 0.0))
    fail(name + ": its settings do not match the LAMMPS 20210929 headers this package was built with");
  const auto on_off = [](bool b) { return std::string(b ? "on" : "off"); };
  if (args.tangential_damping_given && args.tangential_damping != p.tangential_damping())
    fail(std::string("keyword 'tangential_damping': '") + on_off(args.tangential_damping) + "' but " + name +
         " has " +
         (p.tangential_damping() ? "tangential damping (gammat " + std::to_string(p.gammat) + ")"
                                 : std::string("none (dampflag 0 or gammat 0)")) +
         "; on LAMMPS the compute reads it from the pair style: drop the keyword or make them agree");
  if (args.limit_force_given && args.limit_force != p.limit_damping)
    fail("keyword 'limit_damping': '" + on_off(args.limit_force) + "' but " + name + " has limit_damping " +
         on_off(p.limit_damping) + "; on LAMMPS the compute reads it from the pair style: drop the keyword or make "
         "them agree");
  // fix freeze: the pair's own freeze group (the first fix freeze; it set it in init_style)
  e.freeze_bit = gran->*GranPairState::kFreezeBit;
  if (p.history()) find_history(name, m);
  e.newton = force->newton_pair != 0;
  // LAMMPS' Hertz law is LIGGGHTS' hertz/stiffness with one kn (already over
  // nktv2p), its Hooke law LIGGGHTS' hooke/stiffness
  const friction::NormalLaw normal =
      p.hertz() ? friction::NormalLaw::kHertzStiffness : friction::NormalLaw::kHookeStiffness;
  Law out;
  out.stiffest_pair.law = normal;
  out.stiffest_pair.k_n = p.kn;
  out.name = name;
  out.elastic_factor = friction::elastic_energy_factor(normal);
  return out;
}

void LammpsDissipationSeam::warn_once(const Messages& m, const std::string& key, const std::string& text) {
  if (std::find(warned_walls_.begin(), warned_walls_.end(), "/" + key) != warned_walls_.end()) return;
  warned_walls_.push_back("/" + key);
  m.warn(text);
}

void LammpsDissipationSeam::check_rigid_bodies(const Messages& m) {
  // rigid bodies: the pair uses the body's mass; not modelled
  for (int k = 0; k < modify->nfix; ++k)
    if (modify->fix[k]->rigid_flag)
      m.fail(std::string("fix ") + modify->fix[k]->id + " (" + modify->fix[k]->style + "): rigid bodies change the "
             "contact law's effective mass (the body's) and their constraint forces are not contacts; not supported");
}

void LammpsDissipationSeam::find_history(const std::string& name, const Messages& m) {
  State& e = state_;
  for (int k = 0; k < modify->nfix && !e.history; ++k)
    if (std::strcmp(modify->fix[k]->style, "NEIGH_HISTORY") == 0) {
      auto* h = static_cast<FixNeighHistory*>(modify->fix[k]);
      if (h->pair == e.pair) e.history = h;
    }
  if (!e.history) m.fail("the contact history of " + name + " (fix NEIGH_HISTORY) was not found");
}

DissipationSeam::Law LammpsDissipationSeam::init_granular(const std::string& name,
                                                          const friction::DissipationArgs& args, const Messages& m) {
  State& e = state_;
  auto* g = dynamic_cast<PairGranular*>(e.pair);
  if (!g) m.fail(name + ": not the pair_style granular of LAMMPS 20210929 (PairGranular)");
  e.granular = true;
  std::string warning;
  const std::string why = read_granular(g, atom->ntypes, assigned_, e, &warning);
  if (!why.empty()) m.fail(why);
  if (!warning.empty()) warn_once(m, "mixed type pair", warning);
  bool spin_history = false;
  for (std::size_t k = 0; k < e.granular_params.size(); ++k)
    spin_history |= assigned_[k] && (e.granular_params[k].roll ||
                                     e.granular_params[k].twist != friction::GranularTwist::kNone);
  if (spin_history && force->newton_pair == 0)
    warn_once(m, "newton", name + " with rolling or twisting and newton off: LAMMPS 20210929 stores a pair's history twice (once "
           "per atom of a pair on two ranks or across a periodic boundary) and negates the rolling and twisting "
           "history of the second copy (FixNeighHistory, PairGranular::transfer_history), so the two grains of such "
           "a pair get torques that are not equal and opposite; the compute evaluates each pair once, as its first "
           "copy: use newton on");
  // the keywords, if given, must agree with every type pair
  for (std::size_t k = 0; k < e.granular_params.size(); ++k) {
    const friction::GranularParams& p = e.granular_params[k];
    if (!assigned_[k]) continue;
    if (args.limit_force_given && args.limit_force != p.limit_damping)
      m.fail(std::string("keyword 'limit_damping': '") + (args.limit_force ? "on" : "off") + "' but " + name +
             " has limit_damping " + (p.limit_damping ? "on" : "off") + " for a type pair; on LAMMPS the compute "
             "reads it from the pair style: drop the keyword or make them agree");
    const bool damped = p.tangential_coeffs[1] > 0.0 && p.normal_coeffs[1] > 0.0;
    if (args.tangential_damping_given && args.tangential_damping != damped)
      m.fail(std::string("keyword 'tangential_damping': '") + (args.tangential_damping ? "on" : "off") + "' but " +
             name + (damped ? " damps" : " does not damp") + " the tangential motion of a type pair; on LAMMPS the "
             "compute reads it from the pair style: drop the keyword or make them agree");
  }
  if (e.layout.any() || e.jkr) find_history(name, m);
  e.newton = force->newton_pair != 0;
  // for the time-step advice: the stiffest type pair's law (its E as LIGGGHTS' stiffness kn)
  Law out;
  double kmax = -1.0;
  for (std::size_t k = 0; k < e.granular_params.size(); ++k) {
    const friction::GranularParams& p = e.granular_params[k];
    if (assigned_[k] && p.normal_coeffs[0] > kmax) {
      kmax = p.normal_coeffs[0];
      out.stiffest_pair.law = p.normal == friction::GranularNormal::kHooke ? friction::NormalLaw::kHookeStiffness
                                                                            : friction::NormalLaw::kHertzStiffness;
      out.stiffest_pair.k_n = kmax;
    }
  }
  out.name = name;
  out.elastic_factor = 0.0;  // each contact's stored energy is its force pass's (lammps_granular.h)
  return out;
}

void LammpsDissipationSeam::contact_pass(ContactRecorder& recorder) {
  const State& e = state_;
  if (e.granular) {
    const int freeze = e.freeze_bit, ntypes = e.ntypes;
    const int *mask = atom->mask, *type = atom->type;
    const friction::GranularParams* params = e.granular_params.data();
    visit_contacts(atom, recorder, e.pair->list, e.history ? e.history->firstvalue : nullptr, e.history_size,
                   e.layout, !e.newton,
                   [=](const friction::ContactInput& in, int i, int j, friction::ContactForces* f) {
                     const friction::LammpsFrozen frozen{(mask[i] & freeze) != 0, (mask[j] & freeze) != 0};
                     const friction::GranularParams& p = params[(type[i] - 1) * ntypes + (type[j] - 1)];
                     const friction::ContactForcePass c = friction::lammps_granular_force_pass(in, p, frozen);
                     if (c.in_contact) *f = friction::lammps_granular_forces(in, c);
                     return c;
                   },
                   e.jkr && e.history ? e.history->firstflag : nullptr);
    return;
  }
  const friction::LammpsGranParams p = e.params;
  HistoryLayout layout;
  if (p.history()) layout.shear = 0;  // the classic styles' history: the shear only
  const int freeze = e.freeze_bit;
  const int* mask = atom->mask;
  visit_contacts(atom, recorder, e.pair->list, e.history ? e.history->firstvalue : nullptr, kHistoryValues, layout,
                 !e.newton, [&p, freeze, mask](const friction::ContactInput& in, int i, int j,
                                               friction::ContactForces* f) {
                   const friction::LammpsFrozen frozen{(mask[i] & freeze) != 0, (mask[j] & freeze) != 0};
                   const friction::ContactForcePass c = friction::lammps_gran_force_pass(in, p, frozen);
                   if (c.in_contact) *f = friction::lammps_contact_forces(in, c);
                   return c;
                 });
}

void LammpsDissipationSeam::before_force() {
  if (jkr_walls_) save_wall_touch();
  const State& e = state_;
  if (!(e.granular && e.jkr)) return;
  NeighList* list = e.pair->list;
  touch_before_.clear();
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    const int* touch = e.history->firstflag[i];
    touch_before_.insert(touch_before_.end(), touch, touch + list->numneigh[i]);
  }
}

double LammpsDissipationSeam::after_force(int groupbit) {
  // a pair that touched before this step's force pass and does not after it
  // broke: a jkr contact loses its stored energy at LAMMPS' pull-off point
  const State& e = state_;
  if (!(e.granular && e.jkr)) return 0.0;
  NeighList* list = e.pair->list;
  const int *mask = atom->mask, *type = atom->type;
  const auto* tag = atom->tag;
  const double* radius = atom->radius;
  const int nlocal = atom->nlocal;
  double lost = 0.0;
  std::size_t k = 0;
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    const int* touch = e.history->firstflag[i];
    const int* jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; ++jj, ++k) {
      if (k >= touch_before_.size()) return lost;  // (the list changed: no pass between the two calls should)
      if (!touch_before_[k] || touch[jj]) continue;
      const int j = jlist[jj] & NEIGHMASK;
      if (!(mask[i] & groupbit) && !(mask[j] & groupbit)) continue;
      if (!e.newton && j >= nlocal && tag[j] < tag[i]) continue;  // listed on both ranks: counted once
      const friction::GranularParams& p = e.granular_params[(type[i] - 1) * e.ntypes + (type[j] - 1)];
      if (p.normal != friction::GranularNormal::kJkr) continue;
      lost += friction::jkr_pulloff_energy(p, radius[i] * radius[j] / (radius[i] + radius[j]));
    }
  }
  return lost;
}

bool LammpsDissipationSeam::gravity_of(Fix* gravity, double g[3]) const {
  int dim = 0;
  const auto* gvec = static_cast<const double*>(gravity->extract("gvec", dim));  // LAMMPS' fix gravity
  for (int k = 0; gvec && k < 3; ++k) g[k] = gvec[k];
  return gvec != nullptr;
}

void LammpsDissipationSeam::save_half_step() {
  const int n = atom->nlocal;
  half_step_.resize(6 * static_cast<std::size_t>(n));
  double* h = half_step_.data();
  for (int i = 0; i < n; ++i, h += 6)
    for (int k = 0; k < 3; ++k) {
      h[k] = atom->v[i][k];
      h[3 + k] = atom->omega[i][k];
    }
}

int FixDissipationSampler::pack_forward_comm(int n, int* list, double* buf, int pbc_flag, int* pbc) {
  pack_velocities(n, list, buf, pbc_flag, pbc);
  return 6 * n;  // LAMMPS' Comm::forward_comm_fix expects the values packed
}

void FixDissipationSampler::unpack_forward_comm(int n, int first, double* buf) { unpack_velocities(n, first, buf); }
