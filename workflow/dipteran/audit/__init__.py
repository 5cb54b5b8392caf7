"""The audit: every printed equation against the derivation, verdicts from evidence."""
