// lammps-friction-check: lammps-friction with one more, test-only style,
//
//   fix ID all dissipation/forcecheck COMPUTE_ID
//
// which, at post_force of the compute's sample steps (define it after the
// compute: its sampler fix must have run), adds up the forces and torques of
// the contacts compute dissipation re-evaluated (each contact once over all
// ranks, whatever newton) per atom and compares them with LAMMPS' own atom->f
// and atom->torque of that force pass. The scene must have no other force
// (no gravity, no wall/gran) and the compute's group must be `all`, so that
// every contact is re-evaluated. Output (f_ID[n], from the last sample):
//   1 max over atoms |f_ours - f_lammps| / (sum over the atom's contacts of |f_c|)
//   2 the same for torques (scale: sum of lever arm x |f_t|)
//   3 contacts of the sample, 4 sliding contacts, 5 samples checked
#include <mpi.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "atom.h"
#include "error.h"
#include "fix.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "update.h"

#include "compute_dissipation/compute_dissipation.h"
#include "register_styles.h"

using namespace LAMMPS_NS;

namespace {

class FixForceCheck : public Fix {
 public:
  FixForceCheck(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
    if (narg != 4) error->all(FLERR, "fix dissipation/forcecheck: expects the ID of a compute dissipation");
    compute_id_ = arg[3];
    vector_flag = 1;
    size_vector = 5;
    global_freq = 1;
    extvector = 0;
  }
  int setmask() override { return FixConst::POST_FORCE; }
  void init() override {
    const int k = modify->find_compute(compute_id_);
    compute_ = k >= 0 ? dynamic_cast<ComputeDissipation*>(modify->compute[k]) : nullptr;
    if (!compute_) error->all(FLERR, "fix dissipation/forcecheck: no compute dissipation " + compute_id_);
    if (atom->natoms > 100000) error->all(FLERR, "fix dissipation/forcecheck: for small test cells only");
  }
  void post_force(int) override {
    if (!compute_->is_sample_step(update->ntimestep)) return;
    const bigint n = atom->natoms + 1;  // by tag (1..natoms; atom_modify map array)
    // per tag: force (3), torque (3), force scale, torque scale
    std::vector<double> local(8 * n, 0.0), global(8 * n, 0.0);
    const auto* tag = atom->tag;
    double sliding = 0.0;
    for (const ComputeDissipation::StoredContact& c : compute_->stored_contacts()) {
      const friction::ContactForces& f = c.forces;
      const double* en = f.en;
      const double* ft = f.f_t;
      // torque of the tangential force about each centre: -r (en x f_t), LAMMPS' lever arms
      const double exf[3] = {en[1] * ft[2] - en[2] * ft[1], en[2] * ft[0] - en[0] * ft[2],
                             en[0] * ft[1] - en[1] * ft[0]};
      const double fmag = std::sqrt(c.f[0] * c.f[0] + c.f[1] * c.f[1] + c.f[2] * c.f[2]);
      const double tmag = std::sqrt(ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2]);
      double* a = &local[8 * tag[c.i]];
      double* b = &local[8 * tag[c.j]];
      for (int k = 0; k < 3; ++k) {
        a[k] += c.f[k];
        b[k] -= c.f[k];
        a[3 + k] -= f.cri * exf[k];
        b[3 + k] -= f.crj * exf[k];
      }
      a[6] += fmag;
      b[6] += fmag;
      a[7] += f.cri * tmag;
      b[7] += f.crj * tmag;
      sliding += f.sliding ? 1.0 : 0.0;
    }
    MPI_Allreduce(local.data(), global.data(), static_cast<int>(local.size()), MPI_DOUBLE, MPI_SUM, world);
    double worst[2] = {0.0, 0.0};
    for (int i = 0; i < atom->nlocal; ++i) {
      const double* g = &global[8 * tag[i]];
      double df = 0.0, dt = 0.0;
      for (int k = 0; k < 3; ++k) {
        df += (g[k] - atom->f[i][k]) * (g[k] - atom->f[i][k]);
        dt += (g[3 + k] - atom->torque[i][k]) * (g[3 + k] - atom->torque[i][k]);
      }
      if (g[6] > 0.0) worst[0] = std::fmax(worst[0], std::sqrt(df) / g[6]);
      else worst[0] = std::fmax(worst[0], std::sqrt(df) > 0.0 ? 1.0 : 0.0);  // a force without a contact
      if (g[7] > 0.0) worst[1] = std::fmax(worst[1], std::sqrt(dt) / g[7]);
      else worst[1] = std::fmax(worst[1], std::sqrt(dt) > 0.0 ? 1.0 : 0.0);
    }
    double counts[2] = {static_cast<double>(compute_->stored_contacts().size()), sliding};
    MPI_Allreduce(MPI_IN_PLACE, worst, 2, MPI_DOUBLE, MPI_MAX, world);
    MPI_Allreduce(MPI_IN_PLACE, counts, 2, MPI_DOUBLE, MPI_SUM, world);
    out_[0] = std::fmax(out_[0], worst[0]);
    out_[1] = std::fmax(out_[1], worst[1]);
    out_[2] = counts[0];
    out_[3] = counts[1];
    out_[4] += 1.0;
  }
  double compute_vector(int k) override { return out_[k]; }

 private:
  std::string compute_id_;
  ComputeDissipation* compute_ = nullptr;
  double out_[5] = {0.0, 0.0, 0.0, 0.0, 0.0};  // errors: the worst over the samples
};

Fix* make_check(LAMMPS* lmp, int narg, char** arg) { return new FixForceCheck(lmp, narg, arg); }

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  auto* lmp = new LAMMPS(argc, argv, MPI_COMM_WORLD);
  friction::register_styles(lmp);
  (*lmp->modify->fix_map)["dissipation/forcecheck"] = &make_check;
  lmp->input->file();
  delete lmp;
  MPI_Finalize();
  return 0;
}
