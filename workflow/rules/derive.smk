# The model derived from its Lagrangian, and the audit of the paper's printed equations.

rule derivations:
    message: "Deriving the model from its Lagrangian -> {output.md}"
    input:
        LIB,
    output:
        md=DERIVATIONS,
    log:
        f"{RESULTS}/logs/derivations.log",
    script:
        "../scripts/derivations.py"


rule audit:
    message: "Auditing every printed equation against the derivation -> {output.csv}"
    input:
        LIB,
    output:
        csv=AUDIT,
        md=f"{RESULTS}/tables/equation_audit.md",
    params:
        audit=config["audit"],
    log:
        f"{RESULTS}/logs/audit.log",
    script:
        "../scripts/audit.py"
