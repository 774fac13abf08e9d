// compute dissipation: per-contact dissipation rates and the friction
// decomposition of Hurley & Andrade (2015), Eqs. 6-9, in the run, with the
// kinetic stress and (keyword `profile`) a profile across the layer.
//
//   compute ID group-ID dissipation [wall FIX_ID] [start N] [every N] [profile N]
//                                   [tangential_damping on|off] [limitForce on|off]
//
// group-ID is the flowing layer. On sample steps (start, start+every, ...) an
// internal fix (style dissipation/sampler, created by this compute) calls
// sample_forces() from post_force, in the exact state of that step's force
// pass (x(t+dt), v(t+dt/2), tangential history just updated): every contact
// with at least one grain of the group is visited once, whatever the rank
// count, and re-evaluated with the pair style's law (src/core/contact_law.h).
// At end_of_step it calls finish_sample(): rates from those forces and the
// full-step velocities, the kinetic stress, reductions, the columns
// (src/core/dissipation_sample.h), running statistics. Steps that are not
// sampled cost two integer tests. Columns: src/core/*_columns.def.
//
// Files: compute_dissipation.cpp (the style: arguments, checks, output,
// restart data), dissipation_sample_pass.cpp (the sample), dissipation_timestep.cpp
// (the time-step advice).
#pragma once

#include <string>
#include <vector>

#include "compute.h"
#include "core/contact_power.h"
#include "core/dissipation_args.h"
#include "core/dissipation_sample.h"
#include "core/dissipation_statistics.h"
#include "core/contact_law.h"

namespace LAMMPS_NS {

class ComputeDissipation : public Compute {
 public:
  ComputeDissipation(class LAMMPS* lmp, int& iarg, int narg, char** arg);
  ~ComputeDissipation() override;
  void init() override;
  void compute_vector() override;
  void compute_array() override;

  // Called by the sampler fix: the contact forces in post_force, the rates
  // (with full-step velocities) and the rest of the sample in end_of_step.
  bool is_sample_step(bigint step) const;
  // Prints the recommended dt; WARNING if coarse, ERROR if unstable. False (nothing
  // done) while the wall fix has not set up yet.
  bool check_timestep();
  void sample_forces();
  void finish_sample();
  void end_of_run();  // the sampler's post_run: WARNINGs about a run with no sample or an untouched wall
  // Running statistics as a flat array, for the sampler fix's restart data.
  std::vector<double> statistics() const;
  void restore_statistics(const double* data, int n);  // ERROR if they do not fit this compute

 private:
  [[noreturn]] void fail(const std::string& msg) const;
  void warn(const std::string& msg) const;
  std::string group_name_of(int igroup_index) const;
  double gravity_magnitude() const;  // |g| of the fix gravity styles (0 if none) [length/time^2]
  void check_group_without_walls() const;
  void read_law();             // the pair style's models; ERROR naming an unsupported one
  // The law's coefficients per type pair, (i-1)*ntypes + (j-1); ERROR naming a missing property.
  std::vector<friction::ContactLaw> contact_params(const friction::ContactLaw& law);
  // ---- fix wall/gran walls (dissipation_wall_pass.cpp)
  void find_gran_walls();  // init: the walls whose contacts count; a WARNING naming each one that cannot
  void save_half_step();   // post_force: the velocities the walls' force pass saw
  void gather_gran_walls(friction::GranWallSums& out) const;  // end of step: this rank's wall contacts
  class Fix* find_wall_fix() const;
  void gather_grains(friction::SampleInput& in) const;  // stage 1, the grain pass
  void gather_second_stage(const friction::SampleGeometry& g, std::vector<double>& buf) const;

  friction::DissipationArgs args_;
  std::string sampler_id_;
  class PairGran* pair_ = nullptr;
  class Fix* wall_ = nullptr;  // the `wall` fix pressure/wall, set in init()
  int wall_top_bit_ = 0, wall_bottom_bit_ = 0;  // `wall`'s groups or `wall_groups`, 0 without walls
  int find_wall_group(const std::string& name) const;  // bitmask; ERROR if missing or empty
  int ntypes_ = 0;
  std::vector<friction::ContactLaw> params_;  // per type pair, (i-1)*ntypes + (j-1)
  friction::ContactLaw law_;    // the pair style's models (read_law), coefficients unset
  bool shear_history_ = true;   // tangential history: read the stored shear
  friction::ContactKernel kernel_ = nullptr;  // the force pass of law_'s models (read_law)
  double elastic_factor_ = 0.4;              // U = factor F_el deltan for law_ (read_law)

  // A fix wall/gran wall whose contacts are counted, with its own law.
  struct GranMesh {
    class FixMeshSurface* mesh;
    int wall_type;  // its atom type (LIGGGHTS' atomTypeWall): the type pair's coefficients
  };
  struct GranWall {
    class FixWallGran* fix;
    friction::WallContactKernel kernel;
    std::vector<friction::ContactLaw> params;  // per type pair, as params_
    double elastic_factor;
    int history_offset;                        // of the shear in the contact's history; -1: no_history
    class FixPropertyAtom* primitive_history;  // primitive wall with history: its per-atom history
    std::vector<GranMesh> meshes;              // mesh wall: its meshes; primitive: none
  };
  std::vector<GranWall> gran_walls_;
  std::vector<std::string> warned_walls_;  // fixes named in a WARNING already
  std::vector<double> half_step_;          // v, omega of the local grains in the force pass, 6 per grain
  // "" if the protected state of a primitive wall this pass reads (its `shear`
  // motion) is laid out as in the headers; else why not
  std::string check_primitive_wall_state(class FixWallGran* wall) const;
  void gather_primitive_wall(const GranWall& w, friction::GranWallSums& out) const;
  void gather_mesh_wall(const GranWall& w, friction::GranWallSums& out) const;

  struct StoredContact {
    int i, j;  // local / ghost indices, valid until the end of the step
    friction::ContactForces forces;
    double delta[3];  // branch vector x_i - x_j [length]
    double f[3];      // total contact force on i [force]
  };
  std::vector<StoredContact> stored_;  // contacts of the pending sample
  friction::SampleInput force_pass_;   // this rank's part of stage 1 from the force pass
  // buffers of the sample, kept between samples (no allocation per sample)
  mutable std::vector<friction::MomentumSums> kin_all_, kin_edge_, prof_mom_;
  std::vector<double> stage2_local_, stage2_global_;
  bool pending_ = false;

  friction::DissipationStatistics stats_;
  double run_samples_ = 0, run_top_touched_ = 0, run_bottom_touched_ = 0;  // this run's samples
  double run_phi_sum_ = 0;
  friction::LayerSpec layer_;  // where the layer comes from (init)
  std::string walls_name_;     // "fix X" or "groups 'a', 'b'", for messages
  double sample_time_ = 0.0;          // wall time spent in the sample [s]
  double first_sample_wall_ = -1.0;   // MPI_Wtime() at the first sample
};

}  // namespace LAMMPS_NS
