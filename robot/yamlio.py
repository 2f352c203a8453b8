"""The one YAML reader for every input file: scenes, dialog scripts, lexicon, config, task library.

Limits, each refused with a one-line ``error`` of bounded length naming the file:
- size: at most ``MAX_BYTES`` (2 MiB), checked before the file is read;
- encoding: UTF-8 only (the message gives the byte offset of the first bad byte);
- nesting: at most ``MAX_DEPTH`` (50) levels of mappings / lists (PyYAML recurses per level);
- aliases (``*name``): refused in contract files, whose formats never need them; where a
  caller allows them, at most ``MAX_ALIASES`` and ``MAX_NODES`` nodes once expanded, so a
  "billion laughs" file cannot hang or exhaust memory later when something walks or prints it.

``strict_bools=True`` is the contract dialect: only true/false are booleans, so ``on: o1`` keeps
the key ``on`` and ``yes``/``no`` stay words. ``clip`` quotes a user value in at most ~80 characters.
"""
from __future__ import annotations

import re
import reprlib
from pathlib import Path
from typing import Any

import yaml

from robot.errors import RobotAssistantError

MAX_BYTES = 2 * 1024 * 1024
MAX_DEPTH = 50
MAX_ALIASES = 100
MAX_NODES = 100_000
QUOTE_CHARS = 80

_repr = reprlib.Repr()
_repr.maxlevel, _repr.maxdict, _repr.maxlist, _repr.maxtuple, _repr.maxset = 3, 4, 6, 6, 6
_repr.maxstring, _repr.maxother, _repr.maxlong = QUOTE_CHARS, QUOTE_CHARS, 40


def clip(value: Any, limit: int = QUOTE_CHARS) -> str:
    """A bounded repr of a user value for error messages (never walks a huge or shared structure)."""
    text = _repr.repr(value).replace("\n", "\\n")
    return text if len(text) <= limit else text[: limit - 3] + "..."


def clip_text(text: str, limit: int = QUOTE_CHARS) -> str:
    """``text`` on one line, at most ``limit`` characters."""
    one = " ".join(str(text).split())
    return one if len(one) <= limit else one[: limit - 3] + "..."


class YamlLimitError(yaml.YAMLError):
    """A YAML input beyond the reader's limits (depth, aliases, expanded size)."""


class _Limited:
    """Composer mix-in: counts nesting depth and aliases while the node graph is built."""

    allow_aliases = False

    def compose_node(self, parent, index):  # noqa: D401 (PyYAML hook)
        if self.check_event(yaml.AliasEvent):
            self._aliases = getattr(self, "_aliases", 0) + 1
            if not self.allow_aliases:
                mark = self.peek_event().start_mark
                raise YamlLimitError(f"line {mark.line + 1}: YAML aliases (*name) are not allowed in this file; "
                                     "write the value out")
            if self._aliases > MAX_ALIASES:
                raise YamlLimitError(f"more than {MAX_ALIASES} YAML aliases")
        step = 1 if self.check_event(yaml.SequenceStartEvent, yaml.MappingStartEvent) else 0
        self._depth = getattr(self, "_depth", 0) + step
        try:
            if self._depth > MAX_DEPTH:
                mark = self.peek_event().start_mark
                raise YamlLimitError(f"line {mark.line + 1}: nested more than {MAX_DEPTH} levels deep")
            return super().compose_node(parent, index)
        finally:
            self._depth -= step


class SafeLimitedLoader(_Limited, yaml.SafeLoader):
    """yaml.safe_load semantics (YAML 1.1 booleans) with the limits."""


class ContractLoader(_Limited, yaml.SafeLoader):
    """Contract dialect: booleans are only true/false; aliases refused."""


ContractLoader.yaml_implicit_resolvers = {
    k: [(tag, rx) for tag, rx in v if tag != "tag:yaml.org,2002:bool"]
    for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()}
ContractLoader.add_implicit_resolver(
    "tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"), list("tTfF"))


_C = getattr(yaml, "__with_libyaml__", False)
if _C:
    class ContractCLoader(yaml.CSafeLoader):
        """libyaml-speed ContractLoader; its limits are checked on the event stream first."""

    ContractCLoader.yaml_implicit_resolvers = ContractLoader.yaml_implicit_resolvers


def _check_events(text: str, loader: type, allow_aliases: bool) -> None:
    """Depth and alias limits on the (C-parsed) event stream, before any node is composed."""
    depth = aliases = 0
    for ev in yaml.parse(text, Loader=loader):
        if isinstance(ev, (yaml.SequenceStartEvent, yaml.MappingStartEvent)):
            depth += 1
            if depth > MAX_DEPTH:
                raise YamlLimitError(f"line {ev.start_mark.line + 1}: nested more than {MAX_DEPTH} levels deep")
        elif isinstance(ev, (yaml.SequenceEndEvent, yaml.MappingEndEvent)):
            depth -= 1
        elif isinstance(ev, yaml.AliasEvent):
            aliases += 1
            if not allow_aliases:
                raise YamlLimitError(f"line {ev.start_mark.line + 1}: YAML aliases (*name) are not allowed in "
                                     "this file; write the value out")
            if aliases > MAX_ALIASES:
                raise YamlLimitError(f"more than {MAX_ALIASES} YAML aliases")


