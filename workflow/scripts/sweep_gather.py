"""Rule sweep_gather: the chunks of a chunked sweep, in item order, as one file."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from _log import to_log  # noqa: E402

from dipteran.pipeline import chunks  # noqa: E402

log = to_log(snakemake)  # noqa: F821
job = snakemake.wildcards.job  # noqa: F821
result = chunks.gather(job, snakemake.params.cfg, snakemake.input.chunks,  # noqa: F821
                       snakemake.output[0])  # noqa: F821
log.info("%s: %d items gathered from %d chunks", job, len(result),
         len(snakemake.input.chunks))  # noqa: F821
