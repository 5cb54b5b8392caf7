"""Rule chaos_chunk: one chunk of a Section 5.3 grid job (dipteran.chaos.chunks)."""
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from _log import to_log  # noqa: E402

from dipteran.chaos import chunks  # noqa: E402

log = to_log(snakemake)  # noqa: F821
cpu = time.process_time()
job, i = snakemake.wildcards.job, int(snakemake.wildcards.i)  # noqa: F821
table = chunks.compute(job, snakemake.params.cfg, i)  # noqa: F821
chunks.write_chunk(table, snakemake.output[0])  # noqa: F821
log.info("%s chunk %d: %d grid points in %.1f CPU s", job, i, len(table),
         time.process_time() - cpu)
