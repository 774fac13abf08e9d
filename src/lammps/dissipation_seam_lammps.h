// compute dissipation on LAMMPS (Debian's 20210929): its seam
// (engine_seam.h). The law is `pair_style gran/hertz/history`
// (src/core/lammps_hertz_history.h), one global set of coefficients read from
// the pair; newton pair on and off. fix wall/gran walls are not counted yet:
// a WARNING names each one.
#pragma once

#include <string>
#include <vector>

#include "pointers.h"

#include "compute_dissipation/engine_seam.h"
#include "core/lammps_hertz_history.h"

namespace LAMMPS_NS {

class FixNeighHistory;
class Pair;

class LammpsDissipationSeam : public DissipationSeam, protected Pointers {
 public:
  explicit LammpsDissipationSeam(class LAMMPS* lmp) : Pointers(lmp) {}
  const char* engine_name() const override { return "LAMMPS"; }
  Law init_contact_law(const friction::DissipationArgs& args, const Messages& m) override;
  void find_gran_walls(const friction::DissipationArgs& args, const Messages& m) override;
  void contact_pass(ContactRecorder& recorder) override;
  bool has_gran_walls() const override { return false; }
  void save_half_step() override {}
  void gather_gran_walls(int, friction::GranWallSums&) const override {}
  bool gran_wall_forces(const Fix*, int, double*) const override { return false; }
  bool gravity_of(Fix* gravity, double g[3]) const override;

 private:
  struct State {
    Pair* pair = nullptr;
    FixNeighHistory* history = nullptr;  // the pair's contact history (fix NEIGH_HISTORY)
    friction::LammpsHertzHistoryParams params;
    bool newton = false;  // newton pair on: a pair of a local and a ghost atom is listed on one rank only
  };
  State state_;
  std::vector<std::string> warned_walls_;  // walls named in a WARNING already
};

}  // namespace LAMMPS_NS
