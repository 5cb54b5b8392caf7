# Shared helpers: configuration validated before any job runs, figure registry, paths.
from importlib import import_module

from dipteran.pipeline.config import ConfigError, validate as _validate_config

# a --configfile is layered over config/config.yaml: the merged result is what is validated
_SOURCES = ", ".join(str(f) for f in getattr(workflow, "configfiles", [])) or "config"
try:
    _validate_config(config, Path(workflow.basedir) / "config" / "schema.yaml",
                     source=f"config (from {_SOURCES})")
except ConfigError as _err:
    raise WorkflowError(str(_err))

RESULTS = "results"
DERIVATIONS = f"{RESULTS}/derivations/derivations.md"
AUDIT = f"{RESULTS}/tables/equation_audit.csv"
REPORT = [f"{RESULTS}/report/index.html", f"{RESULTS}/report/README.md"]
#: figure -> paper section (the report's category): every configured figure, in paper order
#: (by section, paper figures before extensions);
#: one rule per figure is generated from this registry (figures.smk)
_SECTIONS = {name: import_module(f"dipteran.figures.{name}").SECTION for name in config["figures"]}
FIGURES = {name: _SECTIONS[name] for name in sorted(
    _SECTIONS, key=lambda n: (_SECTIONS[n], n.startswith("ext_"), n))}
LIB = [str(p) for p in Path(workflow.basedir, "workflow", "dipteran").rglob("*.py")]


def figure_outputs(names):
    """Every file that the figure contract asks of the figures `names`."""
    out = []
    for name in names:
        out += [f"{RESULTS}/figures/{name}.png", f"{RESULTS}/figures/{name}.svg",
                f"{RESULTS}/data/{name}.csv"]
    return out
