# Bench data (Section 6): validated at parse time, so a bad file stops the run before any job,
# and once per content (formats.bench_files: a file already validated costs a hash); processed,
# fitted, compared with theory.  The folder is config experimental_dir.  The validation imports
# no model code (formats + units; frictionless only when a table is validated).

from dipteran.experiment import formats as _formats

EXPERIMENTAL_DIR = config.get("experimental_dir", "data/experimental")
#: a measurement is validated once per content (its stamp here): not at every parse
BENCH_STAMPS = ".snakemake/dipteran-validated"
try:
    BENCH_FILES = [str(f) for f in _formats.bench_files(EXPERIMENTAL_DIR, BENCH_STAMPS)]
except _formats.DataError as _err:
    raise WorkflowError(f"bench data (config experimental_dir = {EXPERIMENTAL_DIR}): {_err}")
EXPERIMENT = f"{RESULTS}/experiment"
EXPERIMENT_PROCESSED = {n: f"{EXPERIMENT}/{n}.csv" for n in _formats.PROCESSED} | {
    "meta": f"{EXPERIMENT}/meta.json"}


rule experiment_process:
    message: "Processing the bench data in {params.folder} -> {EXPERIMENT}/"
    input:
        code=import_closure(scripts=["experiment_process.py"]),
        data=BENCH_FILES,
    output:
        **EXPERIMENT_PROCESSED,
    params:
        # the folder the validated bench files are in (inferred from them, not hard-coded)
        folder=lambda wildcards, input: os.path.dirname(input.data[0]),
    threads: rule_resources("experiment_process")["threads"]
    resources:
        mem_mb=rule_resources("experiment_process")["mem_mb"],
        runtime=rule_resources("experiment_process")["runtime"],
    log:
        f"{RESULTS}/logs/experiment_process.log",
    script:
        "../scripts/experiment_process.py"


rule experiment_fit:
    message: "Fitting the model to the bench data; residual statistics -> {output.residuals}"
    input:
        code=import_closure(scripts=["experiment_fit.py"]),
        **EXPERIMENT_PROCESSED,
    output:
        fit=f"{EXPERIMENT}/fit.csv",
        theory=f"{EXPERIMENT}/theory_forced.csv",
        predictions=f"{EXPERIMENT}/predictions.csv",
        residuals=f"{RESULTS}/tables/experiment_residuals.csv",
    params:
        cfg=config["experiment"],
    threads: rule_resources("experiment_fit")["threads"]
    resources:
        mem_mb=rule_resources("experiment_fit")["mem_mb"],
        runtime=rule_resources("experiment_fit")["runtime"],
    log:
        f"{RESULTS}/logs/experiment_fit.log",
    script:
        "../scripts/experiment_fit.py"


rule synthetic_data:
    # opt-in (not in `all`): the SYNTHETIC data set of the virtual prototype; the committed
    # copy in data/experimental/ is refreshed by copying results/synthetic/* there
    message: "Measuring the virtual prototype -> {output}"
    input:
        code=import_closure(scripts=["experiment_synthetic.py"]),
    output:
        directory(f"{RESULTS}/synthetic"),
    params:
        cfg=config["experiment"]["synthetic"],
    threads: rule_resources("synthetic_data")["threads"]
    resources:
        mem_mb=rule_resources("synthetic_data")["mem_mb"],
        runtime=rule_resources("synthetic_data")["runtime"],
    log:
        f"{RESULTS}/logs/synthetic_data.log",
    script:
        "../scripts/experiment_synthetic.py"
