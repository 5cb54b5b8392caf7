"""`python workflow/scripts/bench_bench_data.py [ROWS ...]`: what a large bench recording costs.

Writes the shipped SYNTHETIC data set into a scratch folder with one free release made long
(ROWS samples at 240 frames/s, from the virtual prototype, as `experiment.synthetic` makes the
shipped ones), then times in turn: the validation of that table (`formats.read_table`, seconds
per million rows), the validation again through `formats.bench_files` once stamped (what every
later parse pays), and, for the largest size, the processing and the fit of the folder
(`experiment.bench`). Default sizes: 100 000, 300 000 and 1 000 000 rows."""
from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

from dipteran.experiment import bench, formats, synthetic
from dipteran.experiment.prototype import Prototype
from dipteran.pipeline.config import load
from dipteran.pipeline.io import write_text

ROOT = Path(__file__).resolve().parents[2]


def folder_with_release(folder: Path, rows: int, cfg: dict) -> Path:
    """The synthetic set in `folder`, its first release replaced by one of `rows` samples."""
    synthetic.write(folder, cfg)
    rng = np.random.default_rng(cfg["seed"])
    drift, synthetic.DRIFT = synthetic.DRIFT, 0.0   # the camera's zero drift (0.3 deg/s) would
    try:                                            # carry a 70-minute record past a full turn
        table, meta = synthetic.free_release(Prototype(), rng, cfg["releases_deg"][0],
                                             rows / synthetic.FPS)
    finally:
        synthetic.DRIFT = drift
    th0 = cfg["releases_deg"][0]
    stem = f"release_{th0:+04d}deg".replace("+", "p").replace("-", "m")
    write_text(folder / f"{stem}.csv", table.to_csv(index=False, lineterminator="\n"))
    write_text(folder / f"{stem}.yaml", yaml.safe_dump(meta, sort_keys=False))
    return folder / f"{stem}.csv"


def main(sizes):
    cfg = load(ROOT / "config" / "config.yaml", ROOT / "config" / "schema.yaml")["experiment"]
    for rows in sizes:
        with tempfile.TemporaryDirectory() as tmp:
            csv = folder_with_release(Path(tmp) / "bench", rows, cfg["synthetic"])
            meta = formats.read_sidecar(csv.with_suffix(".yaml"))
            t0 = time.perf_counter()
            n = len(formats.read_table(csv, meta))
            first = time.perf_counter() - t0
            stamps = Path(tmp) / "stamps"
            formats.bench_files(csv.parent, stamps)
            t0 = time.perf_counter()
            formats.bench_files(csv.parent, stamps)
            again = time.perf_counter() - t0
            print(f"{n:>9,d} rows ({csv.stat().st_size / 1e6:.1f} MB): validation {first:6.2f} s "
                  f"({first / n * 1e6:5.1f} s per million rows); stamped, the folder again "
                  f"{again:5.3f} s", flush=True)
            if rows == max(sizes):
                work = Path(tmp) / "out"
                processed = {n: str(work / f"{n}.csv") for n in formats.PROCESSED}
                processed["meta"] = str(work / "meta.json")
                t0 = time.perf_counter()
                bench.process(csv.parent, processed)
                t1 = time.perf_counter()
                bench.fit(processed, cfg, {n: str(work / f"fit_{n}.csv")
                                           for n in ("fit", "theory", "predictions", "residuals")})
                print(f"  processing the folder {t1 - t0:.1f} s, fitting it "
                      f"{time.perf_counter() - t1:.1f} s", flush=True)


if __name__ == "__main__":
    main([int(a) for a in sys.argv[1:]] or [100_000, 300_000, 1_000_000])
