"""The layer contract of pyproject.toml ([tool.importlinter]): lower layers never import higher
ones. Checked with import-linter on the package as it is, and shown to fail on a copy with one
upward import added."""
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LINT = Path(sys.executable).with_name("lint-imports")


def _lint(src: Path, config: Path):
    return subprocess.run([str(LINT), str(config), "--no-cache"], cwd=src.parent,
                          env={"PYTHONPATH": str(src.parent), "PATH": "/usr/bin:/bin"},
                          capture_output=True, text=True)


def test_the_package_keeps_its_layer_contract():
    out = _lint(ROOT / "workflow" / "dipteran", ROOT / "pyproject.toml")
    assert out.returncode == 0, out.stdout + out.stderr


def test_an_upward_import_breaks_the_contract(tmp_path):
    pkg = tmp_path / "dipteran"
    shutil.copytree(ROOT / "workflow" / "dipteran", pkg,
                    ignore=shutil.ignore_patterns("__pycache__"))
    model = pkg / "core" / "model.py"
    model.write_text(model.read_text() + "\nfrom dipteran.figures import fig02  # upward\n")
    out = _lint(pkg, ROOT / "pyproject.toml")
    assert out.returncode != 0
    assert "dipteran.core.model -> dipteran.figures" in out.stdout.replace("\n", " ") or \
        "dipteran.core.model" in out.stdout, out.stdout
