"""Subcommands that compare label sets: agreement, report."""

from __future__ import annotations

from typing import Callable

COMMANDS: dict[str, Callable] = {}
