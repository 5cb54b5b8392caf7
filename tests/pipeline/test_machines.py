"""The same bytes on other CPUs: figures rebuilt under qemu's user-mode emulation of other CPU
models (its CPUID is what numpy, OpenBLAS, glibc and LLVM read to choose their code) equal the
committed results/ byte for byte; and without the machine pins the bytes do move, so the
comparison can fail.

The figures: fig17 (LAPACK least squares under mpmath: the file whose bytes moved with the
OpenBLAS kernel on a second computer) and fig12 (the numba integrators calling libm). qemu is
installed by `make emulator` (a dependency of `make test`); the tests skip where it cannot be.
"""
from __future__ import annotations

import platform
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import clone_env
from dipteran.pipeline import machine

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(__file__).with_name("emulated_figure.py")
FIGURES = ("fig17", "fig12")
#: profile -> qemu CPU model: x86-64 machines other than this one
PROFILES = {"avx2-off": "Nehalem", "avx512-off": "Haswell"}
QEMU = shutil.which("qemu-x86_64")

pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif((platform.system(), platform.machine()) not in machine.BYTE_IDENTICAL,
                       reason="the byte layer is promised on x86-64 Linux only"),
]


def _build(out: Path, env: dict, prefix=()) -> subprocess.CompletedProcess:
    return subprocess.run([*prefix, sys.executable, str(BUILD), str(ROOT), str(out), *FIGURES],
                          env=env, capture_output=True, text=True, timeout=1800)


def _differing(out: Path) -> list[str]:
    committed = {"csv": ROOT / "results" / "data", "png": ROOT / "results" / "figures",
                 "svg": ROOT / "results" / "figures"}
    return [f"{name}.{kind}" for name in FIGURES for kind, folder in committed.items()
            if (out / f"{name}.{kind}").read_bytes() != (folder / f"{name}.{kind}").read_bytes()]


@pytest.mark.skipif(QEMU is None, reason="qemu-x86_64 not installed (make emulator)")
@pytest.mark.parametrize("profile", PROFILES)
def test_emulated_cpu_rebuilds_the_committed_bytes(profile, tmp_path):
    env = machine.pinned_env(clone_env(ROOT))
    run = _build(tmp_path, env, prefix=(QEMU, "-cpu", PROFILES[profile]))
    assert run.returncode == 0, run.stderr[-3000:]
    assert _differing(tmp_path) == []


def test_without_the_pins_the_bytes_move(tmp_path):
    """This CPU's own choices (its AVX2 BLAS kernels, FMA libm) give other bytes than the
    committed, pinned ones: what the emulated rebuilds above would catch."""
    env = {**clone_env(ROOT), machine.SWITCH: "off"}
    env = {k: v for k, v in env.items() if k not in machine.PINS}
    cpu = set(open("/proc/cpuinfo").read().split())
    if not {"avx2", "fma"} <= cpu:
        pytest.skip("this CPU's own choices are the pinned ones (no AVX2/FMA)")
    run = _build(tmp_path, env)
    assert run.returncode == 0, run.stderr[-3000:]
    assert "fig17.csv" in _differing(tmp_path)
