// compute dissipation on LAMMPS: the contacts of the group's grains with
// `fix wall/gran` (xplane, yplane, zplane, zcylinder) and `fix
// wall/gran/region` walls of the classic laws (hooke, hooke/history,
// hertz/history), which walls count (init), and their contacts in one
// sample. Data movement only: the contact's force pass is the law's kernel
// (src/core/lammps_gran_classic.h, lammps_wall_force_pass), its rates
// contact_power.h's.
//
// When: at the end of the step (finish_sample), as on LIGGGHTS: the walls
// have updated their contact histories in their own post_force, positions and
// the walls' state (wiggle phase, region position) are those of the force
// pass, and the velocities the force pass saw were saved in post_force
// (save_half_step).
//
// Which contacts: the ones FixWallGran::post_force and
// FixWallGranRegion::post_force computed a force for (fix_wall_gran.cpp,
// fix_wall_gran_region.cpp), found the same way, read-only:
//   plane: the signed distance to the nearer of lo and hi (a wiggling wall
//     moved to its position at this step, with its velocity), a contact when
//     the distance is <= the radius; zcylinder: the radial distance to the
//     cylinder of radius cylradius about the z axis, curvature radius rwall
//     = -2 or +2 cylinder radii (LAMMPS' choice) for hertz/history;
//     history: the wall's per-atom history_one.
//   region: Region::match then Region::surface(x, radius) (the region in
//     the state the wall's prematch set), the wall velocity at each contact
//     from Region::velocity_contact for a moving region, rwall the contact's
//     curvature radius; history: the wall's slot of that contact's region
//     wall (iwall), read through FixWallGran::pack_exchange (the region
//     wall's per-grain slots are private).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "atom.h"
#include "domain.h"
#include "fix.h"
#include "fix_wall_gran.h"
#include "force.h"
#include "modify.h"
#include "region.h"
#include "update.h"

#include "lammps/dissipation_seam_lammps.h"
#include "lammps/private_member.h"

using namespace LAMMPS_NS;

// Region's private rotation axis (as given to `rotate`, not normalised)
FRICTION_PRIVATE_MEMBER(RegionAxis, Region, double[3], axis)

