"""Load and validate the pipeline configuration; errors name the file, the dotted key, the value
and what is allowed.

The JSON schema (config/schema.yaml with one fragment per figure, config/schema.d/NAME.yaml)
checks types and bounds.  Beyond JSON Schema, five keywords state cross-field rules that a
schema fragment can use for any figure:

  ordered: [lo, hi]        object: instance[lo] < instance[hi] (a range {min, max, n})
  increasing: true         array of numbers: strictly increasing (a [lo, hi] pair, a grid)
  sameLength: [a, b, ...]  object: the arrays a, b, ... have equal lengths (zipped together)
  indexInto: {items: L, field: f, list: S}
                           object: every L[i][f] is a valid index into the array S
  distinctLetters: true    array of panels {letters: [...]}: no panel letter is used twice

Every number must be finite (YAML .nan / .inf are refused anywhere).  `validate_workflow_config`
is what the Snakefile calls; `blame` turns an error raised inside a job into one that names the
config key it came from."""
from __future__ import annotations

import math
import os
import re
import sys
from functools import lru_cache
from pathlib import Path

import yaml

# jsonschema imports rfc3987_syntax (if installed) only for its optional "iri" format checks,
# which compile ~40 grammars at import (1.5 s of every `snakemake -n`); no schema here uses
# format checks, so that import is declined
sys.modules.setdefault("rfc3987_syntax", None)
import jsonschema  # noqa: E402
from jsonschema import ValidationError  # noqa: E402

from dipteran.pipeline.safeyaml import (  # noqa: E402
    MAX_NODES, YAMLLimitError, check, describe, load_file, shorten, size as _tree_size)


def read_yaml(path):
    """A YAML file's content (`safeyaml`: data only, no objects, depth and size bounded)."""
    return load_file(path)


class ConfigError(ValueError):
    """A configuration value that the schema does not allow."""


def _key(path) -> str:
    return ".".join(str(p) for p in path) or "(top level)"


# -- the cross-field keywords ------------------------------------------------------------------

def _ordered(validator, keys, instance, schema):
    lo, hi = keys
    if (validator.is_type(instance, "object") and lo in instance and hi in instance
            and all(validator.is_type(instance[k], "number") for k in keys)
            and not instance[lo] < instance[hi]):
        yield ValidationError(f"value {instance[lo]!r} is not allowed; must be < {hi} = "
                              f"{instance[hi]!r}", path=[lo])


def _increasing(validator, flag, instance, schema):
    if not (flag and validator.is_type(instance, "array")):
        return
    for i in range(1, len(instance)):
        a, b = instance[i - 1], instance[i]
        if validator.is_type(a, "number") and validator.is_type(b, "number") and not a < b:
            yield ValidationError(f"value {b!r} is not allowed; the list must increase "
                                  f"strictly (item {i - 1} is {a!r})", path=[i])
            return


def _same_length(validator, keys, instance, schema):
    if not validator.is_type(instance, "object"):
        return
    present = [k for k in keys if validator.is_type(instance.get(k), "array")]
    for k in present[1:]:
        if len(instance[k]) != len(instance[present[0]]):
            yield ValidationError(f"has {len(instance[k])} items; must have as many as "
                                  f"{present[0]} ({len(instance[present[0]])}): the two lists "
                                  "are paired item by item", path=[k])


def _index_into(validator, spec, instance, schema):
    if not validator.is_type(instance, "object"):
        return
    items, field, target = spec["items"], spec["field"], spec["list"]
    n = len(instance.get(target) or [])
    for i, item in enumerate(instance.get(items) or []):
        j = item.get(field) if isinstance(item, dict) else None
        if validator.is_type(j, "integer") and not 0 <= j < n:
            yield ValidationError(f"value {j!r} is not allowed; must index {target} "
                                  f"(0 .. {n - 1})", path=[items, i, field])


def _distinct_letters(validator, flag, instance, schema):
    if not (flag and validator.is_type(instance, "array")):
        return
    seen = {}
    for i, panel in enumerate(instance):
        for j, letter in enumerate(panel.get("letters", []) if isinstance(panel, dict) else []):
            if letter in seen:
                yield ValidationError(f"value {describe(letter)} is not allowed; panel letter already "
                                      f"used at {seen[letter]}", path=[i, "letters", j])
            seen.setdefault(letter, f"item {i}")


KEYWORDS = {"ordered": _ordered, "increasing": _increasing, "sameLength": _same_length,
            "indexInto": _index_into, "distinctLetters": _distinct_letters}
Validator = jsonschema.validators.extend(jsonschema.Draft202012Validator, KEYWORDS)


# -- messages ------------------------------------------------------------------------------------

def _explain(err: ValidationError) -> str:
    """One line: which key, which value, what is allowed."""
    key = _key(err.absolute_path)
    rule, allowed = err.validator, err.validator_value
    if rule in KEYWORDS:
        return f"key {key}: {err.message}"
    if rule == "additionalProperties":
        extra = sorted(set(err.instance) - set(err.schema.get("properties", {})))
        return (f"key {_key(list(err.absolute_path) + [extra[0]])!s}: unknown key; "
                f"allowed keys here: {sorted(err.schema.get('properties', {}))}")
    if rule == "required":
        missing = [r for r in allowed if r not in err.instance]
        return f"key {_key(list(err.absolute_path) + [missing[0]])}: required but missing"
    words = {"minimum": ">=", "maximum": "<=", "exclusiveMinimum": ">", "exclusiveMaximum": "<",
             "minItems": "at least this many items:", "maxItems": "at most this many items:",
             "type": "of type", "pattern": "matching", "enum": "one of"}
    return (f"key {key}: value {describe(err.instance)} is not allowed; must be "
            f"{words.get(rule, rule)} {describe(allowed)}")


