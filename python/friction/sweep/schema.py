"""The sweep table's columns, in order: an API (tests/liggghts/test_sweep.py
checks it; docs/sweeps.md, "Table", describes it). Never reorder or rename."""
from .. import columns
from ..stats import BALANCES

COMPUTE_MEANS = columns.DISS_MEANS  # the compute's columns (src/core/dissipation_columns.def)
COMPUTE_EXTRAS = [k for k in columns.DISS_EXTRAS if k not in ("last_kinetic", "last_elastic")]
WALL = ["mu_wall", "sigma_top_over_P", "sigma_bottom_over_P", "gap", "wall_power", "gammadot_wall_fix",
        "mu_wall_top", "mu_wall_bottom", "wall_power_shear", "wall_power_piston", "piston_vy_rms", "gap_std"]
BALANCE_COLUMNS = [c for m in BALANCES for c in (m, m + "_err")] + ["wall_work", "contact_work", "d_kinetic",
                                                                     "d_elastic"]
TABLE_COLUMNS = (["dataset", "preset", "point", "I_target", "status", "steady"]
                 + [c for m in COMPUTE_MEANS for c in (m, m + "_err", m + "_std")]
                 + [c for m in COMPUTE_EXTRAS for c in (m, m + "_err")]
                 + [c for m in WALL for c in (m, m + "_err")]
                 + BALANCE_COLUMNS
                 + ["grains", "hd", "stiffness", "dtfrac", "dt", "gstar", "e_ref", "mu_p", "np", "vwall", "every",
                    "steps_per_segment", "seg_strain", "n_segments", "window_start", "window_tP", "strain_window",
                    "strain_total",
                    "wall_time", "pack_wall_time"])
