"""Send a script's logging and warnings to the rule's log file."""
import logging
import warnings


def to_log(snakemake):
    logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, force=True,
                        format="%(levelname)s %(name)s: %(message)s")
    logging.captureWarnings(True)
    warnings.simplefilter("default")
    return logging.getLogger(snakemake.rule)
