"""The machine's part in the bits of a result, and the pins that take it out.

A result may depend on the CPU only through code that picks its instructions at run time. The
rebuild has four such places, each pinned here to code that every x86-64 CPU numpy supports
(its X86_V2 wheel baseline: SSE4.2) runs the same way:

* OpenBLAS (bundled twice: numpy's and scipy's) is built DYNAMIC_ARCH and chooses a kernel
  family for the CPU (Haswell/Zen, SkylakeX, ...); the families block and sum differently, so
  ``solve``, ``lstsq``, ``eig`` differ in the last bits (seen: fig17, the fits).
  ``OPENBLAS_CORETYPE=Nehalem`` and one BLAS thread.
* numpy dispatches its ufunc loops at run time (X86_V3 = AVX2, X86_V4 = AVX-512 with SVML's
  transcendental functions). ``NPY_ENABLE_CPU_FEATURES=X86_V2``: the baseline loops only.
* glibc's libm selects FMA and AVX variants of sin, cos, exp, log, pow, atan, ... by ifunc;
  they round differently from the SSE2 ones (seen: a hash over 4.2e7 values of 14 functions
  changes). The numba kernels call them. ``GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX,...``: the
  SSE2 variants. It acts only on a process started with it: set it before the job starts.
* numba compiles for the host CPU. Without fastmath LLVM neither fuses nor reassociates, and
  no output moved with ``NUMBA_CPU_NAME`` (generic, haswell, skylake-avx512); pinned to
  ``generic`` anyway, which also makes its on-disk cache valid on every x86-64 machine.

Thread counts do not move bits here: no kernel reduces in parallel (no ``prange``), and BLAS is
held to one thread. What is left to a machine beyond these (another architecture, another libm)
is met by rounding the quantities that cannot be bit-stable to their own error and by the
tolerance layer of `dipteran.pipeline.diffing`.

``DIPTERAN_MACHINE_PINS=off`` leaves the machine's own choices in place: for measuring what the
pins cost (README) and for showing that without them the bytes move; never for a rebuild.

`pinned_env()` is applied by the Snakefile (every job inherits it) and by `python -m
dipteran.pipeline.machine CMD ...` (the Makefile runs the tests through it); `profile()` is what
``rebuild.done.json`` records, `effective()` the machine-independent part the report shows.
"""
from __future__ import annotations

import os
import platform
import sys
from pathlib import Path

#: variable -> value, every one of them read by a library when a process starts
PINS = {
    "OPENBLAS_CORETYPE": "Nehalem",
    "OPENBLAS_NUM_THREADS": "1",
    "NPY_ENABLE_CPU_FEATURES": "X86_V2",
    "GLIBC_TUNABLES": "glibc.cpu.hwcaps=-AVX,-AVX2,-FMA,-FMA4,-AVX512F",
    "NUMBA_CPU_NAME": "generic",
}
SWITCH = "DIPTERAN_MACHINE_PINS"
#: architectures whose pinned rebuild is byte-identical to the committed one (the first layer)
BYTE_IDENTICAL = {("Linux", "x86_64")}


def pins_on(env=os.environ) -> bool:
    """False only where the user asked for the machine's own choices (SWITCH=off)."""
    return env.get(SWITCH, "on").lower() != "off"


def pinned_env(env=None) -> dict[str, str]:
    """`env` (default os.environ) with the pins set, on x86-64 Linux (elsewhere the variables
    mean nothing or something else) and unless switched off. A value the machine had set for a
    pinned variable is kept as DIPTERAN_MACHINE_<NAME>, for `profile()`."""
    env = dict(os.environ if env is None else env)
    if pins_on(env) and (platform.system(), platform.machine()) in BYTE_IDENTICAL:
        for k, v in PINS.items():
            if env.get(k, v) != v:
                env[f"DIPTERAN_MACHINE_{k}"] = env[k]
        env.update(PINS)
    return env


