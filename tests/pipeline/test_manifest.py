"""The figure manifest (dipteran.pipeline.manifest): every configured figure has an oracle
test, and the map is read from the sources.  How a test declares the figure it checks (see
the module docstring): its name contains the figure name, or, under tests/figures/, it takes
the ``built`` fixture and names the figure in its body or its parametrize values."""
import json
import textwrap
from pathlib import Path

import yaml

from dipteran.pipeline import manifest as M

ROOT = Path(__file__).resolve().parents[2]


def _configured():
    return list(yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["figures"])


def test_every_configured_figure_has_an_oracle_test():
    tests = M.figure_tests(ROOT / "tests", _configured())
    missing = sorted(n for n, t in tests.items() if not t)
    assert not missing, f"configured figures without an oracle test: {missing}"


def _write(path: Path, text: str):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(textwrap.dedent(text))


def test_the_test_scan_finds_declared_figures_and_misses_undeclared_ones(tmp_path):
    tests = tmp_path / "tests"
    _write(tests / "figures" / "test_a.py", '''
        import pytest
        FIGS = ["figA", "figB", "figC"]

        def test_reads_a(built):
            cfg, t = built["figA"]

        @pytest.mark.parametrize("name", FIGS[1:2])
        def test_each(built, name):
            pass

        @pytest.mark.parametrize("name", ["figC"])
        def test_config_rejects(name):      # reads no figure: not an oracle test
            pass
        ''')
    _write(tests / "other" / "test_b.py", '''
        def test_figD_by_brute_force(tmp_path):
            pass
        ''')
    got = M.figure_tests(tests, ["figA", "figB", "figC", "figD"])
    assert got == {"figA": ["tests/figures/test_a.py::test_reads_a"],
                   "figB": ["tests/figures/test_a.py::test_each"],
                   "figC": [],
                   "figD": ["tests/other/test_b.py::test_figD_by_brute_force"]}


def test_library_calls_are_read_from_the_imports(tmp_path):
    lib = tmp_path / "workflow"
    for mod in ("core/printed", "statics/landscape", "figures/layout/parts", "figures/figX"):
        (lib / "dipteran" / f"{mod}.py").parent.mkdir(parents=True, exist_ok=True)
    _write(lib / "dipteran" / "core" / "printed.py", "def part(n): pass\n")
    _write(lib / "dipteran" / "statics" / "landscape.py", "def equilibria(p): pass\n")
    _write(lib / "dipteran" / "figures" / "layout" / "parts.py", '''
        from dipteran.statics.landscape import equilibria
        ''')
    _write(lib / "dipteran" / "figures" / "figX.py", '''
        from dipteran.core import printed
        from dipteran.figures.layout import parts
        def run(cfg, out):
            return printed.part("12"), parts.grid
        ''')
    calls = M.library_calls(lib / "dipteran" / "figures" / "figX.py", lib)
    assert calls == ["dipteran.core.printed.part", "dipteran.figures.layout.parts.grid",
                     "dipteran.statics.landscape.equilibria"]


def test_the_manifest_chains_config_rule_module_outputs_caption_tests(tmp_path):
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["figures"]
    outs = {"fig06": ["results/figures/fig06.png"]}
    m = M.build({"fig06": "Section 4"}, cfg, outs, ROOT)
    e = m["figures"][0]
    assert (e["config_key"], e["rule"], e["module"], e["caption"]) == (
        "figures.fig06", "fig06", "dipteran.figures.fig06", "workflow/report/fig06.rst")
    assert "dipteran.statics.landscape.equilibria" in e["library_calls"]
    assert e["outputs"] == outs["fig06"] and e["tests"]
    M.write(m, tmp_path / "MANIFEST.md", tmp_path / "manifest.json")
    assert json.loads((tmp_path / "manifest.json").read_text()) == m
    assert "## fig06" in (tmp_path / "MANIFEST.md").read_text()
