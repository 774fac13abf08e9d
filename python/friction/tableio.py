"""The one reader and writer of sweep tables (results/<dataset>-<preset>.csv;
the columns are friction.sweep.schema.TABLE_COLUMNS).

A cell is a number, or empty (NaN: a column the point's segments lack); only
TEXT_COLUMNS hold text. read() refuses, with a TableError of one line naming
the file and the line or column, a file that cannot be read, an empty one, a
header with a repeated or empty name, a needed column that is missing, a row
with more or fewer cells than the header, a file that ends inside a row or
without its last line break (truncated), and a cell that is not a number.
load() gives a tool the finished rows, sorted by I, and leaves out, each
named in Table.warnings, those with a non-finite value where the tool needs
numbers.
"""
import csv
import io
import math
import os

import numpy as np

from .errors import FrictionError
from .files import tmp_name

TEXT_COLUMNS = ("dataset", "preset", "status", "rolling", "engine")


class TableError(FrictionError):
    """A file that is not a usable sweep table; str() names it and what is wrong."""


class Table(dict):
    """Column name -> numpy array, one entry per row: floats (NaN for an empty
    cell) or, for TEXT_COLUMNS, strings. `path` is the file; `warnings` the
    rows load() left out, one line each; `rows_read` the rows in the file,
    `rows_ok` those of them with status ok (load())."""

    def __init__(self, columns, path="", warnings=None, rows_read=0, rows_ok=None):
        super().__init__(columns)
        self.path, self.warnings, self.rows_read, self.rows_ok = path, list(warnings or []), rows_read, rows_ok

    @property
    def nrows(self):
        return len(next(iter(self.values()))) if self else 0

    def select(self, keep):
        """The rows where the boolean array (or index array) `keep` says."""
        return Table({k: v[keep] for k, v in self.items()}, self.path, self.warnings, self.rows_read, self.rows_ok)

    def rows(self):
        """[{column: value}] in row order (value float, or str for text)."""
        return [{k: v[i] for k, v in self.items()} for i in range(self.nrows)]


def _cell(text, path, line, column):
    if column in TEXT_COLUMNS:
        return text
    if text.strip() == "":
        return math.nan
    try:
        return float(text)
    except ValueError:
        raise TableError(f"{path}: line {line}, column {column}: {text[:40]!r} is not a number") from None


def read(path, need=()):
    """Every row of the table at path as a Table (see the module's rules);
    `need`: columns that must be in the header."""
    try:
        with open(path, newline="") as f:
            text = f.read()
    except OSError as e:
        raise TableError(f"{path}: cannot read the table ({e.strerror or e})") from None
    except UnicodeDecodeError:
        raise TableError(f"{path}: not a text file, so not a sweep table") from None
    if not text.strip():
        raise TableError(f"{path}: is empty (no header line): not a sweep table")
    reader = csv.reader(io.StringIO(text))
    try:
        records = [(reader.line_num, r) for r in reader if r]
    except csv.Error as e:
        raise TableError(f"{path}: line {reader.line_num}: not CSV ({e})") from None
    _, header = records[0]
    seen = set()
    for name in header:
        if not name.strip() or name in seen:
            raise TableError(f"{path}: its header has {'an empty' if not name.strip() else 'a repeated'} column "
                             f"name{'' if not name.strip() else ' ' + repr(name)}: not a sweep table")
        seen.add(name)
    missing = [c for c in need if c not in seen]
    if missing:
        more = f" (and {len(missing) - 3} more)" if len(missing) > 3 else ""
        raise TableError(f"{path}: no column {', '.join(repr(c) for c in missing[:3])}{more}: not a sweep table, "
                         "or one older than this tool")
    body = records[1:]
    cut = not text.endswith(("\n", "\r"))
    for n, (line, r) in enumerate(body):
        if len(r) != len(header):
            if cut and n == len(body) - 1 and len(r) < len(header):
                raise TableError(f"{path}: line {line}: the file ends inside a row ({len(r)} of {len(header)} "
                                 "cells): truncated")
            raise TableError(f"{path}: line {line} has {len(r)} cells, its header {len(header)}: not a table "
                             "(a ragged row)")
    if cut:
        raise TableError(f"{path}: line {body[-1][0] if body else 1}: the file ends without its last line "
                         "break: truncated (the last cell may be cut)")
    cols = {}
    for k, name in enumerate(header):
        vals = [_cell(r[k], path, line, name) for line, r in body]
        cols[name] = np.array(vals, dtype=object if name in TEXT_COLUMNS else float)
        if name in TEXT_COLUMNS:
            cols[name] = cols[name].astype(str)
    return Table(cols, path, rows_read=len(body))


def load(path, need=(), finite=()):
    """The finished rows (status ok) of the table at path, sorted by I, as a
    Table. A row with a non-finite value (NaN, inf) in a column of `finite`
    is left out and named in the Table's warnings (`need` and `finite` must
    be in the header; see read())."""
    t = read(path, tuple(dict.fromkeys(("status", "I") + tuple(need) + tuple(finite))))
    t = t.select(t["status"] == "ok")
    t.rows_ok = t.nrows
    t = t.select(np.argsort(t["I"]))
    bad = np.zeros(t.nrows, bool)
    for i in range(t.nrows):
        which = [f"{c} = {t[c][i]:g}" for c in finite if c not in TEXT_COLUMNS and not math.isfinite(t[c][i])]
        if which:
            bad[i] = True
            where = f"point {t['point'][i]:.0f}" if "point" in t else f"row {i + 1}"
            t.warnings.append(f"{path}: {where} (I = {t['I'][i]:.3g}) left out: {', '.join(which)}")
    return t.select(~bad)


def require_rows(t, option=""):
    """TableError naming the file (and the option) when load() left no rows."""
    if not t.nrows:
        ok = f"{t.rows_ok} have status ok" + (", each with a non-finite value" if t.rows_ok else "")
        raise TableError(f"{option + ' ' if option else ''}{t.path}: no finished points to use (of its "
                         f"{t.rows_read} rows, {ok})")


def fmt_cell(v):
    """A table cell: floats with 10 significant digits, the rest as they are."""
    return f"{v:.10g}" if isinstance(v, float) else v


def write(path, columns, rows):
    """Writes the table atomically (a reader sees the old file or the new
    one): the header `columns`, then each row dict's cells in that order ('' where
    a row lacks a column). OSError when it cannot be written."""
    tmp = tmp_name(path)
    try:
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        with open(tmp, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(columns)
            for row in rows:
                w.writerow([fmt_cell(row.get(c, "")) for c in columns])
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
