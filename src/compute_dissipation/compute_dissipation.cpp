#include "compute_dissipation/compute_dissipation.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include "core/arg_error.h"
#include "style_error.h"
#include "core/columns.h"
#include "core/output_layout.h"

using namespace LAMMPS_NS;

void ComputeDissipation::construct(const std::vector<std::string>& tokens, friction::DissipationEngine engine) {
  try {
    output_ = friction::output_of_style(style);
    args_ = friction::parse_dissipation_args(tokens, engine);
  } catch (const friction::ArgError& e) {
    fail(e.what());
  }
  construct_rates_output();
  // the published outputs: the full layout, or the keys of keyword values / profile_values
  try {
    vector_at_ = args_.values.empty() ? std::vector<int>() : friction::diss::vector_layout().layout.select(args_.values, "values");
    profile_at_ = args_.profile_values.empty() ? std::vector<int>()
                                               : friction::profile_layout().select(args_.profile_values, "profile_values");
  } catch (const friction::ArgError& e) {
    fail(e.what());
  }
  defined_at_ = update->ntimestep;
  vector_flag = 1;
  size_vector = vector_at_.empty() ? friction::diss::kVectorSize : static_cast<int>(vector_at_.size());
  extvector = 0;
  vector = new double[size_vector]();
  full_vector_.assign(friction::diss::kVectorSize, 0.0);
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
    size_array_cols = profile_at_.empty() ? friction::profile::kNumColumns : static_cast<int>(profile_at_.size());
    extarray = 0;
    memory->create(array, size_array_rows, size_array_cols, "dissipation:array");
    stats_.profile.columns(array, profile_at_);
  }

  // The sampler fix: post_force of sample steps calls sample().
  sampler_id_ = std::string(id) + "_SAMPLER";
  std::string group_name = group_name_of(igroup);
  const char* fixarg[4] = {sampler_id_.c_str(), group_name.c_str(), "dissipation/sampler", id};
  modify->add_fix(4, const_cast<char**>(fixarg));
}

ComputeDissipation::~ComputeDissipation() {
  if (args_.ledger && seam_) seam_->ledger_enable(false);
  if (modify && modify->find_fix(sampler_id_.c_str()) >= 0) modify->delete_fix(sampler_id_.c_str());
  delete[] vector;
  if (array) memory->destroy(array);
  destroy_rates_output();
}

std::string ComputeDissipation::group_name_of(int igroup_index) const { return group->names[igroup_index]; }

void ComputeDissipation::fail(const std::string& msg) const { friction::style_error(error, ("compute " + std::string(style)).c_str(), msg); }

DissipationSeam::Messages ComputeDissipation::messages() const {
  return {[this](const std::string& m) { fail(m); }, [this](const std::string& m) { warn(m); }};
}

void ComputeDissipation::warn(const std::string& msg) const {
  if (comm->me == 0) friction::style_warning(error, ("compute " + std::string(style)).c_str(), msg);
}

Fix* ComputeDissipation::find_wall_fix() const {
  if (args_.wall_fix.empty()) return nullptr;
  const int k = modify->find_fix(args_.wall_fix.c_str());
  if (k < 0) fail("keyword 'wall': fix '" + args_.wall_fix + "' does not exist");
  Fix* f = modify->fix[k];
  int dim = 0;
  if (std::strcmp(f->style, "pressure/wall") != 0 || !f->extract("columns", dim))
    fail("keyword 'wall': fix '" + args_.wall_fix + "' is not a fix pressure/wall");
  return f;
}

