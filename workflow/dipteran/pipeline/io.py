"""Atomic file writing: every output goes through a temporary file in the same folder and is
renamed into place, so an interrupted job never leaves a half-written (or deleted) result."""
from __future__ import annotations

import os
import tempfile
from pathlib import Path


def atomic_write(path, write):
    """Call `write(tmp_path)`, then rename tmp_path onto `path`; on any failure the temporary
    file is removed and `path` keeps its old content."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=path.suffix)
    os.close(fd)
    try:
        write(tmp)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def write_text(path, text: str):
    """Atomic text write (captions, tables, reports)."""
    atomic_write(path, lambda f: Path(f).write_text(text))
