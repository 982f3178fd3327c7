"""Preprocessing of one shape: points, contacts and part groups, with their artefacts.

The workflow's per-shape rules and its batched library rule both call these
functions, so a shape gets the same artefacts whichever way it is processed.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..atomic import write_json
from ..schemas import read_json, validate


@dataclass(frozen=True)
class PreprocessParams:
    """Parameters of preprocessing (config section ``preprocess``).

    Attributes
    ----------
    points : int
        Analysis points per shape.
    min_points_per_part : int
        Least analysis points on every part.
    contact_threshold : float
        Boundary threshold, fraction of the bounding-box diagonal.
    contact_spread : float
        Boundary-region extent (fraction of the diagonal) that counts as spread.
    contact_samples : int
        Dense sample size for contact detection.
    group_max_added : int
        Most parts added to a base group.
    group_max_per_base : int
        Most part groups grown from one base group.
    seed : int
        Seed of all sampling.
    """

    points: int = 2048
    min_points_per_part: int = 16
    contact_threshold: float = 0.01
    contact_spread: float = 0.05
    contact_samples: int = 20000
    group_max_added: int = 4
    group_max_per_base: int = 12
    seed: int = 0

    @classmethod
    def from_config(cls, section: dict | None, seed: int = 0) -> "PreprocessParams":
        """Build from the config's ``preprocess`` section (missing keys take defaults)."""
        return cls(**{**(section or {}), "seed": seed})


def sample(shape, params: PreprocessParams):
    """Analysis points of a shape (see :func:`fame.geometry.sampling.sample_points`)."""
    from .sampling import sample_points

    return sample_points(shape, params.points, params.min_points_per_part, params.seed)


def contacts(shape, params: PreprocessParams) -> dict:
    """Contacts artefact of a shape (see :func:`fame.geometry.contacts.find_contacts`)."""
    from .contacts import find_contacts

    data = find_contacts(shape, params.contact_threshold, params.contact_spread,
                         params.contact_samples, params.seed)
    validate(data, "contacts")
    return data


def groups(shape, contacts_data: dict, params: PreprocessParams) -> dict:
    """Part-groups artefact of a shape (see :func:`fame.geometry.groups.part_groups`)."""
    from .contacts import relation_graph
    from .groups import part_groups

    data = part_groups(shape, relation_graph(contacts_data), params.group_max_added,
                       params.group_max_per_base)
    validate(data, "groups")
    return data


def read_contacts(path) -> dict:
    """Read and validate a contacts artefact."""
    return read_json(path, "contacts")


def preprocess_shape(shape, params: PreprocessParams):
    """Points, contacts and groups of one shape, in memory.

    Returns
    -------
    cloud : fame.geometry.sampling.PointCloud
    contacts : dict
    groups : dict
    """
    cloud = sample(shape, params)
    c = contacts(shape, params)
    return cloud, c, groups(shape, c, params)


def preprocess_folder(shape_dir, out_dir, params: PreprocessParams, log=print) -> list:
    """Preprocess every shape of a folder into ``out_dir``.

    Writes ``ID.points.ply``, ``ID.contacts.json`` and ``ID.groups.json`` per
    shape and returns the ids processed.
    """
    from .sampling import save_points
    from .shape import load_shape

    out_dir = Path(out_dir)
    ids = []
    files = sorted(Path(shape_dir).glob("*.json"))
    for k, path in enumerate(files, 1):
        shape = load_shape(path)
        cloud, c, g = preprocess_shape(shape, params)
        stem = path.stem
        save_points(cloud, out_dir / f"{stem}.points.ply")
        write_json(out_dir / f"{stem}.contacts.json", c)
        write_json(out_dir / f"{stem}.groups.json", g)
        ids.append(shape.id)
        log(f"[{k}/{len(files)}] {shape.id}: {len(shape.parts)} parts, "
            f"{len(c['pairs'])} contacts, {len(g['groups'])} groups")
    return ids
