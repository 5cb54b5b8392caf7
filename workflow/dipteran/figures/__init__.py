"""One module per figure, each with SECTION (the paper section it belongs to, the report's
grouping) and run(cfg, out): cfg is the figure's config block, out the paths {png, svg, csv}
to write.  `figures.run(name, cfg, out)` dispatches by target name."""
from importlib import import_module


def run(name: str, cfg: dict, out: dict):
    """Build figure `name` (e.g. 'fig02') from its config block into the paths in `out`."""
    return import_module(f"{__name__}.{name}").run(cfg, out)
