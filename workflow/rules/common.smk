# Shared helpers: configuration validated before any job runs, figure registry, paths, the
# exact inputs of each rule (the import closure of the code it runs), threads and resources.
# Parsing stays cheap (`snakemake -n` on an up-to-date tree in about a second): nothing of the
# model is imported here; figure sections and imports are read from the sources with `ast`.
import ast
import os
import re
from functools import lru_cache

from dipteran.pipeline.config import ConfigError, validate_workflow_config

# a --configfile is layered over config/config.yaml: the merged result is what is validated,
# and an error names the file the offending key came from
CONFIG_FILES = [str(f) for f in getattr(workflow, "configfiles", [])] or ["config/config.yaml"]
try:
    validate_workflow_config(config, CONFIG_FILES, Path(workflow.basedir) / "config" / "schema.yaml")
except ConfigError as _err:
    raise WorkflowError(str(_err))
os.environ["DIPTERAN_CONFIGFILES"] = os.pathsep.join(CONFIG_FILES)   # for errors inside jobs

RESULTS = "results"
DERIVATIONS = f"{RESULTS}/derivations/derivations.md"
AUDIT = f"{RESULTS}/tables/equation_audit.csv"
REPORT = [f"{RESULTS}/report/index.html", f"{RESULTS}/report/README.md"]
LIBRARY = Path(workflow.basedir, "workflow")        # the folder holding the dipteran package
SCRIPTS = Path(workflow.basedir, "workflow", "scripts")
MATPLOTLIBRC = "workflow/dipteran/pipeline/matplotlibrc"


def _relative(path: Path) -> str:
    return os.path.relpath(path, workflow.basedir)


@lru_cache(maxsize=None)
def _module_file(name: str):
    """The source file of dipteran module `name` (a package's __init__.py), or None."""
    base = LIBRARY.joinpath(*name.split("."))
    for f in (base.with_suffix(".py"), base / "__init__.py"):
        if f.is_file():
            return f
    return None


#: `import a.b, c` and `from .a import (b, c)` statements at any indentation (function-level
#: imports count too); a regex, not ast: parsing every source costs ~10 ms a file at each parse
_IMPORT = re.compile(r"^[ \t]*(?:import[ \t]+([\w., \t]+)|from[ \t]+(\.*[\w.]*)[ \t]+import[ \t]+"
                     r"(\([^)]*\)|[^\n#]+))", re.M)


@lru_cache(maxsize=None)
def _imports(path: Path, package: str):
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
    return tuple(n for n in found if n.split(".")[0] == "dipteran" and _module_file(n))


def import_closure(*roots: str, scripts=()) -> list[str]:
    """Every dipteran source file that importing the modules `roots` (and running the rule
    scripts `scripts`) executes: the modules, their parent packages, transitively."""
    todo, seen, files = list(roots), set(), set()
    for s in [*scripts, "_log.py"] if scripts else []:    # every script imports _log
        files.add(SCRIPTS / s)
        todo += _imports(SCRIPTS / s, "")
    while todo:
        name = todo.pop()
        parts = name.split(".")
        for i in range(1, len(parts) + 1):          # importing a.b.c runs a, a.b, a.b.c
            mod = ".".join(parts[:i])
            if mod in seen or _module_file(mod) is None:
                continue
            seen.add(mod)
            f = _module_file(mod)
            files.add(f)
            pkg = mod if f.name == "__init__.py" else mod.rpartition(".")[0]
            todo += _imports(f, pkg)
    return sorted(_relative(f) for f in files)


def package_modules(package: str) -> list[str]:
    """Every module of a package (for code that imports its siblings by name at run time)."""
    folder = LIBRARY.joinpath(*package.split("."))
    return [f"{package}.{f.stem}" for f in sorted(folder.glob("*.py")) if f.stem != "__init__"]


def _section(name: str) -> str:
    """SECTION of dipteran.figures.NAME, read from its source (a string constant)."""
    path = LIBRARY / "dipteran" / "figures" / f"{name}.py"
    if not path.is_file():
        raise WorkflowError(f"config key figures.{name}: no figure module {_relative(path)}")
    for node in ast.parse(path.read_bytes()).body:
        if (isinstance(node, ast.Assign) and any(getattr(t, "id", "") == "SECTION"
                                                  for t in node.targets)
                and isinstance(node.value, ast.Constant)):
            return node.value.value
    raise WorkflowError(f"{_relative(path)}: no module-level SECTION = '...' string")


#: figure -> paper section (the report's category): every configured figure, in paper order
#: (by section, paper figures before extensions); one rule per figure (figures.smk)
_SECTIONS = {name: _section(name) for name in config["figures"]}
FIGURES = {name: _SECTIONS[name] for name in sorted(
    _SECTIONS, key=lambda n: (_SECTIONS[n], n.startswith("ext_"), n))}

#: threads and resources of a rule: config `resources: {default: {...}, RULE: {...}}`
_RESOURCES = {"threads": 1, "mem_mb": 2000, "runtime": 15}


def rule_resources(rule_name: str) -> dict:
    """threads, mem_mb and runtime (minutes) of rule `rule_name`: defaults, overridden by the
    config's resources.default, then by resources.RULE."""
    table = config.get("resources", {})
    return {**_RESOURCES, **table.get("default", {}), **table.get(rule_name, {})}


def kept(path):
    """An output that Snakemake must not delete before its job runs (flag `update`): the job
    writes it atomically (dipteran.pipeline.io), so an interrupted or failed job leaves the
    previous, committed version in place (a failed job's file is also restored from
    Snakemake's backup)."""
    return update(path)


def figure_outputs(names):
    """Every file that the figure contract asks of the figures `names`."""
    out = []
    for name in names:
        out += [f"{RESULTS}/figures/{name}.png", f"{RESULTS}/figures/{name}.svg",
                f"{RESULTS}/data/{name}.csv"]
    return out
