import pathlib
import sys

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).parent))


@pytest.fixture(scope="session")
def library():
    """The shapes of the test library (seed 0), each drawn once for all test modules.

    See :class:`library_checks.Library`.
    """
    from library_checks import Library

    return Library()


#: Categories and shapes per category of the small training set of :func:`trained`.
TRAINED_KINDS = ("chair", "table", "cart", "shelf")
TRAINED_PER_KIND = 5


@pytest.fixture(scope="session")
def trained():
    """A small training set (5 chairs, tables, carts and shelves of library seed 0, 1024
    points each) and the four category models trained on it, once for all test modules.

    Returns ``{"items": [(shape, cloud, scene)], "examples": [...], "models": {kind: model}}``.
    """
    from fame.functionality.scenes import simulate
    from fame.functionality.train import make_example, train_category
    from fame.library import generate
    from fame.geometry.sampling import sample_points

    items = []
    for kind in TRAINED_KINDS:
        for i in range(TRAINED_PER_KIND):
            shape = generate(kind, 0, i)
            cloud = sample_points(shape, 1024)
            items.append((shape, cloud, simulate(shape, cloud)))
    examples = [make_example(*item) for item in items]
    models = {kind: train_category(kind, examples) for kind in TRAINED_KINDS}
    return {"items": items, "examples": examples, "models": models}


@pytest.fixture(scope="module")
def population():
    """The default run's four parents as population members (``tests/shapes.py``)."""
    from shapes import PARENTS, parent_member

    return {sid: parent_member(sid) for sid in PARENTS}
