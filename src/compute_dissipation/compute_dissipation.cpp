#include "compute_dissipation/compute_dissipation.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <type_traits>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "fix_mesh_surface.h"
#include "fix_property_atom.h"
#include "fix_property_global.h"
#include "fix_wall_gran.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "pair_gran.h"
#include "update.h"

#include "core/arg_error.h"
#include "style_error.h"
#include "core/columns.h"

using namespace LAMMPS_NS;

ComputeDissipation::ComputeDissipation(LAMMPS* lmp, int& iarg, int narg, char** arg)
    : Compute(lmp, iarg, narg, arg) {
  std::vector<std::string> tokens(arg + iarg, arg + narg);
  iarg = narg;
  try {
    args_ = friction::parse_dissipation_args(tokens);
  } catch (const friction::ArgError& e) {
    fail(e.what());
  }
  vector_flag = 1;
  update_on_run_end_ = true;  // LIGGGHTS: readable between runs (print, variables)
  size_vector = friction::diss::kVectorSize;
  extvector = 0;
  vector = new double[size_vector]();
  stats_ = friction::DissipationStatistics(args_.profile_bins);
  char bounds[96];
  std::snprintf(bounds, sizeof bounds, ", layer %.17g %.17g", args_.layer_lo, args_.layer_hi);
  stats_.label = "group '" + group_name_of(igroup) + "'" +
                 (!args_.wall_fix.empty()      ? ", wall " + args_.wall_fix
                  : !args_.wall_bottom.empty() ? ", wall_groups " + args_.wall_bottom + " " + args_.wall_top
                  : args_.fixed_layer          ? std::string(bounds)
                                               : std::string(" in the whole box"));
  array = nullptr;  // not initialised by LIGGGHTS' Compute
  if (args_.profile_bins > 0) {
    array_flag = 1;
    size_array_rows = args_.profile_bins;
    size_array_cols = friction::profile::kNumColumns;
    extarray = 0;
    memory->create(array, size_array_rows, size_array_cols, "dissipation:array");
    stats_.profile.columns(array);
  }

  // The sampler fix: post_force of sample steps calls sample().
  sampler_id_ = std::string(id) + "_SAMPLER";
  std::string group_name = group_name_of(igroup);
  const char* fixarg[4] = {sampler_id_.c_str(), group_name.c_str(), "dissipation/sampler", id};
  modify->add_fix(4, const_cast<char**>(fixarg));
}

ComputeDissipation::~ComputeDissipation() {
  if (modify && modify->find_fix(sampler_id_.c_str()) >= 0) modify->delete_fix(sampler_id_.c_str());
  delete[] vector;
  if (array) memory->destroy(array);
}

std::string ComputeDissipation::group_name_of(int igroup_index) const { return group->names[igroup_index]; }

void ComputeDissipation::fail(const std::string& msg) const { friction::style_error(error, "compute dissipation", msg); }

void ComputeDissipation::warn(const std::string& msg) const {
  if (comm->me == 0) friction::style_warning(error, "compute dissipation", msg);
}

Fix* ComputeDissipation::find_wall_fix() const {
  if (args_.wall_fix.empty()) return nullptr;
  const int k = modify->find_fix(args_.wall_fix.c_str());
  if (k < 0) fail("keyword 'wall': fix '" + args_.wall_fix + "' does not exist");
  Fix* f = modify->fix[k];
  if (std::strcmp(f->style, "pressure/wall") != 0 || !f->vector_flag || f->size_vector < friction::wall::kNumColumns)
    fail("keyword 'wall': fix '" + args_.wall_fix + "' is not a fix pressure/wall");
  return f;
}

