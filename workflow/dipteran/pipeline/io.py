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


def known_digits(values, errors, digits: int = 2):
    """(values, errors) written to what the errors support: each error to `digits` significant
    digits, its value to the same decimal place. The digits past an error estimate are noise,
    and a machine's rounding noise must not reach a committed file. Where an error is 0, NaN
    or infinite, value and error are returned as they are. Scalars or sequences alike."""
    import numpy as np
    v, e = np.broadcast_arrays(np.array(values, dtype=float), np.array(errors, dtype=float))
    v_out, e_out = v.copy(), e.copy()
    for i in np.ndindex(v.shape):
        if 0 < abs(e[i]) < np.inf:
            place = int(np.floor(np.log10(abs(e[i])))) - (digits - 1)
            if abs(round(float(e[i]), -place)) >= 10.0 ** (place + digits):
                place += 1                # the error rounds up into the next decade (0.0996)
            v_out[i], e_out[i] = round(float(v[i]), -place), round(float(e[i]), -place)
    return (v_out.item(), e_out.item()) if v.shape == () else (v_out, e_out)
