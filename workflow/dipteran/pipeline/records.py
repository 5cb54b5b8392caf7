"""Frozen dataclass results (a ForcedResponse, its branches and sweeps) as canonical JSON.

A chunk job hands its result to the gather and the figure through a file; the file must be
lossless (floats as their shortest round-trip repr, complex as [re, im], arrays with dtype and
shape) and its bytes must depend only on the values (sorted keys, fixed separators), so a
gather writes the same bytes whatever the chunk size.  A record names its class; `decode`
rebuilds only dataclasses of the dipteran package.
"""
from __future__ import annotations

import dataclasses
import importlib
import json
import math

import numpy as np

_PACKAGE = "dipteran."


def _float(x: float):
    """JSON has no NaN or infinity: inside a float array those are written as strings."""
    return x if math.isfinite(x) else repr(x)


def encode(obj):
    """The JSON-ready form of obj (dataclasses, arrays, tuples, lists, dicts, scalars)."""
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        cls = type(obj)
        return {"__record__": f"{cls.__module__}.{cls.__qualname__}",
                **{f.name: encode(getattr(obj, f.name)) for f in dataclasses.fields(obj)}}
    if isinstance(obj, np.ndarray):
        data = obj.ravel().tolist()
        if obj.dtype.kind == "c":
            data = [[_float(z.real), _float(z.imag)] for z in data]
        elif obj.dtype.kind == "f":
            data = [_float(x) for x in data]
        return {"__array__": obj.dtype.str, "shape": list(obj.shape), "data": data}
    if isinstance(obj, (tuple, list)):
        return {"__tuple__": [encode(x) for x in obj]} if isinstance(obj, tuple) \
            else [encode(x) for x in obj]
    if isinstance(obj, dict):
        return {str(k): encode(v) for k, v in obj.items()}
    if isinstance(obj, (bool, np.bool_)):
        return bool(obj)
    if isinstance(obj, (int, np.integer)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        return float(obj) if math.isfinite(obj) else {"__float__": repr(float(obj))}
    if isinstance(obj, complex):
        return {"__complex__": [_float(obj.real), _float(obj.imag)]}
    if obj is None or isinstance(obj, str):
        return obj
    raise TypeError(f"records.encode: cannot store a {type(obj).__name__} ({obj!r:.60})")


def _number(x):
    return float(x) if isinstance(x, str) else x


def decode(data):
    """The inverse of `encode`."""
    if isinstance(data, list):
        return [decode(x) for x in data]
    if not isinstance(data, dict):
        return data
    if "__record__" in data:
        name = data["__record__"]
        if not name.startswith(_PACKAGE):
            raise ValueError(f"records.decode: {name!r} is not a dipteran record")
        module, _, qualname = name.rpartition(".")
        cls = getattr(importlib.import_module(module), qualname)
        return cls(**{k: decode(v) for k, v in data.items() if k != "__record__"})
    if "__array__" in data:
        dtype = np.dtype(data["__array__"])
        flat = data["data"]
        if dtype.kind == "c":
            flat = [complex(_number(re), _number(im)) for re, im in flat]
        elif dtype.kind == "f":
            flat = [_number(x) for x in flat]
        return np.array(flat, dtype=dtype).reshape(data["shape"])
    if "__tuple__" in data:
        return tuple(decode(x) for x in data["__tuple__"])
    if "__float__" in data:
        return float(data["__float__"])
    if "__complex__" in data:
        re, im = data["__complex__"]
        return complex(_number(re), _number(im))
    return {k: decode(v) for k, v in data.items()}


def canonical(data) -> str:
    """Canonical JSON text of already encoded data: the same values give the same bytes."""
    return json.dumps(data, sort_keys=True, separators=(",", ":"), allow_nan=False) + "\n"


def dumps(obj) -> str:
    return canonical(encode(obj))


def loads(text: str):
    return decode(json.loads(text))