namespace {

// The LIGGGHTS 3.8 model names of each kind (the *_MODEL(...) lines of its
// normal_model_*.h, tangential_model_*.h, cohesion_model_*.h,
// rolling_model_*.h, surface_model_*.h headers), to name the one a pair style uses.
struct ModelKind {
  const char* kind;  // PairGran::contact_match's model type
  const char* keyword;  // pair_style keyword
  int shift;            // bit offset of its id in the style's hashcode (contact_models.h)
  std::vector<const char*> names;
};
const ModelKind kKinds[] = {
    {"normal", "model", 0,
     {"hertz/stiffness", "hertz", "hooke", "hooke/stiffness", "hooke/hysteresis", "edinburgh", "edinburgh/stiffness",
      "luding", "thornton_ning", "off"}},
    {"tangential", "tangential", 6, {"history", "no_history", "tan_luding", "off"}},
    {"cohesion", "cohesion", 12, {"off", "sjkr", "sjkr2", "easo/capillary/viscous", "washino/capillary/viscous"}},
    {"rolling_friction", "rolling_friction", 18, {"off", "cdt", "epsd", "epsd2", "epsd3", "luding"}},
    {"surface", "surface", 24, {"default", "multicontact", "superquadric"}},
};
const std::string kSupportedWallLaws =
    "model hertz | hertz/stiffness | hooke | hooke/stiffness, tangential history | no_history, without cohesion and "
    "rolling_friction, surface default";
const std::string kSupportedLaws = "supported: pair_style gran " + kSupportedWallLaws;

// The model of kind k that a pair style or a fix wall/gran uses (their contact_match).
template <class Styled>
std::string model_of(Styled* styled, const ModelKind& k) {
  for (const char* name : k.names)
    if (styled->contact_match(k.kind, name)) return name;
  if constexpr (std::is_same_v<Styled, PairGran>)
    return "with id " + std::to_string(static_cast<int>((styled->hashcode() >> k.shift) & 63));
  else
    return "(not a LIGGGHTS 3.8 name)";
}

// The law of a pair style or a wall into *law (coefficients unset): `found`,
// every model it uses as its keywords ("model hertz tangential history ...");
// `bad`, the ones not supported (empty if none); `tangential`, its tangential model.
struct LawFound {
  friction::ContactLaw law;
  std::string found, bad, tangential;
};
template <class Styled>
LawFound law_of(Styled* styled) {
  LawFound r;
  std::string names[5];
  for (int k = 0; k < 5; ++k) {
    names[k] = model_of(styled, kKinds[k]);
    r.found += std::string(k ? " " : "") + kKinds[k].keyword + " " + names[k];
  }
  if (!friction::normal_law_from_name(names[0].c_str(), &r.law.normal)) r.bad += ", model " + names[0];
  if (!friction::tangential_law_from_name(names[1].c_str(), &r.law.tangential)) r.bad += ", tangential " + names[1];
  for (int k = 2; k < 5; ++k)
    if (names[k] != kKinds[k].names[0]) r.bad += std::string(", ") + kKinds[k].keyword + " " + names[k];
  if (!r.bad.empty()) r.bad = r.bad.substr(2);
  r.tangential = names[1];
  return r;
}

// The history values per contact the law keeps: 3 (the shear) with tangential history.
int history_values(const friction::ContactLaw& law) {
  return law.tangential == friction::TangentialLaw::kHistory ? 3 : 0;
}

}  // namespace

void ComputeDissipation::read_law() {
  const LawFound f = law_of(pair_);
  if (!f.bad.empty())
    fail("the pair style's contact law is not supported: " + f.bad + " (pair_style gran " + f.found + "); " +
         kSupportedLaws);
  law_ = f.law;
  shear_history_ = law_.tangential == friction::TangentialLaw::kHistory;
  kernel_ = friction::contact_kernel(law_);
  elastic_factor_ = friction::elastic_energy_factor(law_.normal);
  const int expected = history_values(law_);
  if (pair_->dnum_pair() != expected)
    fail("unexpected contact history layout (" + std::to_string(pair_->dnum_pair()) + " values per contact, expected " +
         std::to_string(expected) + " of tangential " + f.tangential +
         "): options such as computeElasticPotential are not supported");
}

