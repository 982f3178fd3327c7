"""Reference pages drawn from the code itself: every ``fame`` command from the argument
parser, every configuration key from ``schemas/config.schema.yaml`` with its default.

The docs site builds its CLI and configuration pages from these functions, so the
pages say what the parser and the schema say (``mkdocs build`` runs them through
``docs/hooks.py``).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from ..schemas import SCHEMA_DIR

SCHEMA = SCHEMA_DIR / "config.schema.yaml"
CONFIG = SCHEMA_DIR.parent / "config.yaml"


def _cell(text) -> str:
    """One markdown table cell: no line breaks, no bare bars."""
    return " ".join(str(text).split()).replace("|", "\\|")


def _value(value) -> str:
    if value is None:
        return "`null`"
    text = json.dumps(value) if not isinstance(value, str) else value
    return f"`{text}`" if len(text) <= 60 else f"`{text[:57]}...`"


def _subcommands(parser: argparse.ArgumentParser):
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            helps = {a.dest: a.help for a in action._choices_actions}
            for name, sub in action.choices.items():
                yield name, helps.get(name) or "", sub


def _argument_rows(parser: argparse.ArgumentParser) -> list:
    rows = []
    for action in parser._actions:
        if isinstance(action, (argparse._HelpAction, argparse._SubParsersAction)):
            continue
        name = ", ".join(action.option_strings) or action.dest
        unset = (action.default is None or action.default is False
                 or action.default == argparse.SUPPRESS)
        default = "" if unset or action.required or not action.option_strings \
            else _value(action.default)
        choices = f" (one of {', '.join(map(str, action.choices))})" if action.choices else ""
        rows.append(f"| `{name}` | {_cell((action.help or '') + choices)} | {default} |")
    return rows


def _command_section(command: str, help_text: str, sub, heading: str) -> list:
    """One command's section: its help, usage and arguments, then its own sub-commands'."""
    usage = " ".join(sub.format_usage().split())
    usage = usage[len("usage: "):] if usage.startswith("usage: ") else usage
    lines = [f"{heading} `{command}`", "", _cell(help_text) + ("." if help_text else ""), "",
             "```text", usage, "```", ""]
    rows = _argument_rows(sub)
    if rows:
        lines += ["| argument | meaning | default |", "| --- | --- | --- |", *rows, ""]
    for inner, inner_help, inner_parser in _subcommands(sub):
        lines += _command_section(f"{command} {inner}", inner_help, inner_parser, heading + "#")
    return lines


def cli_markdown(parser: argparse.ArgumentParser | None = None) -> str:
    """The CLI reference page: one section a sub-command, its usage and its arguments.

    Parameters
    ----------
    parser : argparse.ArgumentParser, optional
        The parser to describe; default the ``fame`` command's (:func:`fame.cli.parser`).

    Returns
    -------
    str
        Markdown.
    """
    if parser is None:
        from . import parser as fame_parser

        parser = fame_parser()
    lines = ["# Command-line reference", "",
             "Drawn from the `fame` command's own argument parser when the docs are built "
             "(`fame COMMAND --help` prints the same). Bad input ends with one line "
             "`fame: error: FILE [FIELD]: what is wrong` and exit status 1.", ""]
    for name, help_text, sub in _subcommands(parser):
        lines += _command_section(f"fame {name}", help_text, sub, "##")
    return "\n".join(lines)


_UNSET = object()


def _config_rows(schema: dict, config, prefix: str = "") -> list:
    rows = []
    for key, spec in (schema.get("properties") or {}).items():
        name = f"{prefix}{key}"
        given = isinstance(config, dict) and key in config
        here = config[key] if given else None
        default = here if given else spec.get("default", _UNSET)
        kind = spec.get("type") or ("one of " + ", ".join(map(str, spec["enum"]))
                                    if "enum" in spec else "")
        if isinstance(kind, list):
            kind = " or ".join(kind)
        if "enum" in spec and spec.get("type"):
            kind += ": " + ", ".join(map(str, spec["enum"]))
        shown = "" if spec.get("type") == "object" or default is _UNSET else _value(default)
        rows.append(f"| `{name}` | {_cell(kind)} | {shown} | "
                    f"{_cell(spec.get('description', ''))} |")
        if spec.get("type") == "object" and spec.get("properties"):
            rows += _config_rows(spec, here if isinstance(here, dict)
                                 else spec.get("default") or {}, name + ".")
        items = spec.get("items") or {}
        if spec.get("type") == "array" and items.get("properties"):
            rows += _config_rows(items, {}, name + "[].")
    return rows


def config_markdown(schema_path: Path = SCHEMA, config_path: Path = CONFIG) -> str:
    """The configuration reference page: every key of the workflow's schema, its type, its
    default (``config.yaml``'s value, else the schema's) and its description.

    Parameters
    ----------
    schema_path, config_path : Path
        The schema and the default configuration.

    Returns
    -------
    str
        Markdown.
    """
    import yaml

    schema = yaml.safe_load(Path(schema_path).read_text())
    config = yaml.safe_load(Path(config_path).read_text()) or {}
    lines = ["# Configuration reference", "",
             "Every key of `config.yaml`, drawn from `schemas/config.schema.yaml` when the docs "
             "are built. The workflow validates its config against that schema before any job "
             "runs, and fills in the defaults below (`config.yaml`'s value, else the schema's). "
             "Any key can be set for one run with `--config` or a `--configfile` "
             "(`config/scenarios/` holds examples).", "",
             "| key | type | default | meaning |", "| --- | --- | --- | --- |",
             *_config_rows(schema, config), ""]
    return "\n".join(lines)
