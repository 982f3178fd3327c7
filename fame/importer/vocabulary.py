"""Part names and categories from the keyword maps in ``data/``.

* **Part names**: source part words (manifest ``semantic_guess``, else the file
  stem or group name) are mapped to :data:`fame.vocab.PART_NAMES` with the
  keyword map ``data/part_words.yaml`` (see :func:`part_name`); unmatched parts
  are named ``part``. Labels are ``None``: functionality models predict them.
  Each part keeps ``meta = {"source_file", "source_words", "source_group"}``.
* **Category**: the ``category`` argument, else the manifest's category word
  mapped with ``data/category_map.yaml``; an unknown word gives no category
  (``[]``), the word is kept in ``meta["source"]["category_word"]``.
"""

from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path

from ..errors import FameError
from ..vocab import CATEGORIES, CATEGORY_PART_NAMES, PART_NAMES


#: Folder holding ``part_words.yaml`` and ``category_map.yaml``.
DATA_DIR = Path(__file__).resolve().parents[2] / "data"


def _read_yaml(path):
    """Read a YAML data file, raising :class:`FameError` if unreadable."""
    import yaml

    try:
        return yaml.safe_load(Path(path).read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise FameError(f"cannot read YAML: {exc}", path) from None


def unknown_category(word, path, field) -> FameError:
    """Return the error for ``word`` that is not one of :data:`fame.vocab.CATEGORIES`."""
    return FameError(f"unknown category {word!r}; expected one of {', '.join(CATEGORIES)}",
                     path, field)


@lru_cache(maxsize=None)
def load_part_words(path=DATA_DIR / "part_words.yaml") -> tuple:
    """Load the keyword map from source part words to part names.

    Returns
    -------
    tuple of (tuple of str, tuple of str)
        ``(keywords, candidate names)`` per rule, in order.

    Raises
    ------
    FameError
        If the file is malformed or names a part outside
        :data:`fame.vocab.PART_NAMES`.
    """
    data = _read_yaml(path)
    rules = data.get("rules") if isinstance(data, dict) else None
    if not isinstance(rules, list):
        raise FameError("expected a mapping with a list `rules`", path, "rules")
    out = []
    for i, rule in enumerate(rules):
        if not isinstance(rule, dict) or not rule.get("keywords") or not rule.get("names"):
            raise FameError("expected {keywords: [...], names: [...]}", path, f"rules/{i}")
        bad = [n for n in rule["names"] if n not in PART_NAMES]
        if bad:
            raise FameError(f"unknown part name {bad[0]!r}; expected one of fame.vocab.PART_NAMES",
                            path, f"rules/{i}/names")
        out.append((tuple(str(k).lower() for k in rule["keywords"]), tuple(rule["names"])))
    return tuple(out)


@lru_cache(maxsize=None)
def load_category_map(path=DATA_DIR / "category_map.yaml") -> dict:
    """Load the map from source category words to categories.

    Raises
    ------
    FameError
        If the file is not a mapping onto :data:`fame.vocab.CATEGORIES`.
    """
    data = _read_yaml(path)
    if not isinstance(data, dict):
        raise FameError("expected a mapping from category words to categories", path)
    for word, cat in data.items():
        if cat not in CATEGORIES:
            raise unknown_category(cat, path, str(word))
    return {str(k).lower(): v for k, v in data.items()}


def part_name(words, category=None) -> str:
    """Map free-text source part words to a part name.

    Parameters
    ----------
    words : list of str
        Source part words, e.g. ``["leg1"]`` or ``["table_top"]``.
    category : str, optional
        The shape's category: of a rule's candidate names, the first that the
        category admits is taken, else the first.

    Returns
    -------
    str
        A name from :data:`fame.vocab.PART_NAMES`; ``"part"`` when no word matches.
    """
    admitted = CATEGORY_PART_NAMES.get(category, ())
    for word in words:
        letters = re.sub(r"[^a-z]", "", str(word).lower())
        for keywords, names in load_part_words():
            if letters and any(k in letters for k in keywords):
                return next((n for n in names if n in admitted), names[0])
    return "part"


def map_category(word) -> list:
    """Return the categories of a source category word (``[]`` if unknown)."""
    if not word:
        return []
    cat = load_category_map().get(str(word).strip().lower())
    return [cat] if cat else []


def resolve_category(category: str) -> list:
    """Return the categories of a user-given ``category`` argument.

    Raises
    ------
    FameError
        If it is neither a category nor a word of ``data/category_map.yaml``.
    """
    if category in CATEGORIES:
        return [category]
    mapped = map_category(category)
    if not mapped:
        raise unknown_category(category, None, "category")
    return mapped