std::vector<friction::ContactLaw> ComputeDissipation::contact_params(const friction::ContactLaw& law) {
  ntypes_ = atom->ntypes;
  std::vector<friction::ContactLaw> params(ntypes_ * ntypes_, law);
  const bool stiffness =
      law.normal == friction::NormalLaw::kHertzStiffness || law.normal == friction::NormalLaw::kHookeStiffness;
  const std::string model = std::string("model ") + friction::normal_law_name(law.normal);
  auto find = [&](const char* name, const char* kind, int n1, int n2) {
    Fix* f = modify->find_fix_property(name, "property/global", kind, n1, n2, "compute dissipation", false);
    if (!f) fail(std::string("no fix property/global ") + name + " " + kind + " (needed by the contact law, " + model + ")");
    return static_cast<FixPropertyGlobal*>(f);
  };
  FixPropertyGlobal* mu = find("coefficientFriction", "peratomtypepair", ntypes_, ntypes_);
  FixPropertyGlobal* pair_props[4] = {nullptr, nullptr, nullptr, nullptr};  // kn kt gamman gammat
  FixPropertyGlobal *youngs = nullptr, *poisson = nullptr, *restitution = nullptr;
  double char_vel = 0.0;
  if (stiffness) {
    const char* names[4] = {"kn", "kt", "gamman", "gammat"};
    for (int k = 0; k < 4; ++k) pair_props[k] = find(names[k], "peratomtypepair", ntypes_, ntypes_);
  } else {
    youngs = find("youngsModulus", "peratomtype", ntypes_, 0);
    poisson = find("poissonsRatio", "peratomtype", ntypes_, 0);
    restitution = find("coefficientRestitution", "peratomtypepair", ntypes_, ntypes_);
    if (law.normal == friction::NormalLaw::kHooke) char_vel = find("characteristicVelocity", "scalar", 0, 0)->compute_scalar();
  }
  for (int a = 0; a < ntypes_; ++a)
    for (int b = 0; b < ntypes_; ++b) {
      friction::ContactLaw& p = params[a * ntypes_ + b];
      p.mu = mu->compute_array(a, b);
      if (stiffness) {
        p.k_n = pair_props[0]->compute_array(a, b);
        p.k_t = pair_props[1]->compute_array(a, b);
        p.gamma_n = pair_props[2]->compute_array(a, b);
        p.gamma_t = pair_props[3]->compute_array(a, b);
      } else {
        const double ya = youngs->compute_vector(a), yb = youngs->compute_vector(b);
        const double na = poisson->compute_vector(a), nb = poisson->compute_vector(b);
        const double e = restitution->compute_array(a, b);
        p.y_eff = friction::effective_youngs_modulus(ya, na, yb, nb);
        p.g_eff = friction::effective_shear_modulus(ya, na, yb, nb);
        p.beta = friction::restitution_beta(e);
        p.log_e = std::log(e);
        p.char_vel = char_vel;
      }
      p.tangential_damping = args_.tangential_damping;
      p.limit_force = args_.limit_force;
      p.nktv2p = force->nktv2p;
    }
  return params;
}

