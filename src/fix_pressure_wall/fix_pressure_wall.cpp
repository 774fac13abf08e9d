#include "fix_pressure_wall/fix_pressure_wall.h"

#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "input.h"
#include "modify.h"
#include "update.h"
#include "variable.h"

#include "core/arg_error.h"
#include "style_error.h"
#include "core/columns.h"
#include "core/layer_geometry.h"
#include "core/output_layout.h"

using namespace LAMMPS_NS;

namespace {

// Output columns: src/core/pressure_wall_columns.def (0-based here, f_ID[n] is n+1).
using namespace friction::wall;
constexpr int kRestartVersion = 1;

// What init() sums over all grains: the walls' centroids and the mean density.
struct GrainTotals {
  double top_y = 0.0, bottom_y = 0.0;  // sums of y of the top and the bottom wall grains
  double mass = 0.0, volume = 0.0;     // of all grains
  static constexpr int kSize = 4;      // doubles, for the MPI reduction
};
static_assert(sizeof(GrainTotals) == GrainTotals::kSize * sizeof(double), "GrainTotals::kSize");

// How far the walls reach from their centroids (maxima over all ranks).
struct WallReach {
  double top_extent = -1e300;    // highest point of the top wall above its centroid
  double top_reach = -1e300;     // highest grain centre of the top wall above its centroid
  double bottom_reach = -1e300;  // lowest grain centre of the bottom wall below its centroid
  static constexpr int kSize = 3;
};
static_assert(sizeof(WallReach) == WallReach::kSize * sizeof(double), "WallReach::kSize");

// The fix's state in a restart file: kSize doubles in this order, the
// version first (the layout depends on it).
struct RestartRecord {
  double version, velocity, acceleration, work, last_power, have_power;
  static constexpr int kSize = 6;
};
static_assert(sizeof(RestartRecord) == RestartRecord::kSize * sizeof(double), "RestartRecord::kSize");

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

FixPressureWall::FixPressureWall(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  std::vector<std::string> tokens(arg + 3, arg + narg);
  try {
    args_ = friction::parse_pressure_wall_args(tokens);
  } catch (const friction::ArgError& e) {
    fail(e.what());
  }
  const int ib = group->find(args_.bottom_group.c_str());
  if (ib < 0) fail("keyword 'bottom': group '" + args_.bottom_group + "' does not exist");
  const int it = group->find(args_.top_group.c_str());
  if (it < 0) fail("keyword 'top': group '" + args_.top_group + "' does not exist");
  bottom_bit_ = group->bitmask[ib];
  top_bit_ = group->bitmask[it];

  if (!args_.values.empty()) {
    try {
      values_at_ = friction::pressure_wall_layout().select(args_.values, "values");
    } catch (const friction::ArgError& e) {
      fail(e.what());
    }
  }
  vector_flag = 1;
  size_vector = values_at_.empty() ? kNumColumns : static_cast<int>(values_at_.size());
  defined_at_ = update->ntimestep;
  global_freq = 1;
  extvector = 0;
  restart_global = 1;
}

int FixPressureWall::setmask() {
  return FixConst::INITIAL_INTEGRATE | FixConst::POST_FORCE | FixConst::FINAL_INTEGRATE;
}

void FixPressureWall::fail(const std::string& msg) const { friction::style_error(error, "fix pressure/wall", msg); }

int FixPressureWall::find_variable(const friction::NumberOrVariable& v, const char* keyword) const {
  if (!v.is_variable) return -1;
  std::vector<char> name(v.variable.begin(), v.variable.end());
  name.push_back('\0');
  const int ivar = input->variable->find(name.data());
  if (ivar < 0) fail(std::string("keyword '") + keyword + "': variable '" + v.variable + "' does not exist");
  if (!input->variable->equalstyle(ivar))
    fail(std::string("keyword '") + keyword + "': variable '" + v.variable + "' is not equal-style");
  return ivar;
}

double FixPressureWall::evaluate(const friction::NumberOrVariable& v, const char* keyword) const {
  if (!v.is_variable) return v.value;
  const int ivar = std::strcmp(keyword, "pressure") == 0 ? pressure_var_ : vx_var_;
  // computes the variable uses must be told to be current (LAMMPS convention);
  // only called from setup() and the time steps, never from init()
  modify->clearstep_compute();
  const double value = input->variable->compute_equal(ivar);
  modify->addstep_compute(update->ntimestep + 1);
  if (!std::isfinite(value))
    fail(std::string("keyword '") + keyword + "': variable '" + v.variable + "' is not finite");
  if (std::strcmp(keyword, "pressure") == 0 && !(value > 0.0))
    fail("keyword 'pressure': variable '" + v.variable + "' evaluated to " + format_number(value) +
         ", must be > 0");
  return value;
}

void FixPressureWall::check_other_integrators() const {
  const int walls = top_bit_ | bottom_bit_;
  for (int k = 0; k < modify->nfix; ++k) {
    const Fix* other = modify->fix[k];
    if (other == this) continue;
    // integrators, and other pressure/wall fixes (which do not set time_integrate,
    // so that LIGGGHTS does not count the fix group `all` as integrated)
    if (!other->time_integrate && std::strcmp(other->style, "pressure/wall") != 0) continue;
    int local = 0;
    for (int i = 0; i < atom->nlocal; ++i)
      if ((atom->mask[i] & walls) && (atom->mask[i] & other->groupbit)) ++local;
    int total = 0;
    MPI_Allreduce(&local, &total, 1, MPI_INT, MPI_SUM, world);
    if (total > 0)
      fail(std::to_string(total) + " wall grains (groups '" + args_.bottom_group + "', '" + args_.top_group +
           "') are also time-integrated by fix " + other->id + " (" + other->style +
           "); exclude the walls from that fix's group");
  }
}

void FixPressureWall::init() {
  if (!atom->radius || !atom->rmass) fail("needs per-atom radius and mass (atom_style granular/sphere)");
  if (domain->triclinic) fail("does not support triclinic boxes");
  if (!domain->xperiodic || !domain->zperiodic)
    fail("needs a box periodic in x and z (boundary p f p); the wall area is x*z of the box");
  if (domain->yperiodic) fail("needs a non-periodic y boundary (boundary p f p)");
  if (domain->boundary[1][0] != 1 || domain->boundary[1][1] != 1)
    fail("needs a fixed y boundary (boundary p f p): the top wall must stay inside a box that does not "
         "follow it (shrink-wrapped y is not supported)");

  const int ib = group->find(args_.bottom_group.c_str());
  const int it = group->find(args_.top_group.c_str());
  if (ib < 0) fail("keyword 'bottom': group '" + args_.bottom_group + "' no longer exists");
  if (it < 0) fail("keyword 'top': group '" + args_.top_group + "' no longer exists");
  // groups by name at every run: a group deleted and created again may have another bit
  bottom_bit_ = group->bitmask[ib];
  top_bit_ = group->bitmask[it];
  bottom_count_ = static_cast<double>(group->count(ib));
  top_count_ = static_cast<double>(group->count(it));
  if (bottom_count_ == 0) fail("keyword 'bottom': group '" + args_.bottom_group + "' has no atoms");
  if (top_count_ == 0) fail("keyword 'top': group '" + args_.top_group + "' has no atoms");

  // Overlap of the walls, their extent about their centroids, smallest grain, density.
  int local_overlap = 0;
  GrainTotals local;
  double local_min_r = 1e300;
  for (int i = 0; i < atom->nlocal; ++i) {
    const int m = atom->mask[i];
    if ((m & top_bit_) && (m & bottom_bit_)) ++local_overlap;
    if (m & top_bit_) local.top_y += atom->x[i][1];
    if (m & bottom_bit_) local.bottom_y += atom->x[i][1];
    local.mass += atom->rmass[i];
    local.volume += friction::sphere_volume(atom->radius[i]);
    if (atom->radius[i] < local_min_r) local_min_r = atom->radius[i];
  }
  int overlap = 0;
  const double totals_local[GrainTotals::kSize] = {local.top_y, local.bottom_y, local.mass, local.volume};
  double g[GrainTotals::kSize];
  MPI_Allreduce(&local_overlap, &overlap, 1, MPI_INT, MPI_SUM, world);
  MPI_Allreduce(totals_local, g, GrainTotals::kSize, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&local_min_r, &min_radius_, 1, MPI_DOUBLE, MPI_MIN, world);
  const GrainTotals totals{g[0], g[1], g[2], g[3]};
  if (overlap > 0) fail(std::to_string(overlap) + " grains belong to both the top and the bottom wall");
  top_centroid_ = totals.top_y / top_count_;
  bottom_centroid_ = totals.bottom_y / bottom_count_;
  WallReach reach_local;
  for (int i = 0; i < atom->nlocal; ++i) {
    const double y = atom->x[i][1];
    if (atom->mask[i] & top_bit_) {
      reach_local.top_extent = std::fmax(reach_local.top_extent, y + atom->radius[i] - top_centroid_);
      reach_local.top_reach = std::fmax(reach_local.top_reach, y - top_centroid_);
    } else if (atom->mask[i] & bottom_bit_) {
      reach_local.bottom_reach = std::fmax(reach_local.bottom_reach, bottom_centroid_ - y);
    }
  }
  const double reach_array[WallReach::kSize] = {reach_local.top_extent, reach_local.top_reach, reach_local.bottom_reach};
  double r[WallReach::kSize];
  MPI_Allreduce(reach_array, r, WallReach::kSize, MPI_DOUBLE, MPI_MAX, world);
  const WallReach reach{r[0], r[1], r[2]};
  top_extent_ = reach.top_extent;
  top_reach_ = reach.top_reach;
  bottom_reach_ = reach.bottom_reach;
  if (top_centroid_ <= bottom_centroid_) fail("keyword 'top': the top wall must lie above the bottom wall (in y)");

  check_other_integrators();
  pressure_var_ = find_variable(args_.pressure, "pressure");
  vx_var_ = find_variable(args_.vx, "vx");
  density_ = totals.mass / totals.volume;
  mean_diameter_ = friction::mean_diameter(totals.volume, static_cast<double>(atom->natoms));
  print_output_map();
  // LIGGGHTS neither sets up nor calls a fix defined before a `run ... pre no`:
  // the walls stood still (and its columns read 0) for those steps
  if (!initialized_ && update->ntimestep > defined_at_ && comm->me == 0)
    friction::style_warning(error, "fix pressure/wall",
                            std::string(id) + " was defined at step " + std::to_string(defined_at_) + " and missed " +
                                std::to_string(update->ntimestep - defined_at_) + " steps of a `run ... pre no` "
                                "(LIGGGHTS does not set up or call fixes defined since its last initialisation): "
                                "the walls did not move and its columns read 0 in those steps");
  initialized_ = true;
}

void FixPressureWall::setup_servo() {
  friction::ServoParams params;
  params.area = domain->xprd * domain->zprd;
  const int it = group->find(args_.top_group.c_str());
  params.mass = args_.mass ? *args_.mass : group->mass(it);
  params.damping = friction::default_servo_damping(args_.zeta, params.area, density_, pressure_);
  check_servo(params);
  servo_ = friction::PistonServo(params, servo_.state());
  if (comm->me == 0) {
    const double t_p = mean_diameter_ * std::sqrt(density_ / pressure_);
    char line[512];
    std::snprintf(line, sizeof line,
                  "fix pressure/wall: area %g, piston mass %g (%s), dashpot %g (zeta %g), "
                  "relaxation M/C = %g t_P, t_P = d sqrt(rho/P) = %g, dt = %g t_P\n",
                  params.area, params.mass, args_.mass ? "keyword mass" : "top wall grains", params.damping,
                  args_.zeta, params.damping > 0 ? params.mass / params.damping / t_p : INFINITY, t_p,
                  update->dt / t_p);
    if (screen) std::fputs(line, screen);
    if (logfile) std::fputs(line, logfile);
  }
}

void FixPressureWall::check_servo(const friction::ServoParams& p) const {
  const std::string why = friction::servo_check(p, update->dt, args_.mass ? "mass" : "zeta");
  if (!why.empty()) fail(why);
}

void FixPressureWall::set_wall_velocities() {
  const double vx = evaluate(args_.vx, "vx");
  // a wall that moves more than a tenth of the smallest radius in one step
  // steps through grains (it showed as grains passing through a thin wall)
  if (min_radius_ > 0.0 && !(std::fabs(vx) * update->dt <= 0.1 * min_radius_))
    fail("keyword 'vx': the walls move " + format_number(std::fabs(vx) * update->dt) + " per step at vx " +
         format_number(vx) + " (limit 0.1 x smallest radius = " + format_number(0.1 * min_radius_) +
         "): take a smaller vx or timestep");
  vx_top_ = vx;
  vx_bottom_ = args_.shear == friction::ShearMode::Both ? -vx : 0.0;
  pressure_ = evaluate(args_.pressure, "pressure");
}

friction::WallForceSums FixPressureWall::reduce_wall_sums() const {
  friction::WallForceSums local;
  double** f = atom->f;
  double** x = atom->x;
  // Grain centres beyond the walls' outermost centres have passed through.
  const double y_max = top_centroid_ + top_reach_, y_min = bottom_centroid_ - bottom_reach_;
  for (int i = 0; i < atom->nlocal; ++i) {
    const int m = atom->mask[i];
    if (!(m & (top_bit_ | bottom_bit_))) {
      if (x[i][1] > y_max || x[i][1] < y_min) local.escaped += 1.0;
    } else if (m & top_bit_) {
      for (int k = 0; k < 3; ++k) local.top_force[k] += f[i][k];
      local.top_y += x[i][1];
    } else if (m & bottom_bit_) {
      for (int k = 0; k < 3; ++k) local.bottom_force[k] += f[i][k];
      local.bottom_y += x[i][1];
    }
  }
  double l[friction::WallForceSums::kSize], g[friction::WallForceSums::kSize];
  local.to_array(l);
  MPI_Allreduce(l, g, friction::WallForceSums::kSize, MPI_DOUBLE, MPI_SUM, world);
  return friction::WallForceSums::from_array(g);
}

void FixPressureWall::setup(int) {
  // `run N pre no` sets fixes up without initialising them: a wall fix defined
  // (or replaced) since the last full set-up has no walls yet
  if (!initialized_)
    fail("was not initialised: `run ... pre no` right after the fix was defined or replaced skips the "
         "initialisation it needs (its wall groups, grain counts, centroids); run once without `pre no`");
  set_wall_velocities();
  setup_servo();
  sums_ = reduce_wall_sums();
  // Acceleration from the setup force pass, velocity unchanged (dt = 0).
  servo_.kick(0.0, sums_.top_force[1], pressure_);
  apply_velocities();
  measure(false);
}

void FixPressureWall::apply_velocities() {
  const double vy = servo_.velocity();
  for (int i = 0; i < atom->nlocal; ++i) {
    const int m = atom->mask[i];
    if (!(m & (top_bit_ | bottom_bit_))) continue;
    const bool top = m & top_bit_;
    atom->v[i][0] = top ? vx_top_ : vx_bottom_;
    atom->v[i][1] = top ? vy : 0.0;
    atom->v[i][2] = 0.0;
    atom->omega[i][0] = atom->omega[i][1] = atom->omega[i][2] = 0.0;
  }
}

void FixPressureWall::initial_integrate(int) {
  set_wall_velocities();
  const double dt = update->dt;
  const double dy = servo_.drift(dt);
  if (!(std::fabs(dy) < 0.1 * min_radius_))
    fail("servo wall moved " + format_number(dy) + " in one step (limit 0.1 x smallest radius = " +
         format_number(0.1 * min_radius_) + "): numerical blow-up; reduce the timestep or check the pressure");
  const double dx_top = vx_top_ * dt, dx_bottom = vx_bottom_ * dt;
  double** x = atom->x;
  for (int i = 0; i < atom->nlocal; ++i) {
    const int m = atom->mask[i];
    if (m & top_bit_) {
      x[i][0] += dx_top;
      x[i][1] += dy;
    } else if (m & bottom_bit_) {
      x[i][0] += dx_bottom;
    }
  }
  apply_velocities();
}

void FixPressureWall::post_force(int) {
  sums_ = reduce_wall_sums();
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(sums_.top_force[k]) || !std::isfinite(sums_.bottom_force[k]))
      fail("non-finite force on the walls at step " + std::to_string(update->ntimestep) +
           ": numerical blow-up; reduce the timestep");
  // the area follows the box (fix deform in x or z), the dashpot the area and
  // the target pressure (a variable may change it)
  servo_.set_area(domain->xprd * domain->zprd);
  servo_.set_damping(friction::default_servo_damping(args_.zeta, servo_.params().area, density_, pressure_));
  check_servo(servo_.params());  // the pressure (a variable) and the area may have changed the dashpot
  servo_.kick(update->dt, sums_.top_force[1], pressure_);
}