namespace {

// FixWallGran's wall styles (the enum of fix_wall_gran.cpp)
enum { kXPlane = 0, kYPlane = 1, kZPlane = 2, kZCylinder = 3, kRegion = 4 };

// The protected state of FixWallGran: pointers to members formed through a
// derived class, which C++ allows ([class.protected]); no object of this
// class is ever made.
struct WallGranState : FixWallGran {
  static constexpr int FixWallGran::*kWallStyle = &WallGranState::wallstyle;
  static constexpr int FixWallGran::*kWiggle = &WallGranState::wiggle;
  static constexpr int FixWallGran::*kShear = &WallGranState::wshear;
  static constexpr int FixWallGran::*kAxis = &WallGranState::axis;
  static constexpr int FixWallGran::*kPairStyle = &WallGranState::pairstyle;
  static constexpr bigint FixWallGran::*kTimeOrigin = &WallGranState::time_origin;
  static constexpr double FixWallGran::*kKn = &WallGranState::kn;
  static constexpr double FixWallGran::*kKt = &WallGranState::kt;
  static constexpr double FixWallGran::*kGamman = &WallGranState::gamman;
  static constexpr double FixWallGran::*kGammat = &WallGranState::gammat;
  static constexpr double FixWallGran::*kXmu = &WallGranState::xmu;
  static constexpr int FixWallGran::*kLimitDamping = &WallGranState::limit_damping;
  static constexpr double FixWallGran::*kLo = &WallGranState::lo;
  static constexpr double FixWallGran::*kHi = &WallGranState::hi;
  static constexpr double FixWallGran::*kCylRadius = &WallGranState::cylradius;
  static constexpr double FixWallGran::*kAmplitude = &WallGranState::amplitude;
  static constexpr double FixWallGran::*kOmega = &WallGranState::omega;
  static constexpr double FixWallGran::*kVShear = &WallGranState::vshear;
  static constexpr double FixWallGran::*kDt = &WallGranState::dt;
  static constexpr char* FixWallGran::*kIdRegion = &WallGranState::idregion;
  static constexpr int FixWallGran::*kUseHistory = &WallGranState::use_history;
  static constexpr int FixWallGran::*kSizeHistory = &WallGranState::size_history;
  static constexpr double** FixWallGran::*kHistoryOne = &WallGranState::history_one;
  // the granular wall's sub-models (enums of fix_wall_gran.cpp, 0 = none)
  static constexpr int FixWallGran::*kNormalModel = &WallGranState::normal_model;
  static constexpr int FixWallGran::*kDampingModel = &WallGranState::damping_model;
  static constexpr int FixWallGran::*kTangentialModel = &WallGranState::tangential_model;
  static constexpr int FixWallGran::*kRollModel = &WallGranState::roll_model;
  static constexpr int FixWallGran::*kTwistModel = &WallGranState::twist_model;
  static constexpr int FixWallGran::*kTangentialHistory = &WallGranState::tangential_history;
  static constexpr int FixWallGran::*kRollHistory = &WallGranState::roll_history;
  static constexpr int FixWallGran::*kTwistHistory = &WallGranState::twist_history;
  static constexpr int FixWallGran::*kTangentialIndex = &WallGranState::tangential_history_index;
  static constexpr int FixWallGran::*kRollIndex = &WallGranState::roll_history_index;
  static constexpr int FixWallGran::*kTwistIndex = &WallGranState::twist_history_index;
  static constexpr double(FixWallGran::*kNormalCoeffs)[4] = &WallGranState::normal_coeffs;
  static constexpr double(FixWallGran::*kTangentialCoeffs)[3] = &WallGranState::tangential_coeffs;
  static constexpr double(FixWallGran::*kRollCoeffs)[3] = &WallGranState::roll_coeffs;
  static constexpr double(FixWallGran::*kTwistCoeffs)[3] = &WallGranState::twist_coeffs;
};

// A granular wall's sub-models into w; "" or why they are not counted.
std::string read_granular_wall(FixWallGran* wall, LammpsGranWall& w) {
  const int normal = wall->*WallGranState::kNormalModel, damping = wall->*WallGranState::kDampingModel;
  const int tangential = wall->*WallGranState::kTangentialModel, roll = wall->*WallGranState::kRollModel;
  const int twist = wall->*WallGranState::kTwistModel;
  // fix_wall_gran.cpp's enums count from 0 = none: the pair style's sub-model is one less
  if (normal < 1 || normal > 5 || damping < 0 || damping > 4 || tangential < 1 || tangential > 6 || roll < 0 ||
      roll > 1 || twist < 0 || twist > 2)
    return "its sub-models do not match the LAMMPS 20210929 headers this package was built with";
  friction::GranularParams& p = w.granular_params;
  p.normal = static_cast<friction::GranularNormal>(normal - 1);
  p.damping = damping == 0 ? friction::GranularDamping::kNone : static_cast<friction::GranularDamping>(damping - 1);
  p.tangential = static_cast<friction::GranularTangential>(tangential - 1);
  p.roll = roll != 0;
  p.twist = static_cast<friction::GranularTwist>(twist);
  p.limit_damping = (wall->*WallGranState::kLimitDamping) != 0;
  p.tangential_history = (wall->*WallGranState::kTangentialHistory) != 0;
  for (int k = 0; k < 4; ++k) p.normal_coeffs[k] = (wall->*WallGranState::kNormalCoeffs)[k];
  for (int k = 0; k < 3; ++k) {
    p.tangential_coeffs[k] = (wall->*WallGranState::kTangentialCoeffs)[k];
    p.roll_coeffs[k] = (wall->*WallGranState::kRollCoeffs)[k];
    p.twist_coeffs[k] = (wall->*WallGranState::kTwistCoeffs)[k];
  }
  w.jkr = p.normal == friction::GranularNormal::kJkr;
  if (w.jkr && !(wall->*WallGranState::kUseHistory)) return "jkr without its history (touch flag)";
  w.granular = true;
  w.layout = HistoryLayout();
  if (p.tangential_history) w.layout.shear = wall->*WallGranState::kTangentialIndex;
  if (wall->*WallGranState::kRollHistory) w.layout.roll = wall->*WallGranState::kRollIndex;
  if (wall->*WallGranState::kTwistHistory) w.layout.twist = wall->*WallGranState::kTwistIndex;
  w.history_size = wall->*WallGranState::kSizeHistory;
  if (w.history_size < 0 || w.history_size > 16 || (w.layout.any() && !(wall->*WallGranState::kUseHistory)))
    return "its history layout does not match the LAMMPS 20210929 headers";
  return "";
}


// The stored energy's factor (U = factor F_el overlap): the classic laws'
// by their exponent; 0 for granular, whose force pass gives the energy.
double wall_elastic_factor(const LammpsGranWall& w) {
  if (w.granular) return 0.0;
  return friction::elastic_energy_factor(w.params.hertz() ? friction::NormalLaw::kHertzStiffness
                                                          : friction::NormalLaw::kHookeStiffness);
}

// One wall contact into the sums: the wall's law's force pass on `in` (the
// force pass's velocities), its rates with the grain's full-step velocity and spin.
// elastic_factor: wall_elastic_factor(w), once per wall; `grain`: its local index (for the sums' sink).
void add_contact(const friction::WallContactInput& in, const LammpsGranWall& w, double elastic_factor, double rwall,
                 const double* v_full, const double* omega_full, friction::GranWallSums& out,
                 double* grain_force_torque, int grain) {
  const friction::ContactForcePass c = w.granular
                                           ? friction::lammps_granular_wall_force_pass(in, w.granular_params, rwall)
                                           : friction::lammps_wall_force_pass(in, w.params, rwall);
  if (!c.in_contact) return;
  static const double kNoSpin[3] = {0.0, 0.0, 0.0};
  const friction::ContactForces forces =
      w.granular ? friction::lammps_granular_wall_forces(in, c) : friction::lammps_wall_contact_forces(in, c);
  const friction::ContactRates r = friction::contact_rates(forces, v_full, in.v_wall, omega_full, kNoSpin);
  out.add_contact(c, forces, r, elastic_factor, in.v_wall, grain_force_torque, grain);
}

const char* wall_style_name(int pairstyle) {
  switch (pairstyle) {
    case FixWallGran::HOOKE: return "hooke";
    case FixWallGran::HOOKE_HISTORY: return "hooke/history";
    case FixWallGran::HERTZ_HISTORY: return "hertz/history";
    case FixWallGran::GRANULAR: return "granular";
  }
  return "?";
}

}  // namespace

