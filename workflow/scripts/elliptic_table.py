"""Rule elliptic_table: results/tables/elliptic_vs_full.csv from ext_elliptic_error's tidy CSV
(library: dipteran.figures.ext_elliptic_error.write_table)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from _log import to_log  # noqa: E402

log = to_log(snakemake)  # noqa: F821

from dipteran.figures.ext_elliptic_error import write_table  # noqa: E402

table = write_table(snakemake.input.tidy, snakemake.output.csv)  # noqa: F821
log.info("elliptic_vs_full: %d rows", len(table))
