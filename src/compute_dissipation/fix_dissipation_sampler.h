// Internal fix created by compute dissipation (style dissipation/sampler,
// ID <compute-ID>_SAMPLER): on the compute's sample steps its post_force hands
// the force-pass state to ComputeDissipation::sample_forces(), and its
// end_of_step sends the full-step velocities and spins to the ghost atoms and
// calls finish_sample(); on other steps each returns after one integer test.
// Not meant to be used directly. Shared by the engines but for the ghost
// communication hooks, whose names differ (below).
#pragma once

#include <string>
#include <vector>

#include "fix.h"

namespace LAMMPS_NS {

class FixDissipationSampler : public Fix {
 public:
  FixDissipationSampler(class LAMMPS* lmp, int narg, char** arg);
  int setmask() override;
  void init() override;
  void setup(int vflag) override;  // the time-step guard, once per run
  void pre_force(int vflag) override;  // events between samples (jkr pull-offs): the state before the pass
  void post_force(int vflag) override;
  void end_of_step() override;
  void post_run() override;  // WARNINGs about the run (no sample, an untouched wall)
  // The compute's running statistics go into restart files with this fix;
  // a compute of the same ID defined after read_restart continues them.
  void write_restart(FILE* fp) override;
  void restart(char* buf) override;
  // The engine's forward-communication hooks, which send the full-step v and
  // omega to the ghosts (6 values per atom): LIGGGHTS 3.8 calls them pack_comm
  // and unpack_comm (pack_comm returns the values per atom), LAMMPS
  // pack_forward_comm and unpack_forward_comm (returns the values packed).
  // Each engine's file defines its pair (src/liggghts/, src/lammps/); they
  // override the engine's virtuals, the other pair is neither defined nor used.
  int pack_comm(int n, int* list, double* buf, int pbc_flag, int* pbc);
  void unpack_comm(int n, int first, double* buf);
  int pack_forward_comm(int n, int* list, double* buf, int pbc_flag, int* pbc);
  void unpack_forward_comm(int n, int first, double* buf);
  void pack_velocities(int n, const int* list, double* buf, int pbc_flag, const int* pbc) const;
  void unpack_velocities(int n, int first, const double* buf);

 private:
  std::string compute_id_;
  class ComputeDissipation* compute_ = nullptr;
  std::vector<double> pending_restart_;  // statistics read before the compute was found
  bool timestep_check_pending_ = false;  // setup ran before the wall fix had set up
};

}  // namespace LAMMPS_NS
