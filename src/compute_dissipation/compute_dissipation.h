// compute dissipation: per-contact dissipation rates and the friction
// decomposition of Hurley & Andrade (2015), Eqs. 6-9, in the run, with the
// kinetic stress and (keyword `profile`) a profile across the layer.
//
//   compute ID group-ID dissipation [wall FIX_ID] [start N] [every N] [profile N]
//                                   [tangential_damping on|off] [limitForce on|off]
//                                   [values KEY ...] [profile_values KEY ...] (core/dissipation_args.h)
//
// group-ID is the flowing layer. On sample steps (start, start+every, ...) an
// internal fix (style dissipation/sampler, created by this compute) calls
// sample_forces() from post_force, in the exact state of that step's force
// pass (x(t+dt), v(t+dt/2), tangential history just updated): every contact
// with at least one grain of the group is visited once, whatever the rank
// count, and re-evaluated with the engine's contact law (LIGGGHTS: the pair
// style's, src/core/contact_law.h; LAMMPS: src/core/lammps_gran_classic.h).
// At end_of_step it calls finish_sample(): rates from those forces and the
// full-step velocities, the kinetic stress, reductions, the columns
// (src/core/dissipation_sample.h), running statistics. Steps that are not
// sampled cost two integer tests. Columns: src/core/*_columns.def.
//
// This class uses only the API LIGGGHTS 3.8 and LAMMPS share and is compiled
// once per engine. What differs (the pair style, its contact law and loop,
// the fix wall/gran walls, gravity) is the engine's DissipationSeam
// (engine_seam.h), which the engine's registration file gives the compute;
// the Compute constructor's argument conventions are the two overloads of
// engine_construct() below.
//
// Files: compute_dissipation.cpp (the style: arguments, checks, output,
// restart data), dissipation_sample_pass.cpp (the sample), dissipation_timestep.cpp
// (the time-step advice).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "compute.h"
#include "core/contact_law.h"
#include "core/contact_power.h"
#include "core/contact_rates_split.h"
#include "core/dissipation_args.h"
#include "core/dissipation_sample.h"
#include "core/dissipation_statistics.h"
#include "core/restitution.h"
#include "core/sample_sums.h"
#include "compute_dissipation/engine_seam.h"

namespace LAMMPS_NS {

// A contact of the pending sample (from the force pass to the end of the
// step; tests compare their forces with the engine's).
struct StoredContact {
  int i, j;  // local / ghost indices, valid until the end of the step
  friction::ContactForces forces;
  double delta[3];  // branch vector x_i - x_j [length]
  double f[3];      // total contact force on i [force]
};

// What the force pass gives the sample, filled by the seam's contact loop
// (contact_loop.h) through record(): one rank's sums and stored contacts. A
// local of sample_forces() (stores through the compute's members could alias
// x, v and force reloads in the loop).
class ContactRecorder {
 public:
  // mirrors (or nullptr): where the copies of a pair that another rank keeps go
  // (newton off; dissipation/atom books the local grain's share from them)
  ContactRecorder(std::vector<StoredContact>& stored, int groupbit, int top_bit, int bottom_bit,
                  std::vector<StoredContact>* mirrors = nullptr)
      : stored_(stored), mirrors_(mirrors), groupbit(groupbit), top_bit_(top_bit), bottom_bit_(bottom_bit) {}
  bool keeps_mirrors() const { return mirrors_ != nullptr; }
  // i local, j the ghost of a grain whose rank keeps the pair; not in any sum
  void record_mirror(int i, int j, const friction::ContactForces& forces) {
    mirrors_->push_back(StoredContact{i, j, forces, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}});
  }
  double n_contacts = 0.0, n_sliding = 0.0, elastic = 0.0;  // elastic: sum F_n^el deltan
  double n_roll_limit = 0.0, roll_elastic = 0.0;  // rolling torques at their limit; their springs' energy
  double cohesive = 0.0;  // the cohesion's potential energy (<= 0)
  double hysteresis = 0.0;  // hooke/hysteresis's stored energy (its elastic factor is 0)
  double wall_y[2] = {0.0, 0.0}, wall_vx[2] = {0.0, 0.0}, wall_n[2] = {0.0, 0.0};  // top, bottom
  // One contact of the force pass: i local, j local or ghost; in_i, in_j: in the group.
  void record(int i, int j, bool in_i, bool in_j, const friction::ContactForcePass& c,
              const friction::ContactForces& forces, const double delta[3], double** x, double** v, const int* mask) {
    n_contacts += 1.0;
    n_sliding += c.sliding ? 1.0 : 0.0;
    StoredContact s{i, j, forces, {delta[0], delta[1], delta[2]}, {0.0, 0.0, 0.0}};
    friction::total_force(c, s.f);
    stored_.push_back(s);
    cohesive += c.cohesion_energy;
    hysteresis += c.hysteresis_energy;
    elastic += c.fn_elastic * c.deltan;  // times the law's elastic factor in sample_forces()
    n_roll_limit += c.roll.at_limit ? 1.0 : 0.0;
    roll_elastic += friction::rolling_spring_energy(c.roll);
    if (in_i != in_j) {
      const int w = in_i ? j : i;  // the partner outside the group
      const int side = (mask[w] & top_bit_) ? 0 : (mask[w] & bottom_bit_) ? 1 : -1;
      if (side >= 0) {  // a wall contact: where the wall meets the layer (each counts once)
        wall_y[side] += x[w][1];
        wall_vx[side] += v[w][0];
        wall_n[side] += 1.0;
      }
    }
  }

