"""The pipeline configuration: the shipped file validates; each broken copy is refused by the
same function the Snakefile calls (dipteran.pipeline.config.validate_workflow_config), with an
error naming the dotted key and the file, and nothing written; a handful go through the real
`snakemake` entry in a scratch clone; an error inside a job names the config key."""
import copy
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from conftest import clone_env, tracked_copy
from dipteran.core.params import Params
from dipteran.pipeline.config import (ConfigError, blame, load, read_yaml, validate,
                                      validate_workflow_config)

ROOT = Path(__file__).resolve().parents[2]
CONFIG = ROOT / "config" / "config.yaml"
SCHEMA = ROOT / "config" / "schema.yaml"
SNAKEMAKE = Path(sys.executable).with_name("snakemake")


_SHIPPED = read_yaml(CONFIG)


def shipped() -> dict:
    return copy.deepcopy(_SHIPPED)


def dump(cfg) -> str:
    return yaml.dump(cfg, Dumper=getattr(yaml, "CSafeDumper", yaml.SafeDumper))


def test_shipped_config_validates():
    cfg = shipped()
    assert validate(copy.deepcopy(cfg), SCHEMA) == cfg
    assert load(CONFIG, SCHEMA) == cfg
    assert validate_workflow_config(copy.deepcopy(cfg), [CONFIG], SCHEMA) == cfg


def test_schema_path_as_string_accepted():
    validate(shipped(), str(SCHEMA))


def _node(cfg, path):
    for key in path[:-1]:
        cfg = cfg[key]
    return cfg


def _set(path, value):
    return lambda cfg: _node(cfg, path).__setitem__(path[-1], value)


def _delete(path):
    return lambda cfg: _node(cfg, path).__delitem__(path[-1])


def _append(path, value):
    return lambda cfg: _node(cfg, path)[path[-1]].append(value)


def _range(path, lo, hi, n=10):
    return _set(path, {"min": lo, "max": hi, "n": n})


F = "figures"
NAN, INF = float("nan"), float("inf")
CASE = {"name": "extra", "alpha": 1.0, "beta": 1.5, "gamma": 0.0, "kappa": 1.0, "xi": 0.02,
        "M0": 0.01, "well": "theta3", "Omega": {"min": 0.6, "max": 1.2}, "max_periods": 100}

