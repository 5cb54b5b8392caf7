# The model derived from its Lagrangian, and the audit of the paper's printed equations.
# Inputs: the import closure of the code each rule runs (the audit engine imports its
# evidence modules dipteran.audit.* by name, so all of them count).


rule derivations:
    message: "Deriving the model from its Lagrangian -> {output.md}"
    input:
        code=import_closure("dipteran.pipeline.derivations", scripts=["derivations.py"]),
    output:
        md=kept(DERIVATIONS),
    threads: rule_resources("derivations")["threads"]
    resources:
        mem_mb=rule_resources("derivations")["mem_mb"],
        runtime=rule_resources("derivations")["runtime"],
    log:
        f"{RESULTS}/logs/derivations.log",
    script:
        "../scripts/derivations.py"


rule audit:
    message: "Auditing every printed equation against the derivation -> {output.csv}"
    input:
        code=import_closure(*package_modules("dipteran.audit"), scripts=["audit.py"]),
    output:
        csv=kept(AUDIT),
        md=kept(f"{RESULTS}/tables/equation_audit.md"),
    params:
        audit=config["audit"],
    threads: rule_resources("audit")["threads"]
    resources:
        mem_mb=rule_resources("audit")["mem_mb"],
        runtime=rule_resources("audit")["runtime"],
    log:
        f"{RESULTS}/logs/audit.log",
    script:
        "../scripts/audit.py"
