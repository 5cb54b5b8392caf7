"""Rule report: gather figures, captions and the audit (library: dipteran.pipeline.report)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from _log import to_log  # noqa: E402

log = to_log(snakemake)  # noqa: F821

from dipteran.pipeline import report  # noqa: E402

sm = snakemake  # noqa: F821
report.build(sm.params.figures, Path(sm.input.captions[0]).parent, sm.input.audit,
             sm.input.derivations, sm.output.html, sm.output.md)
log.info("report written: %s", list(sm.output))
