// compute dissipation: the contacts of the group's grains with `fix wall/gran`
// walls, primitive and mesh, in one sample. Data movement only: the contact's
// force pass is the wall law's kernel (src/core/contact_law.h,
// wall_law_force_pass), its rates contact_power.h's.
//
// When: at the end of the step (finish_sample), whatever the order of the
// fixes: the walls have then updated their contact histories in their own
// post_force, positions and meshes are still those of the force pass (fix
// move/mesh moves a mesh in initial_integrate), and the velocities the force
// pass saw were saved in post_force (save_half_step). So each contact is
// re-evaluated in the state of the walls' force pass, and its rates use the
// full-step velocities, as the pair style's contacts do.
//
// Which contacts: the ones LIGGGHTS' wall computed a force for, found with its
// own functions and lists, read-only:
//   primitive (fix_wall_gran.cpp, post_force_primitive): the wall's neighbour
//     list (PrimitiveWall::getNeighbors), the grains of the wall's group,
//     PrimitiveWall::resolveContact; a contact when the distance minus the
//     radius is <= 0. Its history is the per-atom fix history_<wall ID>.
//   mesh (post_force_mesh): each owned and ghost triangle's list of local
//     grains (FixNeighlistMesh::get_contact_list), the closest point on the
//     triangle (TriMesh::resolveTriSphereContactBary), a contact when <= 0 and
//     the triangle is among the grain's partners in the mesh's contact history
//     (FixContactHistoryMesh): after the wall's pass it holds exactly the
//     triangles the wall handled, one of a set of coplanar neighbours sharing a
//     contact. The wall's velocity there is the nodes' velocities ("v", set by
//     fix move/mesh) weighted by the barycentric coordinates.
#include <mpi.h>

#include <cmath>
#include <string>
#include <vector>

#include "atom.h"
#include "fix_contact_history_mesh.h"
#include "fix_mesh_surface.h"
#include "fix_neighlist_mesh.h"
#include "fix_property_atom.h"
#include "fix_wall_gran.h"
#include "primitive_wall.h"
#include "tri_mesh.h"

#include "liggghts/dissipation_seam_liggghts.h"

using namespace LAMMPS_NS;

namespace {

// The protected state of FixWallGran that gives a primitive wall's velocity
// (its keyword `shear DIM V`, fix_wall_gran.cpp): pointers to members formed
// through a derived class, which C++ allows ([class.protected]); no object of
// this class is ever made.
struct WallGranState : FixWallGran {
  static constexpr int FixWallGran::*kShear = &WallGranState::shear_;
  static constexpr int FixWallGran::*kShearDim = &WallGranState::shearDim_;
  static constexpr int FixWallGran::*kShearAxis = &WallGranState::shearAxis_;
  static constexpr double FixWallGran::*kVShear = &WallGranState::vshear_;
  static constexpr double(FixWallGran::*kShearAxisVec)[3] = &WallGranState::shearAxisVec_;
};

// One wall contact into the sums: the wall law's force pass on `in` (the
// force pass's velocities), its rates with the grain's full-step velocity
// and spin; `grain`: its local index (for the sums' sink).
void add_contact(const friction::WallContactInput& in, friction::WallContactKernel kernel,
                 const friction::ContactLaw& law, double elastic_factor, const double* v_full,
                 const double* omega_full, friction::GranWallSums& out, double* grain_force_torque, int grain) {
  const friction::ContactForcePass c = kernel(in, law, friction::kSlidingEps);
  if (!c.in_contact) return;
  static const double kNoSpin[3] = {0.0, 0.0, 0.0};
  const friction::ContactForces forces = friction::wall_contact_forces(in, c);
  const friction::ContactRates r = friction::contact_rates(forces, v_full, in.v_wall, omega_full, kNoSpin);
  out.add_contact(c, forces, r, elastic_factor, in.v_wall, grain_force_torque, grain);
}

void gather_primitive_wall(const Atom* atom, int groupbit, int ntypes_, const GranWall& w,
                           const std::vector<double>& half_step_, friction::GranWallSums& out, double* per_atom);
void gather_mesh_wall(const Atom* atom, int groupbit, int ntypes_, const GranWall& w,
                      const std::vector<double>& half_step_, friction::GranWallSums& out, double* per_atom);

}  // namespace

