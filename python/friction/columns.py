"""The output columns of the styles, read from the one list that the C++ code
compiles (src/core/*_columns.def), and the files generated from it.

  tools/friction columns generate   # rewrite the generated files
  tools/friction columns check      # exit 1 if any is out of date (CTest: test_columns)

Generated (never edit them by hand):
  inputs/columns.lmp        `variable col_<key> index <n>`: scripts name columns
                            as c_diss[${col_mu7}], f_walls[${col_wall_gap}]
  inputs/sweep_print.lmp    every column of compute diss and fix sum, for the sweeps (friction.sweep)
  inputs/shear_summary.lmp  the summary lines of inputs/in.shear (3 significant digits)
  docs/*.md                 the column tables between `<!-- columns:NAME -->` markers

Python users: diss_index("mu7"), diss_index("mu7", std=True), wall_index("gap"), rate_index("diss")
(compute dissipation/atom), local_index("diss") (compute dissipation/local).
"""
import os
import re

from .engine import ROOT
from .errors import FrictionError

CORE = os.path.join(ROOT, "src", "core")
_ENTRY = re.compile(r'^(DISS_SAMPLE|DISS_EXTRA|PROFILE_COLUMN|WALL_COLUMN)\((\w+),\s*(\w+),\s*"([^"]*)",\s*"([^"]*)"\)\s*$')


class Column:
    def __init__(self, kind, enum, key, unit, doc):
        self.kind, self.enum, self.key, self.unit, self.doc = kind, enum, key, unit, doc


def read_def(name):
    cols = []
    with open(os.path.join(CORE, name)) as f:
        for line in f:
            m = _ENTRY.match(line.strip())
            if m:
                cols.append(Column(*m.groups()))
            elif line.strip() and not line.lstrip().startswith("//"):
                raise FrictionError(f"{os.path.join(CORE, name)}: cannot read line: {line.rstrip()}")
    return cols


_RATE_ENTRY = re.compile(r'^RATE_COLUMN\((\w+),\s*(\w+),\s*"([^"]*)",\s*"([^"]*)",\s*"([^"]*)"\)\s*$')


def _global_keys(text):
    """[(sign, key)] of a sum of global keys, e.g. "diss + wg_diss - gjkr_sum"."""
    words = text.split()
    out = [(1, words[0])]
    for k in range(1, len(words), 2):
        if words[k] not in "+-" or k + 1 >= len(words):
            raise FrictionError(f"contact_rate_columns.def: cannot read the sum '{text}'")
        out.append((1 if words[k] == "+" else -1, words[k + 1]))
    return out


def read_rate_def(name="contact_rate_columns.def"):
    """The per-atom / per-contact columns of compute dissipation/atom and
    dissipation/local; each Column also has global_keys, [(sign, key)], the
    global keys whose sum the column summed over all grains equals."""
    cols = []
    with open(os.path.join(CORE, name)) as f:
        for line in f:
            m = _RATE_ENTRY.match(line.strip())
            if m:
                col = Column("RATE_COLUMN", *m.groups()[:4])
                col.global_text = m.group(5)
                col.global_keys = _global_keys(m.group(5))
                cols.append(col)
            elif line.strip() and not line.lstrip().startswith("//"):
                raise FrictionError(f"{os.path.join(CORE, name)}: cannot read line: {line.rstrip()}")
    return cols


_DISS = read_def("dissipation_columns.def")
DISS_SAMPLE = [c for c in _DISS if c.kind == "DISS_SAMPLE"]
DISS_EXTRA = [c for c in _DISS if c.kind == "DISS_EXTRA"]
PROFILE = read_def("profile_columns.def")
WALL = read_def("pressure_wall_columns.def")
DISS_MEANS = [c.key for c in DISS_SAMPLE]
DISS_EXTRAS = [c.key for c in DISS_EXTRA]
WALL_KEYS = [c.key for c in WALL]
PROFILE_KEYS = [c.key for c in PROFILE]
RATE = read_rate_def()
RATE_KEYS = [c.key for c in RATE]


