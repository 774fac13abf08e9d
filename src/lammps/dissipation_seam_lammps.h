// compute dissipation on LAMMPS (Debian's 20210929): its seam
// (engine_seam.h). The laws are the classic granular pair styles
// `gran/hooke`, `gran/hooke/history`, `gran/hertz/history`, alone or as the
// one granular sub-style of `hybrid`/`hybrid/overlay` covering every type
// pair (src/core/lammps_gran_classic.h), with one global set of
// coefficients read from the pair; `pair_style granular` (normal hooke, hertz,
// hertz/material, dmt; every damping and tangential model; rolling sds;
// twisting marshall, sds; src/core/lammps_granular.h) with its sub-models per
// type pair; fix freeze's grains (LAMMPS' effective
// mass rule); newton pair on and off; `fix wall/gran` (planes, zcylinder) and
// `fix wall/gran/region` walls of the same laws, each with its own
// coefficients. Shared by dissipation_seam_lammps.cpp (the pair style, the
// contact pass) and dissipation_wall_pass_lammps.cpp (the walls).
#pragma once

#include <string>
#include <vector>

#include "pointers.h"

#include "compute_dissipation/engine_seam.h"
#include "core/dissipation_sample.h"
#include "core/lammps_gran_classic.h"
#include "core/lammps_granular.h"

namespace LAMMPS_NS {

class FixNeighHistory;
class FixWallGran;
class Pair;
class Region;

// A fix wall/gran or wall/gran/region wall whose contacts are counted, with its own law.
struct LammpsGranWall {
  FixWallGran* fix = nullptr;
  friction::LammpsGranParams params;
  bool granular = false;               // `fix wall/gran ... granular`: its sub-models
  friction::GranularParams granular_params;
  HistoryLayout layout;                // where its per-contact history keeps what
  int history_size = 0;                // values per contact
  Region* region = nullptr;  // wall/gran/region: its region; else nullptr (a plane or a zcylinder)
  bool jkr = false;          // granular jkr (a plane or a zcylinder): its touch flag is history slot 0
};

class LammpsDissipationSeam : public DissipationSeam, protected Pointers {
 public:
  explicit LammpsDissipationSeam(class LAMMPS* lmp) : Pointers(lmp) {}
  const char* engine_name() const override { return "LAMMPS"; }
  Law init_contact_law(const friction::DissipationArgs& args, const Messages& m) override;
  void find_gran_walls(const friction::DissipationArgs& args, const Messages& m) override;
  void contact_pass(ContactRecorder& recorder) override;
  bool has_gran_walls() const override { return !walls_.empty(); }
  void save_half_step() override;
  void gather_gran_walls(int groupbit, friction::GranWallSums& out) const override;
  bool gran_wall_forces(const Fix* wall, int groupbit, double* per_atom) const override;
  bool gravity_of(Fix* gravity, double g[3]) const override;
  // Events at every step: jkr pull-offs (a pair touching before the force
  // pass and not after it broke), the jkr walls' breaks (a grain whose wall
  // touch flag is set before the force pass and clear after every wall's
  // post_force) and the contacts formed inside a region wall (walls_after_step)
  bool tracks_events() const override { return (state_.granular && state_.jkr) || jkr_walls_ || region_walls_; }
  void before_force() override;
  double after_force(int groupbit) override;
  WallEvents walls_after_step(int groupbit) override;

 private:
  struct State {
    Pair* pair = nullptr;                // the granular pair style (a hybrid's sub-style)
    FixNeighHistory* history = nullptr;  // its contact history (fix NEIGH_HISTORY); none for gran/hooke
    friction::LammpsGranParams params;
    // pair_style granular: its sub-models per type pair, (i-1) ntypes + (j-1), and where its history keeps what
    bool granular = false;
    std::vector<friction::GranularParams> granular_params;
    int ntypes = 0;
    HistoryLayout layout;
    int history_size = 0;
    bool jkr = false;  // a type pair with normal jkr: contacts to pull-off (touch flags), pull-off losses
    int freeze_bit = 0;   // fix freeze's group, as the pair style found it (its freeze_group_bit)
    bool newton = false;  // newton pair on: a pair of a local and a ghost atom is listed on one rank only
  };
  void check_rigid_bodies(const Messages& m);
  // a WARNING once per compute (its key among warned_walls_, after a '/')
  void warn_once(const Messages& m, const std::string& key, const std::string& text);
  void find_history(const std::string& name, const Messages& m);  // the pair's fix NEIGH_HISTORY into state_
  Law init_granular(const std::string& name, const friction::DissipationArgs& args, const Messages& m);
  // This rank's contacts of the group with one wall into out (and per_atom,
  // 6 per local grain: force, torque), in the state of the wall's force pass.
  // only: these local grains (else all); half_velocities: their v, omega of
  // the force pass, 6 per local grain (else half_step_)
  void gather_wall(const LammpsGranWall& w, int groupbit, friction::GranWallSums& out, double* per_atom,
                   const std::vector<int>* only = nullptr,
                   const std::vector<double>* half_velocities = nullptr) const;
  void add_region_entries(const LammpsGranWall& w, int groupbit, WallEvents& e) const;
  void save_wall_touch();  // the jkr walls' touch flags into wall_touch_before_
  State state_;
  std::vector<char> touch_before_;         // jkr: the pair list's touch flags before the force pass
  bool jkr_walls_ = false;                 // a counted wall is jkr
  bool region_walls_ = false;              // a counted wall is a region's (entries are tracked every step)
  std::vector<std::vector<char>> wall_touch_before_;  // per wall (walls_), its local grains' touch flags
  std::vector<char> assigned_;             // the type pairs the granular pair style computes (a hybrid's map)
  std::vector<LammpsGranWall> walls_;      // the counted walls (find_gran_walls)
  std::vector<double> half_step_;          // v, omega of the local grains in the force pass, 6 per grain
  std::vector<std::string> warned_walls_;  // walls (and "/" keys of warn_once) named in a WARNING already
};

}  // namespace LAMMPS_NS
