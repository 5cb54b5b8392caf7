# dipteran: rebuild every figure, table and report of Han & Zhang from the derived model.
# Thin on purpose: configuration + validation, the rule files, and `all`.
from pathlib import Path

configfile: "config/config.yaml"


include: "workflow/rules/common.smk"
include: "workflow/rules/derive.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/free.smk"
include: "workflow/rules/experiment.smk"
include: "workflow/rules/sweeps.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/manifest.smk"


rule all:
    default_target: True
    input:
        DERIVATIONS,
        AUDIT,
        figure_outputs(FIGURES),
        ELLIPTIC_TABLE,
        REPORT,
        MANIFEST,


# every output of every rule, whichever rules file defines it, stays in place until its job
# replaces it atomically (see kept() in workflow/rules/common.smk)
keep_every_output(workflow.rules)


onerror:
    # a failed job's previous outputs, restored by Snakemake as if current, are deleted
    # (workflow/scripts/_log.py; kept() in workflow/rules/common.smk)
    from _log import remove_outputs_of_failed_jobs
    from snakemake.logging import logger as _logger

    remove_outputs_of_failed_jobs(snakemake_incomplete, say=_logger.warning)
