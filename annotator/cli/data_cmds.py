"""Subcommands that make data: synth (synthetic Kinect V2 scenes)."""

from __future__ import annotations

from typing import Callable

COMMANDS: dict[str, Callable] = {}
