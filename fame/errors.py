"""One error type for bad input, carrying the file and field at fault."""

from __future__ import annotations


class FameError(Exception):
    """Bad input or a failed stage, reported to the user in one line.

    Parameters
    ----------
    message : str
        What is wrong and what was expected.
    path : str or os.PathLike, optional
        The file at fault.
    field : str, optional
        The field (JSON pointer-like, e.g. ``parts/3/label``) at fault.
    """

    def __init__(self, message: str, path=None, field: str | None = None):
        self.message = message
        self.path = None if path is None else str(path)
        self.field = field
        super().__init__(str(self))

    def __str__(self) -> str:
        where = self.path or ""
        if self.field:
            where = f"{where} [{self.field}]" if where else f"[{self.field}]"
        return f"{where}: {self.message}" if where else self.message