void FixPressureWall::final_integrate() {
  apply_velocities();
  measure(true);
}

void FixPressureWall::measure(bool accumulate) {
  const friction::WallMotion motion{vx_top_, vx_bottom_, servo_.velocity()};
  work_.add(friction::wall_power(sums_, motion), update->dt, accumulate);
  friction::pressure_wall_columns(sums_, top_count_, bottom_count_, motion, servo_.params().area, pressure_, work_,
                                  out_, &top_centroid_, &bottom_centroid_);
  const double gap = out_[kGap];
  const friction::WallForceSums& s = sums_;
  if (top_centroid_ + top_extent_ > domain->boxhi[1])
    fail("the top wall reached the upper y boundary of the box at step " + std::to_string(update->ntimestep) +
         " (the grains dilated or the pressure is too low): enlarge the box in y");
  if (!(gap > 0.0)) fail("the top wall passed below the bottom wall: numerical blow-up");
  if (s.escaped > 0)
    fail(format_number(s.escaped) + " grains passed through a wall (centre above the top wall's highest grain or below "
         "the bottom wall's lowest) at step " + std::to_string(update->ntimestep) +
         ": the walls are too thin or porous; take thicker wall layers");
}

double FixPressureWall::compute_vector(int n) { return out_[values_at_.empty() ? n : values_at_[n]]; }

