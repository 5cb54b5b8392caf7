"""The project's one YAML loader, and values quoted in messages at a bounded length.

Every YAML file the project reads (configs, bench sidecars, the diff tolerances, the schemas)
goes through `load`. Before it builds anything, it reads the event stream and refuses two
kinds of document. It refuses nesting deeper than MAX_DEPTH levels. It refuses a document
larger than MAX_NODES nodes once its aliases are expanded: an alias bomb of eight levels, nine
aliases each, is 43 million nodes in a few hundred bytes. The stream is read iteratively, so
the refusal costs time in proportion to the text, never to the expansion, and deep nesting
cannot overflow the stack. Both limits are about a hundred times what
the real files need. The largest is
config/config.yaml, with 857 nodes. The deepest is config/schema.yaml, with 10 levels.

`describe` quotes a value for an error message: its repr is cut to about QUOTE characters, and
a large value gets its type and size ("a list of 9 items, 43,046,721 leaves"). The size is
counted once per shared node, so the expanded bomb is never walked.
"""
from __future__ import annotations

import reprlib
from pathlib import Path

import yaml

MAX_DEPTH = 64
MAX_NODES = 100_000
QUOTE = 200

LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)      # libyaml when built with it
_OPEN = (yaml.SequenceStartEvent, yaml.MappingStartEvent)
_CLOSE = (yaml.SequenceEndEvent, yaml.MappingEndEvent)
LIMITS = (f"the limits are {MAX_DEPTH} levels of nesting and {MAX_NODES:,} nodes with aliases "
          "expanded (dipteran.pipeline.safeyaml)")


class YAMLLimitError(ValueError):
    """A YAML document beyond the limits: `line` (1-based) and `problem` for the caller's own
    error type; the message names the source, the line and both limits."""

    def __init__(self, source, line: int, problem: str):
        self.source, self.line, self.problem = str(source), line, problem
        super().__init__(f"{source}, line {line}: {problem}; {LIMITS}")


def check(text: str, source="YAML") -> None:
    """Refuse `text` if it nests deeper than MAX_DEPTH or expands beyond MAX_NODES nodes."""
    open_counts: list[list] = []         # per open collection: [nodes so far, anchor]
    sizes: dict[str, int] = {}           # anchor -> expanded size of its (closed) node
    total = 0

    def add(n: int, mark) -> None:
        nonlocal total
        if open_counts:
            open_counts[-1][0] += n
            grown = sum(c[0] for c in open_counts)
        else:
            total += n
            grown = total
        if grown > MAX_NODES:
            raise YAMLLimitError(source, mark.line + 1, f"more than {MAX_NODES:,} nodes once "
                                 "its aliases are expanded (an alias bomb?)")

    for event in _events(text, source):
        if isinstance(event, _OPEN):
            if len(open_counts) >= MAX_DEPTH:
                raise YAMLLimitError(source, event.start_mark.line + 1,
                                     f"nested deeper than {MAX_DEPTH} levels")
            open_counts.append([1, event.anchor])
        elif isinstance(event, _CLOSE):
            n, anchor = open_counts.pop()
            if anchor:
                sizes[anchor] = n
            add(n, event.start_mark)
        elif isinstance(event, yaml.ScalarEvent):
            if event.anchor:
                sizes[event.anchor] = 1
            add(1, event.start_mark)
        elif isinstance(event, yaml.AliasEvent):
            if event.anchor not in sizes:          # an alias to its own ancestor
                raise YAMLLimitError(source, event.start_mark.line + 1,
                                     f"alias *{event.anchor} refers to a node that contains it "
                                     "(an infinite expansion)")
            add(sizes[event.anchor], event.start_mark)


def _events(text: str, source):
    """The parser's events; libyaml's own guard against deep flow nesting (1000 levels, hit
    while it scans ahead) reported as the depth limit."""
    events = yaml.parse(text, Loader=LOADER)
    while True:
        try:
            event = next(events)
        except StopIteration:
            return
        except yaml.YAMLError as exc:
            if "nesting depth" not in str(exc):
                raise
            mark = getattr(exc, "problem_mark", None)
            raise YAMLLimitError(source, mark.line + 1 if mark else 1,
                                 f"nested deeper than {MAX_DEPTH} levels") from None
        yield event


def load(text: str, source="YAML"):
    """The document in `text` (safe loader: data only, no objects), within the limits."""
    check(text, source)
    return yaml.load(text, Loader=LOADER)


def load_file(path):
    """A YAML file's content, within the limits (errors name the file)."""
    return load(Path(path).read_text(encoding="utf-8"), source=path)


def size(value) -> tuple[int, int] | None:
    """(items, leaves) of a container, each shared node counted once per reference but walked
    once; None for a container that contains itself."""
    leaves: dict[int, int] = {}
    stack = [(value, False)]
    on_path: set[int] = set()
    while stack:
        node, done = stack.pop()
        children = list(node.values()) if isinstance(node, dict) else \
            node if isinstance(node, (list, tuple)) else None
        if children is None:
            continue
        if done:
            on_path.discard(id(node))
            leaves[id(node)] = sum(leaves.get(id(c), 1) if isinstance(c, (dict, list, tuple))
                                   else 1 for c in children)
            continue
        if id(node) in leaves:
            continue
        if id(node) in on_path:
            return None
        on_path.add(id(node))
        stack.append((node, True))
        stack += [(c, False) for c in children if isinstance(c, (dict, list, tuple))
                  and id(c) not in leaves]
    return len(value), leaves.get(id(value), 0)


_REPR = reprlib.Repr()
_REPR.maxstring = _REPR.maxother = QUOTE
_REPR.maxlist = _REPR.maxtuple = _REPR.maxdict = _REPR.maxset = 8
_REPR.maxlevel = 3


def describe(value, limit: int = QUOTE) -> str:
    """`value` for a message: a repr of at most about `limit` characters, with the type and
    size of a container or of a long string."""
    text = _REPR.repr(value)
    if len(text) > limit:
        text = text[:limit - 3] + "..."
    if isinstance(value, (dict, list, tuple)):
        counted = size(value)
        kind = "mapping" if isinstance(value, dict) else "list"
        unit = "keys" if isinstance(value, dict) else "items"
        if counted is None:
            return f"{text} (a {kind} that contains itself)"
        return f"{text} (a {kind} of {counted[0]:,} {unit}, {counted[1]:,} leaves)"
    if isinstance(value, (str, bytes)) and len(value) > limit:
        return f"{text} (a string of {len(value):,} characters)"
    return text


def shorten(text: str, limit: int = 2 * QUOTE) -> str:
    """A message of at most about `limit` characters (its length said where it was cut)."""
    if len(text) <= limit:
        return text
    return f"{text[:limit]}... ({len(text):,} characters in all)"
