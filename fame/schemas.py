"""JSON Schemas of the artefacts, and validation with clear errors."""

from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path

from .errors import FameError

#: Folder holding ``*.schema.json`` / ``*.schema.yaml`` (the repository's ``schemas/``).
SCHEMA_DIR = Path(__file__).resolve().parents[1] / "schemas"


@lru_cache(maxsize=None)
def load_schema(name: str) -> dict:
    """Load the schema ``schemas/NAME.schema.json`` (or ``.yaml``).

    Parameters
    ----------
    name : str
        Artefact kind, e.g. ``"shape"``, ``"contacts"``, ``"groups"``.
    """
    path = SCHEMA_DIR / f"{name}.schema.json"
    if path.exists():
        return json.loads(path.read_text())
    import yaml

    return yaml.safe_load((SCHEMA_DIR / f"{name}.schema.yaml").read_text())


#: JSON Schema scalar types that a command-line string may stand for.
_SCALARS = {"integer": lambda v: isinstance(v, int) and not isinstance(v, bool),
            "number": lambda v: isinstance(v, (int, float)) and not isinstance(v, bool),
            "boolean": lambda v: isinstance(v, bool)}


def _types(schema: dict) -> list:
    """Every JSON type a schema allows, its ``anyOf`` and ``oneOf`` alternatives included."""
    types = schema.get("type", [])
    types = [types] if isinstance(types, str) else list(types)
    for alternative in schema.get("anyOf", []) + schema.get("oneOf", []):
        types += _types(alternative)
    return types


def coerce_strings(data, name: str):
    """Turn strings where schema ``name`` asks for a number or a boolean into one.

    Snakemake's ``--config`` keeps the values of a nested mapping as strings
    (``--config models='{heldout_count: 6}'`` gives ``"6"``). A string that
    reads (as YAML) as a value of a type its field allows is replaced by that
    value; every other value is left as it is, for :func:`validate` to judge.

    Returns
    -------
    The data, changed in place where it is a mapping.
    """
    import yaml

    def walk(value, schema):
        if isinstance(value, dict):
            props = schema.get("properties", {})
            for key in value:
                if key in props:
                    value[key] = walk(value[key], props[key])
            return value
        if isinstance(value, list) and isinstance(schema.get("items"), dict):
            return [walk(v, schema["items"]) for v in value]
        types = _types(schema) if isinstance(value, str) else []
        scalars = [t for t in types if t in _SCALARS]
        if scalars and "string" not in types:
            try:
                parsed = yaml.safe_load(value)
            except yaml.YAMLError:
                return value
            if any(_SCALARS[t](parsed) for t in scalars):
                return parsed
        return value

    return walk(data, load_schema(name))


def validate(data, name: str, path=None) -> None:
    """Validate ``data`` against schema ``name``.

    Raises
    ------
    FameError
        Naming ``path``, the first offending field and what was expected.
    """
    import jsonschema

    schema = load_schema(name)
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(data), key=lambda e: list(e.absolute_path))
    if errors:
        err = errors[0]
        if err.context:  # anyOf / oneOf: the alternative that came closest says more
            err = jsonschema.exceptions.best_match(err.context)
        field = "/".join(str(p) for p in err.absolute_path) or "(top level)"
        msg = err.message
        if len(msg) > 300:
            msg = msg[:300] + "..."
        raise FameError(f"does not match {name} schema: {msg}", path, field)


def read_json(path, name: str | None = None):
    """Read a JSON file, optionally validating it against schema ``name``.

    Raises
    ------
    FameError
        If the file is missing, unreadable, not JSON, or violates the schema.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise FameError("file not found", path) from None
    except OSError as exc:
        raise FameError(f"cannot read file: {exc.strerror}", path) from None
    except UnicodeDecodeError as exc:
        raise FameError(f"not UTF-8 text (byte {exc.start}); expected JSON in UTF-8",
                        path) from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise FameError(f"malformed JSON at line {exc.lineno} column {exc.colno}: {exc.msg}", path) from None
    if name is not None:
        validate(data, name, path)
    return data
