# Helpers shared by the rules: shape ids, target lists.
from pathlib import Path


from fame.vocab import CATEGORIES

PARENT_IDS = sorted(p.stem for p in Path(config["parents"]).glob("*.json"))
INPUTS = {entry["id"]: entry for entry in config["inputs"]}
SHAPE_IDS = PARENT_IDS + sorted(INPUTS)
# Categories with a functionality model: the configured library kinds that are categories.
MODEL_CATEGORIES = [k for k in config["library"]["kinds"] if k in CATEGORIES]

overlap = set(PARENT_IDS) & set(INPUTS)
if overlap:
    raise ValueError(f"config.yaml [inputs]: ids {sorted(overlap)} are also parents in {config['parents']}")


wildcard_constraints:
    id="[A-Za-z0-9_-]+",
    kind="[a-z_]+",


def alternatives(ids):
    """A regex matching exactly the given ids (or nothing)."""
    return "|".join(ids) if ids else "(?!x)x"


def library_targets():
    """The library, its contact sheets and its preprocessing, per configured kind."""
    kinds = config["library"]["kinds"]
    return expand(
        ["results/library/{kind}", "results/library/{kind}.png", "results/preprocess/library/{kind}"],
        kind=kinds,
    )


def shape_targets():
    """Points, contacts, labels and groups of every parent and imported shape."""
    return expand(
        "results/shapes/{id}.{artefact}",
        id=SHAPE_IDS,
        artefact=["points.ply", "contacts.json", "labels.json", "groups.json"],
    )


def model_targets():
    """The functionality models and their normalisation table."""
    return expand("results/models/{category}.npz", category=MODEL_CATEGORIES) + [
        "results/models/normalization.json",
        "results/models/evaluation.json",
        "results/scenes/sheet.png",
    ]


def matching_targets():
    """The partial-matching experiment: its JSON, tables and sheets."""
    if not config["matching"].get("hybrids"):
        return []
    return ["results/matching/experiment.json", "results/matching/tables.md",
            "results/matching/sheets"]


def gallery_targets():
    """Descriptors, retrieval check and diversity selection of the library; the ranked gallery."""
    out = expand("results/lfd/library/{kind}", kind=config["library"]["kinds"]) + [
        "results/lfd/library/diverse.json", "results/lfd/library/retrieval.json",
        "results/lfd/library/diverse.png"]
    if config["matching"].get("hybrids"):
        out += ["results/matching/ranked.json", "results/matching/diverse.json",
                "results/matching/gallery.png"]
    return out
