"""`make`: check the generated kernels, then run Snakemake so that it resumes after any
interruption (kill -9, Ctrl-C, out of memory) without the user typing --unlock or
--rerun-incomplete.

  1. `python -m dipteran.core.codegen --check`: the numba kernels match the sympy model.
  2. One `make` at a time: an exclusive lock on .snakemake/dipteran-make.lock, held by the
     Snakemake process itself (the file descriptor survives exec) until it exits.
  3. A stale Snakemake lock (.snakemake/locks/*, left by a killed run) is removed with
     `snakemake --unlock` only when no Snakemake process runs in this directory; otherwise the
     run stops and names the live processes.
  4. `snakemake --rerun-incomplete ...` with the machine pins (dipteran.pipeline.machine; the
     Snakefile sets them again for a bare `snakemake`): jobs that were cut off are rerun.  Their outputs were
     never deleted (rules flag them `update`, jobs write them atomically), so a committed result
     stays in place, old or new, at every moment.

Usage: python workflow/scripts/rebuild.py [snakemake arguments, e.g. --cores 2 fig02]
"""
from __future__ import annotations

import fcntl
import os
import subprocess
import sys
from pathlib import Path

from dipteran.pipeline.machine import pinned_env

ROOT = Path(__file__).resolve().parents[2]
BIN = Path(sys.executable).parent
SNAKEMAKE = BIN / "snakemake"


def live_snakemake(root: Path, exclude=()) -> list[str]:
    """'pid: command' of every running Snakemake process whose working directory is `root`
    (Linux /proc; elsewhere every Snakemake process of the user counts, to be safe)."""
    found = []
    proc = Path("/proc")
    if proc.is_dir():
        for d in proc.iterdir():
            if not d.name.isdigit() or int(d.name) in exclude:
                continue
            try:
                args = (d / "cmdline").read_bytes().split(b"\0")
                cwd = os.readlink(d / "cwd")
            except OSError:
                continue
            cmd = " ".join(a.decode(errors="replace") for a in args if a)
            if "snakemake" in cmd and "rebuild.py" not in cmd and Path(cwd) == root:
                found.append(f"{d.name}: {cmd[:120]}")
        return found
    out = subprocess.run(["ps", "-eo", "pid=,args="], capture_output=True, text=True).stdout
    return [ln.strip() for ln in out.splitlines()
            if "snakemake" in ln and "rebuild.py" not in ln
            and int(ln.split()[0]) not in exclude]


def main(args: list[str]) -> int:
    os.chdir(ROOT)
    env = pinned_env()
    check = subprocess.run([sys.executable, "-m", "dipteran.core.codegen", "--check"], env=env)
    if check.returncode:
        print("make: the generated kernels do not match the model; run "
              "`python -m dipteran.core.codegen` and commit the result", file=sys.stderr)
        return check.returncode
    state = ROOT / ".snakemake"
    state.mkdir(exist_ok=True)
    fd = os.open(state / "dipteran-make.lock", os.O_RDWR | os.O_CREAT, 0o644)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        print("make: another `make` is running in this directory; wait for it to finish",
              file=sys.stderr)
        return 1
    if any((state / "locks").glob("*")):
        live = live_snakemake(ROOT, exclude={os.getpid()})
        if live:
            print("make: Snakemake is running in this directory (it holds the lock):\n  "
                  + "\n  ".join(live), file=sys.stderr)
            return 1
        print("make: removing the lock left by an interrupted run (no Snakemake is running)")
        subprocess.run([str(SNAKEMAKE), "--unlock", "--quiet"], check=True,
                       stdout=subprocess.DEVNULL)
    os.set_inheritable(fd, True)          # the make lock is held until Snakemake exits
    os.execve(SNAKEMAKE, [str(SNAKEMAKE), "--rerun-incomplete", *args], env)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
