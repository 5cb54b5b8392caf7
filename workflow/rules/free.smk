# Tables of the free-vibration work (Section 5.1) drawn from the figures' data.

ELLIPTIC_TABLE = f"{RESULTS}/tables/elliptic_vs_full.csv"


rule elliptic_table:
    message: "Tabulating the elliptic forms against the full model -> {output.csv}"
    input:
        LIB,
        tidy=f"{RESULTS}/data/ext_elliptic_error.csv",
    output:
        csv=ELLIPTIC_TABLE,
    log:
        f"{RESULTS}/logs/elliptic_table.log",
    script:
        "../scripts/elliptic_table.py"