#: (id, mutation of a copy of the shipped config, the dotted key the error must name)
MALFORMED = [
    # -- types, bounds, unknown and missing keys
    ("negative-beta", _set([F, "fig02", "beta"], -1.0), "figures.fig02.beta"),
    ("zero-beta", _set([F, "fig04", "beta"], 0), "figures.fig04.beta"),
    ("unknown-key-in-figure", _set([F, "fig02", "colour"], "red"), "figures.fig02.colour"),
    ("missing-required-beta", _delete([F, "fig04", "beta"]), "figures.fig04.beta"),
    ("missing-audit-seed", _delete(["audit", "seed"]), "audit.seed"),
    ("missing-figure", _delete([F, "fig02"]), "figures.fig02"),
    ("string-for-number", _set([F, "fig02", "beta"], "one"), "figures.fig02.beta"),
    ("string-for-integer", _set([F, "fig02", "theta_points"], "241"),
     "figures.fig02.theta_points"),
    ("float-for-integer-n", _set([F, "fig04", "alpha_surface", "n"], 10.5),
     "figures.fig04.alpha_surface.n"),
    ("surface-n-too-small", _set([F, "fig02", "alpha_surface", "n"], 1),
     "figures.fig02.alpha_surface.n"),
    ("surface-unknown-key", _set([F, "fig02", "alpha_surface", "step"], 0.1),
     "figures.fig02.alpha_surface.step"),
    ("theta-points-too-small", _set([F, "fig04", "theta_points"], 5), "figures.fig04.theta_points"),
    ("audit-points-below-200", _set(["audit", "points"], 199), "audit.points"),
    ("audit-dps-below-30", _set(["audit", "dps"], 29), "audit.dps"),
    ("audit-negative-seed", _set(["audit", "seed"], -1), "audit.seed"),
    ("letter-uppercase", _set([F, "fig02", "panels", 0, "letters"], ["A", "b"]),
     "figures.fig02.panels.0.letters.0"),
    ("letter-two-chars", _set([F, "fig04", "panels", 1, "letters"], ["c", "dd"]),
     "figures.fig04.panels.1.letters.1"),
    ("letters-count", _set([F, "fig02", "panels", 1, "letters"], ["c"]),
     "figures.fig02.panels.1.letters"),
    ("empty-panels", _set([F, "fig02", "panels"], []), "figures.fig02.panels"),
    ("panel-missing-gamma", _delete([F, "fig04", "panels", 0, "gamma"]),
     "figures.fig04.panels.0.gamma"),
    ("alpha-curve-zero", _set([F, "fig04", "alpha_curves"], [0.5, 0, 1.0]),
     "figures.fig04.alpha_curves.1"),
    ("alpha-curves-empty", _set([F, "fig02", "alpha_curves"], []), "figures.fig02.alpha_curves"),
    ("unknown-top-level", _set(["plots"], {"dpi": 300}), "plots"),
    ("unknown-figure", _set([F, "fig99"], {}), "figures.fig99"),
    ("fig11-xi-negative", _set([F, "fig11", "sets", 1, "xi"], -0.1), "figures.fig11.sets.1.xi"),
    ("fig12-printed-unknown-form", _set([F, "fig12", "printed", 1], "36"),
     "figures.fig12.printed.1"),
    ("fig14-panel-point-missing-beta", _delete([F, "fig14", "panels", 0, "points", 1, "beta"]),
     "figures.fig14.panels.0.points.1.beta"),
    ("forced-well-unknown", _set([F, "ext_forced_response", "cases", 0, "well"], "theta5"),
     "figures.ext_forced_response.cases.0.well"),
    ("elliptic-form-unknown", _set([F, "ext_elliptic_error", "points", 0, "forms", 0], "cubic"),
     "figures.ext_elliptic_error.points.0.forms.0"),
    ("fig05-level-fraction-one", _set([F, "fig05", "levels", "small", 0], 1.0),
     "figures.fig05.levels.small.0"),
    # -- non-finite numbers, anywhere
    ("beta-nan", _set([F, "fig02", "beta"], NAN), "figures.fig02.beta"),
    ("beta-inf", _set([F, "fig02", "beta"], INF), "figures.fig02.beta"),
    ("gamma-minus-inf", _set([F, "fig03", "gamma"], -INF), "figures.fig03.gamma"),
    ("nan-in-list", _set([F, "fig13", "betas", 2], NAN), "figures.fig13.betas.2"),
    ("inf-range-max", _set([F, "fig09", "alpha_surface", "max"], INF),
     "figures.fig09.alpha_surface.max"),
    ("nan-initial-condition", _set([F, "fig12", "initial", 1, 0], NAN),
     "figures.fig12.initial.1.0"),
    ("nan-in-forced-case", _set([F, "ext_forced_response", "cases", 1, "M0"], NAN),
     "figures.ext_forced_response.cases.1.M0"),
    ("inf-K-clip", _set([F, "fig07", "K_clip", 1], INF), "figures.fig07.K_clip.1"),
    ("nan-hb-tol", _set([F, "ext_forced_response", "hb_tol"], NAN),
     "figures.ext_forced_response.hb_tol"),
    ("nan-level", _set([F, "fig16", "levels", "large", 0], NAN), "figures.fig16.levels.large.0"),
    ("nan-q-range", _set([F, "fig11", "q_range", 0], NAN), "figures.fig11.q_range.0"),
    # -- every range has min < max
    ("surface-min-equals-max", _range([F, "fig02", "alpha_surface"], 1.0, 1.0),
     "figures.fig02.alpha_surface.min"),
    ("surface-min-above-max", _range([F, "fig04", "alpha_surface"], 3.0, 0.5),
     "figures.fig04.alpha_surface.min"),
    ("fig03-curves-reversed", _range([F, "fig03", "alpha_curves"], 2.0, 0.1),
     "figures.fig03.alpha_curves.min"),
    ("fig06-alpha-diagram-reversed", _range([F, "fig06", "alpha_diagram"], 3.5, 0.01),
     "figures.fig06.alpha_diagram.min"),
    ("fig06-beta-surface-reversed", _range([F, "fig06", "beta_surface"], 3.0, 0.02),
     "figures.fig06.beta_surface.min"),
    ("fig08-alpha-trace-reversed", _range([F, "fig08", "alpha_trace"], 2.5, 0.02),
     "figures.fig08.alpha_trace.min"),
    ("fig10-alpha-plane-reversed", _range([F, "fig10", "alpha_plane"], 3.0, 0.01),
     "figures.fig10.alpha_plane.min"),
    ("fig13-alpha-reversed", _range([F, "fig13", "alpha"], 3.0, 0.005),
     "figures.fig13.alpha.min"),
    ("region-map-beta-reversed", _range([F, "ext_region_map", "beta"], 3.0, 0.01),
     "figures.ext_region_map.beta.min"),
    ("fig15-xi-reversed", _set([F, "fig15", "xi"], {"min": 0.5, "max": 0.1, "n": 26}),
     "figures.fig15.xi.min"),
    ("forced-Omega-reversed", _set([F, "ext_forced_response", "cases", 0, "Omega"],
                                   {"min": 1.2, "max": 0.6}),
     "figures.ext_forced_response.cases.0.Omega.min"),
    ("forced-Omega-empty", _set([F, "ext_forced_response", "cases", 2, "Omega"],
                                {"min": 1.0, "max": 1.0}),
     "figures.ext_forced_response.cases.2.Omega.min"),
    ("fig08-gamma-surface-reversed", _set([F, "fig08", "gamma_surface"], [1.6, 0.0]),
     "figures.fig08.gamma_surface.1"),
    ("fig10-gamma-surface-reversed", _set([F, "fig10", "gamma_surface"], [1.0, 1.0]),
     "figures.fig10.gamma_surface.1"),
    ("fig07-K-clip-reversed", _set([F, "fig07", "K_clip"], [3.0, -3.0]),
     "figures.fig07.K_clip.1"),
    ("fig11-q-range-reversed", _set([F, "fig11", "q_range"], [2.0, -2.0]),
     "figures.fig11.q_range.1"),
    # -- monotone grids
    ("elliptic-s-not-monotone", _set([F, "ext_elliptic_error", "s"], [0.02, 0.3, 0.1, 2.0]),
     "figures.ext_elliptic_error.s.2"),
    ("elliptic-s-repeated", _set([F, "ext_elliptic_error", "s"], [0.1, 0.5, 0.5]),
     "figures.ext_elliptic_error.s.2"),
    # -- lists paired item by item, indices into other lists
    ("fig12-printed-shorter", _set([F, "fig12", "printed"], [None, "35"]),
     "figures.fig12.printed"),
    ("fig12-initial-longer", _append([F, "fig12", "initial"], [0.3, 0.0]),
     "figures.fig12.printed"),
    ("fig11-portrait-set-out-of-range", _set([F, "fig11", "portraits", 2, "set"], 5),
     "figures.fig11.portraits.2.set"),
    ("fig11-portrait-set-negative", _set([F, "fig11", "portraits", 0, "set"], -1),
     "figures.fig11.portraits.0.set"),
    # -- at most as many panels as the figure can letter, each letter once
    ("fig05-too-many-alphas", _set([F, "fig05", "alphas"], [0.5, 1.0, 1.5, 2.0, 2.5]),
     "figures.fig05.alphas"),
    ("fig15-too-many-epsilons", _set([F, "fig15", "epsilons"], [-0.05, 0.0, 0.05, 0.5, 1.0]),
     "figures.fig15.epsilons"),
    ("forced-too-many-cases", _append([F, "ext_forced_response", "cases"], CASE),
     "figures.ext_forced_response.cases"),
    ("fig02-letter-twice", _set([F, "fig02", "panels", 1, "letters"], ["b", "d"]),
     "figures.fig02.panels.1.letters.0"),
    ("fig07-letter-twice", _set([F, "fig07", "panels", 1, "letters"], ["c", "a"]),
     "figures.fig07.panels.1.letters.1"),
    ("fig14-letter-twice", _set([F, "fig14", "panels", 1, "letters"], ["a", "d"]),
     "figures.fig14.panels.1.letters.0"),
    ("elliptic-letter-twice", _set([F, "ext_elliptic_error", "points", 1, "letters"], ["b", "c"]),
     "figures.ext_elliptic_error.points.1.letters.1"),
    # -- rule resources
    ("resources-zero-threads", _set(["resources"], {"fig02": {"threads": 0}}),
     "resources.fig02.threads"),
    ("resources-unknown-key", _set(["resources"], {"default": {"gpus": 1}}),
     "resources.default.gpus"),
]


