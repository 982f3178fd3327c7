"""The docs' generated pages and the pipeline picture: drawn from the parser, the schema and
the workflow, so they say what the code does."""

import argparse
from pathlib import Path

import networkx as nx
import pytest
import yaml

from fame.cli import parser
from fame.cli.reference import SCHEMA, cli_markdown, config_markdown
from fame.errors import FameError
from fame.views.pipeline import draw_pipeline, layers, loop_edges, rule_graph, rule_stages

ROOT = Path(__file__).resolve().parents[1]


def schema_keys(spec, prefix=""):
    for key, sub in (spec.get("properties") or {}).items():
        yield prefix + key
        yield from schema_keys(sub, f"{prefix}{key}.")
        if (sub.get("items") or {}).get("properties"):
            yield from schema_keys(sub["items"], f"{prefix}{key}[].")


def test_configuration_reference_has_every_key_with_its_default():
    page = config_markdown()
    keys = list(schema_keys(yaml.safe_load(SCHEMA.read_text())))
    assert len(keys) > 60
    for key in keys:
        assert f"| `{key}` |" in page, key
    assert "| `library.count` | integer | `30` |" in page  # config.yaml's value
    assert "| `augment.real.parents` | integer | `24` |" in page  # the schema's default


def test_cli_reference_has_every_command_and_argument():
    page = cli_markdown()
    sub = next(a for a in parser()._actions if hasattr(a, "choices") and a.choices)
    for name, command in sub.choices.items():
        assert f"## `fame {name}`" in page, name
        for action in command._actions:
            if action.option_strings and action.dest != "help":
                assert f"`{', '.join(action.option_strings)}`" in page, (name, action.dest)
            nested = isinstance(action, argparse._SubParsersAction)
            if action.dest != "help" and not nested and not action.help:
                pytest.fail(f"fame {name} {action.dest} has no help for the reference")
    assert "| `--count` | shapes to generate | `20` |" in page  # fame library's default


def test_readme_stays_short_and_its_commands_are_the_setup():
    readme = (ROOT / "README.md").read_text()
    assert len(readme.splitlines()) <= 250
    assert "pip install -e . && snakemake --cores 2" in readme
    assert "mkdocs build --strict && python -m pytest -q" in readme
    assert "mkdocs build --strict && python -m pytest -q" in (ROOT / ".ci" / "run").read_text()


def test_pipeline_is_the_workflows_rule_graph(tmp_path):
    stages = rule_stages()
    assert stages["crossover"] == "evolution" and stages["model"] == "functionality models"
    result = draw_pipeline(tmp_path / "pipeline.png")
    assert {"library", "model", "crossover", "generation", "evolved"} <= set(result["rules"])
    assert "all" not in result["rules"]  # the target only gathers
    assert (tmp_path / "pipeline.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    names, edges = rule_graph()
    rows = layers(names, edges)
    depth = {n: d for d, row in enumerate(rows) for n in row}
    graph = nx.DiGraph(edges)
    up = [(a, b) for a, b in edges if depth[a] >= depth[b]]
    assert set(up) == loop_edges(names, edges) and up  # only the generations' loop runs up
    assert all(nx.has_path(graph, b, a) for a, b in up)
    # Snakemake numbers the rules anew each run: the picture must not depend on it
    renumber = {n: 100 + k for k, n in enumerate(sorted(names, reverse=True))}
    inverse = {v: k for k, v in renumber.items()}
    again = layers({renumber[n]: v for n, v in names.items()},
                   [(renumber[a], renumber[b]) for a, b in edges])
    assert [[names[n] for n in row] for row in rows] == \
        [[names[inverse[m]] for m in row] for row in again]


def test_pipeline_of_an_unknown_target_is_one_clear_error(tmp_path):
    with pytest.raises(FameError, match="rulegraph failed"):
        draw_pipeline(tmp_path / "x.png", target="no_such_rule")
    assert not (tmp_path / "x.png").exists()