// ---- which walls count (init)
void LammpsDissipationSeam::find_gran_walls(const friction::DissipationArgs&, const Messages& m) {
  walls_.clear();
  jkr_walls_ = region_walls_ = false;
  wall_touch_before_.clear();
  for (int k = 0; k < modify->nfix; ++k) {
    Fix* f = modify->fix[k];
    if (std::strncmp(f->style, "wall/gran", 9) != 0) continue;
    auto* wall = dynamic_cast<FixWallGran*>(f);
    std::string why;  // why its contacts cannot be counted
    LammpsGranWall w;
    w.fix = wall;
    if (!wall) {
      why = "not a fix wall/gran of LAMMPS 20210929";
    } else {
      const int pairstyle = wall->*WallGranState::kPairStyle;
      const int wallstyle = wall->*WallGranState::kWallStyle;
      friction::LammpsGranParams& p = w.params;
      p.kn = wall->*WallGranState::kKn;
      p.kt = wall->*WallGranState::kKt;
      p.gamman = wall->*WallGranState::kGamman;
      p.gammat = wall->*WallGranState::kGammat;
      p.xmu = wall->*WallGranState::kXmu;
      p.limit_damping = (wall->*WallGranState::kLimitDamping) != 0;
      p.dampflag = p.gammat > 0.0 ? 1 : 0;
      if (pairstyle == FixWallGran::HOOKE) p.style = friction::LammpsGranStyle::kHooke;
      else if (pairstyle == FixWallGran::HOOKE_HISTORY) p.style = friction::LammpsGranStyle::kHookeHistory;
      else if (pairstyle == FixWallGran::HERTZ_HISTORY) p.style = friction::LammpsGranStyle::kHertzHistory;
      const bool history = (wall->*WallGranState::kUseHistory) != 0;
      if (wallstyle < kXPlane || wallstyle > kRegion)
        why = "its wall style does not match the LAMMPS 20210929 headers this package was built with";
      else if (pairstyle == FixWallGran::GRANULAR)
        why = read_granular_wall(wall, w);
      else if (pairstyle < FixWallGran::HOOKE || pairstyle > FixWallGran::GRANULAR || history != p.history() ||
               (history && wall->*WallGranState::kSizeHistory != 3))
        why = std::string("its state does not match the LAMMPS 20210929 headers this package was built with (") +
              wall_style_name(pairstyle) + ")";
      else if (history) {  // the classic laws: the shear only
        w.layout.shear = 0;
        w.history_size = 3;
      }
      if (why.empty() && wallstyle == kZCylinder && wall->*WallGranState::kShear && wall->*WallGranState::kAxis != 2)
        why = "a zcylinder with 'shear x' or 'shear y': LAMMPS 20210929 adds each grain's rotation velocity to the "
              "wall velocity of the grains before it (a running sum over the grains), which is not modelled";
      if (why.empty() && wallstyle == kRegion && w.jkr)
        why = "jkr on a region wall: LAMMPS 20210929's FixWallGranRegion clears history slot 0 of the grain, not "
              "that of the contact it skips, so a grain's touch flags mix its region contacts; not modelled";
      if (why.empty() && wallstyle == kRegion) {
        const char* id = wall->*WallGranState::kIdRegion;
        const int iregion = id ? domain->find_region(id) : -1;
        if (iregion < 0)
          why = "its region was not found";
        else
          w.region = domain->regions[iregion];
      }
      // a union or intersect of moving regions: LAMMPS' wall law sees the
      // compound region, which does not move itself (velocity_contact gives 0)
      Region* r = w.region;
      if (why.empty() && r && r->rotateflag) {
        const double* axis = r->*get(friction_private::RegionAxis());
        const double norm = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
        if (std::fabs(norm - 1.0) > 1e-12 &&
            std::find(warned_walls_.begin(), warned_walls_.end(), std::string(f->id) + "/axis") == warned_walls_.end()) {
          warned_walls_.push_back(std::string(f->id) + "/axis");
          m.warn(std::string("fix ") + f->id + " (" + f->style + "): region " + r->id + " rotates about an axis of "
                 "length " + std::to_string(norm) + ", and LAMMPS 20210929 takes its spin as the angular rate times "
                 "that axis (Region::set_velocity): the wall velocity at its contacts, in LAMMPS' law and in "
                 "wg_power_in, is that many times the surface's, and the energy balance does not close; give the "
                 "rotate keyword a unit axis");
        }
      }
      if (why.empty() && r && r->dynamic && !r->moveflag && !r->rotateflag &&
          std::find(warned_walls_.begin(), warned_walls_.end(), f->id) == warned_walls_.end()) {
        warned_walls_.push_back(f->id);
        m.warn(std::string("fix ") + f->id + " (" + f->style + "): region " + r->id + " (" + r->style +
               ") moves through its sub-regions, and LAMMPS 20210929 gives its contacts the wall velocity 0 "
               "(Region::velocity_contact of the compound region): the contacts are counted with that law, but "
               "the moving surface's work is not F . v_wall, wg_power_in misses it, and the energy balance of the "
               "group does not close");
      }
    }
    if (why.empty()) {
      walls_.push_back(w);
      jkr_walls_ = jkr_walls_ || w.jkr;
      region_walls_ = region_walls_ || w.region != nullptr;
      continue;
    }
    if (std::find(warned_walls_.begin(), warned_walls_.end(), f->id) != warned_walls_.end()) continue;
    warned_walls_.push_back(f->id);
    m.warn(std::string("contacts with the walls of fix ") + f->id + " (" + f->style + ") are not counted: " + why +
           "; their dissipation, forces and contacts are missing from every column, and the energy balance of the "
           "group does not close while grains touch them");
  }
}

