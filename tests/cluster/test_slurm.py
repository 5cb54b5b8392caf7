"""The chunked sweeps run unchanged on a real Slurm: a single-node cluster is started on this
machine (workflow/cluster/local_slurm.sh), a reduced sweep is rebuilt through
snakemake-executor-plugin-slurm with profiles/slurm, and the outputs are byte-identical to the
same rebuild run locally. `make test-cluster` runs this; it skips, saying why, where Slurm is not
installed (Debian: apt-get install slurm-wlm munge)."""
from __future__ import annotations

import filecmp
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import clone_env, tracked_copy

ROOT = Path(__file__).resolve().parents[2]
SNAKEMAKE = Path(sys.executable).with_name("snakemake")
SLURM = ROOT / "workflow" / "cluster" / "local_slurm.sh"
#: the reduced sweep: every chunked sweep (rules/sweeps.smk), the grids shrunk so that each
#: still has several chunk jobs, gathered deterministically
TARGETS = ["results/chaos/ext_lyapunov_map.csv", "results/chaos/ext_basins.csv",
           "results/bifurcation/ext_region_map.csv", "results/forced/ext_forced_response.json"]
REDUCED = """
figures:
  ext_lyapunov_map:
    grids:
      default: {Omega: {min: 0.6, max: 1.4, n: 5}, M0: {min: 0.05, max: 0.4, n: 4},
                initial: 1, transient: 20, periods: 40}
    chunk: 6
  ext_basins:
    grids:
      default: {n: 24, periods: 10}
    chunk: 150
  ext_region_map:
    alpha: {min: 0.01, max: 3.0, n: 61}
    beta: {min: 0.01, max: 3.0, n: 31}
    chunk: 93
"""

pytestmark = pytest.mark.cluster


def _snakemake(cwd: Path, env: dict, *args) -> subprocess.CompletedProcess:
    env = {**clone_env(cwd), **env}
    (cwd / "reduced.yaml").write_text(REDUCED)
    return subprocess.run([str(SNAKEMAKE), *TARGETS, *args, "--configfile", "reduced.yaml"],
                          cwd=cwd, env=env, capture_output=True, text=True, timeout=1800)


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    if not all(shutil.which(x) for x in ("slurmctld", "slurmd", "munged", "sbatch")):
        pytest.skip("Slurm is not installed (apt-get install slurm-wlm munge)")
    state = tmp_path_factory.mktemp("slurm")
    up = subprocess.run([str(SLURM), "start", str(state)], capture_output=True, text=True,
                        timeout=120)
    if up.returncode != 0:
        pytest.skip(f"a local Slurm could not be started: {up.stderr.strip()[-500:]}")
    yield {"SLURM_CONF": str(state / "slurm.conf"),
           "PATH": f"{state / 'bin'}{os.pathsep}{os.environ['PATH']}"}
    subprocess.run([str(SLURM), "stop", str(state)], capture_output=True, timeout=60)


def _outputs(repo: Path) -> list[str]:
    res = repo / "results"
    return sorted(str(p.relative_to(res)) for p in res.rglob("*")
                  if p.is_file() and not str(p.relative_to(res)).startswith("logs"))


def test_a_reduced_sweep_through_slurm_is_byte_identical_to_a_local_run(cluster, tmp_path):
    local = tracked_copy(tmp_path / "local")
    run = _snakemake(local, {}, "--cores", "2")
    assert run.returncode == 0, run.stderr[-3000:]
    remote = tracked_copy(tmp_path / "slurm")
    run = _snakemake(remote, cluster, "--profile", "profiles/slurm", "--slurm-no-account",
                     "--jobs", "4")
    assert run.returncode == 0, run.stderr[-3000:]
    log = run.stdout + run.stderr
    submitted = log.count("has been submitted with SLURM jobid")
    planned = int(re.search(r"^total\s+(\d+)", log, re.M).group(1))     # Snakemake's job stats
    assert submitted == planned >= 20, log[-3000:]   # every chunk and gather went through Slurm
    names = _outputs(local)
    assert names and names == _outputs(remote)
    match, mismatch, errors = filecmp.cmpfiles(local / "results", remote / "results", names,
                                               shallow=False)
    assert not mismatch and not errors, (mismatch, errors)
