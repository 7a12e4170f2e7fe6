"""Subcommands that start the web app: serve (labeling), review."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Callable, Literal

import tyro

from annotator.app.web.hosts import DEFAULT_HOST
from annotator.model.detector import DEFAULT_THRESHOLD

__all__ = ["COMMANDS", "review", "serve"]

#: An option given once per value (``--token alice=A --token bob=B``): each one is kept (a plain
#: tuple option would keep only the last ``--token``).
_Repeated = Annotated[tuple[str, ...], tyro.conf.UseAppendAction]


def serve(
    store: tyro.conf.Positional[Path],
    annotator: str,
    round: int = 1,
    host: str = DEFAULT_HOST,
    port: int = 8080,
    seed: int = 0,
    crop_radius: float = 0.15,
    crop_from: Path | None = None,
    token: _Repeated = (),
    allow_origin: _Repeated = (),
    vr_port: int | None = None,
    vr: bool = True,
    https: bool = False,
    regenerate_cert: bool = False,
    suggest: Path | None = None,
    suggest_model: str | None = None,
    order: Literal["store", "uncertainty"] = "store",
    detect: Path | None = None,
    detect_threshold: float = DEFAULT_THRESHOLD,
    compress: Literal["remote", "always", "never"] = "remote",
) -> int:
    """Label cutting planes in the browser: open the printed URL, click an ear, drag the tool, save.

    Args:
        store: The label store (HDF5) whose frames to label; labels are appended to it.
        annotator: Your name; labels are saved under it (each browser can change its own in the panel, unless its token binds a name).
        round: Annotation round. Round 2 and later are blind (only your own labels of the round are shown) and shuffled.
        host: Interface to bind. Anything but loopback puts the app on the network: a token is then required (docs/security.md).
        port: TCP port (0 picks a free one).
        seed: Seed of the frame shuffle in rounds 2 and later.
        crop_radius: Radius (m) of the crop sphere drawn around each ROI: the model sees the cloud inside it.
        crop_from: A training set (.h5) or trained run whose crop radius to draw instead of --crop-radius.
        token: NAME=SECRET binds a browser holding SECRET to annotator NAME (repeat for several people); a bare SECRET is one token for --annotator. Required on a network bind (generated when not given).
        allow_origin: An extra page origin allowed to open the websocket (e.g. https://label.example.org behind a TLS proxy; repeatable).
        vr_port: Port of the WebXR (VR) page; default PORT + 1 (0: a free one).
        vr: Also serve the WebXR (VR) page for a headset (--no-vr: don't).
        suggest: A trained run: each ROI you have not labelled opens with the tool at its predicted cut (blue); P accepts it, moving the tool adjusts it. Round 1 only.
        suggest_model: Like --suggest, from predictions already in the store (`annotator predict ... --model-id ID`).
        order: Frame order: the store's, or `uncertainty` (the model's most uncertain ears first; needs --suggest).
        regenerate_cert: With --https: make a new self-signed certificate and key even if the kept pair is good (a damaged or mismatched pair is remade anyway).
        detect: A detector run (`annotator train-detector`): frames without ROIs open with its proposed ROIs (orange); one becomes an ROI of the store when you accept it (P), place the tool on it or save it; Delete dismisses it. With --suggest, a proposed ear also starts at the model's plane. Allowed in blind rounds (a proposal carries no plane).
        detect_threshold: The score (0-1) a detection needs to be proposed.
        compress: Which browsers get a deflated websocket: `remote` (those on other machines: about half the bytes of a real Kinect frame, for ~30-45 ms of server CPU per switch), `always` (also for a browser behind an SSH tunnel, which looks local), or `never`.
        https: Serve the VR page over https with a self-signed certificate (made once) so a headset on the network has the secure context WebXR needs; a Quest on USB can use `adb reverse` and plain http://localhost instead (docs/vr.md).
    """
    from annotator.app.labeling import LabelingApp
    from annotator.app.web.server import AppServer, Page, tls_context

    if crop_from is not None:
        from annotator.model.train import crop_spec_of

        crop_radius = crop_spec_of(crop_from).radius_m
    proposals = _proposals(store, detect, detect_threshold)
    suggestions = _suggestions(store, round, suggest, suggest_model, crop_radius, proposals)
    if suggest is not None and crop_from is None:
        from annotator.model.train import crop_spec_of

        crop_radius = crop_spec_of(suggest).radius_m  # draw the crop the suggesting model sees
    with AppServer(host) as srv:
        app = srv.add(LabelingApp(store, annotator, round, host=host, port=port, seed=seed, crop_radius_m=crop_radius,
                                  tokens=token, allow_origins=allow_origin, suggestions=suggestions, order=order,
                                  proposals=proposals, compress=compress))
        pages = [Page(app.url, "annotator: {name}: open {url}", "annotator: open {url} in a browser")]
        vr_page = None
        if vr:
            from annotator.app.vr import VRFrontEnd

            ssl_ctx = tls_context(host, regenerate=regenerate_cert) if https else None
            # The second front end on the same workspace: one store, one set of rules. Added
            # last, stopped first: its headsets' sessions autosave into the open workspace.
            vr_page = srv.add(VRFrontEnd(
                app.workspace, app.annotator, host=host, port=(port + 1 if port else 0) if vr_port is None else vr_port,
                ssl_context=ssl_ctx, guard=app.guard, allow_origins=allow_origin,
            ).start())
            pages.append(Page(vr_page.url, "annotator: {name}: VR (WebXR) page {url}", "annotator: VR (WebXR) page: {url}"))
        done, total = app.progress()
        print(
            f"annotator: labeling {store} as {app.annotator!r}, round {app.round}"
            f"{' (blind, shuffled)' if app.round >= 2 else ''}: {done} of {total} frames labeled",
            flush=True,
        )
        srv.announce(app.guard, pages)  # one URL per person where tokens bind names, else the one URL
        if vr_page is not None:
            print(f"annotator: a Quest on USB: adb reverse tcp:{vr_page.port} tcp:{vr_page.port} (docs/vr.md)", flush=True)
        srv.serve(app.server, ready=lambda: print(
            "annotator: Ctrl+C (or SIGTERM, SIGHUP) stops the server; unsaved edits are saved first", flush=True))
    return 0


def _proposals(store: Path, run: Path | None, threshold: float) -> dict | None:
    """The detector's proposed ROIs of the frames of ``store`` without ROIs, found once at start-up."""
    import time

    if run is None:
        return None
    from annotator.model.detect_store import proposals, skip_notice
    from annotator.store import LabelStore

    t0 = time.perf_counter()
    with LabelStore(store, readonly=True) as s:
        out, rep = proposals(run, s, threshold)
    if rep.skipped:
        print(skip_notice(rep.skipped), flush=True)
    print(f"annotator: {len(out)} proposed ROIs by {rep.name} on {len(rep.ms)} frames without ROIs "
          f"in {time.perf_counter() - t0:.1f} s", flush=True)
    return out


def _suggestions(store: Path, round: int, run: Path | None, model_id: str | None, radius_m: float,
                 proposals: dict | None = None) -> dict | None:
    """The model's suggestions for every ROI of ``store`` (and every proposed ROI), computed once
    at start-up (a batch; opening a frame then only looks them up)."""
    import time

    from annotator.errors import AnnotatorError

    if run is None and model_id is None:
        return None
    if run is not None and model_id is not None:
        raise AnnotatorError("give --suggest RUN or --suggest-model ID, not both")
    if int(round) >= 2:
        raise AnnotatorError(
            f"--round {round} is blind: a model suggestion would anchor the second labeler and bias the "
            "inter-rater figure; --suggest is for round 1"
        )
    from annotator.model.suggest import suggest as run_suggest
    from annotator.model.suggest import suggestions_from_predictions
    from annotator.store import LabelStore

    t0 = time.perf_counter()
    with LabelStore(store, readonly=True) as s:
        if model_id is not None:
            out = suggestions_from_predictions(s, model_id, radius_m)
        else:
            from annotator.store import Roi

            extra = [Roi(fid, rid, p.center) for (fid, rid), p in (proposals or {}).items()]
            out = run_suggest(run, s, extra=extra)
    print(f"annotator: {len(out)} suggestions by {model_id or Path(run).name} in {time.perf_counter() - t0:.1f} s", flush=True)
    return out


def review(
    store: tyro.conf.Positional[Path],
    model: Annotated[str, tyro.conf.arg(aliases=("--model-id",))],
    against: tuple[str, ...] = (),
    compare_model: tuple[str, ...] = (),
    annotator: str = "reviewer",
    round: int = 1,
    host: str = DEFAULT_HOST,
    port: int = 8080,
    token: _Repeated = (),
    allow_origin: _Repeated = (),
) -> int:
    """Review a model's predictions against demonstrations in the browser; accept or correct them.

    Shows the demonstrated plane and the prediction per sample, errors in mm and degrees, a
    sortable/filterable table, best/median/worst, histograms and the summary per split. Accept
    saves the prediction, correct saves the dragged tool, as a new demonstration by --annotator
    with provenance `model:ID` / `model:ID corrected`.

    Args:
        store: The label store (.h5).
        model: The model id to review.
        against: Labels to compare with: NAME/K, annotator=NAME[,round=K], round=K or reference;
            give two (e.g. `alice/1 alice/2`) to see the model next to both rounds.
        compare_model: Other model ids to show next to MODEL (against the first --against).
        annotator: The reviewer: accepted/corrected planes are saved as this annotator's demonstrations.
        round: The round the reviewer's demonstrations are saved in.
        host: Interface to bind; anything but loopback puts the app on the network: a token is then required (docs/security.md).
        port: Port to serve on.
        token: NAME=SECRET binds a browser holding SECRET to reviewer NAME (repeatable); a bare SECRET is one token for --annotator.
        allow_origin: An extra page origin allowed to open the websocket (e.g. behind a TLS proxy; repeatable).
    """
    from annotator.app.review import serve_review

    serve_review(store, model, against=list(against), compare_models=list(compare_model), reviewer=annotator,
                 round=round, host=host, port=port, tokens=token, allow_origins=allow_origin)
    return 0


COMMANDS: dict[str, Callable] = {"serve": serve, "review": review}