def _layout1_counts():
    """Layout 1's per-sample and extra counts, from src/core/output_layout.h (the C++ rule's constants)."""
    text = open(os.path.join(CORE, "output_layout.h")).read()
    get = lambda name: int(re.search(rf"{name} = (\d+);", text).group(1))  # noqa: E731
    return get("kLayout1Samples"), get("kLayout1Extras")


def diss_vector_keys():
    """Every entry of the full vector in its published order (src/core/output_layout.h):
    layout 1 (the means of its per-sample quantities, their '<key>_std', its extras),
    then every later entry of dissipation_columns.def in file order (a per-sample
    quantity as its mean and '<key>_std', an extra as its value)."""
    n_samples, n_extras = _layout1_counts()
    keys = DISS_MEANS[:n_samples] + [k + "_std" for k in DISS_MEANS[:n_samples]] + DISS_EXTRAS[:n_extras]
    samples, extras = 0, 0
    for c in _DISS:  # file order
        if c.kind == "DISS_SAMPLE":
            samples += 1
            if samples > n_samples:
                keys += [c.key, c.key + "_std"]
        else:
            extras += 1
            if extras > n_extras:
                keys.append(c.key)
    return keys


# All the work of the contact forces and torques of the pair style's contacts
# (compute dissipation's columns, energy/time), what the grains' energy
# balance counts: the dissipation plus the work of LIGGGHTS' incremental
# springs, tangential and rolling. The same for the fix wall/gran walls.
CONTACT_WORK = ("diss", "stick_power", "roll_spring_power", "twist_spring_power")
WALL_CONTACT_WORK = ("wg_diss", "wg_stick_power", "wg_roll_spring_power", "wg_twist_spring_power")
# What the walls put into the grains (energy/time): the moving walls' work
# and the stored energy of the contacts that form inside a LAMMPS region wall.
WALL_INPUT = ("wg_power_in", "wg_entry_power")
# keys appended after rows and segments were written by earlier builds, 0 in
# all of those (the compute refused the rolling models then)
ADDED_ZERO = ("roll_spring_power", "wg_roll_spring_power", "twist_spring_power", "wg_twist_spring_power")


def contact_work_rate(row, keys=CONTACT_WORK):
    """Sum of the `keys` of a row (a dict of the compute's means); a key of
    ADDED_ZERO that an older row lacks counts 0."""
    return sum(row[k] if k in row or k not in ADDED_ZERO else 0.0 for k in keys)


def diss_index(key, std=False):
    """c_ID[n] of a compute dissipation column of the full vector (1-based): diss_index("nc") -> 22."""
    keys = diss_vector_keys()
    name = key + "_std" if std else key
    if std and key not in DISS_MEANS:
        raise KeyError(f"{key} has no standard deviation column")
    return keys.index(name) + 1


def wall_index(key):
    return WALL_KEYS.index(key) + 1


def profile_index(key):
    return PROFILE_KEYS.index(key) + 1


def rate_index(key):
    """c_ID[n] of a compute dissipation/atom column (1-based)."""
    return RATE_KEYS.index(key) + 1


def local_index(key):
    """c_ID[n] of a compute dissipation/local column: i, j (the tags), then the rate columns."""
    return (["i", "j"] + RATE_KEYS).index(key) + 1


# ---- generated files

HEADER = "# GENERATED by `tools/friction columns generate` from src/core/*_columns.def: do not edit.\n"


def gen_columns_lmp():
    out = [HEADER, "# Column numbers by name: c_diss[${col_mu7}], c_diss[${col_mu7_std}], f_walls[${col_wall_gap}],\n",
           "# c_diss[${col_prof_phi}] (a column of the profile array). Including it twice is harmless.\n"]
    for k in DISS_MEANS:
        out.append(f"variable col_{k} index {diss_index(k)}\n")
    for k in DISS_MEANS:
        out.append(f"variable col_{k}_std index {diss_index(k, std=True)}\n")
    for k in DISS_EXTRAS:
        out.append(f"variable col_{k} index {diss_index(k)}\n")
    for k in WALL_KEYS:
        out.append(f"variable col_wall_{k} index {wall_index(k)}\n")
    for k in PROFILE_KEYS:
        out.append(f"variable col_prof_{k} index {profile_index(k)}\n")
    for k in RATE_KEYS:  # compute dissipation/atom's columns: c_datom[${col_atom_diss}]
        out.append(f"variable col_atom_{k} index {rate_index(k)}\n")
    for k in ["i", "j"] + RATE_KEYS:  # compute dissipation/local's: c_dloc[${col_local_diss}]
        out.append(f"variable col_local_{k} index {local_index(k)}\n")
    return "".join(out)


