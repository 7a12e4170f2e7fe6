"""Subcommands that start the web app: serve (labeling), review."""

from __future__ import annotations

from typing import Callable

COMMANDS: dict[str, Callable] = {}
