"""Rule experiment_fit: fits, theory and residual statistics (dipteran.experiment.bench)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from _log import to_log  # noqa: E402

from dipteran.experiment import bench  # noqa: E402

log = to_log(snakemake)  # noqa: F821
table = bench.fit(dict(snakemake.input), snakemake.params.cfg, dict(snakemake.output))  # noqa: F821
log.info("fitted %d parameters", len(table))