def gen_sweep_print():
    out = [HEADER, "# Prints every column of compute diss and fix sum (inputs/sweep_segment.lmp)\n",
           "# as `key value` pairs for the sweeps (python/friction/sweep).\n",
           'print "sweep walls: sigma_top $(f_sum[1]) sigma_bottom $(f_sum[2]) shear $(f_sum[3]) gap $(f_sum[4]) '
           'gammadot_wall $(f_sum[5]) power $(f_sum[6]) vx $(f_sum[7]) shear_top $(f_sum[8]) shear_bottom $(f_sum[9]) '
           'power_shear $(f_sum[10]) power_piston $(f_sum[11]) vy2 $(f_sum[12]) gap2 $(f_sum[13]) '
           'steps ${nseg} dt ${dt}"\n']
    keys = diss_vector_keys()
    for start in range(0, len(keys), 10):
        part = " ".join(f"{k} $(c_diss[{i + 1}])" for i, k in enumerate(keys) if start <= i < start + 10)
        out.append(f'print "sweep diss: {part}"\n')
    return "".join(out)


# in.shear's summary lines: (line label, [(name, LIGGGHTS expression)]).
# `c:key` is c_diss[col of key]; `f:k` is f_sum[k] (in.shear's fix sum).
SUMMARY = [
    ("walls (average over strain ${strain}/2)",
     [("sigma_yy_top/P", "f:1/v_P"), ("sigma_yy_bottom/P", "f:2/v_P"), ("mu_wall", "f:3/f:1"),
      ("gap/d", "f:4/v_dvol"), ("gammadot_wall", "f:5")]),
    ("friction",
     [("I", "c:I"), ("mu_Eq7", "c:mu7_of_means"), ("mu_Eq6", "c:mu6_of_means"),
      ("mu_total_stress", "c:mu_total_of_means"), ("mu_Eq6_paper_form", "c:mu6_paper"), ("mu_n", "c:mu_n"),
      ("mu_s", "c:mu_s"), ("mu_s_actual", "c:mu_s_actual"), ("mu_r", "c:mu_r")]),  # (mu_r appended: issue 26)
    ("factors",
     [("Z", "c:Z"), ("phi", "c:phi"), ("Z*phi/I", "c:zphi_over_i"), ("Gn/Gtilde", "c:gn_norm"),
      ("Gs/Gtilde", "c:gs_norm"), ("sliding_fraction", "c:sliding_fraction"), ("samples", "c:samples")]),
    ("stresses",
     [("sigma_yy_contact/P", "c:sigma_yy/v_P"), ("sigma_yy_kinetic/P", "c:sigma_yy_kin/v_P"),
      ("shear_contact/P", "c:sigma_yx/v_P"), ("shear_kinetic/P", "c:sigma_yx_kin/v_P"),
      ("mu7_whole_layer", "c:mu7_layer_of_means")]),
    ("checks",
     [("Eq3_correlations", "c:corr_lhs"), ("Eq3_rhs", "c:corr_rhs"),
      ("sticking_spring_work/dissipation", "c:stick_power/c:diss"), ("compute_time_share", "c:time_share")]),
]


def _expr(e):
    e = re.sub(r"c:(\w+)", lambda m: f"c_diss[{diss_index(m.group(1))}]", e)
    return re.sub(r"f:(\d+)", r"f_sum[\1]", e)


