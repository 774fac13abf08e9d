// compute dissipation, keyword check_forces: at the first sample of each run,
// the contact forces and torques the compute re-evaluates, summed per grain
// of the group (pair contacts, fix wall/gran walls, gravity), against the
// engine's own force and torque on each grain in that force pass
// (src/core/force_check.h; the torques: contact_torques of contact_power.h,
// tangential and rolling). A law or a setting the compute does not model
// shows as a difference: an ERROR naming the grain. Data movement only.
//
// What the engine's force holds when the sampler's post_force runs: the pair
// style's forces and those of the fixes whose post_force ran before it (the
// fixes defined before the compute). Of those, fix wall/gran walls and fix
// gravity are re-evaluated here, fix pressure/wall and other computes'
// samplers add no force, fix freeze zeroes its grains' (they are not
// compared); any other fix with a post_force there is named in a
// WARNING and the check is skipped.
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "fix.h"
#include "modify.h"
#include "update.h"

#include "compute_dissipation/compute_dissipation.h"
#include "core/force_check.h"

using namespace LAMMPS_NS;

void ComputeDissipation::save_engine_forces() {
  const int n = atom->nlocal;
  engine_forces_.assign(6 * static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      engine_forces_[6 * i + k] = atom->f[i][k];
      engine_forces_[6 * i + 3 + k] = atom->torque[i][k];
    }
}