 private:
  std::vector<StoredContact>& stored_;
  std::vector<StoredContact>* mirrors_;

 public:
  const int groupbit;  // the compute's group

 private:
  const int top_bit_, bottom_bit_;  // the walls' groups (0 without)
};

// Registered as three styles (src/register_styles.cpp,
// src/lammps/register_styles_lammps.cpp), the output chosen by the style
// name (friction::output_of_style): `dissipation` the global vector (and
// profile array); `dissipation/atom` also a per-atom array, each grain's
// current rates by mechanism at a sample step; `dissipation/local` also a
// local array, one row per contact (dissipation_rates_output.cpp).
class ComputeDissipation : public Compute, private friction::WallContactSink {
 public:
  // The engine's Compute constructor arguments (LIGGGHTS 3.8: lmp, iarg, narg,
  // arg; LAMMPS: lmp, narg, arg), passed on to its Compute and to the
  // engine_construct() of that convention; `seam` is the engine's.
  template <typename... EngineArgs>
  ComputeDissipation(std::unique_ptr<DissipationSeam> seam, class LAMMPS* lmp, EngineArgs&&... args)
      : Compute(lmp, args...), seam_(std::move(seam)) {
    engine_construct(args...);
  }
  ~ComputeDissipation() override;
  void init() override;
  // Called at every run's set-up, also by `run N pre no`, which skips init()
  // (and does not set up fixes defined since): ERROR if init() has not run
  // since the compute was defined or its `wall` fix was replaced.
  void setup() override;
  void compute_vector() override;
  void compute_array() override;
  // dissipation/atom, dissipation/local: the values of this step's sample;
  // ERROR at a step that was not sampled (dissipation_rates_output.cpp)
  void compute_peratom() override;
  void compute_local() override;
  // dissipation/atom: the shares booked on ghost atoms go to their owners
  int pack_reverse_comm(int n, int first, double* buf) override;
  void unpack_reverse_comm(int n, int* list, double* buf) override;

  // Called by the sampler fix: the contact forces in post_force, the rates
  // (with full-step velocities) and the rest of the sample in end_of_step.
  bool is_sample_step(bigint step) const;
  // Prints the recommended dt; WARNING if coarse or unstable (ERROR with
  // timestep_check error). False (nothing done) while the wall fix has not set up yet.
  bool check_timestep();
  void sample_forces();
  // Events between samples (DissipationSeam::tracks_events): called by the
  // sampler at every step, in pre_force and post_force (before sample_forces).
  bool tracks_events() const { return seam_->tracks_events(); }
  void events_before_force() { seam_->before_force(); }
  void events_after_force();
  void wall_events_after_step();  // the sampler's end_of_step, before finish_sample
  void finish_sample();

  void end_of_run();  // the sampler's post_run: WARNINGs about a run with no sample or an untouched wall
  using StoredContact = LAMMPS_NS::StoredContact;
  const std::vector<StoredContact>& stored_contacts() const { return stored_; }
  // Running statistics as a flat array, for the sampler fix's restart data.
  std::vector<double> statistics() const;
  void restore_statistics(const double* data, int n);  // ERROR if they do not fit this compute

