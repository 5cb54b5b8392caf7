"""Rule derivations: write the derivation document (library: dipteran.pipeline.derivations)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from _log import to_log  # noqa: E402

log = to_log(snakemake)  # noqa: F821

from dipteran.pipeline.derivations import document  # noqa: E402
from dipteran.pipeline.io import write_text  # noqa: E402

text = document()
write_text(snakemake.output.md, text)  # noqa: F821
log.info("wrote %d characters", len(text))