def gen_shear_summary():
    out = [HEADER, "# The summary lines of inputs/in.shear, with 3 significant digits (the thermo\n",
           "# columns keep full precision). Needs compute diss, fix sum (f_walls[1,3,4,5,10]) and v_P, v_dvol.\n"]
    for label, items in SUMMARY:
        words = []
        for name, e in items:
            var = "sum_" + re.sub(r"\W", "_", name)
            x = _expr(e)
            if name == "samples":  # a count: as it is
                out.append(f"variable {var} equal {x}\n")
                words.append(f"{name} ${{{var}}}")
                continue
            # round to 3 significant digits; ${} prints equal-style variables with %.15g
            out.append(f"variable {var}_x equal {x}\n")
            out.append(f"variable {var}_e equal floor(log(abs(v_{var}_x)+1e-300))-2\n")
            # an integer power of ten (exact), multiplied or divided by
            out.append(f"variable {var}_s equal round(exp(abs(v_{var}_e)*ln(10)))\n")
            out.append(f"variable {var} equal (v_{var}_e<0)*round(v_{var}_x*v_{var}_s)/v_{var}_s+"
                       f"(v_{var}_e>=0)*round(v_{var}_x/v_{var}_s)*v_{var}_s\n")
            words.append(f"{name} ${{{var}}}")
        out.append(f'print "in.shear {label}: {" ".join(words)}"\n')
    return "".join(out)


def _md_table(cols, first_index, std_block=None):
    lines = ["| n | key | quantity | units |", "|---|---|---|---|"]
    for k, c in enumerate(cols):
        lines.append(f"| {first_index + k} | `{c.key}` | {c.doc} | {c.unit} |")
    return "\n".join(lines) + "\n"


def gen_doc_tables():
    m = len(DISS_SAMPLE)
    return {
        "dissipation-means": _md_table(DISS_SAMPLE, 1) +
        f"\nc_ID[{m + 1}..{2 * m}] are the standard deviations in time of the same quantities, in the same order "
        f"(key `<key>_std`).\n",
        "dissipation-extras": _md_table(DISS_EXTRA, 2 * m + 1),
        "profile": _md_table(PROFILE, 1),
        "wall": _md_table(WALL, 1),
        "dissipation-atom": _rate_table(RATE, 1),
        "dissipation-local": "| n | key | quantity | units |\n|---|---|---|---|\n"
                             "| 1 | `i` | atom ID (tag) of grain i | - |\n"
                             "| 2 | `j` | atom ID of grain j; 0 for a fix wall/gran wall | - |\n" +
                             "".join(f"| {k + 3} | `{c.key}` | {c.doc} | {c.unit} |\n" for k, c in enumerate(RATE)),
    }


def _rate_table(cols, first_index):
    """The per-atom table, with the global keys each column sums to."""
    lines = ["| n | key | quantity | units | summed over all grains = (global keys) |", "|---|---|---|---|---|"]
    for k, c in enumerate(cols):
        lines.append(f"| {first_index + k} | `{c.key}` | {c.doc} | {c.unit} | `{c.global_text}` |")
    return "\n".join(lines) + "\n"


DOCS = ["docs/compute-dissipation.md", "docs/fix-pressure-wall.md", "docs/compute-dissipation-atom.md"]


def _fill_doc(text, tables):
    def repl(m):
        name = m.group(1)
        if name not in tables:
            raise FrictionError(f"unknown table marker '{name}' (have {', '.join(tables)})")
        return f"<!-- columns:{name} -->\n{tables[name]}<!-- /columns:{name} -->"
    return re.sub(r"<!-- columns:([\w-]+) -->\n.*?<!-- /columns:\1 -->", repl, text, flags=re.S)


def generated():
    """{path: content} of every generated file."""
    files = {"inputs/columns.lmp": gen_columns_lmp(), "inputs/sweep_print.lmp": gen_sweep_print(),
             "inputs/shear_summary.lmp": gen_shear_summary()}
    tables = gen_doc_tables()
    for d in DOCS:
        p = os.path.join(ROOT, d)
        if os.path.exists(p):
            files[d] = _fill_doc(open(p).read(), tables)
    return files


def update(write):
    """The generated files that differ from their source, [relative path];
    with write, rewritten."""
    stale = []
    for rel, text in generated().items():
        path = os.path.join(ROOT, rel)
        old = open(path).read() if os.path.exists(path) else None
        if old != text:
            if write:
                with open(path, "w") as f:
                    f.write(text)
            stale.append(rel)
    return stale