void ComputeDissipation::init() {
  if (group->count(igroup) == 0) fail("group '" + std::string(group->names[igroup]) + "' has no atoms");
  if (!force->pair) fail(std::string("no pair style is defined; ") + kSupportedLaws);
  pair_ = dynamic_cast<PairGran*>(force->pair);
  if (!pair_ || std::strcmp(force->pair_style, "gran") != 0)
    fail(std::string("pair style '") + force->pair_style + "' is not supported; " + kSupportedLaws);
  read_law();
  if (!atom->radius || !atom->rmass || !atom->omega) fail("needs atom_style granular/sphere");
  if (pair_->freeze_group_bit() || pair_->fr_pair())
    fail("fix freeze or rigid bodies change the contact law's effective mass; not supported");
  if (modify->find_fix(sampler_id_.c_str()) < 0)
    fail("its internal fix " + sampler_id_ + " was removed (unfix); re-create the compute");
  if (domain->triclinic)
    fail("does not support triclinic boxes (LIGGGHTS 3.8 loses grains in a triclinic granular box; the layer, the "
         "slab and the profile are defined in an orthogonal box)");
  params_ = contact_params(law_);
  // the wall fix and its groups, once per run (fixes cannot change during a run)
  wall_ = find_wall_fix();
  wall_top_bit_ = wall_bottom_bit_ = 0;
  layer_ = friction::LayerSpec();
  if (wall_) {
    int dim = 0;
    wall_top_bit_ = *static_cast<int*>(wall_->extract("top_groupbit", dim));
    wall_bottom_bit_ = *static_cast<int*>(wall_->extract("bottom_groupbit", dim));
    walls_name_ = "fix " + args_.wall_fix + " (keyword 'wall')";
  } else if (!args_.wall_bottom.empty()) {  // groups by name at every run (a group may be re-created)
    wall_bottom_bit_ = find_wall_group(args_.wall_bottom);
    wall_top_bit_ = find_wall_group(args_.wall_top);
    walls_name_ = "groups '" + args_.wall_bottom + "', '" + args_.wall_top + "' (keyword 'wall_groups')";
  }
  if (args_.has_walls()) {
    layer_.kind = friction::LayerKind::kWalls;
    check_group_without_walls();
  } else if (args_.fixed_layer) {
    layer_.kind = friction::LayerKind::kFixed;
    layer_.fixed = {args_.layer_lo, args_.layer_hi};
    if (!(args_.layer_lo >= domain->boxlo[1] && args_.layer_hi <= domain->boxhi[1]))
      fail("keyword 'layer': the bounds must lie inside the box in y (" + std::to_string(domain->boxlo[1]) + " .. " +
           std::to_string(domain->boxhi[1]) + ")");
  }
  find_gran_walls();
  run_samples_ = run_top_touched_ = run_bottom_touched_ = run_phi_sum_ = 0;
}

int ComputeDissipation::find_wall_group(const std::string& name) const {
  const int k = group->find(name.c_str());
  if (k < 0) fail("keyword 'wall_groups': group '" + name + "' does not exist");
  if (group->count(k) == 0) fail("keyword 'wall_groups': group '" + name + "' has no atoms");
  return group->bitmask[k];
}

void ComputeDissipation::check_group_without_walls() const {
  int local = 0, total = 0;
  for (int i = 0; i < atom->nlocal; ++i)
    if ((atom->mask[i] & groupbit) && (atom->mask[i] & (wall_top_bit_ | wall_bottom_bit_))) ++local;
  MPI_Allreduce(&local, &total, 1, MPI_INT, MPI_SUM, world);
  if (total > 0)
    fail("group '" + std::string(group->names[igroup]) + "' contains " + std::to_string(total) +
         " grains of the walls, " + walls_name_ + ": the group must be the flowing grains "
         "only (phi, Z and the stresses are those of the layer between the walls), e.g. "
         "`group flow subtract all BOTTOM TOP`");
}

