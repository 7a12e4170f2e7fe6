"""Subcommands over the label store: import, import-planes, label, info, merge, export-labels."""

from __future__ import annotations

from typing import Callable

COMMANDS: dict[str, Callable] = {}
