"""A map of every figure (results/MANIFEST.md and its machine-readable twin results/manifest.json):
figure -> config key -> rule -> module -> library functions it calls -> outputs -> caption ->
the tests that check it.

Everything is read from the sources, nothing typed: the library calls from the figure
module's imports (and those of the shared helpers in dipteran.figures.layout it imports; only
the callables), the tests from the test sources.  An oracle test of figure NAME is a test
function whose name contains NAME (``test_fig06_...``, anywhere under tests/), or a test
function under tests/figures/ that reads the built figures (takes the fixture ``built``, made
with tests/oracles.py ``build``) and names NAME as a string in its body (``built["fig06"]``)
or in the values of its ``pytest.mark.parametrize`` (directly or through a module-level list
such as ``FIGS``, also sliced).  `unchecked(manifest)` lists the configured figures no test
checks.
"""
from __future__ import annotations

import ast
import importlib
import json
import re
from pathlib import Path

from dipteran.pipeline.io import write_text

LAYOUT = "dipteran.figures.layout"
BUILT = "built"                 # the fixture through which a figure test reads the figures


# -- library calls from imports ----------------------------------------------------------------
def _module_file(library: Path, name: str) -> Path | None:
    base = library.joinpath(*name.split("."))
    for f in (base.with_suffix(".py"), base / "__init__.py"):
        if f.is_file():
            return f
    return None


def library_calls(path: Path, library: Path, _seen=None) -> list[str]:
    """Fully qualified dipteran names the module at `path` uses: names imported from a
    dipteran module, and attributes used on an imported dipteran module (``printed.part``);
    through dipteran.figures.layout helpers, their calls too.  `library`: the folder holding
    the package dipteran."""
    seen = set() if _seen is None else _seen
    tree = ast.parse(path.read_text())
    aliases: dict[str, str] = {}              # local name -> dipteran module
    found: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("dipteran"):
            for a in node.names:
                full = f"{node.module}.{a.name}"
                if _module_file(library, full):
                    aliases[a.asname or a.name] = full
                else:
                    found.add(full)
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name.startswith("dipteran"):
                    aliases[a.asname or a.name] = a.name
    for node in ast.walk(tree):
        if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name)
                and node.value.id in aliases):
            found.add(f"{aliases[node.value.id]}.{node.attr}")
    modules = set(aliases.values()) | {n.rpartition(".")[0] for n in found}
    for mod in sorted(modules):
        if mod.startswith(LAYOUT) and mod not in seen:
            seen.add(mod)
            f = _module_file(library, mod)
            if f is not None:
                found |= set(library_calls(f, library, seen))
    return sorted(found)


# -- tests that check a figure -----------------------------------------------------------------
def _strings(node) -> set[str]:
    return {n.value for n in ast.walk(node) if isinstance(n, ast.Constant)
            and isinstance(n.value, str)}


def _literals(tree) -> dict:
    """Module-level names bound to literals (e.g. FIGS = ["fig17", ...])."""
    out = {}
    for node in tree.body:
        if isinstance(node, ast.Assign):
            try:
                value = ast.literal_eval(node.value)
            except ValueError:
                continue
            out.update({t.id: value for t in node.targets if isinstance(t, ast.Name)})
    return out


def _evaluate(node, names: dict):
    """A parametrize argument built from literals and those names (FIGS, FIGS[:3]), else None."""
    try:
        return eval(compile(ast.Expression(body=node), "<parametrize>", "eval"),
                    {"__builtins__": {}}, dict(names))
    except Exception:          # anything not made of literals and module-level literals
        return None


def _flat(value) -> set[str]:
    if isinstance(value, str):
        return {value}
    if isinstance(value, (list, tuple)):
        return set().union(*map(_flat, value)) if value else set()
    return set()


