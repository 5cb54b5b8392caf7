"""Rule sweep_chunk: one chunk of a chunked sweep (dipteran.pipeline.chunks)."""
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from _log import to_log  # noqa: E402

from dipteran.pipeline import chunks  # noqa: E402

log = to_log(snakemake)  # noqa: F821
cpu = time.process_time()
job, i, cfg = snakemake.wildcards.job, int(snakemake.wildcards.i), snakemake.params.cfg  # noqa: F821
result = chunks.compute(job, cfg, i)
chunks.write_chunk(job, cfg, i, result, snakemake.output[0])  # noqa: F821
log.info("%s chunk %d: %d items in %.1f CPU s", job, i, len(result), time.process_time() - cpu)
