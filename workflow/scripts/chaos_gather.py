"""Rule chaos_gather: the chunks of a Section 5.3 grid job, in grid order, as one table."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from _log import to_log  # noqa: E402

from dipteran.chaos import chunks  # noqa: E402

log = to_log(snakemake)  # noqa: F821
job = snakemake.wildcards.job  # noqa: F821
table = chunks.gather(snakemake.input.chunks, snakemake.output[0],  # noqa: F821
                      chunks.size(job, snakemake.params.cfg))  # noqa: F821
log.info("%s: %d grid points gathered from %d chunks", job, len(table),
         len(snakemake.input.chunks))  # noqa: F821