void ComputeDissipation::check_forces() {
  // the fixes whose post_force ran before the sampler's
  const int sampler = modify->find_fix(sampler_id_.c_str());
  std::vector<const Fix*> walls;
  struct Gravity {
    int groupbit;
    double g[3];
  };
  std::vector<Gravity> gravity;  // each fix gravity acts on its own group
  std::string unknown;
  int frozen = 0;  // the groups of fix freeze: their force is zeroed, their grains are not compared
  for (int k = 0; k < sampler; ++k) {
    Fix* f = modify->fix[k];
    if (!(f->setmask() & FixConst::POST_FORCE)) continue;
    const std::string style = f->style;
    Gravity gk{f->groupbit, {0.0, 0.0, 0.0}};
    if (style.compare(0, 9, "wall/gran") == 0) {
      walls.push_back(f);
    } else if (style == "freeze") {
      frozen |= f->groupbit;
    } else if (style == "gravity" && seam_->gravity_of(f, gk.g)) {
      gravity.push_back(gk);
    } else if (style != "pressure/wall" && style != "dissipation/sampler") {
      unknown += std::string(unknown.empty() ? "" : ", ") + "fix " + f->id + " (" + style + ")";
    }
  }
  if (!unknown.empty()) {
    warn("check_forces: not checked: " + unknown + " adds to the forces before this compute samples them, and "
         "the compute does not re-evaluate what it adds (define the compute before it, or leave the check out)");
    return;
  }
  const int nlocal = atom->nlocal;
  const auto* tag = atom->tag;
  const int* mask = atom->mask;
  // per atom tag, summed over the ranks: ours, the engine's, and which grains are compared
  double local_max = 0.0, max_tag = 0.0;
  for (int i = 0; i < nlocal; ++i) local_max = std::fmax(local_max, static_cast<double>(tag[i]));
  MPI_Allreduce(&local_max, &max_tag, 1, MPI_DOUBLE, MPI_MAX, world);
  if (max_tag > 2e7) {
    warn("check_forces: not checked: atom IDs up to " + std::to_string(static_cast<long>(max_tag)) +
         " (the check keeps three numbers per ID on every rank; it stops at 2e7)");
    return;
  }
  const std::size_t n = static_cast<std::size_t>(max_tag);
  // forces and torques per tag: ours, the engine's
  std::vector<double> ours(3 * n, 0.0), engine(3 * n, 0.0), checked(n, 0.0);
  std::vector<double> ours_t(3 * n, 0.0), engine_t(3 * n, 0.0);
  for (const StoredContact& c : stored_) {
    const std::size_t ti = static_cast<std::size_t>(tag[c.i]) - 1, tj = static_cast<std::size_t>(tag[c.j]) - 1;
    double torque_i[3], torque_j[3];
    friction::contact_torques(c.forces, torque_i, torque_j);
    for (int d = 0; d < 3; ++d) {
      ours[3 * ti + d] += c.f[d];
      ours[3 * tj + d] -= c.f[d];
      ours_t[3 * ti + d] += torque_i[d];
      ours_t[3 * tj + d] += torque_j[d];
    }
  }
  std::vector<double> wall_forces(6 * static_cast<std::size_t>(nlocal), 0.0);  // force, torque per grain
  for (const Fix* w : walls)
    if (!seam_->gran_wall_forces(w, groupbit, wall_forces.data())) {
      warn(std::string("check_forces: not checked: the contacts of fix ") + w->id + " (" + w->style +
           ") are not counted (see its WARNING)");
      return;
    }
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit) || (mask[i] & frozen)) continue;
    const std::size_t t = static_cast<std::size_t>(tag[i]) - 1;
    checked[t] = 1.0;
    for (int d = 0; d < 3; ++d) {
      ours[3 * t + d] += wall_forces[6 * i + d];
      engine[3 * t + d] = engine_forces_[6 * i + d];
      ours_t[3 * t + d] += wall_forces[6 * i + 3 + d];
      engine_t[3 * t + d] = engine_forces_[6 * i + 3 + d];
    }
    for (const Gravity& gr : gravity)
      if (mask[i] & gr.groupbit)
        for (int d = 0; d < 3; ++d) ours[3 * t + d] += atom->rmass[i] * gr.g[d];
  }
  for (std::vector<double>* a : {&ours, &engine, &checked, &ours_t, &engine_t})
    MPI_Allreduce(MPI_IN_PLACE, a->data(), static_cast<int>(a->size()), MPI_DOUBLE, MPI_SUM, world);
  // the scale's floor: the largest contact force and torque (grains at rest
  // have net forces near 0; the round-off is that of the contacts they sum)
  double floor_local[2] = {0.0, 0.0}, floor[2];
  for (const StoredContact& c : stored_) {
    double ti[3], tj[3];
    friction::contact_torques(c.forces, ti, tj);
    floor_local[0] = std::fmax(floor_local[0], std::sqrt(c.f[0] * c.f[0] + c.f[1] * c.f[1] + c.f[2] * c.f[2]));
    floor_local[1] = std::fmax(floor_local[1], std::sqrt(ti[0] * ti[0] + ti[1] * ti[1] + ti[2] * ti[2]));
    floor_local[1] = std::fmax(floor_local[1], std::sqrt(tj[0] * tj[0] + tj[1] * tj[1] + tj[2] * tj[2]));
  }
  MPI_Allreduce(floor_local, floor, 2, MPI_DOUBLE, MPI_MAX, world);
  const friction::ForceCheck r = friction::compare_forces(ours, engine, checked, floor[0]);
  const friction::ForceCheck rt = friction::compare_forces(ours_t, engine_t, checked, floor[1]);
  char line[800];
  std::snprintf(line, sizeof line,
                "compute dissipation %s: check_forces at step %ld: %ld grains, the largest difference from %s's "
                "force %.3g of the largest force (%.4g, net or of a contact), from its torque %.3g of the largest torque "
                "(%.4g; tolerance "
                "%.0e)",
                id, static_cast<long>(update->ntimestep), r.checked, seam_->engine_name(), r.worst, r.scale,
                rt.worst, rt.scale, friction::kForceCheckTolerance);
  if (comm->me == 0) {
    if (screen) std::fprintf(screen, "%s\n", line);
    if (logfile) std::fprintf(logfile, "%s\n", line);
  }
  // a difference beyond the tolerance: an ERROR naming the grain, both values and the likely cause
  auto refuse = [&](const friction::ForceCheck& c, const char* what, const char* cause) {
    std::snprintf(line, sizeof line,
                  "check_forces: on grain %ld the re-evaluated %s (%.10g %.10g %.10g) differs from %s's "
                  "(%.10g %.10g %.10g) by %.3g of the largest %s: the pair style or a wall uses %s, and its "
                  "dissipation columns are not those of the run",
                  c.worst_tag, what, c.ours[0], c.ours[1], c.ours[2], seam_->engine_name(), c.engine[0], c.engine[1],
                  c.engine[2], c.worst, what, cause);
    fail(line);
  };
  if (!r.passed())
    refuse(r, "force", "a law or a setting this compute does not model (or declares otherwise: keywords "
                       "tangential_damping, limitForce, limit_damping)");
  if (!rt.passed())
    refuse(rt, "torque", "a rolling or tangential law or a setting this compute does not model (e.g. torsionTorque)");
}
