"""The start-up cost of a pipeline job, step by step: `import dipteran`, importing a figure
module, `model.derived()` (from the disk cache when warm), one lambdify.  Run it twice (the
first run fills the caches): python workflow/scripts/job_startup.py [figure, default fig02]"""
import sys
import time
from importlib import import_module


def main(figure: str = "fig02"):
    c0, t0 = time.process_time(), time.perf_counter()
    import dipteran  # noqa: F401
    t1 = time.perf_counter()
    import_module(f"dipteran.figures.{figure}")
    t2 = time.perf_counter()
    from dipteran.core import model, numeric
    model.derived()
    t3 = time.perf_counter()
    numeric.numpy_fn("potential")
    t4 = time.perf_counter()
    print(f"import dipteran {t1 - t0:.3f} s; import {figure} {t2 - t1:.2f} s; model.derived() "
          f"{t3 - t2:.2f} s; lambdify {t4 - t3:.2f} s; total {t4 - t0:.2f} s wall, "
          f"{time.process_time() - c0:.2f} s CPU")


if __name__ == "__main__":
    main(*sys.argv[1:])
