"""Build figures as their rule does (`dipteran.figures.run` on the configured block), outside
Snakemake, so that tests/pipeline/test_machines.py can run them under qemu's emulation of
another CPU (qemu-user follows no exec: the whole job must be this one process).

Usage: python emulated_figure.py REPO OUT_DIR NAME [NAME ...]
"""
import sys
from pathlib import Path

repo, out = Path(sys.argv[1]), Path(sys.argv[2])
sys.path.insert(0, str(repo / "workflow"))

from dipteran import figures  # noqa: E402
from dipteran.pipeline.config import load  # noqa: E402

config = load(repo / "config" / "config.yaml", repo / "config" / "schema.yaml")
out.mkdir(parents=True, exist_ok=True)
for name in sys.argv[3:]:
    figures.run(name, config["figures"][name],
                {kind: str(out / f"{name}.{kind}") for kind in ("png", "svg", "csv")})