def missing_pins(env=os.environ) -> list[str]:
    """The pins this process should have started with and did not ('NAME=value')."""
    want = pinned_env(env)
    return [f"{k}={want[k]}" for k in PINS if k in want and env.get(k) != want[k]]


def byte_identical_here() -> bool:
    """True where a pinned rebuild must equal the committed bytes (the first layer)."""
    return (platform.system(), platform.machine()) in BYTE_IDENTICAL and pins_on()


def _cpuinfo() -> dict[str, str]:
    info = {}
    with_file = Path("/proc/cpuinfo")
    if with_file.is_file():
        for line in with_file.read_text().splitlines():
            key, _, value = line.partition(":")
            info.setdefault(key.strip(), value.strip())
    return info


def _blas() -> list[dict]:
    """Each loaded BLAS (numpy's and scipy's): its kernel family in effect and threads."""
    import numpy  # noqa: F401  (loads numpy's OpenBLAS)
    import scipy.linalg  # noqa: F401  (loads scipy's)
    from threadpoolctl import threadpool_info
    return sorted(({"library": Path(i["filepath"]).name.split("-")[0], "version": i["version"],
                    "core": i.get("architecture"), "threads": i["num_threads"]}
                   for i in threadpool_info() if i["user_api"] == "blas"),
                  key=lambda b: b["library"])


def _numpy_dispatch() -> dict:
    from numpy._core._multiarray_umath import __cpu_baseline__, __cpu_dispatch__
    from numpy._core._multiarray_umath import __cpu_features__
    return {"baseline": list(__cpu_baseline__),
            "in_effect": [f for f in __cpu_dispatch__ if __cpu_features__.get(f)]}


def effective() -> dict:
    """What decides the bits, as in effect in this process: the same on every x86-64 Linux
    machine under the pins (so a committed report can carry it)."""
    import numba
    return {"architecture": platform.machine(), "system": platform.system(),
            "libc": " ".join(platform.libc_ver()),
            "numpy_dispatch": _numpy_dispatch(), "blas": _blas(),
            "numba_cpu": numba.config.CPU_NAME or "host",
            "libm_hwcaps": os.environ.get("GLIBC_TUNABLES", "") if "glibc" in
            platform.libc_ver()[0] else "",
            "pins": "on" if byte_identical_here() else "off"}


def profile() -> dict:
    """The whole machine profile: `effective()` plus the host itself (CPU model and flags,
    what numpy's dispatch finds, what the machine set for the pinned variables before the pins,
    the thread caps and versions), for ``rebuild.done.json``."""
    import numba
    import numpy
    import scipy
    cpu = _cpuinfo()
    return {**effective(),
            "cpu_model": cpu.get("model name", platform.processor()),
            "cpu_flags": sorted(cpu.get("flags", "").split()),
            "cpus": os.cpu_count(),
            "machine_set": {k: os.environ.get(f"DIPTERAN_MACHINE_{k}") for k in PINS
                            if os.environ.get(f"DIPTERAN_MACHINE_{k}")},
            "thread_caps": {k: os.environ[k] for k in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS",
                                                       "MKL_NUM_THREADS", "NUMBA_NUM_THREADS")
                            if k in os.environ},
            "versions": {"python": platform.python_version(), "numpy": numpy.__version__,
                         "scipy": scipy.__version__, "numba": numba.__version__}}


def exec_pinned(argv: list[str]) -> None:
    """Replace this process by `argv` run with the pins."""
    os.execvpe(argv[0], argv, pinned_env())


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: python -m dipteran.pipeline.machine COMMAND [ARGS...]  (runs COMMAND "
                 "with the machine pins)\n       python -m dipteran.pipeline.machine --profile")
    if sys.argv[1] == "--profile":            # of a process started with the pins
        if missing_pins():
            exec_pinned([sys.executable, "-m", "dipteran.pipeline.machine", "--profile"])
        import json
        print(json.dumps(profile(), indent=1))
    else:
        exec_pinned(sys.argv[1:])
