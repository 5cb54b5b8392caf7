# The report: figures with captions, the audit table, a summary of the verdicts.
# Inputs: every figure's outputs, the captions, the audit, and the report code itself.


rule report:
    message: "Writing the report -> results/report/"
    input:
        figures=figure_outputs(FIGURES),
        captions=[f"workflow/report/{f}.rst" for f in FIGURES],
        audit=AUDIT,
        derivations=DERIVATIONS,
        code=import_closure("dipteran.pipeline.report", scripts=["report.py"]),
    output:
        html=kept(REPORT[0]),
        md=kept(REPORT[1]),
    params:
        figures=FIGURES,
    threads: rule_resources("report")["threads"]
    resources:
        mem_mb=rule_resources("report")["mem_mb"],
        runtime=rule_resources("report")["runtime"],
    log:
        f"{RESULTS}/logs/report.log",
    script:
        "../scripts/report.py"