void ComputeDissipation::init() {
  // an empty group is normal before the first insertion (computes are defined
  // early in LIGGGHTS scripts): the group's checks wait for its first grains
  group_checked_ = false;
  if (!seam_) fail("created without its engine's seam (an internal error of the registration)");
  law_ = seam_->init_contact_law(args_, messages());  // the engine's: pair style, law, fix freeze / rigid bodies
  if (!atom->radius || !atom->rmass || !atom->omega) fail("needs atom_style granular/sphere");
  if (modify->find_fix(sampler_id_.c_str()) < 0)
    fail("its internal fix " + sampler_id_ + " was removed (unfix); re-create the compute");
  if (domain->triclinic)
    fail("does not support triclinic boxes (the layer, the slab and the profile are defined in an orthogonal box; "
         "LIGGGHTS 3.8 also loses grains in a triclinic granular box)");
  // the wall fix and its groups, once per run (fixes cannot change during a run)
  wall_ = find_wall_fix();
  wall_top_bit_ = wall_bottom_bit_ = 0;
  layer_ = friction::LayerSpec();
  if (wall_) {
    int dim = 0;
    wall_top_bit_ = *static_cast<int*>(wall_->extract("top_groupbit", dim));
    wall_bottom_bit_ = *static_cast<int*>(wall_->extract("bottom_groupbit", dim));
    wall_columns_ = static_cast<const double*>(wall_->extract("columns", dim));  // by key, not by its `values`
    walls_name_ = "fix " + args_.wall_fix + " (keyword 'wall')";
  } else if (!args_.wall_bottom.empty()) {  // groups by name at every run (a group may be re-created)
    wall_bottom_bit_ = find_wall_group(args_.wall_bottom);
    wall_top_bit_ = find_wall_group(args_.wall_top);
    walls_name_ = "groups '" + args_.wall_bottom + "', '" + args_.wall_top + "' (keyword 'wall_groups')";
  }
  if (args_.has_walls()) {
    layer_.kind = friction::LayerKind::kWalls;
  } else if (args_.fixed_layer) {
    layer_.kind = friction::LayerKind::kFixed;
    layer_.fixed = {args_.layer_lo, args_.layer_hi};
    if (!(args_.layer_lo >= domain->boxlo[1] && args_.layer_hi <= domain->boxhi[1]))
      fail("keyword 'layer': the bounds must lie inside the box in y (" + std::to_string(domain->boxlo[1]) + " .. " +
           std::to_string(domain->boxhi[1]) + ")");
  }
  if (group->count(igroup) > 0) check_group();
  seam_->find_gran_walls(args_, messages());
  print_output_map();
  ledger_init();
  run_samples_ = run_top_touched_ = run_bottom_touched_ = run_phi_sum_ = run_empty_samples_ = 0;
  run_entries_ = run_entry_energy_ = 0;
  run_first_entry_ = -1;
  run_checked_ = check_pending_ = false;
  // LIGGGHTS 3.8 neither sets up nor calls a compute (its sampler fix) defined
  // before a `run ... pre no`: no sample was taken in those steps
  if (!initialized_ && update->ntimestep > defined_at_)
    warn(std::string(id) + " was defined at step " + std::to_string(defined_at_) + " and missed " +
         std::to_string(update->ntimestep - defined_at_) + " steps of a `run ... pre no` (LIGGGHTS does not set up "
         "or call what was defined since its last initialisation): no sample was taken in them");
  initialized_ = true;
}

void ComputeDissipation::check_group() {
  if (args_.has_walls()) check_group_without_walls();
  group_checked_ = true;
}

void ComputeDissipation::setup() {
  rates_step_ = -1;  // the set-up may have sorted or moved atoms: the last sample's rows are no one's now
  if (!initialized_)
    fail("was not initialised: `run ... pre no` right after the compute was defined skips the initialisation "
         "it needs (its contact law, walls, layer); run once without `pre no`");
  check_wall_current();
}

