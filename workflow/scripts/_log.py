"""The start of every rule script: the job's thread count for numba and OpenMP (the
rule's `threads:`, so two jobs on two cores do not each spin up every core), and the script's
logging and warnings sent to the rule's log file; a job started without the machine pins
(dipteran.pipeline.machine) is refused.  Call it before importing numpy.

It also marks the job as running, as soon as a rule script imports this module (before the
library it runs, whose import may fail): `.snakemake/dipteran-jobs/KEY.json` (KEY: a hash of
the job's output paths; rule, outputs, pid, start), removed when the script ends normally with
every output in place, kept when it raises (the failure recorded) or is killed.  When a job
fails, Snakemake restores the previous version of its `update`-flagged outputs (kept() in
workflow/rules/common.smk) with a fresh time stamp and records it as finished: a later run
would count it as current.  The Snakefile's `onerror:` calls `remove_outputs_of_failed_jobs`,
which deletes those outputs, so the next run rebuilds them."""
import atexit
import hashlib
import json
import logging
import os
import shutil
import sys
import time
import warnings
from pathlib import Path

from dipteran.pipeline.io import write_text
from dipteran.pipeline.machine import missing_pins

# OpenBLAS is held to one thread by the machine pins (dipteran.pipeline.machine)
THREAD_VARIABLES = ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS")
#: the running jobs' markers, relative to the working directory of the run
MARKERS = Path(".snakemake") / "dipteran-jobs"
_MARKED: set[Path] = set()


def to_log(snakemake):
    mark_running(snakemake.rule, list(snakemake.output))   # first: any failure below counts
    missing = missing_pins()
    if missing:                           # started around the Snakefile, which sets them
        raise RuntimeError(f"rule {snakemake.rule}: the job started without the machine pins "
                           f"({', '.join(missing)}); its bytes would depend on this CPU. Run it "
                           "through snakemake or make (dipteran.pipeline.machine)")
    threads = max(1, int(snakemake.threads))
    numba_loaded = "numba" in sys.modules
    for var in THREAD_VARIABLES:
        # numba reads its variable once, at import; changed later, the next compilation refuses
        # it ("Cannot set NUMBA_NUM_THREADS ... once the threads have been launched")
        if not (numba_loaded and var == "NUMBA_NUM_THREADS"):
            os.environ[var] = str(threads)
    if numba_loaded:                      # imported already (by the script preamble): cap it
        import numba
        numba.set_num_threads(min(threads, numba.config.NUMBA_NUM_THREADS))
    logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, force=True,
                        format="%(levelname)s %(name)s: %(message)s")
    logging.captureWarnings(True)
    warnings.simplefilter("default")
    return logging.getLogger(snakemake.rule)


# -- the running job's marker --------------------------------------------------------------

def marker_path(outputs, root=".") -> Path:
    """The marker of the job writing `outputs` (paths as the rule names them)."""
    key = hashlib.sha256("\0".join(sorted(map(str, outputs))).encode()).hexdigest()[:16]
    return Path(root) / MARKERS / f"{key}.json"


def mark_running(rule: str, outputs, root=".") -> Path:
    """Write this job's marker (atomically) and arrange its end: removed at a normal exit with
    every output present; kept, with the failure recorded, after an uncaught exception (a
    sys.excepthook chained to the previous one) or an exit that left an output missing; kept
    as it is when the process is killed (nothing runs). A sys.exit(1) would count as a normal
    end (Python calls no hook for it): rule scripts raise instead."""
    outputs = [str(f) for f in outputs]
    path = marker_path(outputs, os.path.abspath(root))     # absolute: a later chdir is harmless
    if path in _MARKED:                   # marked when this module was imported
        return path
    _MARKED.add(path)
    where = [os.path.join(os.path.abspath(root), f) for f in outputs]
    record = {"rule": rule, "outputs": outputs, "pid": os.getpid(), "start": time.time()}
    path.parent.mkdir(parents=True, exist_ok=True)
    write_text(path, json.dumps(record, indent=1) + "\n")
    failed = []
    previous = sys.excepthook

    def hook(kind, value, tb):
        try:
            failed.append(f"{kind.__name__}: {value}")
            write_text(path, json.dumps({**record, "failed": failed[0]}, indent=1) + "\n")
        finally:
            previous(kind, value, tb)

    def at_exit():
        if failed:
            return
        absent = [f for f, p in zip(outputs, where) if not os.path.exists(p)]
        if absent:                        # Snakemake fails the job and restores the others
            write_text(path, json.dumps({**record, "failed": f"ended without writing "
                                         f"{', '.join(absent)}"}, indent=1) + "\n")
        else:
            path.unlink(missing_ok=True)

    sys.excepthook = hook
    atexit.register(at_exit)
    return path


def read_markers(root=".") -> list[tuple[Path, dict]]:
    """(marker, record) of every job marker left under `root`, oldest first."""
    out = []
    for p in sorted((Path(root) / MARKERS).glob("[!.]*.json")):   # not a write's temporary
        try:
            out.append((p, json.loads(p.read_text())))
        except (OSError, ValueError):     # written atomically: only an alien file gets here
            continue
    return sorted(out, key=lambda pr: pr[1].get("start", 0))


def remove_outputs_of_failed_jobs(incomplete, root=".", say=print) -> list[str]:
    """After a failed run (the Snakefile's `onerror:`): for every job marker left, delete the
    outputs it lists and the marker, with one line (`say`) per deleted file; returns those.

    `incomplete(paths)` is the subset of `paths` that Snakemake marks as incomplete (its job
    started and was never finished: the run was killed or interrupted). Such a job is left
    alone: Snakemake reruns it (make's --rerun-incomplete) before counting its outputs, the
    rerun replaces the marker, and its outputs stay in place, committed ones included.  Only a
    job that Snakemake finished as failed, with its previous outputs restored from the backup
    under a fresh time stamp, loses them."""
    removed = []
    for marker, record in read_markers(root):
        outputs = record.get("outputs", [])
        if incomplete(outputs):
            continue
        for f in outputs:
            p = Path(root) / f
            if p.is_dir() and not p.is_symlink():
                shutil.rmtree(p)
            elif p.exists() or p.is_symlink():
                p.unlink()
            else:
                continue
            removed.append(f)
            say(f"removed {f}: its job failed; the previous version is not current "
                "(git checkout restores the committed one)")
        marker.unlink(missing_ok=True)
    return removed


# A rule script imports this module first, before the library it runs: its job is marked now,
# so that an error while importing that library (before to_log) is a failure like any other.
_job = getattr(sys.modules.get("__main__"), "snakemake", None)   # the script's preamble sets it
if type(_job).__module__ == "snakemake.iocontainers" and type(_job).__name__ == "Snakemake":
    mark_running(_job.rule, list(_job.output))
