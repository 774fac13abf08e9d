"""The sweep's atomic writes (friction.files) hold when several writers share a file:
Slurm array tasks write one table and one restitution cache, and
benchmarks/speed_error.py runs two points of a work directory in threads.

Eight threads and two processes each replace the same json file 300 times;
every write must succeed and every read must see a complete file (old or
new). With one shared temporary name (the bug this guards against) a writer
renames a file another writer has just renamed away and fails, or a reader
sees a half-written file.
"""
import multiprocessing
import os
import sys
import tempfile
import threading

from friction import sweep

N_WRITES = 300


def hammer(path, tag, errors):
    for k in range(N_WRITES):
        try:
            sweep.write_json(path, dict(tag=tag, k=k, pad="x" * 2000))
            d = sweep.read_json(path)
            if set(d) != {"tag", "k", "pad"}:
                errors.append(f"incomplete file: {sorted(d)}")
        except Exception as e:  # noqa: BLE001 -- any failure is the finding
            errors.append(f"{tag}: {type(e).__name__}: {e}")
            return


def threads(path, prefix):
    errors = []
    ts = [threading.Thread(target=hammer, args=(path, f"{prefix}{i}", errors)) for i in range(8)]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    return errors


def child(path, prefix, queue):
    queue.put(threads(path, prefix))


def main():
    with tempfile.TemporaryDirectory(prefix="friction-sweep-files-") as work:
        path = os.path.join(work, "shared.json")
        queue = multiprocessing.Queue()
        procs = [multiprocessing.Process(target=child, args=(path, f"p{j}-", queue)) for j in range(2)]
        for p in procs:
            p.start()
        errors = threads(path, "main-")
        for p in procs:
            errors += queue.get(timeout=300)
            p.join()
        leftovers = [f for f in os.listdir(work) if f != "shared.json"]
        print(f"{len(errors)} errors, {len(leftovers)} temporary files left")
        for e in errors[:5]:
            print("  ", e)
        if errors or leftovers:
            sys.exit(1)
        print("ok: 24 writers x", N_WRITES, "atomic replacements")


if __name__ == "__main__":
    main()
