"""A point's segments: the values one LIGGGHTS run of inputs/sweep_segment.lmp
prints (block_from_log), and the seg_KK.json files the sweep keeps of them
(read_segments)."""
import math
import os

from ..files import BadFile, read_json
from ..scene import SCENE

# keys every segment file must have (point_done, decumulate)
SEGMENT_KEYS = ("samples", "steps", "strain", "wall_time", "mu7", "phi", "Z", "sigma_top_over_P",
                "sigma_bottom_over_P", "mu_wall")
# the sweep's segments carry no `written_by`; a tool that continues a point
# elsewhere (studies/hurley2015/breathing.py) stamps its own, so that such a
# file, copied into a point's directory, is refused instead of averaged in
WRITTEN_BY = "written_by"


def read_segments(pdir):
    """Finished segments of a point (their printed, cumulative values), in
    order; stops at the first gap. BadFile for a corrupt one, or one another
    tool wrote (WRITTEN_BY)."""
    segs = []
    while True:
        j = os.path.join(pdir, f"seg_{len(segs):02d}.json")
        if not os.path.exists(j):
            return segs
        seg = read_json(j)
        if seg.get(WRITTEN_BY, "sweep") != "sweep":
            raise BadFile(j, f"was written by {seg[WRITTEN_BY]}, not by the sweep: it is not one of this point's "
                             f"segments; move it out of {pdir}")
        missing = [k for k in SEGMENT_KEYS if not isinstance(seg.get(k), (int, float))]
        if missing:
            raise BadFile(j, f"lacks the numbers {', '.join(missing)}")
        segs.append(seg)


def parse_pairs(text, tag):
    """{key: value} of the lines `tag key value key value ...` in text (NaN
    for a value that is not a number)."""
    out = {}
    for line in text.splitlines():
        if line.startswith(tag):
            parts = line[len(tag):].split()
            for k in range(0, len(parts) - 1, 2):
                try:
                    out[parts[k]] = float(parts[k + 1])
                except ValueError:
                    out[parts[k]] = float("nan")
    return out


def errors(text):
    """LIGGGHTS' ERROR lines in text."""
    return [line for line in text.splitlines() if line.startswith("ERROR")]


def block_from_log(text):
    """One segment's block: the compute's columns and the wall averages.
    KeyError, ValueError or ZeroDivisionError when the log lacks them."""
    diss = parse_pairs(text, "sweep diss:")
    walls = parse_pairs(text, "sweep walls:")
    b = dict(diss)
    P = SCENE["P"]
    b.update(sigma_top_over_P=walls["sigma_top"] / P, sigma_bottom_over_P=walls["sigma_bottom"] / P,
             mu_wall=walls["shear"] / walls["sigma_top"], gap=walls["gap"], gammadot_wall_fix=walls["gammadot_wall"],
             wall_power=walls["power"], dt=walls["dt"])
    if "shear_top" in walls:  # the walls one by one, and the piston's part of the power
        b.update(mu_wall_top=walls["shear_top"] / walls["sigma_top"],
                 mu_wall_bottom=walls["shear_bottom"] / walls["sigma_bottom"] if walls["sigma_bottom"] else float("nan"),
                 wall_power_shear=walls["power_shear"], wall_power_piston=walls["power_piston"],
                 piston_vy_rms=math.sqrt(max(0.0, walls["vy2"])),
                 gap_std=math.sqrt(max(0.0, walls["gap2"] - walls["gap"] ** 2)))
    # the grains' size segregation (inputs/sweep_structure.lmp): the segment's mean and its last sample;
    # segments of an older build lack it
    structure = parse_pairs(text, "sweep structure:")
    if "segregation" in structure:
        b.update(segregation=structure["segregation"], segregation_end=structure["segregation_end"])
    # strain of the segment from the walls' speed difference and the mean gap
    vw = abs(walls["vx"])
    b["strain"] = 2 * vw * walls["steps"] * walls["dt"] / walls["gap"] if walls["gap"] > 0 else float("nan")
    return b