@pytest.mark.parametrize("name, mutate, key", MALFORMED, ids=[m[0] for m in MALFORMED])
def test_malformed_config_refused_naming_key_and_file(name, mutate, key, tmp_path, monkeypatch):
    cfg = shipped()
    mutate(cfg)
    assert cfg != shipped()
    bad = tmp_path / "bad.yaml"
    bad.write_text(dump(cfg))
    monkeypatch.chdir(tmp_path)                  # anything written would land here
    with pytest.raises(ConfigError) as info:
        validate_workflow_config(read_yaml(bad), [bad], SCHEMA)
    msg = str(info.value)
    # the dotted key appears as a whole key, not as the prefix of a longer one, with its file
    assert f"{bad}: key {key}:" in msg or f"{bad}: key {key} " in msg, msg
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.yaml"]


def test_enough_distinct_malformed_configs():
    assert len({m[0] for m in MALFORMED}) == len(MALFORMED) >= 60


def test_error_names_the_file_that_sets_the_key(tmp_path):
    """An overlay (--configfile) over config/config.yaml: its own key is blamed on it, a key
    it does not set on config/config.yaml."""
    overlay = tmp_path / "overlay.yaml"
    overlay.write_text("figures:\n  fig02:\n    beta: .nan\n")
    cfg = shipped()
    cfg["figures"]["fig02"]["beta"] = NAN
    cfg["figures"]["fig04"]["beta"] = -1.0        # as if config.yaml itself were broken
    with pytest.raises(ConfigError) as info:
        validate_workflow_config(cfg, [CONFIG, overlay], SCHEMA)
    msg = str(info.value)
    assert f"{overlay}: key figures.fig02.beta:" in msg, msg
    assert f"{CONFIG}: key figures.fig04.beta:" in msg, msg


