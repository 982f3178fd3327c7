"""Light field descriptors on disk (:mod:`fame.views.lfd`): checked ``.npy`` files.

A descriptor is a finite float array ``(light_fields, 10, features)``, written
atomically (temporary file, then rename) and checked again when read.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..atomic import atomic_path
from ..errors import FameError
from .lfd_cameras import VIEWS


def _check_descriptor(array, path=None) -> np.ndarray:
    """Return ``array`` as a float32 descriptor, or raise FameError."""
    array = np.asarray(array)
    if array.ndim != 3 or array.shape[1] != VIEWS or not np.issubdtype(array.dtype, np.floating):
        raise FameError(f"not a light field descriptor: expected a float array (light_fields, {VIEWS}, "
                        f"features), got {array.dtype} {array.shape}", path)
    if not np.isfinite(array).all():
        raise FameError("light field descriptor holds non-finite values", path)
    return array.astype(np.float32, copy=False)


def save_descriptor(array, path) -> None:
    """Write a descriptor to ``path`` (``.npy``) atomically (temporary file, then rename).

    Raises
    ------
    FameError
        If ``array`` is not a finite descriptor or ``path`` does not end in ``.npy``.
    """
    array = _check_descriptor(array, path)
    if Path(path).suffix != ".npy":
        raise FameError("descriptor files must end in .npy", path)
    with atomic_path(path) as tmp, open(tmp, "wb") as fh:
        np.save(fh, array, allow_pickle=False)


def load_descriptor(path) -> np.ndarray:
    """Read a descriptor written by :func:`save_descriptor`.

    Raises
    ------
    FameError
        If the file is missing, unreadable or not a finite descriptor.
    """
    try:
        array = np.load(path, allow_pickle=False)
    except FileNotFoundError:
        raise FameError("descriptor file not found", path) from None
    except (OSError, ValueError, EOFError) as exc:
        raise FameError(f"cannot read descriptor: {exc}", path) from None
    return _check_descriptor(array, path)
