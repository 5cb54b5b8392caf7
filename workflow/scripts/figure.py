"""Rule figNN: build one paper figure from its config block (library: dipteran.figures)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from _log import to_log  # noqa: E402

from dipteran import figures  # noqa: E402

log = to_log(snakemake)  # noqa: F821
out = {k: snakemake.output[k] for k in ("png", "svg", "csv")}  # noqa: F821
table = figures.run(snakemake.params.name, snakemake.params.cfg, out)  # noqa: F821
log.info("%s: %d plotted numbers", snakemake.params.name, len(table))  # noqa: F821
