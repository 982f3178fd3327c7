"""``python -m fame.cli``: the ``fame`` command."""

from . import main

main()