void FixPressureWall::print_output_map() {
  if (map_printed_) return;
  map_printed_ = true;
  if (comm->me != 0) return;
  const std::string text = "fix pressure/wall " + std::string(id) + ": vector of " + std::to_string(size_vector) +
                           " values" + (values_at_.empty() ? " (the full layout, docs/fix-pressure-wall.md)" : " (keyword values)") +
                           ":\n" + friction::pressure_wall_layout().map_text("f_" + std::string(id), values_at_);
  if (screen) std::fputs(text.c_str(), screen);
  if (logfile) std::fputs(text.c_str(), logfile);
}

void FixPressureWall::write_restart(FILE* fp) {
  const friction::ServoState& st = servo_.state();
  const RestartRecord rec{static_cast<double>(kRestartVersion), st.velocity, st.acceleration, work_.work,
                          work_.last_power, work_.have_power ? 1.0 : 0.0};
  const double list[RestartRecord::kSize] = {rec.version, rec.velocity, rec.acceleration, rec.work, rec.last_power,
                                     rec.have_power};
  if (comm->me == 0) {
    int size = sizeof(list);
    std::fwrite(&size, sizeof(int), 1, fp);
    std::fwrite(list, sizeof(double), RestartRecord::kSize, fp);
  }
}

void FixPressureWall::restart(char* buf) {
  double list[RestartRecord::kSize];
  std::memcpy(list, buf, sizeof(double));  // the version first: the layout depends on it
  if (static_cast<int>(list[0]) != kRestartVersion)
    fail("restart file holds state of an unknown version " + format_number(list[0]));
  std::memcpy(list, buf, sizeof(list));
  const RestartRecord rec{list[0], list[1], list[2], list[3], list[4], list[5]};
  friction::ServoState st;
  st.velocity = rec.velocity;
  st.acceleration = rec.acceleration;
  servo_.set_state(st);
  work_.work = rec.work;
  work_.last_power = rec.last_power;
  work_.have_power = rec.have_power != 0.0;
}

void* FixPressureWall::extract(const char* name, int& dim) {
  dim = 0;
  if (std::strcmp(name, "top_groupbit") == 0) return &top_bit_;
  if (std::strcmp(name, "bottom_groupbit") == 0) return &bottom_bit_;
  if (std::strcmp(name, "columns") == 0) {  // the full layout, whatever keyword values publishes
    dim = 1;
    return out_;
  }
  return nullptr;
}