void ComputeDissipation::check_wall_current() const {
  if (args_.wall_fix.empty()) return;
  const int k = modify->find_fix(args_.wall_fix.c_str());
  if (k < 0 || modify->fix[k] != wall_)
    fail("keyword 'wall': fix '" + args_.wall_fix + "' was " + (k < 0 ? "deleted" : "replaced") +
         " since the last initialisation, which `run ... pre no` skips (LIGGGHTS then runs without the new fix); "
         "run once without `pre no`");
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

void ComputeDissipation::end_of_run() {
  if (run_entries_ > 0)
    warn("in this run " + std::to_string(static_cast<long>(run_entries_)) + " grain-wall contacts (the first at step " +
         std::to_string(static_cast<long>(run_first_entry_)) + ") formed with the grain's centre outside a fix "
         "wall/gran/region's region a step before: grains crossed the wall's surface from the region's outside, "
         "where LAMMPS' region walls do not act, and the wall's force started at an overlap of up to a radius. The "
         "stored energy those contacts started with, " + std::to_string(run_entry_energy_) + ", is "
         "work of no force: it is in wg_entry_power, an input of the energy balance like wg_power_in (are grains "
         "left outside the walls, e.g. inserted or not deleted there?)");
  if (run_samples_ > 0 && run_empty_samples_ == run_samples_) {
    warn("group '" + std::string(group->names[igroup]) + "' had no grains in any of the " +
         std::to_string(static_cast<long>(run_samples_)) + " samples of this run: its columns hold no measurement "
         "of it (NaN, or the earlier runs' statistics)");
    return;
  }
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
  double* full = full_vector_.data();
  stats_.vector(full);
  // the same value on every rank (scripts may branch on it): the slowest rank's share
  const double elapsed = first_sample_wall_ >= 0 ? MPI_Wtime() - first_sample_wall_ : 0.0;
  const double share = elapsed > 0 ? sample_time_ / elapsed : 0.0;
  MPI_Allreduce(&share, &full[friction::diss::vector_layout().extra_at[friction::diss::kTimeShare]], 1, MPI_DOUBLE,
                MPI_MAX, world);
  ledger_fill(full);
  for (int k = 0; k < size_vector; ++k) vector[k] = full[vector_at_.empty() ? k : vector_at_[k]];
}

void ComputeDissipation::compute_array() {
  invoked_array = update->ntimestep;
  stats_.profile.columns(array, profile_at_);
}

void ComputeDissipation::print_output_map() {
  if (map_printed_) return;
  map_printed_ = true;
  if (comm->me != 0) return;
  const std::string c = "c_" + std::string(id);
  std::string text = "compute dissipation " + std::string(id) + ": vector of " + std::to_string(size_vector) +
                     " values" + (vector_at_.empty() ? " (the full layout, docs/compute-dissipation.md)" : " (keyword values)") +
                     ":\n" + friction::diss::vector_layout().layout.map_text(c, vector_at_);
  if (array_flag)
    text += "compute dissipation " + std::string(id) + ": array of " + std::to_string(size_array_rows) +
            " bins x " + std::to_string(size_array_cols) + " columns:\n" +
            friction::profile_layout().map_text(c + "[bin]", profile_at_);
  if (books_rates()) {  // dissipation/atom, dissipation/local
    const bool per_atom = output_ == friction::DissipationOutput::kAtom;
    const friction::OutputLayout rows(per_atom ? friction::rate_keys() : friction::local_keys());
    text += "compute " + std::string(style) + " " + std::string(id) + ": " +
            (per_atom ? "per-atom array of " : "local array (a row per contact) of ") + std::to_string(rows.size()) +
            " columns, at its sample steps only (docs/compute-dissipation-atom.md):\n" + rows.map_text(c, {});
  }
  if (screen) std::fputs(text.c_str(), screen);
  if (logfile) std::fputs(text.c_str(), logfile);
}

// The record: the statistics, then (keyword ledger) the ledger's values
// followed by their count and kLedgerRecordMagic; records without it (written
// before the ledger, or without the keyword) hold the statistics only.
namespace {
constexpr double kLedgerRecordMagic = -2.0261223e21;  // never a statistic's last value
}

std::vector<double> ComputeDissipation::statistics() const {
  std::vector<double> out = stats_.to_array();
  if (args_.ledger) {
    const std::vector<double> l = ledger_to_array();
    out.insert(out.end(), l.begin(), l.end());
    out.push_back(static_cast<double>(l.size()));
    out.push_back(kLedgerRecordMagic);
  }
  return out;
}

void ComputeDissipation::restore_statistics(const double* data, int n) {
  if (n >= 2 && data[n - 1] == kLedgerRecordMagic) {
    const double nl = data[n - 2];
    if (!(nl >= 0 && nl <= n - 2 && nl == std::floor(nl)))
      fail("cannot continue the energy ledger of compute " + std::string(id) + " from the restart file: its record is "
           "corrupt; give this compute another ID to start anew");
    const int m = static_cast<int>(nl);
    if (args_.ledger) ledger_from_array(data + n - 2 - m, m);
    n -= m + 2;
  } else if (args_.ledger && stats_.samples() == 0 && n > 0) {
    warn("keyword 'ledger': the restart file holds no ledger of compute " + std::string(id) +
         " (written without keyword ledger): the ledger starts anew");
  }
  const std::string why = stats_.from_array(data, n);
  if (!why.empty())
    fail("cannot continue the running statistics of compute " + std::string(id) + " from the restart file: " + why +
         "; give this compute another ID to start new statistics");
}
