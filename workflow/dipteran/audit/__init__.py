"""The audit: every printed equation against the derivation, verdicts from evidence
(dipteran.audit.engine decides; one evidence module per paper section)."""
from dipteran.audit.engine import Settings, VERDICTS, markdown, run, summary, write  # noqa: F401