def _non_finite(node, path=()):
    """(path, value) of every NaN or infinite number in a config tree."""
    if isinstance(node, float) and not math.isfinite(node):
        yield list(path), node
    elif isinstance(node, dict):
        for k, v in node.items():
            yield from _non_finite(v, (*path, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _non_finite(v, (*path, i))


def _lookup(tree, path):
    for p in path:
        if isinstance(tree, dict) and p in tree:
            tree = tree[p]
        elif isinstance(tree, list) and isinstance(p, int) and 0 <= p < len(tree):
            tree = tree[p]
        else:
            raise KeyError(p)
    return tree


def origin(path, files) -> str:
    """The config file that sets the dotted key `path` (the last of `files` that has it,
    Snakemake's order of precedence); for a missing key, the file of its nearest parent."""
    trees = []
    for f in files:
        try:
            trees.append((str(f), read_yaml(f) or {}))
        except (OSError, yaml.YAMLError, YAMLLimitError):
            continue
    for depth in range(len(path), -1, -1):
        for name, tree in reversed(trees):
            try:
                _lookup(tree, path[:depth])
                return name
            except KeyError:
                pass
    return ", ".join(map(str, files)) or "config"


def load_schema(schema_path: Path) -> dict:
    """The root schema with every figure's fragment (schema.d/NAME.yaml) merged in."""
    schema_path = Path(schema_path)
    schema = read_yaml(schema_path)
    figures = schema["properties"]["figures"]
    figures["properties"] = {f.stem: read_yaml(f)
                             for f in sorted(schema_path.parent.glob("schema.d/*.yaml"))}
    figures["required"] = sorted(figures["properties"])
    return schema


def _validator(schema_path: Path):
    """The schema's validator, made once per state of the schema files."""
    schema_path = Path(schema_path).resolve()
    files = [schema_path, *sorted(schema_path.parent.glob("schema.d/*.yaml"))]
    return _cached_validator(schema_path, tuple((str(f), f.stat().st_mtime_ns) for f in files))


@lru_cache(maxsize=8)
def _cached_validator(schema_path, stamp):
    return Validator(load_schema(schema_path))


def problems(config: dict, schema_path: Path) -> list[tuple[list, str]]:
    """Every problem of `config`: (key path, one-line explanation), sorted by key. A tree
    beyond the YAML limits (`safeyaml`) is one problem, found before anything walks it."""
    size = _tree_size(config)
    if size is None or size[1] > MAX_NODES:
        return [([], f"(top level): {describe(config)} is beyond {MAX_NODES:,} leaves or "
                     "contains itself; nothing was validated")]
    found = [(p, f"key {_key(p)}: value {v!r} is not allowed; must be a finite number")
             for p, v in _non_finite(config)]
    found += [(list(e.absolute_path), _explain(e))
              for e in _validator(schema_path).iter_errors(config)]
    return sorted(found, key=lambda pe: (list(map(str, pe[0])), pe[1]))


def validate(config: dict, schema_path: Path, source: str = "config", files=()) -> dict:
    """Validate a config dict against the YAML schema; ConfigError lists every problem, each
    prefixed by the file it came from (`files`, in order of precedence) or by `source`."""
    found = problems(config, schema_path)
    if found:
        lines = "\n".join(f"  {origin(p, files) if files else source}: {text}"
                          for p, text in found)
        raise ConfigError(f"invalid configuration ({len(found)} problem(s)):\n{lines}")
    return config


def validate_workflow_config(config: dict, files, schema_path: Path) -> dict:
    """The Snakefile's check, before any job: each of `files` (config/config.yaml, then each
    --configfile) within the YAML limits, then Snakemake's merged `config` from them."""
    for f in files:
        try:
            check(Path(f).read_text(encoding="utf-8"), source=f)
        except YAMLLimitError as exc:
            raise ConfigError(f"invalid configuration: {exc}") from None
    return validate(config, schema_path, files=[str(f) for f in files])


def load(config_path: Path, schema_path: Path) -> dict:
    """Read a YAML config file and validate it."""
    config_path = Path(config_path)
    try:
        config = read_yaml(config_path)
    except YAMLLimitError as exc:
        raise ConfigError(f"invalid configuration: {exc}") from None
    except yaml.YAMLError as exc:
        raise ConfigError(f"{config_path}: not valid YAML: {shorten(str(exc))}") from exc
    if not isinstance(config, dict):
        raise ConfigError(f"{config_path}: top level must be a mapping of keys")
    return validate(config, schema_path, source=str(config_path))


# -- errors inside a job -------------------------------------------------------------------------

def _leaves(node, path):
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _leaves(v, (*path, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _leaves(v, (*path, i))
    yield list(path), node


def blame(err: BaseException, block: dict, prefix: str, files=None) -> ConfigError:
    """A ConfigError for `err` raised while computing from config block `prefix` (e.g.
    'figures.fig02'): it names the block's keys whose names the message mentions (e.g.
    'Params.beta = -1' -> figures.fig02.beta), their values and the config file."""
    if files is None:
        files = [f for f in os.environ.get("DIPTERAN_CONFIGFILES", "").split(os.pathsep) if f]
    text = f"{type(err).__name__}: {shorten(str(err))}"
    words = set(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", str(err)))
    hits = [(p, v) for p, v in _leaves(block, ()) if p and isinstance(p[-1], str)
            and p[-1] in words and not isinstance(v, (dict, list))]
    head = prefix.split(".")
    where = origin(head, files) if files else "config"
    if hits:
        keys = "; ".join(f"key {_key(head + p)} = {describe(v)}" for p, v in hits)
    else:
        keys = f"key {prefix} (no single key of the block is named by the error)"
    return ConfigError(f"{where}: {keys}: the job failed with {text}")
