"""Rule figNN: build one paper figure from its config block (library: dipteran.figures).
An error inside the computation is reported with the config key it came from."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from _log import to_log  # noqa: E402

log = to_log(snakemake)  # noqa: F821

from dipteran import figures  # noqa: E402
from dipteran.pipeline.config import blame  # noqa: E402

name, cfg = snakemake.params.name, snakemake.params.cfg  # noqa: F821
out = {k: snakemake.output[k] for k in ("png", "svg", "csv")}  # noqa: F821
try:
    table = figures.run(name, cfg, out)
except Exception as err:              # reported with the config key, the original chained
    raise blame(err, cfg, f"figures.{name}") from err
log.info("%s: %d plotted numbers", name, len(table))
