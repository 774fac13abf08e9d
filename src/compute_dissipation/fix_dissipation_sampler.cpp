#include "compute_dissipation/fix_dissipation_sampler.h"

#include "compute_dissipation/compute_dissipation.h"
#include "error.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;

FixDissipationSampler::FixDissipationSampler(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  if (narg != 4) error->all(FLERR, "fix dissipation/sampler is internal to compute dissipation");
  compute_id_ = arg[3];
}

int FixDissipationSampler::setmask() { return FixConst::POST_FORCE; }

void FixDissipationSampler::init() {
  const int k = modify->find_compute(compute_id_.c_str());
  compute_ = k >= 0 ? dynamic_cast<ComputeDissipation*>(modify->compute[k]) : nullptr;
  if (!compute_) error->all(FLERR, "fix dissipation/sampler: its compute dissipation no longer exists");
}

void FixDissipationSampler::post_force(int) {
  if (compute_->is_sample_step(update->ntimestep)) compute_->sample();
}
