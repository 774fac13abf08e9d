// compute dissipation: the contact loop of both engines' seams
// (DissipationSeam::contact_pass, engine_seam.h), over the pair style's half
// neighbour list in the force pass's state. Included by the seams' files only.
#pragma once

#include "atom.h"
#include "neigh_list.h"

#include "compute_dissipation/compute_dissipation.h"

namespace LAMMPS_NS {

// Every touching pair with a grain of the recorder's group, the history of
// (i, jj) at first_history[i][stride jj] (none: nullptr), its values where
// `layout` puts them. A pair of a local
// and a ghost atom that is listed on both ranks (newton off) is kept where
// tag i < tag j. law(in, i, j, &forces) returns the force pass of a contact
// and sets its ContactForces. first_touch (LAMMPS' fix NEIGH_HISTORY flags,
// or nullptr): a pair whose flag is set is visited beyond contact too (jkr
// holds a contact to pull-off), with ContactInput::touch set.
template <class Law>
void visit_contacts(Atom* atom, ContactRecorder& t, NeighList* list, double** first_history, int stride,
                    const HistoryLayout& layout, bool ghost_pairs_on_two_ranks, const Law& law,
                    int** first_touch = nullptr) {
  const int groupbit = t.groupbit;
  double **x = atom->x, **v = atom->v, **omega = atom->omega, *radius = atom->radius, *rmass = atom->rmass;
  int* mask = atom->mask;
  const auto* tag = atom->tag;
  const int nlocal = atom->nlocal;
  friction::ContactInput in;
  friction::ContactForces forces;
  const bool shear = layout.shear >= 0, roll = layout.roll >= 0, normal = layout.normal >= 0;
  const bool twist = layout.twist >= 0;
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    const int* jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];
    const double* allhist = first_history ? first_history[i] : nullptr;
    const int* touch = first_touch ? first_touch[i] : nullptr;
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2], radi = radius[i];
    const bool in_i = mask[i] & groupbit;
    const auto tag_i = tag[i];
    for (int jj = 0; jj < jnum; ++jj) {
      const int j = jlist[jj] & NEIGHMASK;
      // most neighbours do not touch: the overlap test comes first
      const double dx = xi - x[j][0], dy = yi - x[j][1], dz = zi - x[j][2];
      const double rsum = radi + radius[j];
      in.touch = touch && touch[jj];
      if (!in.touch && dx * dx + dy * dy + dz * dz >= rsum * rsum) continue;
      const bool in_j = mask[j] & groupbit;
      if (!in_i && !in_j) continue;
      // the other rank's copy of a pair listed on two ranks: only for the
      // recorder's mirrors (dissipation/atom books its local grain's share)
      const bool mirror = ghost_pairs_on_two_ranks && j >= nlocal && tag[j] < tag_i;
      if (mirror && !t.keeps_mirrors()) continue;
      in.delta[0] = dx;
      in.delta[1] = dy;
      in.delta[2] = dz;
      const double* h = allhist ? allhist + stride * jj : nullptr;  // this pair's history
      for (int k = 0; k < 3; ++k) {
        in.v_i[k] = v[i][k];
        in.v_j[k] = v[j][k];
        in.omega_i[k] = omega[i][k];
        in.omega_j[k] = omega[j][k];
        in.shear[k] = h && shear ? h[layout.shear + k] : 0.0;
      }
      if (roll)  // (otherwise the input's zeros)
        for (int k = 0; k < 3; ++k) in.roll_history[k] = h ? h[layout.roll + k] : 0.0;
      if (normal) in.normal_history = h ? h[layout.normal] : 0.0;
      if (twist) in.twist_history = h ? h[layout.twist] : 0.0;
      in.radi = radi;
      in.radj = radius[j];
      in.mi = rmass[i];
      in.mj = rmass[j];
      const friction::ContactForcePass c = law(in, i, j, &forces);
      if (!c.in_contact) continue;
      if (mirror)
        t.record_mirror(i, j, forces);
      else
        t.record(i, j, in_i, in_j, c, forces, in.delta, x, v, mask);
    }
  }
}

}  // namespace LAMMPS_NS
