# The heavy sweeps as chunk jobs and their deterministic gather (dipteran.pipeline.chunks):
# the Lyapunov map and the basins (Section 5.3), the region map (Section 4), the forced
# response (Section 5.2).  Each job is named after the figure that draws it; its config block
# figures.JOB sets `chunk` (items per job); the gathered file is the figure's
# `inputs: {KEY: results/FOLDER/JOB.EXT}`, so the generic figure rule pulls it in.
# Their input, resource and path functions live in common.smk (a rules file holds rules only).


rule sweep_chunk:
    message: "Computing chunk {wildcards.i} of {wildcards.job}"
    input:
        code=import_closure(scripts=["sweep_chunk.py"]),
    output:
        temp(f"{RESULTS}/{{folder}}/{{job}}/chunk{{i}}.{{ext}}"),   # only the gather is kept
    wildcard_constraints:
        folder="|".join(sorted({j.folder for j in _chunks.JOBS.values()})),
        job="|".join(_chunks.JOBS),
        i=r"\d+",
        ext="csv|json",
    threads: 1
    resources:
        mem_mb=_chunk_mem_mb,
        runtime=_chunk_runtime,
    params:
        cfg=_chunk_config,
    log:
        f"{RESULTS}/logs/{{folder}}/{{job}}/chunk{{i}}.{{ext}}.log",
    script:
        "../scripts/sweep_chunk.py"


rule sweep_gather:
    message: "Gathering the chunks of {wildcards.job} -> {output}"
    input:
        code=import_closure(scripts=["sweep_gather.py"]),
        chunks=_chunk_files,
    output:
        kept(f"{RESULTS}/{{folder}}/{{job}}.{{ext}}"),
    wildcard_constraints:
        folder="|".join(sorted({j.folder for j in _chunks.JOBS.values()})),
        job="|".join(_chunks.JOBS),
        ext="csv|json",
    threads: 1
    resources:
        mem_mb=400,
        runtime=2,
    params:
        cfg=_chunk_config,
    log:
        f"{RESULTS}/logs/{{folder}}/{{job}}/gather.{{ext}}.log",
    script:
        "../scripts/sweep_gather.py"
