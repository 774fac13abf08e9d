"""friction.stats.decumulate recovers each segment's block from the
cumulative values compute dissipation prints (its statistics continue across
restart files), checked against numpy on the per-sample data.

Synthetic per-sample series for every averaged column (sigma_yy, sigma_yx,
diss, stick_power with physical signs, |gammadot| V, the detached flag, the
rest Gaussian), in segments of unequal sample counts with a drifting mean (a
transient); the "printed" values of segment n are what the compute reports
after segments 0..n: means, sample standard deviations (ddof 1), the ratios
of means mu7_of_means = <sigma_yx>/<sigma_yy> and mu6_of_means =
<diss + stick_power> / (<sigma_yy> <|gammadot| V>), the sample count. Every
block value must match numpy on that segment's own samples to 1e-9 relative.
Segments of an older build, without the newer columns, give the same blocks
for the columns they have.
"""
import sys

import numpy as np
from friction import sweep

rng = np.random.default_rng(20261213)
counts = [406, 406, 381, 406, 1000, 57]
cols = sweep.COMPUTE_MEANS
series = {c: [] for c in cols + ["detached_fraction", "gdot_v"]}
for k, m in enumerate(counts):
    drift = 1.0 + 3.0 * np.exp(-k)  # a transient that decays over the segments
    for c in cols:
        base = {"sigma_yy": 1000.0 * drift, "sigma_yx": 450.0, "diss": 0.3, "stick_power": 0.01,
                "roll_spring_power": 0.002, "twist_spring_power": 0.001}.get(c, 1.0 + k)
        series[c].append(base * (1.0 + 0.2 * rng.standard_normal(m)))
    series["detached_fraction"].append((rng.random(m) < 0.1 * k).astype(float))
    series["gdot_v"].append(0.02 * drift * (1.0 + 0.1 * rng.standard_normal(m)))


def printed(upto):
    """What the compute prints after segments 0..upto."""
    out = {}
    cat = {c: np.concatenate(v[:upto + 1]) for c, v in series.items()}
    for c in cols:
        out[c] = float(np.mean(cat[c]))
        out[c + "_std"] = float(np.std(cat[c], ddof=1))
    out["detached_fraction"] = float(np.mean(cat["detached_fraction"]))
    out["mu7_of_means"] = out["sigma_yx"] / out["sigma_yy"]
    # the compute's contact work
    work = out["diss"] + out["stick_power"] + out.get("roll_spring_power", 0.0) + out.get("twist_spring_power", 0.0)
    out["mu6_of_means"] = work / (out["sigma_yy"] * float(np.mean(cat["gdot_v"])))
    out["samples"] = float(len(cat["diss"]))
    out.update(corr_lhs=0.0, corr_rhs=0.0, time_share=0.01, steps=1000, strain=0.5, wall_time=1.0)
    return out


segs = [printed(k) for k in range(len(counts))]
blocks = sweep.decumulate(segs)
worst, failures = 0.0, []
for k, b in enumerate(blocks):
    want = {c: float(np.mean(series[c][k])) for c in cols}
    want.update({c + "_std": float(np.std(series[c][k], ddof=1)) for c in cols})
    want["detached_fraction"] = float(np.mean(series["detached_fraction"][k]))
    want["mu7_of_means"] = want["sigma_yx"] / want["sigma_yy"]
    want["mu6_of_means"] = (want["diss"] + want["stick_power"] + want["roll_spring_power"] +
                            want["twist_spring_power"]) / (
        want["sigma_yy"] * float(np.mean(series["gdot_v"][k])))
    want["samples"] = float(counts[k])
    for key, w in want.items():
        err = abs(b[key] - w) / max(abs(w), 1e-300)
        worst = max(worst, err)
        if err > 1e-9:
            failures.append(f"segment {k} {key}: {b[key]!r} != {w!r} (rel {err:.2e})")
# the cumulative values themselves differ from the blocks (else the test proves nothing)
if not abs(segs[3]["sigma_yy"] - blocks[3]["sigma_yy"]) > 1e-3 * blocks[3]["sigma_yy"]:
    failures.append("the cumulative and block values hardly differ: the data cannot tell them apart")
# segments printed by an older build lack the newer columns (here the wg_* walls): decumulate
# recovers the columns they have, exactly as above, and leaves the missing ones out
newer = [c for c in cols if c.startswith("wg_")]
old_segs = [{k: v for k, v in seg.items() if not any(k in (c, c + "_std") for c in newer)} for seg in segs]
try:
    old_blocks = sweep.decumulate(old_segs)
    for k, (b_old, b_new) in enumerate(zip(old_blocks, blocks)):
        if any(c in b_old for c in newer):
            failures.append(f"older segments, block {k}: a column they lack appears in the block")
        for key in ("sigma_yy", "sigma_yx_std", "mu7_of_means", "mu6_of_means", "samples"):
            if b_old[key] != b_new[key]:
                failures.append(f"older segments, block {k} {key}: {b_old[key]!r} != {b_new[key]!r}")
except KeyError as e:
    failures.append(f"segments of an older build (without {newer[0]} ...): decumulate raised KeyError {e}")
print(f"{len(blocks)} blocks, {len(want)} values each: worst relative difference {worst:.2e}")
for f in failures[:10]:
    print("FAIL", f)
sys.exit(1 if failures else 0)
