# Tables of the free-vibration work (Section 5.1) drawn from the figures' data.

ELLIPTIC_TABLE = f"{RESULTS}/tables/elliptic_vs_full.csv"


rule elliptic_table:
    message: "Tabulating the elliptic forms against the full model -> {output.csv}"
    input:
        code=import_closure("dipteran.figures.ext_elliptic_error", scripts=["elliptic_table.py"]),
        tidy=f"{RESULTS}/data/ext_elliptic_error.csv",
    output:
        csv=kept(ELLIPTIC_TABLE),
    threads: rule_resources("elliptic_table")["threads"]
    resources:
        mem_mb=rule_resources("elliptic_table")["mem_mb"],
        runtime=rule_resources("elliptic_table")["runtime"],
    log:
        f"{RESULTS}/logs/elliptic_table.log",
    script:
        "../scripts/elliptic_table.py"
