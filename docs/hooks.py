"""MkDocs hook: pages made at build time from the project's own files: the home page from
``README.md`` (its links into ``docs/`` made relative), and the command-line and
configuration references from the parser and the schema (``fame.cli.reference``)."""

from pathlib import Path

from mkdocs.structure.files import File

README = Path(__file__).resolve().parents[1] / "README.md"


def on_files(files, config):
    from fame.cli.reference import cli_markdown, config_markdown

    home = README.read_text().replace("](docs/", "](")
    for uri, content in (("index.md", home), ("reference/cli.md", cli_markdown()),
                         ("reference/configuration.md", config_markdown())):
        files.append(File.generated(config, uri, content=content))
    return files
