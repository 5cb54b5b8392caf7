# One rule per figure (paper figures figNN and extensions ext_*), generated from FIGURES:
# each calls dipteran.figures.NAME.run with its config block figures.NAME. A block may name
# files made by other rules under `inputs:` (name -> path, e.g. a gathered sweep); they become
# named inputs of the figure rule, and run() reads them from cfg["inputs"].

for _fig in FIGURES:

    rule:
        name: _fig
        message: f"Building {_fig} from config figures.{_fig}"
        input:
            LIB,
            caption=f"workflow/report/{_fig}.rst",
            **config["figures"][_fig].get("inputs", {}),
        output:
            png=report(f"{RESULTS}/figures/{_fig}.png", caption=f"../report/{_fig}.rst",
                       category=FIGURES[_fig], labels={"figure": _fig}),
            svg=f"{RESULTS}/figures/{_fig}.svg",
            csv=f"{RESULTS}/data/{_fig}.csv",
        params:
            name=_fig,
            cfg=config["figures"][_fig],
        log:
            f"{RESULTS}/logs/{_fig}.log",
        script:
            "../scripts/figure.py"
