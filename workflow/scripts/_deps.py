"""What a rule runs, read from the sources without importing them (workflow/rules/common.smk
uses it at parse time, so `snakemake -n` stays cheap): the import closure of a module, the
module list of a package, and a figure module's SECTION string."""
from __future__ import annotations

import ast
import os
import re
from functools import lru_cache
from pathlib import Path

SCRIPTS = Path(__file__).resolve().parent
LIBRARY = SCRIPTS.parent                      # workflow/: the folder holding the package

#: `import a.b, c` and `from .a import (b, c)` statements at any indentation (function-level
#: imports count too); a regex, not ast: parsing every source costs ~10 ms a file at each parse
_IMPORT = re.compile(r"^[ \t]*(?:import[ \t]+([\w., \t]+)|from[ \t]+(\.*[\w.]*)[ \t]+import[ \t]+"
                     r"(\([^)]*\)|[^\n#]+))", re.M)


@lru_cache(maxsize=None)
def module_file(name: str):
    """The source file of dipteran module `name` (a package's __init__.py), or None."""
    base = LIBRARY.joinpath(*name.split("."))
    for f in (base.with_suffix(".py"), base / "__init__.py"):
        if f.is_file():
            return f
    return None


@lru_cache(maxsize=None)
def imports(path: Path, package: str) -> tuple[str, ...]:
    """Names of the dipteran modules that the source file `path` imports; `package`
    resolves relative imports."""
    found = []
    for plain, base, names in _IMPORT.findall(path.read_text()):
        if plain:
            found += [n.split(" as ")[0].strip() for n in plain.split(",")]
            continue
        level = len(base) - len(base.lstrip("."))
        if level:
            parts = package.split(".")[: len(package.split(".")) - level + 1]
            base = ".".join(parts + ([base.lstrip(".")] if base.lstrip(".") else []))
        found.append(base)
        found += [f"{base}.{n.split(' as ')[0].strip()}" for n in names.strip("()").split(",")
                  if n.strip()]                            # `from pkg import module`
    return tuple(n for n in found if n.split(".")[0] == "dipteran" and module_file(n))


def import_closure(*roots: str, scripts=(), relative_to: Path = LIBRARY.parent) -> list[str]:
    """Every dipteran source file that importing the modules `roots` (and running the rule
    scripts `scripts`, which import _log) executes: the modules and their parent packages,
    transitively; paths relative to `relative_to` (the repository root)."""
    todo, seen, files = list(roots), set(), set()
    for s in [*scripts, "_log.py"] if scripts else []:
        files.add(SCRIPTS / s)
        todo += imports(SCRIPTS / s, "")
    while todo:
        parts = todo.pop().split(".")
        for i in range(1, len(parts) + 1):          # importing a.b.c runs a, a.b, a.b.c
            mod = ".".join(parts[:i])
            f = module_file(mod)
            if mod in seen or f is None:
                continue
            seen.add(mod)
            files.add(f)
            todo += imports(f, mod if f.name == "__init__.py" else mod.rpartition(".")[0])
    return sorted(os.path.relpath(f, relative_to) for f in files)


def package_modules(package: str) -> list[str]:
    """Every module of a package (for code that imports its siblings by name at run time)."""
    folder = LIBRARY.joinpath(*package.split("."))
    return [f"{package}.{f.stem}" for f in sorted(folder.glob("*.py")) if f.stem != "__init__"]


def section(name: str) -> str:
    """SECTION of dipteran.figures.NAME, read from its source (a module-level string);
    ValueError names the file when it is missing."""
    path = LIBRARY / "dipteran" / "figures" / f"{name}.py"
    if not path.is_file():
        raise ValueError(f"config key figures.{name}: no figure module "
                         f"{os.path.relpath(path, LIBRARY.parent)}")
    for node in ast.parse(path.read_bytes()).body:
        if (isinstance(node, ast.Assign) and isinstance(node.value, ast.Constant)
                and any(getattr(t, "id", "") == "SECTION" for t in node.targets)):
            return node.value.value
    raise ValueError(f"{os.path.relpath(path, LIBRARY.parent)}: no module-level "
                     "SECTION = '...' string")