std::string LAMMPS_NS::primitive_wall_state_problem(FixWallGran* wall) {
  if (wall->is_mesh_wall()) return "";
  const int shear = wall->*WallGranState::kShear, dim = wall->*WallGranState::kShearDim;
  const int axis = wall->*WallGranState::kShearAxis;
  // is_moving() returns shear_ for a primitive wall: a check of the layout
  const bool sane = shear == wall->is_moving() && (shear == 0 || (dim >= 0 && dim < 3)) && axis >= -1 && axis < 3;
  return sane ? "" : "its state does not match the LIGGGHTS 3.8 headers this package was built with";
}

void LAMMPS_NS::gather_gran_wall(const Atom* atom, int groupbit, int ntypes, const GranWall& w,
                      const std::vector<double>& half_step, friction::GranWallSums& out, double* per_atom) {
  if (w.meshes.empty())
    gather_primitive_wall(atom, groupbit, ntypes, w, half_step, out, per_atom);
  else
    gather_mesh_wall(atom, groupbit, ntypes, w, half_step, out, per_atom);
}

namespace {

void gather_primitive_wall(const Atom* atom, int groupbit, int ntypes_, const GranWall& w,
                           const std::vector<double>& half_step_, friction::GranWallSums& out, double* per_atom) {
  FixWallGran* wall = w.fix;
  PrimitiveWall* pw = wall->primitiveWall();
  double **x = atom->x, **v = atom->v, **omega = atom->omega, *radius = atom->radius, *rmass = atom->rmass;
  const int* mask = atom->mask;
  const int* type = atom->type;
  double** history = w.primitive_history ? w.primitive_history->array_atom : nullptr;
  const friction::ContactLaw* params_wall = &w.params[wall->atom_type_wall() - 1];
  friction::WallContactInput in;
  // post_force_primitive: the wall's `shear` velocity, about its axis for a cylinder
  const bool shear = wall->*WallGranState::kShear;
  const int axis = wall->*WallGranState::kShearAxis;
  if (shear) in.v_wall[wall->*WallGranState::kShearDim] = wall->*WallGranState::kVShear;
  const double* axis_vec = wall->*WallGranState::kShearAxisVec;
  int* list = nullptr;
  const int n = pw->getNeighbors(list);
  for (int k = 0; k < n; ++k) {
    const int i = list[k];
    if (!(mask[i] & wall->groupbit) || !(mask[i] & groupbit)) continue;
    double delta[3];
    const double distance = pw->resolveContact(x[i], radius[i], delta);  // centre distance - radius
    if (!(distance <= 0.0)) continue;
    if (shear && axis >= 0) {
      double rdist[3];
      pw->calcRadialDistance(x[i], rdist);
      in.v_wall[0] = axis_vec[1] * rdist[2] - axis_vec[2] * rdist[1];
      in.v_wall[1] = axis_vec[2] * rdist[0] - axis_vec[0] * rdist[2];
      in.v_wall[2] = axis_vec[0] * rdist[1] - axis_vec[1] * rdist[0];
    }
    const double* half = half_step_.data() + 6 * static_cast<std::size_t>(i);
    for (int d = 0; d < 3; ++d) {
      in.delta[d] = -delta[d];
      in.v_i[d] = half[d];
      in.omega_i[d] = half[3 + d];
      in.shear[d] = history && w.history.shear >= 0 ? history[i][w.history.shear + d] : 0.0;
      in.roll_history[d] = history && w.history.roll >= 0 ? history[i][w.history.roll + d] : 0.0;
    }
    in.normal_history = history && w.history.normal >= 0 ? history[i][w.history.normal] : 0.0;
    in.overlap = -distance;
    in.radi = radius[i];
    in.mi = rmass[i];
    add_contact(in, w.kernel, params_wall[(type[i] - 1) * ntypes_], w.elastic_factor, v[i], omega[i], out,
                per_atom ? per_atom + 6 * static_cast<std::size_t>(i) : nullptr, i);
  }
}

void gather_mesh_wall(const Atom* atom, int groupbit, int ntypes_, const GranWall& w,
                      const std::vector<double>& half_step_, friction::GranWallSums& out, double* per_atom) {
  double **x = atom->x, **v = atom->v, **omega = atom->omega, *radius = atom->radius, *rmass = atom->rmass;
  const int* mask = atom->mask;
  const int* type = atom->type;
  const int nlocal = atom->nlocal;
  friction::WallContactInput in;
  for (const GranMesh& gm : w.meshes) {
    TriMesh* mesh = gm.mesh->triMesh();
    FixContactHistoryMesh* contacts = gm.mesh->contactHistory();
    FixNeighlistMesh* neighbours = gm.mesh->meshNeighlist();
    MultiVectorContainer<double, 3, 3>* v_nodes_c =
        mesh->prop().getElementProperty<MultiVectorContainer<double, 3, 3> >("v");
    double*** v_nodes = v_nodes_c ? v_nodes_c->begin() : nullptr;
    const friction::ContactLaw* params_wall = &w.params[gm.wall_type - 1];
    const int ntri = mesh->sizeLocal() + mesh->sizeGhost();
    for (int tri = 0; tri < ntri; ++tri) {
      const std::vector<int>& grains = neighbours->get_contact_list(tri);
      for (const int i : grains) {
        if (i >= nlocal || !(mask[i] & groupbit)) continue;
        double delta[3], bary[3];
        int barysign = -1;
        const double distance =
            mesh->resolveTriSphereContactBary(i, tri, radius[i], x[i], delta, bary, barysign, !atom->shapetype_flag);
        if (!(distance <= 0.0)) continue;
        // the wall handled this contact on this triangle iff it is the grain's partner
        const int id = mesh->id(tri);
        int slot = -1;
        for (int s = 0; s < contacts->nneighs(i) && slot < 0; ++s)
          if (contacts->get_partner_idTri(i, s) == id) slot = s;
        if (slot < 0) continue;  // a coplanar neighbour carries the contact
        const double* all = contacts->contacthistory(i, slot);
        const double* history = w.history.shear >= 0 ? all + w.history.shear : nullptr;
        const double* roll = w.history.roll >= 0 ? all + w.history.roll : nullptr;
        in.normal_history = w.history.normal >= 0 ? all[w.history.normal] : 0.0;
        const double* half = half_step_.data() + 6 * static_cast<std::size_t>(i);
        for (int d = 0; d < 3; ++d) {
          in.delta[d] = -delta[d];
          in.v_i[d] = half[d];
          in.omega_i[d] = half[3 + d];
          in.shear[d] = history ? history[d] : 0.0;
          in.roll_history[d] = roll ? roll[d] : 0.0;
          in.v_wall[d] = v_nodes ? bary[0] * v_nodes[tri][0][d] + bary[1] * v_nodes[tri][1][d] +
                                       bary[2] * v_nodes[tri][2][d]
                                 : 0.0;
        }
        in.overlap = -distance;
        in.radi = radius[i];
        in.mi = rmass[i];
        add_contact(in, w.kernel, params_wall[(type[i] - 1) * ntypes_], w.elastic_factor, v[i], omega[i], out,
                per_atom ? per_atom + 6 * static_cast<std::size_t>(i) : nullptr, i);
      }
    }
  }
}

}  // namespace
