# Shared helpers: configuration validated before any job runs, figure registry, paths, the
# exact inputs of each rule (the import closure of the code it runs), threads and resources.
# Parsing stays cheap (`snakemake -n` on an up-to-date tree in about a second): nothing of the
# model is imported here; figure sections and imports are read from the sources
# (workflow/scripts/_deps.py).
import os
import sys

from dipteran.pipeline.config import ConfigError, origin, validate_workflow_config
from dipteran.pipeline.machine import pinned_env
from dipteran.pipeline.provenance import config_hash, source_hash

# a --configfile is layered over config/config.yaml: the merged result is what is validated,
# and an error names the file the offending key came from
# (in order of precedence: the Snakefile's `configfile:`, then each --configfile)
_CLI_FILES = [str(f) for f in workflow.config_settings.configfiles]
CONFIG_FILES = [str(f) for f in workflow.configfiles if str(f) not in _CLI_FILES] + _CLI_FILES
try:
    validate_workflow_config(config, CONFIG_FILES, Path(workflow.basedir) / "config" / "schema.yaml")
except ConfigError as _err:
    raise WorkflowError(str(_err))
os.environ.update(DIPTERAN_CONFIGFILES=os.pathsep.join(CONFIG_FILES))   # errors inside jobs
# every job starts with the machine pins (dipteran.pipeline.machine): the same bytes on any CPU
os.environ.update(pinned_env())

RESULTS = "results"
DERIVATIONS = f"{RESULTS}/derivations/derivations.md"
AUDIT = f"{RESULTS}/tables/equation_audit.csv"
REPORT = [f"{RESULTS}/report/index.html", f"{RESULTS}/report/README.md",
          f"{RESULTS}/report/erratum.html"]
MATPLOTLIBRC = "workflow/dipteran/pipeline/matplotlibrc"

sys.path.insert(0, str(Path(workflow.basedir, "workflow", "scripts")))
from _deps import import_closure, package_modules, section as _section_of  # noqa: E402


def _section(name: str) -> str:
    try:
        return _section_of(name)
    except ValueError as err:
        raise WorkflowError(str(err))


#: figure -> paper section (the report's category): every configured figure, in paper order
#: (by section, paper figures before extensions); one rule per figure (figures.smk)
_SECTIONS = {name: _section(name) for name in config["figures"]}
FIGURES = {name: _SECTIONS[name] for name in sorted(
    _SECTIONS, key=lambda n: (_SECTIONS[n], n.startswith("ext_"), n))}

#: threads and resources of a rule: config `resources: {default: {...}, RULE: {...}}`
_RESOURCES = {"threads": 1, "mem_mb": 2000, "runtime": 15}


def rule_resources(rule_name: str) -> dict:
    """threads, mem_mb and runtime (minutes) for `rule_name`: the defaults,
    overridden by the config's resources.default, then by resources.RULE."""
    table = config.get("resources", {})
    return {**_RESOURCES, **table.get("default", {}), **table.get(rule_name, {})}


def kept(path):
    """An output that Snakemake must not delete before its job runs (flag `update`): the job
    writes it atomically (dipteran.pipeline.io), so the previous, committed version stays in
    place until the new one replaces it.

    Interrupted (Ctrl-C, kill -9 of make or Snakemake with its jobs, a closed terminal): the
    previous version stays, and Snakemake marks the output incomplete, so the next `make`
    (--rerun-incomplete) reruns the job before anything counts it; no committed file is ever
    missing.  Failed (the script raised, or its process alone was killed, e.g. by the
    out-of-memory killer, while Snakemake ran on): Snakemake restores the previous version from
    its backup, with a fresh time stamp, and records the job as finished, so a later run would
    count that old output as current.  The job's marker (to_log, workflow/scripts/_log.py)
    survives the failure, and the Snakefile's `onerror:` (which Snakemake also calls after a
    Ctrl-C) deletes the outputs it lists unless Snakemake still marks them incomplete: the next
    run rebuilds them, and `git checkout` brings back the committed ones."""
    return update(path)


def keep_every_output(rules):
    """Flag every output of `rules` as kept (what kept() does for one path), unless it is a
    temp(), pipe() or service() file, which Snakemake must manage itself."""
    for r in rules:
        for f in r.output:
            if not {"temp", "pipe", "service"} & set(f.flags):
                f.set_flags({**f.flags, "update": True})


def snakemake_incomplete(paths) -> set:
    """The `paths` that Snakemake marks incomplete (job started, never finished: it reruns
    them). Snakemake's own record, read through its private API (pinned in requirements.lock;
    tests/pipeline/test_stale.py notices a change)."""
    persistence = workflow.persistence
    persistence._clear_cache()
    return persistence._filter_incomplete_keys([str(p) for p in paths])


def figure_outputs(names):
    """Every file that the figure contract asks of the figures `names`."""
    out = []
    for name in names:
        out += [f"{RESULTS}/figures/{name}.png", f"{RESULTS}/figures/{name}.svg",
                f"{RESULTS}/data/{name}.csv"]
    return out


# -- the chunked sweeps of sweeps.smk: each chunk's config, inputs and resources -----------
from dipteran.pipeline import chunks as _chunks

# a sweep whose estimated cost is beyond config `budget` is refused before any job
for _job in _chunks.JOBS:
    if _job in config["figures"]:
        try:
            _chunks.check_budget(_job, config["figures"][_job], config["budget"])
        except ValueError as _err:
            raise WorkflowError(f"{origin(['figures', _job], CONFIG_FILES)}: {_err}")


def _chunk_config(wildcards):
    """The figure block of the job; refuses a folder or extension that is not the job's."""
    job = _chunks.job(wildcards.job)
    if (wildcards.folder, wildcards.ext) != (job.folder, job.ext):
        raise WorkflowError(f"{wildcards.job} is gathered to {job.gathered}, not "
                            f"{RESULTS}/{wildcards.folder}/{wildcards.job}.{wildcards.ext}")
    return config["figures"][wildcards.job]


def _chunk_files(wildcards):
    n = _chunks.count(wildcards.job, _chunk_config(wildcards))
    return [f"{RESULTS}/{wildcards.folder}/{wildcards.job}/chunk{i}.{wildcards.ext}"
            for i in range(n)]


def _chunk_runtime(wildcards):
    return _chunks.runtime(wildcards.job, _chunk_config(wildcards))


def _chunk_mem_mb(wildcards):
    return _chunks.job(wildcards.job).mem_mb
