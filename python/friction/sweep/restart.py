"""Checks of LIGGGHTS 3.8's and LAMMPS 20210929's restart files before a sweep relies on them."""
import os

import numpy as np


# LAMMPS 20210929 (write_restart.cpp): each rank's atoms as the int flag
# PERPROC (lmprestart.h's enum: 47), an int n, n doubles; then MAGIC_STRING
# with its terminating 0
LAMMPS_PERPROC = 47
LAMMPS_MAGIC = b"LammpS RestartT\0"


def restart_problem(path, natoms=None, engine="liggghts"):
    """None when path is a complete restart file of the engine (with natoms
    atoms, when given), else what is wrong with it. LIGGGHTS 3.8 writes the
    atoms last, one chunk per rank (an int n, then n doubles tiling into
    per-atom records whose first value is the record's length), and exits 0
    even when the disk filled up under write_restart: such a file ends inside
    its atom data. LAMMPS writes each chunk after the int PERPROC and ends
    the file with its magic string. The chunks are found backwards from the
    end of the file (LAMMPS: from before the magic string)."""
    if not os.path.exists(path):
        return "does not exist"
    try:
        raw = np.fromfile(path, dtype=np.uint8)
    except OSError as e:
        return f"cannot be read ({e.strerror})"
    size = raw.size
    if size == 0:
        return "is empty"
    lammps = engine == "lammps"
    if lammps:
        if raw[size - len(LAMMPS_MAGIC):].tobytes() != LAMMPS_MAGIC:
            return "does not end with LAMMPS' magic string (truncated, e.g. written on a full disk)"
        size -= len(LAMMPS_MAGIC)
    cands = []  # (byte offset, int there, end of a chunk starting there) at the 4 alignments
    for a in range(4):
        k = (size - a) // 4
        if k > 0:
            ints = np.frombuffer(raw[a:a + 4 * k].tobytes(), "<i4").astype(np.int64)
            offs = a + 4 * np.arange(k, dtype=np.int64)
            cands.append((offs, ints, offs + 4 + 8 * ints))

    def records(start, n):  # atom records tiling the n doubles at start, or -1
        buf = np.frombuffer(raw[start:start + 8 * n].tobytes(), "<f8")
        pos = count = 0
        while pos < n:
            m = buf[pos]
            if not (2 <= m <= 1e6 and m == int(m)) or pos + int(m) > n:
                return -1
            pos += int(m)
            count += 1
        return count

    end, atoms, chunks = size, 0, 0
    while natoms is None or atoms < natoms:
        found = None
        for offs, ints, ends in cands:
            for i in np.nonzero((ends == end) & (ints > 0))[0][::-1]:
                c = records(int(offs[i]) + 4, int(ints[i]))
                if c > 0:
                    found = (int(offs[i]), c)
                    break
            if found:
                break
        if not found:
            break
        if lammps:  # the chunk's flag before its count
            flag = int(np.frombuffer(raw[found[0] - 4:found[0]].tobytes(), "<i4")[0]) if found[0] >= 4 else -1
            if flag != LAMMPS_PERPROC:
                break
            found = (found[0] - 4, found[1])
        end, atoms, chunks = found[0], atoms + found[1], chunks + 1
    if chunks == 0:
        return "does not end with complete atom data (truncated, e.g. written on a full disk)"
    if natoms is not None and atoms != natoms:
        return (f"holds {atoms} atoms in its last {chunks} chunk(s), not {natoms} (truncated, e.g. written "
                f"on a full disk)")
    return None


def pack_atoms(pack):
    """Grain count of a packing (pack.json), or None if it does not say."""
    try:
        return int(pack["walls_bottom"] + pack["walls_top"] + pack["flowing"])
    except (KeyError, TypeError, ValueError):
        return None