  // ---- keyword ledger, the every-step energy ledger (dissipation_ledger.cpp):
  // the engine books each force pass's powers (LIGGGHTS: the package's wrapper
  // contact models); the sampler fix hands them over at every step
  bool ledger_on() const { return args_.ledger; }
  void ledger_setup();        // the sampler's setup: the set-up pass's elastic energy; the start if due
  void ledger_after_force();  // the sampler's post_force, every step: the pass's powers times dt
  void ledger_end_of_step();  // the sampler's end_of_step: the start, if due at this step's end

 private:
  // ---- the engines' Compute constructor conventions
  // LIGGGHTS 3.8: the style's arguments start at iarg (advanced past them);
  // its computes can be updated at the end of a run (readable between runs:
  // print, variables), a member only LIGGGHTS' Compute has (a template, so
  // that only LIGGGHTS' build instantiates it)
  template <class Self = ComputeDissipation>
  void engine_construct(int& iarg, int narg, char** arg) {
    const std::vector<std::string> tokens(arg + iarg, arg + narg);
    iarg = narg;
    static_cast<Self*>(this)->update_on_run_end_ = true;
    construct(tokens, friction::DissipationEngine::kLiggghts);
  }
  // LAMMPS: the style's arguments are arg[3..]
  void engine_construct(int narg, char** arg) {
    construct(std::vector<std::string>(arg + 3, arg + narg), friction::DissipationEngine::kLammps);
  }

  std::unique_ptr<DissipationSeam> seam_;
  // ---- dissipation/atom, dissipation/local (dissipation_rates_output.cpp)
  friction::DissipationOutput output_ = friction::DissipationOutput::kGlobal;
  bool books_rates() const { return output_ != friction::DissipationOutput::kGlobal; }
  void construct_rates_output();  // the flags and sizes of the style's output
  void destroy_rates_output();
  // at the end of a sample step: begin_rates() zeroes the rows, the walls'
  // contacts arrive through wall_contact() (the seam's wall pass), then
  // finish_rates() books the pair contacts, sends the ghosts' shares to their
  // owners and marks the values as this step's
  void begin_rates();
  void wall_contact(int grain, const friction::ContactRates& r) override;
  void finish_rates();
  void require_current_rates(const char* what) const;  // ERROR unless this step's sample made them
  bigint rates_step_ = -1;  // the step of the published rates (-1: none; reset at every run's setup)
  int nmax_rates_ = 0;       // rows of array_atom
  std::vector<double> rows_;  // dissipation/local: the rows of the sample, rate::kLocalColumns each
  int maxrows_ = 0;           // rows of array_local
  double event_loss_ = 0.0;  // this rank's energy lost in events since the last sample [energy]
  long event_steps_ = 0;     // the steps they were gathered over
  double wall_event_loss_ = 0.0;  // the same for the walls' events (walls_after_step) [energy]
  double wall_entries_ = 0.0, wall_entry_energy_ = 0.0;  // [-], [energy]
  double sample_event_time_ = 0.0;  // the time the walls' events of this sample were gathered over [time]
  long wall_event_steps_ = 0;
  DissipationSeam::Messages messages() const;  // fail() and warn() for the seam

  void construct(const std::vector<std::string>& tokens, friction::DissipationEngine engine);  // the style's arguments
  [[noreturn]] void fail(const std::string& msg) const;
  friction::DissipationArgs args_;
  DissipationSeam::Law law_;  // from the seam's init_contact_law()
  void warn(const std::string& msg) const;
  std::string group_name_of(int igroup_index) const;
  double gravity_magnitude() const;  // |g| of the fix gravity styles (0 if none) [length/time^2]
  void check_group_without_walls() const;
  void check_group();  // the checks of the group's grains (at init, or at the first sample with grains)
  bool group_checked_ = false;
  class Fix* find_wall_fix() const;
  void gather_grains(friction::SampleInput& in) const;  // stage 1, the grain pass
  void gather_second_stage(friction::SecondStageSums& sums) const;  // stage 2, contacts and grains
  void check_finite(const std::vector<double>& sums, const char* what) const;  // ERROR on a blow-up
  // keyword check_forces (dissipation_force_check.cpp): the engine's forces of
  // the first sample of a run (post_force), then their comparison (end of step)
  void save_engine_forces();
  void check_forces();
  std::vector<double> engine_forces_;  // force and torque, 6 per local grain
  bool run_checked_ = false, check_pending_ = false;

