"""What a results tree was built from, in a form that is the same for every clone of the same
code: a SHA-256 over the source files (everything the pipeline reads: code, config, data,
captions, notebooks, the lock file; results/ and caches excluded), the hash of the merged
config, and the pinned package versions.

Why not the git commit: results/ is committed after it is built, so the commit that holds a
report is never the commit it was built from; a tree hash names the code exactly and a
scratch copy without .git computes the same one. `python -m dipteran.pipeline.provenance`
prints the hash of the working tree, to compare with a report's.
"""
from __future__ import annotations

import hashlib
import json
import re
import sys
from pathlib import Path

#: what the pipeline reads; everything else (results/, .snakemake/, caches) is output or state
SOURCES = ("Snakefile", "Makefile", "pyproject.toml", "requirements.lock", "config", "workflow",
           "notebooks", "data", "profiles")
SKIP = re.compile(r"(__pycache__|\.pyc$|\.egg-info|\.ipynb_checkpoints|/\.|^\.)")


def source_files(root: Path) -> list[Path]:
    """The source files under root, sorted by their path relative to root."""
    root = Path(root)
    out = []
    for name in SOURCES:
        p = root / name
        candidates = [p] if p.is_file() else sorted(p.rglob("*")) if p.is_dir() else []
        out += [f for f in candidates if f.is_file() and not SKIP.search(str(f.relative_to(root)))]
    return sorted(out, key=lambda f: str(f.relative_to(root)))


def source_hash(root: Path) -> str:
    """SHA-256 over (relative path, content) of every source file."""
    h = hashlib.sha256()
    for f in source_files(root):
        h.update(str(f.relative_to(root)).encode() + b"\0" + f.read_bytes() + b"\0")
    return h.hexdigest()


def config_hash(config: dict) -> str:
    """SHA-256 of the merged config in canonical JSON (key order does not matter)."""
    return hashlib.sha256(json.dumps(config, sort_keys=True, default=str).encode()).hexdigest()


def pinned_versions(lock: Path, names=("numpy", "scipy", "mpmath", "sympy", "pandas",
                                       "matplotlib", "numba", "snakemake")) -> dict[str, str]:
    """name -> version of the packages `names`, as pinned in the lock file."""
    pins = dict(re.findall(r"^([A-Za-z0-9_.-]+)==(\S+)", Path(lock).read_text(), flags=re.M))
    return {n: pins[n] for n in names if n in pins}


if __name__ == "__main__":
    print(source_hash(Path(sys.argv[1]) if len(sys.argv) > 1 else Path(".")))
