"""Load and validate the pipeline configuration; errors name the file, key, value and rule."""
from __future__ import annotations

from pathlib import Path

import jsonschema
import yaml


class ConfigError(ValueError):
    """A configuration value that the schema does not allow."""


def _key(path) -> str:
    return ".".join(str(p) for p in path) or "(top level)"


def _explain(err: jsonschema.ValidationError) -> str:
    """One line: which key, which value, what is allowed."""
    key = _key(err.absolute_path)
    rule, allowed = err.validator, err.validator_value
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
    return f"key {key}: value {err.instance!r} is not allowed; must be {words.get(rule, rule)} {allowed}"


def load_schema(schema_path: Path) -> dict:
    """The root schema with every figure's fragment (schema.d/NAME.yaml) merged in."""
    schema_path = Path(schema_path)
    schema = yaml.safe_load(schema_path.read_text())
    figures = schema["properties"]["figures"]
    figures["properties"] = {f.stem: yaml.safe_load(f.read_text())
                             for f in sorted(schema_path.parent.glob("schema.d/*.yaml"))}
    figures["required"] = sorted(figures["properties"])
    return schema


def validate(config: dict, schema_path: Path, source: str = "config") -> dict:
    """Validate a config dict against the YAML schema; ConfigError lists every problem."""
    schema = load_schema(schema_path)
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(config), key=lambda e: list(map(str, e.absolute_path)))
    if errors:
        lines = "\n".join(f"  {source}: {_explain(e)}" for e in errors)
        raise ConfigError(f"invalid configuration ({len(errors)} problem(s)):\n{lines}")
    for name, fig in config.get("figures", {}).items():
        rng = fig.get("alpha_surface")
        if rng and rng["min"] >= rng["max"]:
            raise ConfigError(f"  {source}: key figures.{name}.alpha_surface.min: value "
                              f"{rng['min']!r} is not allowed; must be < max = {rng['max']!r}")
    return config


def load(config_path: Path, schema_path: Path) -> dict:
    """Read a YAML config file and validate it."""
    config_path = Path(config_path)
    try:
        config = yaml.safe_load(config_path.read_text())
    except yaml.YAMLError as exc:
        raise ConfigError(f"{config_path}: not valid YAML: {exc}") from exc
    if not isinstance(config, dict):
        raise ConfigError(f"{config_path}: top level must be a mapping of keys")
    return validate(config, schema_path, source=str(config_path))
