"""Atomic writes and checked reads of the JSON work files (a sweep's
pack.json, seg_KK.json, point.json, restitution.json)."""
import json
import os
import threading

from .errors import FrictionError


class BadFile(FrictionError):
    """A work file that cannot be used; str() names the file and what is wrong."""

    def __init__(self, path, reason):
        super().__init__(f"{path}: {reason}")
        self.path, self.reason = path, reason


def tmp_name(path):
    """A temporary name next to path, own to this process and thread (parallel
    Slurm tasks and threads write the same table and caches)."""
    return f"{path}.{os.getpid()}.{threading.get_ident()}.tmp"


def write_json(path, obj):
    """Atomic: a reader (or a resumed sweep) sees the old file or the new one."""
    tmp = tmp_name(path)
    with open(tmp, "w") as f:
        json.dump(obj, f, indent=1, sort_keys=True)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def read_json(path):
    """The JSON object in path; BadFile (naming the file) when it is unreadable,
    empty, not JSON or not an object."""
    try:
        with open(path) as f:
            text = f.read()
    except (OSError, UnicodeDecodeError) as e:
        raise BadFile(path, f"cannot be read ({getattr(e, 'strerror', None) or e})") from None
    if not text.strip():
        raise BadFile(path, "is empty")
    try:
        obj = json.loads(text)
    except json.JSONDecodeError as e:
        raise BadFile(path, f"is not valid JSON ({e.msg}, line {e.lineno} column {e.colno})") from None
    if not isinstance(obj, dict):
        raise BadFile(path, f"holds a JSON {type(obj).__name__}, not an object")
    return obj