// ---- jkr walls: a grain touching before the force pass and not after it broke
void LammpsDissipationSeam::save_wall_touch() {
  wall_touch_before_.resize(walls_.size());
  const int nlocal = atom->nlocal;
  for (std::size_t k = 0; k < walls_.size(); ++k) {
    std::vector<char>& before = wall_touch_before_[k];
    before.clear();
    if (!walls_[k].jkr) continue;
    double** h = walls_[k].fix->*WallGranState::kHistoryOne;
    before.resize(nlocal);
    for (int i = 0; i < nlocal; ++i) before[i] = h[i][0] != 0.0;
  }
}

DissipationSeam::WallEvents LammpsDissipationSeam::walls_after_step(int groupbit) {
  WallEvents e;
  const int nlocal = atom->nlocal;
  const int* mask = atom->mask;
  double** x = atom->x;
  for (std::size_t k = 0; k < walls_.size(); ++k) {
    const LammpsGranWall& w = walls_[k];
    if (w.region) {
      add_region_entries(w, groupbit, e);
      continue;
    }
    if (!w.jkr || k >= wall_touch_before_.size()) continue;
    const std::vector<char>& before = wall_touch_before_[k];
    if (before.size() != static_cast<std::size_t>(nlocal)) continue;
    double** h = w.fix->*WallGranState::kHistoryOne;
    // where LAMMPS breaks a contact: a plane's at overlap -pulloff_distance;
    // the zcylinder's from inside beyond overlap 0 (delr > R skips the grain),
    // where it formed (nothing lost), from outside (delr < 0: rwall = +2
    // cylinder radii) at -pulloff_distance, as a plane's
    const int style = w.fix->*WallGranState::kWallStyle;
    const double cyl = w.fix->*WallGranState::kCylRadius;
    for (int i = 0; i < nlocal; ++i) {
      if (!before[i] || h[i][0] != 0.0 || !(mask[i] & groupbit) || !(mask[i] & w.fix->groupbit)) continue;
      if (style <= kZPlane)
        e.lost += friction::lammps_wall_jkr_break_energy(w.granular_params, atom->radius[i], 0.0);
      else if (std::sqrt(x[i][0] * x[i][0] + x[i][1] * x[i][1]) > cyl)
        e.lost += friction::lammps_wall_jkr_break_energy(w.granular_params, atom->radius[i], 2.0 * cyl);
    }
  }
  return e;
}

