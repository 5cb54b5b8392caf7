# The heavy grids of Section 5.3 (Lyapunov map, basins) as chunk jobs and their gather.
# Each job is named after the figure that draws it; its config block figures.JOB sets the
# fidelity, the grids and `chunk` (grid points per job); the gathered table is the figure's
# `inputs: {grid: results/chaos/JOB.csv}`, so the generic figure rule pulls it in.
# Their input and runtime functions live in common.smk (a rules file holds rules only).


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
