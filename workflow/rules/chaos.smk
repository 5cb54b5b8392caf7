# The heavy grids of Section 5.3 (Lyapunov map, basins) as chunk jobs and their gather.
# Each job is named after the figure that draws it; its config block figures.JOB sets the
# fidelity, the grids and `chunk` (grid points per job); the gathered table is the figure's
# `inputs: {grid: results/chaos/JOB.csv}`, so the generic figure rule pulls it in.
from dipteran.chaos import chunks as _chunks

#: CPU minutes per grid point at default fidelity for the `runtime` resource: measured 3.5e-4
#: (map) and 6e-6 (basins) on one core, with a margin of 3; publication grids cost ~20x more
_MINUTES_PER_POINT = {"ext_lyapunov_map": 1e-3, "ext_basins": 2e-5}


def _chunk_files(wildcards):
    n = _chunks.count(wildcards.job, config["figures"][wildcards.job])
    return [f"{RESULTS}/chaos/{wildcards.job}/chunk{i}.csv" for i in range(n)]


def _runtime(wildcards):
    cfg = config["figures"][wildcards.job]
    scale = 1 if cfg["fidelity"] == "default" else 20
    return max(1, int(round(_MINUTES_PER_POINT[wildcards.job] * cfg["chunk"] * scale)) + 1)


rule chaos_chunk:
    message: "Computing chunk {wildcards.i} of {wildcards.job}"
    input:
        code=import_closure(scripts=["chaos_chunk.py"]),
    output:
        temp(f"{RESULTS}/chaos/{{job}}/chunk{{i}}.csv"),   # only the gathered table is kept
    wildcard_constraints:
        job="|".join(_chunks.JOBS),
        i=r"\d+",
    threads: 1
    resources:
        mem_mb=600,
        runtime=_runtime,
    params:
        cfg=lambda wildcards: config["figures"][wildcards.job],
    log:
        f"{RESULTS}/logs/chaos/{{job}}/chunk{{i}}.log",
    script:
        "../scripts/chaos_chunk.py"


rule chaos_gather:
    message: "Gathering the chunks of {wildcards.job} -> {output}"
    input:
        code=import_closure(scripts=["chaos_gather.py"]),
        chunks=_chunk_files,
    output:
        kept(f"{RESULTS}/chaos/{{job}}.csv"),
    wildcard_constraints:
        job="|".join(_chunks.JOBS),
    threads: 1
    resources:
        mem_mb=400,
        runtime=2,
    params:
        cfg=lambda wildcards: config["figures"][wildcards.job],
    log:
        f"{RESULTS}/logs/chaos/{{job}}/gather.log",
    script:
        "../scripts/chaos_gather.py"