def test_every_problem_is_listed_once():
    cfg = shipped()
    cfg["figures"]["fig02"]["beta"] = -1.0
    cfg["figures"]["fig12"]["printed"] = [None]
    cfg["audit"]["dps"] = 12
    with pytest.raises(ConfigError, match=r"3 problem\(s\)") as info:
        validate(cfg, SCHEMA)
    assert "figures.fig04" not in str(info.value)


def test_load_rejects_non_mapping_and_bad_yaml(tmp_path):
    f = tmp_path / "c.yaml"
    f.write_text("- just\n- a list\n")
    with pytest.raises(ConfigError, match="mapping"):
        load(f, SCHEMA)
    f.write_text("audit: {points: [1, 2\n")
    with pytest.raises(ConfigError, match="YAML"):
        load(f, SCHEMA)


def test_job_error_names_the_config_key():
    """The issue's case: Params refuses a value inside a job; the error names
    figures.fig02.beta (and its file), not only Params.beta."""
    block = copy.deepcopy(shipped()["figures"]["fig02"])
    with pytest.raises(ValueError) as info:
        Params(alpha=1.0, beta=-block["beta"])
    err = blame(info.value, block, "figures.fig02", files=[str(CONFIG)])
    msg = str(err)
    assert f"{CONFIG}: key figures.fig02.beta = 1.0" in msg, msg
    assert "Params.beta" in msg and isinstance(err, ConfigError)
    vague = str(blame(RuntimeError("no root"), block, "figures.fig02", files=[str(CONFIG)]))
    assert "key figures.fig02 " in vague and "RuntimeError: no root" in vague


# --- the real Snakemake entry, in a scratch clone (a handful only: each costs a parse) -------

@pytest.fixture(scope="module")
def clone(tmp_path_factory):
    return tracked_copy(tmp_path_factory.mktemp("config-clone"))


def _snakemake(repo, *args):
    return subprocess.run([str(SNAKEMAKE), "--cores", "1", *args], cwd=repo, env=clone_env(repo),
                          capture_output=True, text=True, timeout=300)


def _written(repo):
    return sorted(str(p.relative_to(repo)) for p in repo.rglob("*")
                  if p.is_file() and ".snakemake" not in p.parts and "__pycache__" not in p.parts)


SNAKEMAKE_CASES = [
    ("beta-nan", "figures:\n  fig02:\n    beta: .nan\n", "figures.fig02.beta", ["-n"]),
    ("Omega-reversed", None, "figures.ext_forced_response.cases.0.Omega.min", ["-n"]),
    ("fig12-lengths", "figures:\n  fig12:\n    printed: [null]\n", "figures.fig12.printed",
     ["fig12"]),
    ("s-not-monotone", "figures:\n  ext_elliptic_error:\n    s: [0.3, 0.1]\n",
     "figures.ext_elliptic_error.s.1", ["ext_elliptic_error"]),
]


@pytest.mark.skipif(not SNAKEMAKE.exists(), reason="snakemake not installed next to python")
@pytest.mark.parametrize("name, text, key, args", SNAKEMAKE_CASES,
                         ids=[c[0] for c in SNAKEMAKE_CASES])
def test_snakemake_refuses_bad_config_and_writes_nothing(clone, tmp_path, name, text, key, args):
    bad = tmp_path / "bad.yaml"
    if text is None:                    # a list is replaced whole by Snakemake's merge
        cases = shipped()["figures"]["ext_forced_response"]["cases"]
        cases[0]["Omega"] = {"min": 1.2, "max": 0.6}
        text = dump({"figures": {"ext_forced_response": {"cases": cases}}})
    bad.write_text(text)
    before = _written(clone)
    proc = _snakemake(clone, *args, "--configfile", str(bad))   # targets before it
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0, out
    assert f"{bad}: key {key}:" in out, out
    assert "figures.fig04" not in out, out           # only what is broken is named
    assert _written(clone) == before and not (clone / "results").exists()


@pytest.mark.skipif(not SNAKEMAKE.exists(), reason="snakemake not installed next to python")
def test_snakemake_dry_run_accepts_shipped_config(clone):
    proc = _snakemake(clone, "-n")
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out[-3000:]
    assert "invalid configuration" not in out
    for target in ("fig02", "fig04", "audit", "derivations", "report"):
        assert target in proc.stdout