def _expanded_size(node: yaml.Node, memo: dict[int, int]) -> int:
    """Nodes of ``node`` with every alias expanded (memoised: linear in the graph, not its expansion)."""
    stack, order = [node], []
    while stack:                       # iterative post-order: the depth is bounded anyway
        n = stack.pop()
        if id(n) in memo:
            continue
        order.append(n)
        memo[id(n)] = -1
        if isinstance(n, yaml.SequenceNode):
            stack.extend(n.value)
        elif isinstance(n, yaml.MappingNode):
            stack.extend(x for kv in n.value for x in kv)
    for n in reversed(order):
        if isinstance(n, yaml.SequenceNode):
            children = n.value
        elif isinstance(n, yaml.MappingNode):
            children = [x for kv in n.value for x in kv]
        else:
            children = []
        memo[id(n)] = min(1 + sum(max(memo[id(c)], 1) for c in children), MAX_NODES + 1)
    return memo[id(node)]


def parse_yaml(text: str, *, strict_bools: bool = True, allow_aliases: bool = False) -> Any:
    """Parse YAML text within the limits; raises yaml.YAMLError (YamlLimitError for a limit)."""
    if _C:
        loader_cls = ContractCLoader if strict_bools else yaml.CSafeLoader
        _check_events(text, loader_cls, allow_aliases)
    else:
        base = ContractLoader if strict_bools else SafeLimitedLoader
        loader_cls = type("Loader", (base,), {"allow_aliases": allow_aliases})
    loader = loader_cls(text)
    try:
        node = loader.get_single_node()
        if node is None:
            return None
        if allow_aliases and _expanded_size(node, {}) > MAX_NODES:
            raise YamlLimitError(f"more than {MAX_NODES} values once its aliases are expanded")
        return loader.construct_document(node)
    finally:
        loader.dispose()


def _yaml_problem(e: yaml.YAMLError) -> str:
    if isinstance(e, yaml.MarkedYAMLError) and e.problem:
        where = f"line {e.problem_mark.line + 1}: " if e.problem_mark is not None else ""
        return clip_text(where + e.problem, 120)
    return clip_text(str(e).splitlines()[0] if str(e) else type(e).__name__, 120)


def decode_yaml_bytes(raw: bytes, source: str, error: type[RobotAssistantError], what: str) -> str:
    """UTF-8 text of a YAML file or ``error`` naming the first bad byte."""
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise error(f"{source}: not UTF-8 text (bad byte 0x{raw[e.start]:02x} at offset {e.start}); "
                    f"save the {what} as UTF-8") from None


def load_yaml_text(text: str, source: str, error: type[RobotAssistantError], what: str = "file", *,
                   strict_bools: bool = True, allow_aliases: bool = False) -> Any:
    """Parse YAML text (already read) within the limits, or raise ``error`` in one line."""
    if len(text) > MAX_BYTES:
        raise error(f"{source}: the {what} is {len(text):,} characters; the limit is {MAX_BYTES:,}")
    try:
        return parse_yaml(text, strict_bools=strict_bools, allow_aliases=allow_aliases)
    except YamlLimitError as e:
        raise error(f"{source}: {clip_text(str(e), 120)}") from None
    except yaml.YAMLError as e:
        raise error(f"{source}: not valid YAML ({_yaml_problem(e)}); fix the syntax") from None
    except RecursionError:            # belt and braces: depth is limited above
        raise error(f"{source}: nested too deeply; at most {MAX_DEPTH} levels") from None


def read_yaml_file(path: str | Path, error: type[RobotAssistantError], what: str = "file", *,
                   strict_bools: bool = True, allow_aliases: bool = False, max_bytes: int = MAX_BYTES) -> Any:
    """Read and parse a YAML file within the limits; a missing, unreadable, oversized, non-UTF-8
    or malformed file raises ``error`` with one line naming the file and the fix."""
    p = Path(path)
    try:
        if not p.is_file():
            raise error(f"{path}: no such {what}; give the path of a {what} (YAML)")
        size = p.stat().st_size
        if size > max_bytes:
            raise error(f"{path}: the {what} is {size:,} bytes; the limit is {max_bytes:,} (is it the right file?)")
        with open(p, "rb") as f:
            raw = f.read(max_bytes + 1)
    except OSError as e:
        raise error(f"{path}: cannot read the {what} ({e.strerror or e})") from None
    if len(raw) > max_bytes:
        raise error(f"{path}: the {what} is over {max_bytes:,} bytes; the limit is {max_bytes:,}")
    text = decode_yaml_bytes(raw, str(path), error, what)
    return load_yaml_text(text, str(path), error, what, strict_bools=strict_bools, allow_aliases=allow_aliases)
