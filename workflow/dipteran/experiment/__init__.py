"""Section 6: bench data. Formats, validation, processing, identification, the virtual prototype."""
