"""Rule report: gather figures, captions and the audit (library: dipteran.pipeline.report)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from _log import to_log  # noqa: E402

log = to_log(snakemake)  # noqa: F821

from dipteran.pipeline import machine, provenance, report  # noqa: E402

sm = snakemake  # noqa: F821
prov = {"source": sm.params.source, "config": sm.params.config,
        "packages": provenance.pinned_versions(sm.input.lock), "machine": machine.effective()}
report.build(sm.params.figures, Path(sm.input.captions[0]).parent, sm.input.audit,
             sm.input.derivations, sm.output.html, sm.output.md, out_erratum=sm.output.erratum,
             paper_figures=sm.input.paper_figures, provenance=prov,
             notebook_dir=Path(sm.input.notebooks[0]).parent if sm.input.notebooks else None)
log.info("report written: %s", list(sm.output))