  std::string sampler_id_;
  class Fix* wall_ = nullptr;  // the `wall` fix pressure/wall, set in init()
  const double* wall_columns_ = nullptr;  // its every column (its extract "columns"), read by key
  double wall_column(int key) const { return wall_columns_[key]; }
  int wall_top_bit_ = 0, wall_bottom_bit_ = 0;  // `wall`'s groups or `wall_groups`, 0 without walls
  int find_wall_group(const std::string& name) const;  // bitmask; ERROR if missing or empty

  std::vector<StoredContact> stored_;  // contacts of the pending sample
  // dissipation/atom with newton off: this rank's copies of the pairs another
  // rank keeps (their local grain's share is booked here)
  std::vector<StoredContact> mirrored_;
  friction::SampleInput force_pass_;   // this rank's part of stage 1 from the force pass
  // reduction buffers of the sample, kept between samples
  std::vector<double> stage1_local_, stage1_global_, stage2_local_, stage2_global_;
  bool pending_ = false;

  friction::DissipationStatistics stats_;
  // ---- the energy ledger (keyword ledger; dissipation_ledger.cpp). Sums are
  // this rank's (the cumulative ones: this rank's share, restored on rank 0)
  // unless marked global.
  struct LedgerAccount {
    bool begun = false, start_due = false;  // started (global); starting at this step's end
    double start_step = -1.0, steps = 0.0;  // global
    double cum[5] = {0.0, 0.0, 0.0, 0.0, 0.0};  // gn, gamma_t, gs_act, gs_paper, stick [energy]
    double gravity = 0.0;                        // work of the fix gravity styles [energy]
    double rates[5] = {0.0, 0.0, 0.0, 0.0, 0.0};  // the last real pass's powers, as cum [energy/time]
    double elastic = 0.0;                         // the last pass's elastic energy [energy]
    double kinetic0 = 0.0, elastic0 = 0.0;        // global, at the start [energy]
    double fp[4] = {0.0, 0.0, 0.0, 0.0};  // global: the last sample's gn, gamma_t, gs_act, stick with v(t+dt/2)
  };
  LedgerAccount ledger_;
  double ledger_fp_local_[4] = {0.0, 0.0, 0.0, 0.0};  // this rank's part of fp at a sample
  std::vector<std::pair<class Fix*, int>> ledger_gravity_;  // the fix gravity styles and their group bits
  void ledger_init();
  void ledger_start();          // the baseline (collective)
  double kinetic_all() const;   // kinetic energy of all grains (collective)
  void ledger_fill(double* full) const;  // its columns into the full vector (collective)
  void ledger_sample_check();   // sample_forces(): fp with the force pass's velocities
  std::vector<double> ledger_to_array() const;  // for restart data (collective)
  void ledger_from_array(const double* data, int n);
  // published outputs: positions in the full layouts of keyword values /
  // profile_values (output_layout.h); empty: the full layout
  std::vector<int> vector_at_, profile_at_;
  std::vector<double> full_vector_;  // the full vector, from which `vector` is selected
  bool map_printed_ = false;
  bool initialized_ = false;
  bigint defined_at_ = 0;  // the step the compute was defined at
  // ERROR if the `wall` fix was deleted or replaced since init(): `run N pre
  // no` skips init, and the stored fix would be a freed one (checked at setup
  // and at every sample)
  void check_wall_current() const;
  void print_output_map();  // the key of each c_ID[n] in the log, at the first init
  double run_samples_ = 0, run_top_touched_ = 0, run_bottom_touched_ = 0;  // this run's samples
  double run_phi_sum_ = 0;
  double run_empty_samples_ = 0;  // samples of this run with no grain in the group
  // this run's wall contacts formed inside the wall (GranWallSums::n_entries), their stored energy at
  // formation [energy], the step of the first
  double run_entries_ = 0, run_entry_energy_ = 0;
  bigint run_first_entry_ = -1;
  friction::LayerSpec layer_;  // where the layer comes from (init)
  std::string walls_name_;     // "fix X" or "groups 'a', 'b'", for messages
  double sample_time_ = 0.0;          // wall time spent in the sample [s]
  double first_sample_wall_ = -1.0;   // MPI_Wtime() at the first sample
};

}  // namespace LAMMPS_NS
