# The report: figures with captions, the audit table, a summary of the verdicts.
# Inputs: every figure's outputs, the captions, the audit, and the report code itself.


rule report:
    message: "Writing the report -> results/report/"
    input:
        figures=figure_outputs(FIGURES),
        captions=[f"workflow/report/{f}.rst" for f in FIGURES],
        audit=AUDIT,
        derivations=DERIVATIONS,
        code=import_closure("dipteran.pipeline.report", "dipteran.pipeline.provenance",
                            scripts=["report.py"]),
        paper_figures="workflow/report/paper_figures.yaml",
        lock="requirements.lock",
        notebooks=sorted(str(p) for p in Path(workflow.basedir, "notebooks").glob("*.py")),
        # the bench tables the experiment section reads (its data hash is checked across them)
        bench=[*EXPERIMENT_PROCESSED.values(), f"{EXPERIMENT}/fit.csv",
               f"{RESULTS}/tables/experiment_residuals.csv"],
    output:
        html=kept(REPORT[0]),
        md=kept(REPORT[1]),
        erratum=kept(REPORT[2]),
    params:
        figures=FIGURES,
        # what the results were built from (dipteran.pipeline.provenance): a change of any
        # source file or of the config reruns the report
        source=source_hash(Path(workflow.basedir)),
        config=config_hash(config),
    threads: rule_resources("report")["threads"]
    resources:
        mem_mb=rule_resources("report")["mem_mb"],
        runtime=rule_resources("report")["runtime"],
    log:
        f"{RESULTS}/logs/report.log",
    script:
        "../scripts/report.py"
