"""JSON Schemas of the YAML contract files (docs/CONTRACTS.md), shipped as package data.

``scene``, ``dialog``, ``tasks`` and ``lexicon`` (``<name>.schema.json`` here). The task library is
validated with its schema on every load; the others document the formats and are checked
against every shipped example by tests/robot/test_schemas.py (their loaders give the more
specific messages). ``check`` turns the most relevant schema violation into one sentence that
names the file and the key path and quotes the bad value in at most ~80 characters.
"""
from __future__ import annotations

import functools
import json
from pathlib import Path
from typing import Any

from robot.errors import RobotAssistantError
from robot.yamlio import clip, clip_text

SCHEMA_DIR = Path(__file__).parent
NAMES = ("scene", "dialog", "tasks", "lexicon")


@functools.lru_cache(maxsize=None)
def schema(name: str) -> dict:
    """The parsed schema ``<name>.schema.json``."""
    return json.loads((SCHEMA_DIR / f"{name}.schema.json").read_text(encoding="utf-8"))


@functools.lru_cache(maxsize=None)
def validator(name: str):
    """A jsonschema validator of schema ``name`` (checked once against the meta-schema)."""
    from jsonschema import Draft202012Validator  # noqa: PLC0415 (only needed when validating)

    Draft202012Validator.check_schema(schema(name))
    return Draft202012Validator(schema(name))


def _path(parts) -> str:
    out = ""
    for p in parts:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out or "<top>"


def describe(error) -> str:
    """One sentence for a jsonschema ValidationError (never its message, which repeats the value)."""
    where, v, sch, inst = _path(error.absolute_path), error.validator, error.validator_value, error.instance
    if v == "enum":
        return f"{where} is {clip(inst)}; use one of {', '.join(str(x) for x in sch if x is not None)}"
    if v == "const":
        return f"{where} is {clip(inst)}; it must be {clip(sch)}"
    if v == "type":
        kinds = sch if isinstance(sch, list) else [sch]
        return f"{where} must be {' or '.join(kinds)}, got {clip(inst)}"
    if v == "required":
        missing = [k for k in sch if isinstance(inst, dict) and k not in inst]
        return f"{where} lacks the key '{missing[0] if missing else sch[0]}'"
    if v == "additionalProperties" and isinstance(inst, dict):
        known = sorted((error.schema.get("properties") or {}))
        unknown = sorted(str(k) for k in inst if k not in known)
        return (f"{where} has unknown key(s) {clip_text(', '.join(unknown), 60)}"
                + (f"; known keys: {', '.join(known)}" if known else ""))
    if v == "propertyNames":
        return f"{where} has a key that is not allowed (allowed: {clip_text(json.dumps(sch), 80)})"
    if v in ("minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum"):
        return f"{where} is {clip(inst)}; its {v} is {sch}"
    if v in ("minLength", "maxLength", "minItems", "maxItems", "maxProperties"):
        return f"{where} breaks {v} {sch} (got {clip(inst)})"
    if v in ("anyOf", "oneOf"):
        return f"{where} is {clip(inst)}, which matches none of the allowed forms"
    return f"{where}: {v} {clip_text(json.dumps(sch, default=str), 60)} does not hold for {clip(inst)}"


_PRIORITY = ("additionalProperties", "type", "enum", "const", "propertyNames")


def first_error(data: Any, name: str):
    """The most telling violation of schema ``name`` by ``data``, or None: an unknown key
    (usually a typo), then a wrong type or value, then anything else such as a missing key;
    among equals the shallowest."""
    from jsonschema.exceptions import best_match, relevance  # noqa: PLC0415

    errors = list(validator(name).iter_errors(data))
    if not errors:
        return None
    rank = {v: i for i, v in enumerate(_PRIORITY)}
    best = min(errors, key=lambda e: (rank.get(e.validator, len(rank)), len(e.absolute_path)))
    return best if best.validator in rank else best_match(errors, key=relevance)


def check(data: Any, name: str, source: str, error: type[RobotAssistantError], fix: str = "") -> None:
    """Raise ``error`` ("<source>: <key path> ...; <fix>") if ``data`` breaks schema ``name``."""
    err = first_error(data, name)
    if err is not None:
        raise error(f"{source}: {describe(err)}" + (f"; {fix}" if fix else ""))
