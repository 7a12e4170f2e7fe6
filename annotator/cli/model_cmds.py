"""Subcommands of the learning side: export, train, evaluate, predict, study-size."""

from __future__ import annotations

from typing import Callable

COMMANDS: dict[str, Callable] = {}