void ComputeDissipation::find_gran_walls() {
  gran_walls_.clear();
  for (int k = 0; k < modify->nfix; ++k) {
    Fix* f = modify->fix[k];
    if (std::strncmp(f->style, "wall/gran", 9) != 0) continue;
    auto* wall = dynamic_cast<FixWallGran*>(f);
    std::string why;  // why its contacts cannot be counted
    GranWall w{wall, nullptr, {}, 0.0, -1, nullptr, {}};
    if (!wall) {
      why = "not a fix wall/gran of LIGGGHTS 3.8";
    } else {
      const LawFound law = law_of(wall);
      const int expected = law.bad.empty() ? history_values(law.law) : 0;
      if (!law.bad.empty())
        why = "its contact law is not supported: " + law.bad + " (" + law.found + ")";
      else if (wall->dnum() != expected)
        why = "unexpected contact history layout (" + std::to_string(wall->dnum()) + " values per contact, expected " +
              std::to_string(expected) + " of tangential " + law.tangential +
              "): options such as computeElasticPotential are not supported";
      else if (!wall->is_mesh_wall() && !wall->primitiveWall())
        why = "neither a primitive nor a mesh wall";
      if (why.empty()) {
        w.kernel = friction::wall_contact_kernel(law.law);
        w.params = contact_params(law.law);
        w.elastic_factor = friction::elastic_energy_factor(law.law.normal);
        // tangential history's shear is the only history then, at offset 0 (get_history_offset does not
        // know it: the model does not register its name), as for the pair style
        w.history_offset = expected > 0 ? 0 : -1;
        if (wall->is_mesh_wall()) {
          for (int m = 0; m < wall->n_meshes(); ++m) {
            FixMeshSurface* mesh = wall->mesh_list()[m];
            if (!mesh->contactHistory() || !mesh->hasNeighList()) why = "mesh " + std::string(mesh->id) + " has no contact list";
            w.meshes.push_back({mesh, mesh->atomTypeWall()});
          }
        } else if (expected > 0) {
          const int h = modify->find_fix(("history_" + std::string(wall->id)).c_str());
          w.primitive_history = h >= 0 ? dynamic_cast<FixPropertyAtom*>(modify->fix[h]) : nullptr;
          if (!w.primitive_history) why = "its contact history (fix history_" + std::string(wall->id) + ") is missing";
        }
        if (why.empty()) why = check_primitive_wall_state(wall);
      }
    }
    if (why.empty()) {
      gran_walls_.push_back(std::move(w));
      continue;
    }
    if (std::find(warned_walls_.begin(), warned_walls_.end(), f->id) != warned_walls_.end()) continue;
    warned_walls_.push_back(f->id);
    warn(std::string("contacts with the walls of fix ") + f->id + " (" + f->style + ") are not counted: " + why +
         "; their dissipation, forces and contacts are missing from every column, and the energy balance of the group "
         "does not close while grains touch them (counted: fix wall/gran primitive and mesh walls with " +
         kSupportedWallLaws + ")");
  }
}

void ComputeDissipation::end_of_run() {
  if (run_samples_ == 0) {
    warn("no sample was taken in this run (start " + std::to_string(args_.start) + ", every " +
         std::to_string(args_.every) + ", last step " + std::to_string(update->ntimestep) +
         (stats_.samples() > 0 ? "): the columns still hold the earlier runs' statistics"
                               : "): its columns are NaN until the first sample"));
    return;
  }
  if (layer_.kind == friction::LayerKind::kBox) {
    const double phi = run_phi_sum_ / run_samples_;
    if (phi < 0.1)
      warn("group '" + std::string(group->names[igroup]) + "' fills a solid fraction of only " +
           std::to_string(phi) + " of the box: without keyword wall, wall_groups or layer the volume V is the whole "
           "box, so phi, I, Gamma~ and every mu are those of the box, not of the flowing layer");
    return;
  }
  if (layer_.kind != friction::LayerKind::kWalls) return;
  for (const auto& side : {std::make_pair("top", run_top_touched_), std::make_pair("bottom", run_bottom_touched_)})
    if (side.second == 0)
      warn("in the " + std::to_string(static_cast<long>(run_samples_)) + " samples of this run no grain of group '" +
           group->names[igroup] + "' touched the " + side.first + " wall, " + walls_name_ +
           ": that bound of the layer is the wall's mean height, and phi, Z, the stresses and every mu are not "
           "those of a layer sheared between the walls (is the group the whole flowing layer?)");
}

void ComputeDissipation::compute_vector() {
  invoked_vector = update->ntimestep;
  stats_.vector(vector);
  // the same value on every rank (scripts may branch on it): the slowest rank's share
  const double elapsed = first_sample_wall_ >= 0 ? MPI_Wtime() - first_sample_wall_ : 0.0;
  const double share = elapsed > 0 ? sample_time_ / elapsed : 0.0;
  MPI_Allreduce(&share, &vector[2 * friction::diss::kNumSample + friction::diss::kTimeShare], 1, MPI_DOUBLE,
                MPI_MAX, world);
}

void ComputeDissipation::compute_array() {
  invoked_array = update->ntimestep;
  stats_.profile.columns(array);
}

std::vector<double> ComputeDissipation::statistics() const { return stats_.to_array(); }

void ComputeDissipation::restore_statistics(const double* data, int n) {
  const std::string why = stats_.from_array(data, n);
  if (!why.empty())
    fail("cannot continue the running statistics of compute " + std::string(id) + " from the restart file: " + why +
         "; give this compute another ID to start new statistics");
}