def figure_tests(tests: Path, names) -> dict[str, list[str]]:
    """figure -> test ids ("tests/x/test_y.py::test_z") checking it (see the module)."""
    out = {n: [] for n in names}
    for path in sorted(tests.rglob("test_*.py")):
        tree = ast.parse(path.read_text())
        lists = _literals(tree)
        rel = path.relative_to(tests.parent).as_posix()
        figure_module = (tests / "figures") in path.parents
        for fn in tree.body:
            if not (isinstance(fn, ast.FunctionDef) and fn.name.startswith("test_")):
                continue
            mentioned = {n for n in names if n in fn.name}
            reads_figures = BUILT in {a.arg for a in fn.args.args}
            if not (figure_module and reads_figures):
                for n in sorted(mentioned):
                    out[n].append(f"{rel}::{fn.name}")
                continue
            mentioned |= _strings(fn)
            for dec in fn.decorator_list:
                if isinstance(dec, ast.Call) and "parametrize" in ast.unparse(dec.func):
                    mentioned |= _strings(dec)
                    for a in dec.args:
                        mentioned |= _flat(_evaluate(a, lists))
            for n in names:
                if n in mentioned:
                    out[n].append(f"{rel}::{fn.name}")
    return out


def _caption_title(path: Path) -> str:
    """The caption's bold title (its first **...**)."""
    m = re.search(r"\*\*(.+?)\*\*", path.read_text(), re.S) if path.is_file() else None
    return " ".join(m.group(1).split()) if m else ""


def functions(names) -> list[str]:
    """Those of the qualified names that are callables of the library (functions, classes)."""
    out = []
    for name in names:
        mod, _, attr = name.rpartition(".")
        try:
            if callable(getattr(importlib.import_module(mod), attr)):
                out.append(name)
        except (ImportError, AttributeError):
            continue
    return out


# -- the manifest ------------------------------------------------------------------------------
def build(figures: dict, config_figures: dict, outputs: dict, root: Path) -> dict:
    """The manifest of the figures `figures` (name -> paper section, in report order):
    config_figures: the config's `figures:` block; outputs: name -> output paths (the figure
    rule's); root: the repository root."""
    library, tests = root / "workflow", root / "tests"
    checked = figure_tests(tests, list(figures))
    entries = []
    for name, section in figures.items():
        module = library / "dipteran" / "figures" / f"{name}.py"
        caption = root / "workflow" / "report" / f"{name}.rst"
        entries.append({
            "figure": name, "section": section, "config_key": f"figures.{name}",
            "inputs": dict(config_figures.get(name, {}).get("inputs", {})),
            "rule": name, "module": f"dipteran.figures.{name}",
            "module_file": module.relative_to(root).as_posix(),
            "library_calls": functions(library_calls(module, library)) if module.is_file()
            else [],
            "outputs": list(outputs.get(name, [])),
            "caption": caption.relative_to(root).as_posix(),
            "caption_title": _caption_title(caption),
            "tests": checked[name],
        })
    return {"figures": entries}


def unchecked(manifest: dict) -> list[str]:
    """Configured figures that no test checks."""
    return [e["figure"] for e in manifest["figures"] if not e["tests"]]


def markdown(manifest: dict) -> str:
    """The manifest as a Markdown page, one section per figure."""
    lines = ["# Manifest: every figure, where it comes from and what checks it", "",
             "Generated by `dipteran.pipeline.manifest` (rule `manifest`) from the config, the "
             "rules, the sources and the tests; `manifest.json` holds the same.", ""]
    missing = unchecked(manifest)
    if missing:
        lines += [f"**No oracle test:** {', '.join(missing)}.", ""]
    for e in manifest["figures"]:
        calls = ", ".join(f"`{c}`" for c in e["library_calls"]) or "none"
        tests = "; ".join(f"`{t}`" for t in e["tests"]) or "**none**"
        inputs = ", ".join(f"`{k}: {v}`" for k, v in e["inputs"].items())
        lines += [f"## {e['figure']}: {e['caption_title']}", "",
                  f"- section: {e['section']}",
                  f"- config key: `{e['config_key']}`" + (f" (inputs {inputs})" if inputs else ""),
                  f"- rule: `{e['rule']}`",
                  f"- module: `{e['module']}` (`{e['module_file']}`)",
                  f"- library calls: {calls}",
                  f"- outputs: {', '.join(f'`{o}`' for o in e['outputs'])}",
                  f"- caption: `{e['caption']}`",
                  f"- tests: {tests}", ""]
    return "\n".join(lines)


def write(manifest: dict, md_path, json_path) -> None:
    write_text(json_path, json.dumps(manifest, indent=1, sort_keys=True) + "\n")
    write_text(md_path, markdown(manifest))
