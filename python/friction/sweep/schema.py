"""The sweep table's columns, in order: an API (tests/liggghts/test_sweep.py
checks it; docs/sweeps.md, "Table", describes it). Never reorder or rename."""
from .. import columns
from ..stats import BALANCES
from .rule import COST_KEYS

COMPUTE_MEANS = columns.DISS_MEANS  # the compute's columns (src/core/dissipation_columns.def)
# (the values at the last sample are a state, not a sweep point's measurement)
# nor is the energy ledger (keyword ledger: cum_*, ledger_*, fp_*), a run's account, not in the tables
COMPUTE_EXTRAS = [k for k in columns.DISS_EXTRAS if k not in ("last_kinetic", "last_elastic", "last_cohesive_energy",
                                                              "last_wg_cohesive_energy")
                  and not k.startswith(("cum_", "ledger_", "fp_"))]
_N1, _E1 = columns._layout1_counts()
# The compute's keys the table held first (layout 1) and those appended since,
# by the change that added them; a new key goes into a new group at the end.
_MEANS_1, _EXTRAS_1 = COMPUTE_MEANS[:_N1], [k for k in columns.DISS_EXTRAS[:_E1] if k in COMPUTE_EXTRAS]
ROLLING_MEANS = ["mu_r", "gr_sum", "roll_spring_power", "rolling_limit_fraction", "roll_elastic", "wg_gr_sum",
                 "wg_roll_spring_power"]  # 2026-12-22, rolling resistance (issue 26)
COHESION_MEANS = ["cohesive_energy", "wg_cohesive_energy"]  # 2026-12-22, cohesion (issue 26)
PLASTIC_MEANS = ["mu_plastic", "gp_sum", "wg_gp_sum"]  # 2026-12-22, hooke/hysteresis (issue 26)
ROLL_DASHPOT_MEANS = ["gr_visc_sum", "wg_gr_visc_sum"]  # 2026-12-22, rolling_friction epsd, epsd3 (issue 26)
TWIST_MEANS = ["mu_twist", "gtw_sum", "gtw_visc_sum", "twist_spring_power", "wg_gtw_sum", "wg_gtw_visc_sum",
               "wg_twist_spring_power"]  # 2026-12-22, LAMMPS pair_style granular's twisting (issue 27)
JKR_MEANS = ["gjkr_sum"]  # 2026-12-22, LAMMPS pair_style granular's jkr pull-off losses (issue 27)
ENTRY_MEANS = ["wg_entry_power", "wg_gjkr_sum"]  # 2026-12-22, LAMMPS region walls entered from outside, jkr walls (issue 27)
assert COMPUTE_MEANS == (_MEANS_1 + ROLLING_MEANS + COHESION_MEANS + PLASTIC_MEANS + ROLL_DASHPOT_MEANS + TWIST_MEANS +
                         JKR_MEANS + ENTRY_MEANS) and COMPUTE_EXTRAS == _EXTRAS_1, \
    "a key was appended to src/core/dissipation_columns.def: give it a group at the end of TABLE_COLUMNS"
WALL = ["mu_wall", "sigma_top_over_P", "sigma_bottom_over_P", "gap", "wall_power", "gammadot_wall_fix",
        "mu_wall_top", "mu_wall_bottom", "wall_power_shear", "wall_power_piston", "piston_vy_rms", "gap_std"]
BALANCE_COLUMNS = [c for m in BALANCES for c in (m, m + "_err")] + ["wall_work", "contact_work", "d_kinetic",
                                                                     "d_elastic"]
TABLE_COLUMNS = (["dataset", "preset", "point", "I_target", "status", "steady"]
                 + [c for m in _MEANS_1 for c in (m, m + "_err", m + "_std")]
                 + [c for m in _EXTRAS_1 for c in (m, m + "_err")]
                 + [c for m in WALL for c in (m, m + "_err")]
                 + BALANCE_COLUMNS
                 + ["grains", "hd", "stiffness", "dtfrac", "dt", "gstar", "e_ref", "mu_p", "np", "vwall", "every",
                    "steps_per_segment", "seg_strain", "n_segments", "window_start", "window_tP", "strain_window",
                    "strain_total",
                    "wall_time", "pack_wall_time"]
                 # appended 2026-12-22: rolling resistance, its columns and the data set's model and coefficient
                 + [c for m in ROLLING_MEANS for c in (m, m + "_err", m + "_std")]
                 + ["rolling", "mu_roll"]
                 + [c for m in COHESION_MEANS for c in (m, m + "_err", m + "_std")]
                 + [c for m in PLASTIC_MEANS for c in (m, m + "_err", m + "_std")]
                 + [c for m in ROLL_DASHPOT_MEANS for c in (m, m + "_err", m + "_std")]
                 + [c for m in TWIST_MEANS for c in (m, m + "_err", m + "_std")]
                 + [c for m in JKR_MEANS for c in (m, m + "_err", m + "_std")]
                 + [c for m in ENTRY_MEANS for c in (m, m + "_err", m + "_std")]
                 # appended 2026-12-22: the point's cost in grain-steps (rule.point_cost; issue 28)
                 + list(COST_KEYS)
                 # whether the point's window met the target errors (rule.judge: the preset's rel_err of mu7,
                 # or run --target's)
                 + ["targets_met"]
                 # the engine that ran the points (tools/friction sweep --engine)
                 + ["engine"]
                 # the point whose last state segment 0 started from (--warm-start), -1: the packing
                 + ["start_point"]
                 # appended 2026-12-22: the flowing grains' size segregation across the gap
                 # (inputs/sweep_structure.lmp): its window mean, and its value at the window's end
                 # (what a warm start from this point inherits)
                 + ["segregation", "segregation_err", "segregation_end"])
