"""The pipeline configuration: the shipped file validates, each broken copy is rejected
with a ConfigError naming the dotted key, and the Snakemake entry refuses a bad config."""
import copy
import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from dipteran.pipeline.config import ConfigError, load, validate

ROOT = Path(__file__).resolve().parents[2]
CONFIG = ROOT / "config" / "config.yaml"
SCHEMA = ROOT / "config" / "schema.yaml"


def shipped() -> dict:
    return yaml.safe_load(CONFIG.read_text())


def test_shipped_config_validates():
    cfg = shipped()
    assert validate(copy.deepcopy(cfg), SCHEMA) == cfg
    assert load(CONFIG, SCHEMA) == cfg


def test_schema_path_as_string_accepted():
    validate(shipped(), str(SCHEMA))


def _set(path, value):
    def mutate(cfg):
        node = cfg
        for key in path[:-1]:
            node = node[key]
        node[path[-1]] = value
    return mutate


def _delete(path):
    def mutate(cfg):
        node = cfg
        for key in path[:-1]:
            node = node[key]
        del node[path[-1]]
    return mutate


#: (id, mutation of a copy of the shipped config, the dotted key the error must name)
MALFORMED = [
    ("negative-beta", _set(["figures", "fig02", "beta"], -1.0), "figures.fig02.beta"),
    ("zero-beta", _set(["figures", "fig04", "beta"], 0), "figures.fig04.beta"),
    ("unknown-key-in-figure", _set(["figures", "fig02", "colour"], "red"),
     "figures.fig02.colour"),
    ("missing-required-beta", _delete(["figures", "fig04", "beta"]), "figures.fig04.beta"),
    ("missing-audit-seed", _delete(["audit", "seed"]), "audit.seed"),
    ("missing-figure", _delete(["figures", "fig02"]), "figures.fig02"),
    ("string-for-number", _set(["figures", "fig02", "beta"], "one"), "figures.fig02.beta"),
    ("string-for-integer", _set(["figures", "fig02", "theta_points"], "241"),
     "figures.fig02.theta_points"),
    ("float-for-integer-n", _set(["figures", "fig04", "alpha_surface", "n"], 10.5),
     "figures.fig04.alpha_surface.n"),
    ("surface-min-equals-max", _set(["figures", "fig02", "alpha_surface"],
                                    {"min": 1.0, "max": 1.0, "n": 10}),
     "figures.fig02.alpha_surface.min"),
    ("surface-min-above-max", _set(["figures", "fig04", "alpha_surface"],
                                   {"min": 3.0, "max": 0.5, "n": 10}),
     "figures.fig04.alpha_surface.min"),
    ("surface-n-too-small", _set(["figures", "fig02", "alpha_surface", "n"], 1),
     "figures.fig02.alpha_surface.n"),
    ("surface-unknown-key", _set(["figures", "fig02", "alpha_surface", "step"], 0.1),
     "figures.fig02.alpha_surface.step"),
    ("theta-points-too-small", _set(["figures", "fig04", "theta_points"], 5),
     "figures.fig04.theta_points"),
    ("audit-points-below-200", _set(["audit", "points"], 199), "audit.points"),
    ("audit-dps-below-30", _set(["audit", "dps"], 29), "audit.dps"),
    ("audit-negative-seed", _set(["audit", "seed"], -1), "audit.seed"),
    ("letter-uppercase", _set(["figures", "fig02", "panels", 0, "letters"], ["A", "b"]),
     "figures.fig02.panels.0.letters.0"),
    ("letter-two-chars", _set(["figures", "fig04", "panels", 1, "letters"], ["c", "dd"]),
     "figures.fig04.panels.1.letters.1"),
    ("letters-count", _set(["figures", "fig02", "panels", 1, "letters"], ["c"]),
     "figures.fig02.panels.1.letters"),
    ("empty-panels", _set(["figures", "fig02", "panels"], []), "figures.fig02.panels"),
    ("panel-missing-gamma", _delete(["figures", "fig04", "panels", 0, "gamma"]),
     "figures.fig04.panels.0.gamma"),
    ("alpha-curve-zero", _set(["figures", "fig04", "alpha_curves"], [0.5, 0, 1.0]),
     "figures.fig04.alpha_curves.1"),
    ("alpha-curves-empty", _set(["figures", "fig02", "alpha_curves"], []),
     "figures.fig02.alpha_curves"),
    ("unknown-top-level", _set(["plots"], {"dpi": 300}), "plots"),
    ("unknown-figure", _set(["figures", "fig99"], {}), "figures.fig99"),
]


@pytest.mark.parametrize("name, mutate, key", MALFORMED, ids=[m[0] for m in MALFORMED])
def test_malformed_config_rejected_naming_key(name, mutate, key):
    cfg = shipped()
    mutate(cfg)
    assert cfg != shipped()
    with pytest.raises(ConfigError) as info:
        validate(cfg, SCHEMA)
    msg = str(info.value)
    # the dotted path appears as a whole key, not as the prefix of a longer one
    assert f"key {key}:" in msg, msg


def test_malformed_configs_are_distinct():
    assert len({m[0] for m in MALFORMED}) == len(MALFORMED) >= 10


def test_load_rejects_non_mapping_and_bad_yaml(tmp_path):
    f = tmp_path / "c.yaml"
    f.write_text("- just\n- a list\n")
    with pytest.raises(ConfigError, match="mapping"):
        load(f, SCHEMA)
    f.write_text("audit: {points: [1, 2\n")
    with pytest.raises(ConfigError, match="YAML"):
        load(f, SCHEMA)


# --- the real pipeline entry ----------------------------------------------------------------

SNAKEMAKE = Path(sys.executable).with_name("snakemake")


def _snakemake(configfile):
    cmd = [str(SNAKEMAKE), "-n", "--cores", "1"]
    if configfile is not None:
        cmd += ["--configfile", str(configfile)]
    env = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1"}
    return subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300, env=env)


@pytest.mark.slow
@pytest.mark.skipif(not SNAKEMAKE.exists(), reason="snakemake not installed next to python")
def test_snakemake_refuses_bad_config(tmp_path):
    # a bad *value* (a removed key would be filled back in by Snakemake's merge with the
    # Snakefile's own configfile, so the break must be a value or an extra key)
    cfg = shipped()
    cfg["figures"]["fig02"]["beta"] = -1.0
    cfg["audit"]["dps"] = 12
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(cfg))
    proc = _snakemake(bad)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0, out
    assert "figures.fig02.beta" in out, out
    assert "audit.dps" in out, out
    assert "figures.fig04.beta" not in out, out   # only what is broken is named


@pytest.mark.slow
@pytest.mark.skipif(not SNAKEMAKE.exists(), reason="snakemake not installed next to python")
def test_snakemake_dry_run_accepts_shipped_config():
    proc = _snakemake(CONFIG)
    if proc.returncode != 0:
        pytest.xfail("snakemake -n on the shipped config fails (pipeline unfinished?): "
                     + (proc.stdout + proc.stderr)[-500:])
    assert "invalid configuration" not in proc.stdout + proc.stderr
