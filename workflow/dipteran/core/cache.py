"""A disk cache for the sympy derivations, keyed by a hash of the sources they come from.

`model.derived()` takes seconds of sympy work; every pipeline job and every test process used to
repeat it.  `cached(sources)` pickles the result once per tree state: the key is the SHA-256 of
the named source files (next to this module), the sympy version and the Python version, so an
edit of the model, or another sympy, derives afresh.  The folder is $DIPTERAN_CACHE_DIR, else
$XDG_CACHE_HOME/dipteran, else ~/.cache/dipteran; a file is written atomically (write, rename),
so concurrent jobs never read a partial pickle; an unreadable entry is derived again."""
from __future__ import annotations

import functools
import hashlib
import os
import pickle
import sys
from pathlib import Path

from dipteran.pipeline.io import atomic_write

PACKAGE = Path(__file__).resolve().parents[1]      # workflow/dipteran


def folder() -> Path:
    """Where cached derivations live (see the module docstring)."""
    if os.environ.get("DIPTERAN_CACHE_DIR"):
        return Path(os.environ["DIPTERAN_CACHE_DIR"])
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "dipteran"


def key(name: str, sources) -> str:
    """Hash of the sources (paths relative to the package), sympy and Python versions."""
    import sympy

    h = hashlib.sha256(f"{name}|sympy {sympy.__version__}|{sys.version_info[:3]}".encode())
    for rel in sorted(sources):
        h.update(rel.encode() + b"\0" + (PACKAGE / rel).read_bytes())
    return h.hexdigest()[:24]


def cached(*sources: str):
    """Decorate a function of no arguments whose result depends only on `sources`
    (paths relative to workflow/dipteran, e.g. "core/model.py")."""
    def wrap(fn):
        @functools.wraps(fn)
        def load_or_derive():
            path = folder() / f"{fn.__module__}.{fn.__qualname__}-{key(fn.__qualname__, sources)}.pkl"
            try:
                with open(path, "rb") as fh:
                    return pickle.load(fh)
            except (OSError, EOFError, pickle.UnpicklingError, AttributeError, ImportError):
                pass
            value = fn()
            try:
                atomic_write(path, lambda tmp: Path(tmp).write_bytes(pickle.dumps(value, protocol=4)))
            except OSError:                    # a read-only home: derive every time
                pass
            return value
        load_or_derive.uncached = fn
        return load_or_derive
    return wrap
