# The report: figures with captions, the audit table, a summary of the verdicts.

rule report:
    message: "Writing the report -> results/report/"
    input:
        figures=figure_outputs(FIGURES),
        captions=[f"workflow/report/{f}.rst" for f in FIGURES],
        audit=AUDIT,
        derivations=DERIVATIONS,
    output:
        html=REPORT[0],
        md=REPORT[1],
    params:
        figures=FIGURES,
    log:
        f"{RESULTS}/logs/report.log",
    script:
        "../scripts/report.py"
