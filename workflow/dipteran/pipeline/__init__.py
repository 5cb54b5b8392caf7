"""The pipeline's plumbing: configuration, atomic file writing, plotting style, figure diffing,
the derivation document and the report."""
