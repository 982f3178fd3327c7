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
