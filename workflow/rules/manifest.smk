# The map of every figure: figure -> config key -> rule -> module -> library calls -> outputs ->
# caption -> the tests that check it (dipteran.pipeline.manifest), read from the sources.
# Inputs: the figure modules and what they import, the captions, the tests, the code.

MANIFEST = [f"{RESULTS}/MANIFEST.md", f"{RESULTS}/manifest.json"]


rule manifest:
    message: "Mapping every figure to its config, rule, code, outputs, caption and tests -> {output.md}"
    input:
        # the manifest imports each figure module to tell its callables from its constants
        code=import_closure("dipteran.pipeline.manifest", *[f"dipteran.figures.{f}" for f in FIGURES],
                            scripts=["manifest.py"]),
        captions=[f"workflow/report/{f}.rst" for f in FIGURES],
        tests=sorted(str(p) for p in Path("tests").rglob("test_*.py")),
    output:
        md=kept(MANIFEST[0]),
        json=kept(MANIFEST[1]),
    params:
        figures=FIGURES,
        config_figures=config["figures"],
        outputs={f: figure_outputs([f]) for f in FIGURES},
    log:
        f"{RESULTS}/logs/manifest.log",
    script:
        "../scripts/manifest.py"
