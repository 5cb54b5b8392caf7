"""Rule manifest: results/MANIFEST.md and results/manifest.json (dipteran.pipeline.manifest)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from _log import to_log  # noqa: E402

log = to_log(snakemake)  # noqa: F821

from dipteran.pipeline import manifest  # noqa: E402

sm = snakemake  # noqa: F821
root = Path(__file__).resolve().parents[2]
m = manifest.build(dict(sm.params.figures), dict(sm.params.config_figures),
                   dict(sm.params.outputs), root)
manifest.write(m, sm.output.md, sm.output.json)
missing = manifest.unchecked(m)
log.info("%d figures mapped; without an oracle test: %s", len(m["figures"]), missing or "none")
