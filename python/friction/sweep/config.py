"""Data sets and presets of the shear sweeps (friction.sweep).

A data set fixes the grains (restitution, friction) and the inertial numbers;
a preset fixes the cell and numerics (grain count, stiffness, time step,
segment strain and the averaging rule). A sweep is one data set at one preset.
"""
import math

from ..scene import SCENE

# Restitution is set at the pressure velocity scale v_ref = sqrt(P/rho), the
# typical relative speed of grains in dense flow; gamma_n follows from the
# restitution tool (friction-restitution --e E --v-ref v_ref) for each preset's
# stiffness and time step, so e(v_ref) is the same at every preset.
DATASETS = {
    # DS1: the paper's primary set, lower restitution, 26 points over I = 1e-3 .. 1
    "ds1": dict(e_ref=0.5, mu_p=0.3, I=[10 ** (-3 + 3 * k / 25) for k in range(26)]),
    # DS2: higher restitution, same grains otherwise, 18 points
    "ds2": dict(e_ref=0.9, mu_p=0.3, I=[10 ** (-3 + 3 * k / 17) for k in range(18)]),
    # DS3: DS1's grains with rolling resistance (epsd2, mu_r 0.1), 14 points over I = 1e-3 .. 0.5 (issue 26)
    "ds3": dict(e_ref=0.5, mu_p=0.3, rolling="epsd2", mu_roll=0.1, I=[10 ** (-3 + 2.7 * k / 13) for k in range(14)]),
    # a 3-point set for the CI end-to-end test
    "tiny": dict(e_ref=0.5, mu_p=0.3, I=[0.05, 0.15, 0.4]),
}

# Segment rule (all presets): a point is sheared in segments of `seg_strain`;
# each segment is one LIGGGHTS run from the previous segment's restart file;
# its block average is recovered from the compute's cumulative values
# (friction.stats.decumulate). See friction.stats
# (steady_window) for how the steady window is chosen from the blocks:
# min_blocks drift-free blocks at least; rel_err is both the drift tolerance
# and the target relative standard error of mu7; min_seg_time [t_P] is the
# shortest segment. momentum_tol: the walls' shear stress must match the
# bulk's total shear stress within it or 2 standard errors (errors over
# super-blocks of at least balance_block_tP pressure times; at high I the
# walls' stresses stay correlated over ~10 t_P). max_tP 400 where the momentum
# rule applies: at I >~ 0.4 the 1000-grain cell balances its shear stress only
# after 100-200 t_P (docs/friction-measures.md).
# the paper's cell: ~10,000 grains, h/d >= 20, (k_n/P)^(2/3) = 1e4
_PAPER = dict(N=10000, hd=20, stiff=1e4, dtfrac=0.05, seg_strain=0.5, min_seg_time=2.0, min_segments=6,
              max_segments=20, min_blocks=4, rel_err=0.01, min_window_tP=40, max_tP=400, wall_tol=0.03,
              samples_per_segment=400, momentum_tol=0.02, balance_block_tP=10)
PRESETS = {
    "paper": _PAPER,
    # this 2-core machine: ~1,000 grains, h/d = 16, (k_n/P)^(2/3) = 1e3 (the
    # committed results/*-reduced.csv); 0.025 of the paper preset's cost
    "reduced": dict(N=1000, hd=16, stiff=1e3, dtfrac=0.05, seg_strain=0.5, min_seg_time=2.0, min_segments=5,
                    max_segments=12, min_blocks=4, rel_err=0.02,
                    min_window_tP=40, max_tP=150, wall_tol=0.05, samples_per_segment=400),
    # the cheapest setting that stays within ~1 % of the paper preset in mu and
    # phi (benchmarks/speed_error.py, benchmarks/RESULTS.md): the paper's
    # stiffness and time step, a 1,000-grain cell at h/d 20; 0.1-0.23 of the
    # paper preset's cost. (The stiffness, not the cell, is what `reduced` pays
    # for: its Z is 22-82 % high.) Its averaging rule is `reduced`'s.
    "fast": dict(_PAPER, N=1000, min_segments=5, max_segments=12, rel_err=0.02, wall_tol=0.05),
    # CI: a few hundred grains, short segments
    "tiny": dict(N=300, hd=6, stiff=1e3, dtfrac=0.05, seg_strain=0.25, min_seg_time=0.5, min_segments=3,
                 max_segments=3, min_blocks=2, rel_err=1.0,
                 min_window_tP=0, max_tP=0, wall_tol=10.0, samples_per_segment=50),
}

# the cross-section between `fast` and `paper`: `fast` with 3,000 grains (an
# 11 x 11 d cell), for the cell-size term of docs/friction-measures.md
PRESETS["mid"] = dict(PRESETS["fast"], N=3000)

