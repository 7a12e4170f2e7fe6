"""The project's error types: one base class, so callers can catch everything we raise on purpose."""

from __future__ import annotations

__all__ = ["AnnotatorError", "CloudReadError", "StoreError", "StoreLockedError", "SchemaError", "NewerSchemaError", "StoreDamagedError", "display_path"]


class AnnotatorError(Exception):
    """Base of every error the project raises deliberately (bad input, bad files, bad state)."""


def display_path(path: object) -> str:
    """``path`` as printable text: bytes of a file name that are not UTF-8 (kept by Python as
    surrogate escapes) are shown as ``\\xNN``, so printing or logging it never raises."""
    text = str(path)
    try:
        text.encode("utf-8")
        return text
    except UnicodeEncodeError:
        return text.encode("utf-8", "surrogateescape").decode("utf-8", "backslashreplace")


class CloudReadError(AnnotatorError, ValueError):
    """A cloud file could not be read; the message names the file and what is wrong.

    ``path`` is the path as given (it may hold surrogate escapes for a non-UTF-8 name); the
    message uses :func:`display_path`, so it always prints."""

    def __init__(self, path: object, problem: str) -> None:
        self.path = str(path)
        self.problem = problem
        super().__init__(f"{display_path(path)}: {problem}")


class StoreError(AnnotatorError):
    """The label store refused an operation; nothing was written."""


class StoreLockedError(StoreError):
    """Another process holds the store's write lock."""


class SchemaError(StoreError):
    """The store file has a schema version this code cannot open."""


class NewerSchemaError(SchemaError):
    """The store was written by a newer annotator (a schema version above the one this code
    reads): not damage, so recovery never rewrites it."""


class StoreDamagedError(StoreError):
    """A store file failed its checksum or a journal record is damaged. Nothing was changed.

    ``path``: the damaged file; ``recovery``: what to run (e.g. ``annotator recover S.h5``), or
    "" when only a backup can help. The message says both.
    """

    def __init__(self, message: str, path: object = "", recovery: str = "") -> None:
        self.path = str(path)
        self.recovery = recovery
        super().__init__(message)
