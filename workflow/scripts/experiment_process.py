"""Rule experiment_process: validate a bench folder and process it (dipteran.experiment.bench)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from _log import to_log  # noqa: E402

from dipteran.experiment import bench  # noqa: E402

log = to_log(snakemake)  # noqa: F821
meta = bench.process(snakemake.params.folder, dict(snakemake.output))  # noqa: F821
log.info("processed %d files of %s (model %s, data hash %s; %d marked synthetic)",
         len(meta["files"]), meta["folder"], meta["model"], meta["data_hash"],
         len(meta["synthetic"]))
