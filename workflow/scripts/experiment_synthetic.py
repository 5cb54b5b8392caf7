"""Rule synthetic_data: write the SYNTHETIC bench data set (dipteran.experiment.synthetic)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from _log import to_log  # noqa: E402

from dipteran.experiment import synthetic  # noqa: E402

log = to_log(snakemake)  # noqa: F821
names = synthetic.write(snakemake.output[0], snakemake.params.cfg)  # noqa: F821
log.info("wrote %s", names)
