# One rule per figure (paper figures figNN and extensions ext_*), generated from FIGURES:
# each calls dipteran.figures.NAME.run with its config block figures.NAME. A block may name
# files made by other rules under `inputs:` (name -> path, e.g. a gathered sweep); they become
# named inputs of the figure rule, and run() reads them from cfg["inputs"].
# Inputs are exactly what the job reads: the import closure of the figure's module (and of the
# rule script), the matplotlibrc, and the `inputs:` files; the caption is an input of the
# report only, so editing prose recomputes no figure.

for _fig in FIGURES:
    _res = rule_resources(_fig)

    rule:
        name: _fig
        message: f"Building {_fig} from config figures.{_fig}"
        input:
            code=import_closure(f"dipteran.figures.{_fig}", scripts=["figure.py"]),
            rc=MATPLOTLIBRC,
            **config["figures"][_fig].get("inputs", {}),
        output:
            png=kept(report(f"{RESULTS}/figures/{_fig}.png", caption=f"../report/{_fig}.rst",
                            category=FIGURES[_fig], labels={"figure": _fig})),
            svg=kept(f"{RESULTS}/figures/{_fig}.svg"),
            csv=kept(f"{RESULTS}/data/{_fig}.csv"),
        params:
            name=_fig,
            cfg=config["figures"][_fig],
        threads: _res["threads"]
        resources:
            mem_mb=_res["mem_mb"],
            runtime=_res["runtime"],
        log:
            f"{RESULTS}/logs/{_fig}.log",
        script:
            "../scripts/figure.py"
