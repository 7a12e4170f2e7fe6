"""Subcommands that start the web app: serve (labeling), review."""

from __future__ import annotations

from pathlib import Path
from typing import Callable

import tyro

__all__ = ["COMMANDS", "serve"]


def serve(
    store: tyro.conf.Positional[Path],
    annotator: str,
    round: int = 1,
    host: str = "127.0.0.1",
    port: int = 8080,
    seed: int = 0,
    crop_radius: float = 0.15,
) -> int:
    """Label cutting planes in the browser: open the printed URL, click an ear, drag the tool, save.

    Args:
        store: The label store (HDF5) whose frames to label; labels are appended to it.
        annotator: Your name; labels are saved under it (each browser can change its own in the panel).
        round: Annotation round. Round 2 and later are blind (only your own labels of the round are shown) and shuffled.
        host: Interface to bind. Anything but loopback exposes the app: viser has no authentication.
        port: TCP port (0 picks a free one).
        seed: Seed of the frame shuffle in rounds 2 and later.
        crop_radius: Radius (m) of the crop sphere drawn around each ROI: the model sees the cloud inside it (use the training set's).
    """
    from annotator.app.labeling import LabelingApp
    from annotator.app.shell import serve_until_stopped, warn_if_exposed

    warn_if_exposed(host)
    app = LabelingApp(store, annotator, round, host=host, port=port, seed=seed, crop_radius_m=crop_radius)
    done, total = app.progress()
    print(
        f"annotator: labeling {store} as {app.annotator!r}, round {app.round}"
        f"{' (blind, shuffled)' if app.round >= 2 else ''}: {done} of {total} frames labeled",
        flush=True,
    )
    print(f"annotator: open {app.url()} in a browser (Ctrl+C to stop; unsaved edits are saved)", flush=True)
    serve_until_stopped(app.server, app.stop)
    return 0

COMMANDS: dict[str, Callable] = {"serve": serve}