// A region wall's contacts that formed in this step with the grain already
// inside the wall: its centre a step before, x - dt v_half, outside the
// region (LAMMPS' wall computed no contact for it), inside now. v_half, the
// velocity of the drift, is v - dt/2 F/m at the end of the step (velocity
// Verlet's second half-kick undone; across a periodic boundary remapped).
// Their stored energy now is what they start with (WallEvents::entry_energy).
void LammpsDissipationSeam::add_region_entries(const LammpsGranWall& w, int groupbit, WallEvents& e) const {
  double **x = atom->x, **v = atom->v, **f = atom->f, **omega = atom->omega, **torque = atom->torque;
  const double *rmass = atom->rmass, *radius = atom->radius;
  const int* mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double dt = update->dt, dtf = 0.5 * dt * force->ftm2v;
  Region* region = w.region;
  std::vector<int> entered;
  std::vector<double> half;  // the entered grains' v_half and omega_half, 6 per local grain (gather_wall's)
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & w.fix->groupbit) || !(mask[i] & groupbit)) continue;
    if (!region->match(x[i][0], x[i][1], x[i][2])) continue;
    double v_half[3], before[3];
    for (int d = 0; d < 3; ++d) {
      v_half[d] = v[i][d] - dtf * f[i][d] / rmass[i];
      before[d] = x[i][d] - dt * v_half[d];
    }
    domain->remap(before);
    if (region->match(before[0], before[1], before[2])) continue;
    entered.push_back(i);
    half.resize(6 * static_cast<std::size_t>(nlocal), 0.0);
    const double dtirot = dtf / (0.4 * rmass[i] * radius[i] * radius[i]);  // nve/sphere's inertia 2/5 m r^2
    for (int d = 0; d < 3; ++d) {
      half[6 * i + d] = v_half[d];
      half[6 * i + 3 + d] = omega[i][d] - dtirot * torque[i][d];
    }
  }
  if (entered.empty()) return;
  friction::GranWallSums sums;
  gather_wall(w, groupbit, sums, nullptr, &entered, &half);
  e.entries += sums.n_contacts;
  e.entry_energy += sums.elastic;
}

