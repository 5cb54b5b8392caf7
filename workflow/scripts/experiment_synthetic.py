"""Rule synthetic_data: write the SYNTHETIC bench data set (dipteran.experiment.synthetic), and,
when config experiment.synthetic.raw has them, the raw example folders (forced_records/,
releases/, duffing_base/) beside it."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from _log import to_log  # noqa: E402

from dipteran.experiment import synthetic  # noqa: E402

log = to_log(snakemake)  # noqa: F821
names = synthetic.write(snakemake.output[0], snakemake.params.cfg)  # noqa: F821
log.info("wrote %s", names)
raw = synthetic.write_raw(snakemake.output[0], snakemake.params.cfg)  # noqa: F821
for folder, stems in raw.items():
    log.info("wrote %s/: %d raw records", folder, len(stems))