# `fast` at a coarser time step where the walls are slow: at a point whose
# walls' relative speed 2 v_wall is at most sqrt(P/rho), the time-step
# guard's fastest expected impact is sqrt(P/rho) itself and its accuracy
# bound (t_c/10 of the smallest grains, d 0.8 d~) is 0.080 t_c of the nominal
# grains; dtfrac_slow = 0.075 stays 6 % inside it, so the guard is silent,
# and costs 2/3 of t_c/20 there (I <~ 0.05: 86 % of DS1's cost at `fast`).
# gamma* is calibrated at each time step (e(v_ref) = e_ref), and
# benchmarks/speed_error.py found t_c/10 within the noise of t_c/20 at
# I = 0.03-0.33 (docs/notes/2026-12-time-to-a-curve.md).
PRESETS["quick"] = dict(PRESETS["fast"], dtfrac_slow=0.075)
# CI: `tiny` with `quick`'s time-step rule (tests/liggghts/test_sweep_quick.py)
PRESETS["tiny-quick"] = dict(PRESETS["tiny"], dtfrac_slow=0.075)

def point_dtfrac(preset, vwall):
    """dt / t_c of a point of `preset` whose walls move at +-vwall [m/s]: the
    preset's dtfrac_slow where 2 vwall <= sqrt(P/rho) (see `quick`), else dtfrac."""
    p = PRESETS[preset]
    slow = p.get("dtfrac_slow")
    if slow is not None and 2.0 * vwall <= math.sqrt(SCENE["P"] / SCENE["rho"]):
        return slow
    return p["dtfrac"]


def time_step(stiff, dtfrac):
    """dt [s] of the scene at rigidity stiff = (k_n/P)^(2/3) and dt / t_c = dtfrac, with the formulas of
    inputs/shear_params.lmp (t_c: the Hertz collision time of the nominal grains at sqrt(P/rho))."""
    d, rho, P = SCENE["d"], SCENE["rho"], SCENE["P"]
    kn = P * stiff ** 1.5
    vref = math.sqrt(P / rho)
    return dtfrac * 2.48 * d * math.sqrt(rho / kn) * (vref * math.sqrt(rho / kn)) ** (-0.2)


def scene_numbers(preset, dtfrac=None):
    """kn, dt and v_ref of a preset (at dt / t_c = dtfrac: its own by default), with the formulas of
    inputs/shear_params.lmp."""
    p = PRESETS[preset]
    d, rho, P = SCENE["d"], SCENE["rho"], SCENE["P"]
    return dict(kn=P * p["stiff"] ** 1.5, dt=time_step(p["stiff"], dtfrac or p["dtfrac"]), vref=math.sqrt(P / rho),
                tP=d * math.sqrt(rho / P))


# What each preset is for (the docs' preset table, `tools/friction sweep presets`).
PRESET_USE = {
    "paper": "the paper's cell; the reference",
    "reduced": "the first committed sweeps (`results/*-reduced.csv`); softer grains",
    "fast": "the paper's grains in a 1,000-grain cell: the sweeps of `results/*-fast.csv`",
    "quick": "`fast` at t_c/13.3 where the walls are slower than sqrt(P/rho): 2/3 of its cost there",
    "mid": "the cell-size study (docs/friction-measures.md)",
    "tiny": "CI only",
    "tiny-quick": "CI only (`tiny` with `quick`'s time steps)",
}


def _num(x):
    if isinstance(x, int):
        return f"{x:,}"
    e = math.log10(x) if x > 0 else 0.5
    return f"1e{int(round(e))}" if x >= 1000 and abs(e - round(e)) < 1e-12 else f"{x:g}"


def presets_markdown():
    """The presets as a markdown table (docs/sweeps.md's generated block)."""
    lines = ["| preset | grains | h/d | (k_n/P)^(2/3) | dt | segment | steady window | use |",
             "|---|---|---|---|---|---|---|---|"]
    for name, p in PRESETS.items():
        window = (f">= {p['min_segments']} segments, >= {p['min_blocks']} drift-free blocks, "
                  f">= {_num(p['min_window_tP'])} t_P, rel. error of mu <= {_num(100 * p['rel_err'])} %")
        slow = f" (t_c/{1 / p['dtfrac_slow']:.3g} where 2 v_wall <= sqrt(P/rho))" if p.get("dtfrac_slow") else ""
        if p.get("momentum_tol") is not None:
            window += f", walls' shear = bulk's within {_num(100 * p['momentum_tol'])} % or 2 se"
        lines.append(f"| `{name}` | {_num(p['N'])} | {_num(p['hd'])} | {_num(p['stiff'])} | t_c/{_num(1 / p['dtfrac'])}{slow} "
                     f"| {_num(p['seg_strain'])} strain, >= {_num(p['min_seg_time'])} t_P | {window} "
                     f"| {PRESET_USE.get(name, '')} |")
    return "\n".join(lines)


def datasets_markdown():
    """The data sets as a markdown table (docs/sweeps.md's generated block)."""
    lines = ["| data set | points | I | restitution | mu_p | rolling resistance |", "|---|---|---|---|---|---|"]
    for name, d in DATASETS.items():
        I = d["I"]
        roll = f"{d['rolling']}, mu_r {_num(d['mu_roll'])}" if "rolling" in d else "none"
        lines.append(f"| `{name}` | {len(I)} | {min(I):.3g} .. {max(I):.3g} | e = {_num(d['e_ref'])} at v = sqrt(P/rho) "
                     f"| {_num(d['mu_p'])} | {roll} |")
    return "\n".join(lines)

