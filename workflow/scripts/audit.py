"""Rule audit: printed equations against the derivation (library: dipteran.audit)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from _log import to_log  # noqa: E402

log = to_log(snakemake)  # noqa: F821

from dipteran import audit  # noqa: E402

cfg = snakemake.params.audit  # noqa: F821
rows = audit.run(audit.Settings(points=cfg["points"], dps=cfg["dps"], seed=cfg["seed"]))
audit.write(rows, snakemake.output.csv, snakemake.output.md)  # noqa: F821
log.info("verdicts: %s", audit.summary(rows))
