"""The project's error types: one base class, so callers can catch everything we raise on purpose."""

from __future__ import annotations

__all__ = ["AnnotatorError", "CloudReadError", "StoreError", "StoreLockedError", "SchemaError", "StoreDamagedError"]


class AnnotatorError(Exception):
    """Base of every error the project raises deliberately (bad input, bad files, bad state)."""


class CloudReadError(AnnotatorError, ValueError):
    """A cloud file could not be read; the message names the file and what is wrong."""

    def __init__(self, path: object, problem: str) -> None:
        self.path = str(path)
        self.problem = problem
        super().__init__(f"{self.path}: {problem}")


class StoreError(AnnotatorError):
    """The label store refused an operation; nothing was written."""


class StoreLockedError(StoreError):
    """Another process holds the store's write lock."""


class SchemaError(StoreError):
    """The store file has a schema version this code cannot open."""


class StoreDamagedError(StoreError):
    """A store file failed its checksum or a journal record is damaged. Nothing was changed.

    ``path``: the damaged file; ``recovery``: what to run (e.g. ``annotator recover S.h5``), or
    "" when only a backup can help. The message says both.
    """

    def __init__(self, message: str, path: object = "", recovery: str = "") -> None:
        self.path = str(path)
        self.recovery = recovery
        super().__init__(message)
