"""The start of every rule script: the job's thread count for numba and OpenMP (the
rule's `threads:`, so two jobs on two cores do not each spin up every core), and the script's
logging and warnings sent to the rule's log file; a job started without the machine pins
(dipteran.pipeline.machine) is refused.  Call it before importing numpy."""
import logging
import os
import sys
import warnings

from dipteran.pipeline.machine import missing_pins

# OpenBLAS is held to one thread by the machine pins (dipteran.pipeline.machine)
THREAD_VARIABLES = ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS")


def to_log(snakemake):
    missing = missing_pins()
    if missing:                           # started around the Snakefile, which sets them
        raise RuntimeError(f"rule {snakemake.rule}: the job started without the machine pins "
                           f"({', '.join(missing)}); its bytes would depend on this CPU. Run it "
                           "through snakemake or make (dipteran.pipeline.machine)")
    threads = max(1, int(snakemake.threads))
    numba_loaded = "numba" in sys.modules
    for var in THREAD_VARIABLES:
        # numba reads its variable once, at import; changed later, the next compilation refuses
        # it ("Cannot set NUMBA_NUM_THREADS ... once the threads have been launched")
        if not (numba_loaded and var == "NUMBA_NUM_THREADS"):
            os.environ[var] = str(threads)
    if numba_loaded:                      # imported already (by the script preamble): cap it
        import numba
        numba.set_num_threads(min(threads, numba.config.NUMBA_NUM_THREADS))
    logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, force=True,
                        format="%(levelname)s %(name)s: %(message)s")
    logging.captureWarnings(True)
    warnings.simplefilter("default")
    return logging.getLogger(snakemake.rule)