bool LammpsDissipationSeam::gran_wall_forces(const Fix* wall, int groupbit, double* per_atom) const {
  for (const LammpsGranWall& w : walls_)
    if (w.fix == wall) {
      friction::GranWallSums ignored;
      gather_wall(w, groupbit, ignored, per_atom);
      return true;
    }
  return false;
}

void LammpsDissipationSeam::gather_gran_walls(int groupbit, friction::GranWallSums& out) const {
  for (const LammpsGranWall& w : walls_) gather_wall(w, groupbit, out, nullptr);
}

// ---- one wall's contacts in a sample
void LammpsDissipationSeam::gather_wall(const LammpsGranWall& w_at_init, int groupbit, friction::GranWallSums& out,
                                        double* per_atom, const std::vector<int>* only,
                                        const std::vector<double>* half_velocities) const {
  // the wall's settings as they are now: LAMMPS' FixWallGran::init() runs
  // after the computes' init() and changes a granular wall's tsuji damping
  // coefficient in place (again at every run), so they are read here
  LammpsGranWall w = w_at_init;
  if (w.granular) read_granular_wall(w.fix, w);
  const double elastic_factor = wall_elastic_factor(w);

  FixWallGran* wall = w.fix;
  double **x = atom->x, **v = atom->v, **omega = atom->omega, *radius = atom->radius, *rmass = atom->rmass;
  const int* mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int wallstyle = wall->*WallGranState::kWallStyle;
  const HistoryLayout& layout = w.layout;
  const bool history = layout.any();
  friction::WallContactInput in;
  // one contact's stored history (values at h) into `in`, where the layout puts them
  const auto fill_history = [&](const double* h) {
    for (int d = 0; d < 3; ++d) {
      in.shear[d] = h && layout.shear >= 0 ? h[layout.shear + d] : 0.0;
      in.roll_history[d] = h && layout.roll >= 0 ? h[layout.roll + d] : 0.0;
    }
    in.twist_history = h && layout.twist >= 0 ? h[layout.twist] : 0.0;
  };
  const std::vector<double>& half_step = half_velocities ? *half_velocities : half_step_;
  const auto fill_grain = [&](int i) {
    const double* half = half_step.data() + 6 * static_cast<std::size_t>(i);
    for (int d = 0; d < 3; ++d) {
      in.v_i[d] = half[d];
      in.omega_i[d] = half[3 + d];
    }
    in.radi = radius[i];
    in.mi = rmass[i];
  };
  const auto grain_out = [&](int i) { return per_atom ? per_atom + 6 * static_cast<std::size_t>(i) : nullptr; };

  if (wallstyle == kRegion) {
    Region* region = w.region;
    const bool dynamic = region->dynamic_check() != 0;
    std::vector<double> packed;
    const int count = only ? static_cast<int>(only->size()) : nlocal;
    for (int k = 0; k < count; ++k) {
      const int i = only ? (*only)[k] : k;
      if (!(mask[i] & wall->groupbit) || !(mask[i] & groupbit)) continue;
      if (!region->match(x[i][0], x[i][1], x[i][2])) continue;
      const int nc = region->surface(x[i][0], x[i][1], x[i][2], radius[i]);
      if (nc == 0) continue;
      // the wall's history slots of this grain: count, then (iwall, history[3]) per slot
      if (history) {
        packed.resize(static_cast<std::size_t>(wall->maxsize_restart()) + 16);
        wall->pack_exchange(i, packed.data());
      }
      fill_grain(i);
      for (int ic = 0; ic < nc; ++ic) {
        const Region::Contact& rc = region->contact[ic];
        in.delta[0] = rc.delx;
        in.delta[1] = rc.dely;
        in.delta[2] = rc.delz;
        in.overlap = radius[i] - rc.r;
        for (int d = 0; d < 3; ++d) in.v_wall[d] = 0.0;
        if (dynamic) region->velocity_contact(in.v_wall, x[i], ic);
        // the history slot LAMMPS used for contact ic: FixWallGranRegion's
        // update_contacts sets c2r[slot m] = the contact on slot m's wall, and
        // post_force reads slot c2r[ic]: the contact on slot ic's wall gives
        // the slot number (the inverse of the intended map: the same for up
        // to two contacts, another face's history for a 3-cycle at a corner)
        const double* h = nullptr;  // (iwall, history[size]) slots after the count
        if (history) {
          const int count = static_cast<int>(ubuf(packed[0]).i);
          const auto slot = [&](int s) { return packed.data() + 1 + (1 + w.history_size) * s; };
          if (ic < count) {
            const int wall_of_slot = static_cast<int>(ubuf(slot(ic)[0]).i);
            for (int k = 0; k < nc && k < count && !h; ++k)
              if (region->contact[k].iwall == wall_of_slot) h = slot(k) + 1;
          }
        }
        fill_history(h);
        add_contact(in, w, elastic_factor, rc.radius, v[i], omega[i], out, grain_out(i), i);
      }
    }
    return;
  }

  // a plane or the zcylinder (FixWallGran::post_force)
  double wlo = wall->*WallGranState::kLo, whi = wall->*WallGranState::kHi;
  double vwall[3] = {0.0, 0.0, 0.0};
  const int axis = wall->*WallGranState::kAxis;
  if (wall->*WallGranState::kWiggle) {
    const double amplitude = wall->*WallGranState::kAmplitude, w_omega = wall->*WallGranState::kOmega;
    const double arg = w_omega * (update->ntimestep - wall->*WallGranState::kTimeOrigin) * wall->*WallGranState::kDt;
    if (wallstyle == axis) {
      wlo = wlo + amplitude - amplitude * std::cos(arg);
      whi = whi + amplitude - amplitude * std::cos(arg);
    }
    vwall[axis] = amplitude * w_omega * std::sin(arg);
  } else if (wall->*WallGranState::kShear) {
    vwall[axis] = wall->*WallGranState::kVShear;
  }
  const double cylradius = wall->*WallGranState::kCylRadius;
  // (a jkr wall keeps its touch flag there even without other history)
  double** history_one = history || w.jkr ? wall->*WallGranState::kHistoryOne : nullptr;
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & wall->groupbit) || !(mask[i] & groupbit)) continue;
    double del[3] = {0.0, 0.0, 0.0};
    double rwall = 0.0;
    if (wallstyle <= kZPlane) {
      const double del1 = x[i][wallstyle] - wlo, del2 = whi - x[i][wallstyle];
      del[wallstyle] = del1 < del2 ? del1 : -del2;
    } else {  // zcylinder
      const double delxy = std::sqrt(x[i][0] * x[i][0] + x[i][1] * x[i][1]);
      const double delr = cylradius - delxy;
      if (delr > radius[i]) continue;  // LAMMPS' dz = cylradius: no contact
      del[0] = -delr / delxy * x[i][0];
      del[1] = -delr / delxy * x[i][1];
      rwall = delxy < cylradius ? -2.0 * cylradius : 2.0 * cylradius;
    }
    const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
    // jkr: in contact while the touch flag is set (LAMMPS clears it beyond R + pulloff_distance(R))
    if (w.jkr ? history_one[i][0] == 0.0 : rsq > radius[i] * radius[i]) continue;
    in.touch = w.jkr;
    fill_grain(i);
    for (int d = 0; d < 3; ++d) {
      in.delta[d] = del[d];
      in.v_wall[d] = vwall[d];
    }
    fill_history(history_one ? history_one[i] : nullptr);
    in.overlap = radius[i] - std::sqrt(rsq);
    add_contact(in, w, elastic_factor, rwall, v[i], omega[i], out, grain_out(i), i);
  }
}
