"""The labeling app: demonstrate cutting planes on a store's frames in the browser.

One :class:`LabelingApp` per process serves one store to many browsers. Each browser gets a
:class:`ClientSession` with its own frame, tool, selection, GUI and scene nodes (viser's
per-client ``client.scene`` / ``client.gui``); every write goes through the app's single
:class:`~annotator.store.LabelStore`, under one lock.

Ordering. viser runs synchronous callbacks on a thread pool, so two events from one browser
may run out of order. Here every callback is a coroutine that runs on viser's event loop in
websocket-message order; gizmo poses are stamped with a per-client sequence number right there
(:class:`~annotator.app.tool.PoseSequencer`), and all other work is queued, in that order, on
the session's own single worker thread. The pose that is saved is the last one the browser
sent.

Blindness. A session only ever reads demonstrations of its own annotator and round: other
annotators' labels and other rounds' labels never reach the browser. Round >= 2 shows the
frames in a seeded shuffled order.

Unsaved changes. Moving the tool marks the selected ROI dirty ("unsaved changes" in the
panel); switching frames (next/previous/next unlabeled/go to), closing the browser and
stopping the server autosave every dirty ROI of the frame as status "ok", so no demonstration
is ever lost and no dialog interrupts a labeling run. Undo reverts unsaved edits first, then steps back through saved versions (each
undo appends the previous version to the append-only history).
"""

from __future__ import annotations

import collections
import sys
import threading
import time
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np

from annotator.app import scene as scene_draw
from annotator.app.frames import FrameCache, PreparedFrame
from annotator.app.tool import GizmoPose, PoseSequencer, gimbal_quaternions, nearest_point_on_ray, plane_from_gizmos, roi_center_near
from annotator.errors import AnnotatorError

__all__ = ["HOTKEYS", "LabelingApp", "ClientSession", "PreparedFrame", "frame_order", "LOOPBACK_HOSTS", "browser_url", "warn_if_exposed"]

LOOPBACK_HOSTS = ("127.0.0.1", "localhost", "::1")


def warn_if_exposed(host: str) -> None:
    """Print a warning on stderr when ``host`` is not loopback: viser has no authentication."""
    if host not in LOOPBACK_HOSTS:
        print(
            f"annotator: warning: binding {host}: viser has no authentication, so anyone who can "
            "reach this port can read the clouds and write labels under any name. Use a trusted "
            "network or an SSH tunnel (ssh -L 8080:localhost:8080 ...) instead.",
            file=sys.stderr,
        )


def browser_url(host: str, port: int) -> str:
    """The URL a browser on this machine opens for a server bound to ``host:port``: a wildcard
    bind (0.0.0.0, ::) is reached through loopback, and IPv6 literals get brackets."""
    host = {"0.0.0.0": "127.0.0.1", "": "127.0.0.1", "::": "::1"}.get(host, host)
    return f"http://[{host}]:{port}" if ":" in host else f"http://{host}:{port}"


DECIDED = ("ok", "unsure", "skip")
PROVENANCE = "annotator serve"

#: (label, hotkey, modifier, description) of every command; listed in the GUI and docs.
HOTKEYS: list[tuple[str, str, str | None, str]] = [
    ("Save", "enter", None, "save the frame's changed ROIs (status ok)"),
    ("Save and next", "space", None, "save, then the frame's next unlabeled ROI, else the next unlabeled frame"),
    ("Next frame", "N", None, "next frame (autosaves)"),
    ("Previous frame", "B", None, "previous frame (autosaves)"),
    ("Next unlabeled", "U", None, "jump to the next frame not fully labeled (autosaves)"),
    ("Skip ROI", "K", None, "mark the selected ROI skip, with the comment"),
    ("Unsure", "I", None, "save the selected ROI as unsure, with the comment"),
    ("Undo", "Z", None, "undo the last change on this frame"),
    ("Add ROI", "R", None, "the next click on the cloud adds an ROI (an ear) there"),
    ("Next ROI", "T", None, "select the next ROI of the frame"),
    ("Delete label", "delete", None, "delete the selected ROI's label (or the empty ROI)"),
    ("Colour by depth", "C", None, "toggle RGB / depth colouring"),
    ("Sensor view", "1", None, "camera at the sensor, looking +z, y down"),
    ("Left view", "2", None, "look at the cloud from its left (-x) side"),
    ("Right view", "3", None, "look at the cloud from its right (+x) side"),
    ("Orbit tool", "F", None, "close-up: orbit about the tool's P0"),
]


def frame_order(frame_ids: list[str], round: int, seed: int) -> list[str]:
    """Round 1: the store's order. Round >= 2: a shuffle seeded by ``seed`` and the round, so a
    second pass does not replay the first one's sequence."""
    ids = list(frame_ids)
    if round <= 1:
        return ids
    rng = np.random.default_rng([int(seed), int(round)])
    return [ids[i] for i in rng.permutation(len(ids))]


@dataclass
class Working:
    """The annotator's current (possibly unsaved) plane for one ROI."""

    p0: np.ndarray
    nz: np.ndarray
    dirty: bool = False
    status: str | None = None  # the saved status, None if never saved
    comment: str = ""


class LabelingApp(FrameCache):
    """Serve ``store_path`` for ``annotator`` in ``round`` on ``host:port`` (0 = a free port).

    ``app.port`` is the bound port; ``app.sessions`` maps viser client ids to sessions;
    ``app.stop()`` shuts down and closes the store.
    """

    def __init__(
        self,
        store_path: str | Path,
        annotator: str,
        round: int = 1,
        *,
        host: str = "127.0.0.1",
        port: int = 8080,
        seed: int = 0,
        cache_frames: int = 8,
        prefetch: bool = True,
        verbose: bool = False,
    ) -> None:
        import viser

        from annotator.store import LabelStore

        if not annotator or not annotator.strip():
            raise AnnotatorError("--annotator must be a non-empty name")
        if int(round) < 1:
            raise AnnotatorError(f"--round must be >= 1, got {round}")
        self.store_path = Path(store_path)
        if not self.store_path.exists():
            raise AnnotatorError(f"{self.store_path}: no such store (create one with `annotator import` or `make sample`)")
        self.annotator = annotator.strip()
        self.round = int(round)
        self.seed = int(seed)
        self.lock = threading.RLock()  # every store access
        self.store = LabelStore(self.store_path)
        try:
            with self.lock:
                ids = [fid for fid in self.store.frame_ids() if self.store.frame_info(fid).has_cloud]
                self._rois: dict[str, dict[str, np.ndarray]] = {}
                self._labels: dict[str, dict[str, dict[str, Any]]] = {}  # annotator -> frame -> roi -> latest
                self._reindex()
            if not ids:
                raise AnnotatorError(f"{self.store_path}: no frame with a point cloud to label")
            self.order = frame_order(ids, self.round, self.seed)
            self._index = {fid: i for i, fid in enumerate(self.order)}
            FrameCache.__init__(self, cache_frames, prefetch=prefetch, thread_name="annotator-prefetch")
            self.sessions: dict[int, ClientSession] = {}
            self.server = viser.ViserServer(host=host, port=port, verbose=verbose)
        except BaseException:
            self.store.close()
            raise
        self.host = host
        self.port = self.server.get_port()
        #: Vertical field of view (rad) of the camera presets: the Kinect V2 depth camera's.
        self.fov_rad = float(2.0 * np.arctan(212.0 / 365.5))
        self.server.scene.set_up_direction((0.0, -1.0, 0.0))
        self.server.on_client_connect(self._on_connect)
        self.server.on_client_disconnect(self._on_disconnect)

    # ---- store-side state (shared by all sessions) ---------------------------------------
    def _reindex(self) -> None:
        """(Re)build the ROI index and drop the per-annotator label indices (rebuilt lazily)."""
        rois: dict[str, dict[str, np.ndarray]] = collections.defaultdict(dict)
        for roi in self.store.rois():
            rois[roi.frame_id][roi.roi_id] = np.asarray(roi.center, dtype=np.float64)
        self._rois = rois
        self._labels = {}

    def refresh(self) -> None:
        """Pick up what other processes (another ``serve`` on this store) wrote."""
        with self.lock:
            if self.store.refresh():
                self._reindex()

    def _labels_of(self, annotator: str) -> dict[str, dict[str, Any]]:
        """frame -> roi -> latest demonstration (any status) of ``annotator`` in this round only:
        nothing of another annotator or round is ever read into a session."""
        index = self._labels.get(annotator)
        if index is None:
            index = collections.defaultdict(dict)
            for d in self.store.demonstrations(annotator=annotator, round=self.round, latest=True, include_deleted=True):
                index[d.frame_id][d.roi_id] = d
            self._labels[annotator] = index
        return index

    def rois(self, fid: str) -> dict[str, np.ndarray]:
        with self.lock:
            return dict(self._rois.get(fid, {}))

    def my_label(self, fid: str, roi_id: str, annotator: str | None = None) -> Any | None:
        """The latest label of ``annotator`` (default: the server's) in this round, or None
        (a Demonstration, maybe with status deleted)."""
        with self.lock:
            return self._labels_of(annotator or self.annotator).get(fid, {}).get(roi_id)

    def is_labeled(self, fid: str, annotator: str | None = None) -> bool:
        """Every ROI of the frame has a decision (ok / unsure / skip) by ``annotator`` this round."""
        with self.lock:
            rois = self._rois.get(fid, {})
            labels = self._labels_of(annotator or self.annotator).get(fid, {})
            return bool(rois) and all(r in labels and labels[r].status in DECIDED for r in rois)

    def progress(self, annotator: str | None = None) -> tuple[int, int]:
        """(frames labeled, frames) for ``annotator`` (default: the server's) and this round."""
        with self.lock:
            return sum(self.is_labeled(f, annotator) for f in self.order), len(self.order)

    def write(
        self, fid: str, roi_id: str, p0: np.ndarray, nz: np.ndarray, status: str, comment: str = "",
        provenance: str = PROVENANCE, annotator: str | None = None,
    ) -> Any:
        """Append a demonstration by ``annotator`` in this round (durable on return); index it."""
        who = annotator or self.annotator
        with self.lock:
            demo = self.store.add_demonstration(
                fid, roi_id, np.asarray(p0, dtype=np.float64), np.asarray(nz, dtype=np.float64),
                annotator=who, round=self.round, status=status, comment=comment, provenance=provenance,
            )
            self._labels_of(who)[fid][roi_id] = demo
            return demo

    def add_roi(self, fid: str, center: np.ndarray) -> str:
        with self.lock:
            existing = set(self._rois.get(fid, {}))
            for roi in self.store.rois(fid):
                existing.add(roi.roi_id)
            k = 1
            while f"roi{k}" in existing:
                k += 1
            roi_id = f"roi{k}"
            roi = self.store.add_roi(fid, roi_id, center=tuple(float(c) for c in center))
            self._rois[fid][roi_id] = np.asarray(roi.center, dtype=np.float64)
            return roi_id

    def delete_empty_roi(self, fid: str, roi_id: str) -> bool:
        """Remove an ROI without live labels (the store refuses otherwise: then False)."""
        from annotator.errors import StoreError

        with self.lock:
            try:
                self.store.delete_roi(fid, roi_id)
            except StoreError:
                return False
            self._rois[fid].pop(roi_id, None)
            for index in self._labels.values():
                index.get(fid, {}).pop(roi_id, None)
            return True

    def history(self, fid: str, roi_id: str, annotator: str | None = None) -> list[Any]:
        with self.lock:
            return list(self.store.history(fid, roi_id, annotator or self.annotator, self.round))

    def _read_frame(self, fid: str) -> Any:
        with self.lock:
            return self.store.load_frame(fid)

    # ---- lifecycle -------------------------------------------------------------------------
    def _on_connect(self, client: Any) -> None:
        session = ClientSession(self, client)
        self.sessions[client.client_id] = session
        session.start()

    def _on_disconnect(self, client: Any) -> None:
        """A browser went away: save its unsaved edits (as a frame switch would), then close."""
        session = self.sessions.pop(client.client_id, None)
        if session is not None:
            session.end()

    def url(self) -> str:
        return browser_url(self.host, self.port)

    def stop(self) -> None:
        """Autosave every browser's unsaved edits, then shut down and close the store."""
        for session in list(self.sessions.values()):
            session.end()
        self.sessions.clear()
        self._stop_prefetch()
        try:
            self.server.stop()
        finally:
            with self.lock:
                self.store.close()

    def __enter__(self) -> "LabelingApp":
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()


class ClientSession:
    """One browser's labeling state, GUI and scene (all per-client)."""

    def __init__(self, app: LabelingApp, client: Any) -> None:
        self.app = app
        self.client = client
        self.annotator = app.annotator
        self.executor = ThreadPoolExecutor(max_workers=1, thread_name_prefix=f"annotator-client{client.client_id}")
        self.poses = PoseSequencer()
        self.index = 0
        self.frame_id: str | None = None
        self.frame: PreparedFrame | None = None
        self.working: dict[str, Working] = {}
        self.selected: str | None = None
        self.undo_stack: list[tuple[str, str, Any | None]] = []  # (frame, roi, previous latest or None)
        self.last_click: np.ndarray | None = None
        self.color_mode = "rgb"
        self.point_size = 0.0025
        self.closed = False
        self.disconnected = False
        self.switch_ms: list[float] = []
        self._cloud: Any = None
        self._others: list[Any] = []
        self._sphere: Any = None
        self._placed: dict[str, GizmoPose] = {}
        self.adding_roi = False
        self._camera_ready = False
        self._lock = threading.RLock()

    # ---- plumbing --------------------------------------------------------------------------
    def submit(self, fn: Callable[..., Any], *args: Any, always: bool = False) -> Future:
        """Run ``fn`` on this session's worker thread, after everything submitted before it.
        Once the browser has gone, only ``always`` work (the autosave) still runs."""
        if self.closed:
            fut: Future = Future()
            fut.set_result(None)
            return fut
        return self.executor.submit(self._guarded, fn, always, *args)

    def _guarded(self, fn: Callable[..., Any], always: bool, *args: Any) -> Any:
        if self.closed or (self.disconnected and not always):
            return None
        try:
            with self._lock:
                return fn(*args)
        except AnnotatorError as exc:
            self.notify("Error", str(exc), color="red")
        except Exception as exc:  # keep the session alive; report it to the user and the console
            if self.closed:
                return None
            import traceback

            traceback.print_exc()
            self.notify("Internal error", f"{type(exc).__name__}: {exc}", color="red")
        return None

    def wait_idle(self, timeout: float = 10.0) -> None:
        """Block until every queued action of this session has run (tests, benchmarks)."""
        self.submit(lambda: None).result(timeout=timeout)

    def notify(self, title: str, body: str, color: str = "blue") -> None:
        try:
            self.client.add_notification(title, body, auto_close_seconds=4.0, color=color)
        except Exception:
            pass

    def close(self) -> None:
        self.closed = True
        self.executor.shutdown(wait=False, cancel_futures=True)

    def end(self) -> None:
        """The browser went away or the server stops: save unsaved edits (as a frame switch
        would; queued GUI work is skipped from now on), then close."""
        self.disconnected = True
        try:
            self.submit(self._autosave, always=True).result(timeout=10)
        except Exception:
            pass
        self.close()

    def _button(self, gui: Any, label: str, action: Callable[[], Any], **kw: Any) -> Any:
        btn = gui.add_button(label, **kw)

        async def on_click(event: Any) -> None:
            if event.client_id is not None:
                self.submit(action)

        btn.on_click(on_click)
        return btn

    # ---- setup -----------------------------------------------------------------------------
    def start(self) -> None:
        self._build_gui()
        self._build_tool()
        client = self.client

        @client.scene.on_click()
        async def _(event: Any) -> None:
            origin, direction = event.ray_origin, event.ray_direction
            if origin is not None and direction is not None:
                self.submit(self.click, np.asarray(origin), np.asarray(direction))

        @client.scene.on_click(modifier="shift")
        async def _(event: Any) -> None:
            origin, direction = event.ray_origin, event.ray_direction
            if origin is not None and direction is not None:
                self.submit(self.orbit_about_ray, np.asarray(origin), np.asarray(direction))

        first = next((i for i, f in enumerate(self.app.order) if not self.app.is_labeled(f, self.annotator)), 0)
        self.submit(self.show, first)
        self.submit(self.camera_preset, "sensor")
        self.submit(self._start_following)

    def _build_gui(self) -> None:
        gui = self.client.gui
        app = self.app
        gui.configure_theme(control_width="large", dark_mode=False, show_share_button=False)
        self.md_status = gui.add_markdown("")
        self.md_progress = gui.add_markdown("")
        self.name_box = gui.add_text("Annotator", initial_value=self.annotator, hint="your name: labels are saved under it, and you see only yours")
        self._button(gui, "Label as this name", lambda: self.set_annotator(str(self.name_box.value)))
        with gui.add_folder("Frame"):
            self._button(gui, "Previous (B)", self.prev_frame)
            self._button(gui, "Next (N)", self.next_frame)
            self._button(gui, "Next unlabeled (U)", self.next_unlabeled)
            self.goto = gui.add_number("Go to #", initial_value=1, min=1, max=len(app.order), step=1)

            async def on_goto(event: Any) -> None:
                if event.client_id is not None:
                    self.submit(self.go_to, int(event.target.value) - 1)

            self.goto.on_update(on_goto)
        with gui.add_folder("ROI"):
            self.roi_dropdown = gui.add_dropdown("Selected ROI", options=("(none)",), initial_value="(none)")

            async def on_roi(event: Any) -> None:
                if event.client_id is not None:
                    self.submit(self.select_roi, str(event.target.value))

            self.roi_dropdown.on_update(on_roi)
            self._button(gui, "Add ROI (R), then click", self.add_roi)
            self._button(gui, "Delete label (Del)", self.delete_label, color="red")
        with gui.add_folder("Label"):
            self.comment = gui.add_text("Comment", initial_value="")
            self._button(gui, "Save (Enter)", self.save, color="green")
            self._button(gui, "Save and next (Space)", self.save_and_next, color="green")
            self._button(gui, "Skip ROI (K)", lambda: self.mark("skip"))
            self._button(gui, "Unsure (I)", lambda: self.mark("unsure"))
            self._button(gui, "Undo (Z)", self.undo)
        with gui.add_folder("View"):
            self.color_dropdown = gui.add_dropdown("Colour", options=("RGB", "Depth"), initial_value="RGB")

            async def on_color(event: Any) -> None:
                if event.client_id is not None:
                    self.submit(self.set_color_mode, "depth" if event.target.value == "Depth" else "rgb")

            self.color_dropdown.on_update(on_color)
            self.size_slider = gui.add_slider("Point size (mm)", min=0.5, max=10.0, step=0.5, initial_value=self.point_size * 1000)

            async def on_size(event: Any) -> None:
                if event.client_id is not None:
                    self.submit(self.set_point_size, float(event.target.value) / 1000.0)

            self.size_slider.on_update(on_size)
            self._button(gui, "Sensor view (1)", lambda: self.camera_preset("sensor"))
            self._button(gui, "Left view (2)", lambda: self.camera_preset("left"))
            self._button(gui, "Right view (3)", lambda: self.camera_preset("right"))
            self._button(gui, "Orbit about tool (F)", self.orbit_about_tool)
            self.follow = gui.add_checkbox("Close-up on each frame", initial_value=True, hint="on every frame switch, look at the selected ROI's tool as F does")
        if app.round == 1:
            self._build_agreement(gui)
        with gui.add_folder("Hotkeys", expand_by_default=False):
            rows = "\n".join(
                f"| {('Ctrl+' if m else '') + k.capitalize() if len(k) > 1 else k} | {label}: {desc} |" for label, k, m, desc in HOTKEYS
            )
            gui.add_markdown(
                "| Key | Action |\n|---|---|\n" + rows
                + "\n| Click | put the tool (P0) on the nearest cloud point |\n| Shift+click | orbit about that point |"
                + "\n| Drag arrows | move P0; drag the rings to tilt nz |"
            )
        actions: dict[str, Callable[[], Any]] = {
            "Save": self.save, "Save and next": self.save_and_next, "Next frame": self.next_frame, "Previous frame": self.prev_frame,
            "Next unlabeled": self.next_unlabeled, "Skip ROI": lambda: self.mark("skip"),
            "Unsure": lambda: self.mark("unsure"), "Undo": self.undo, "Add ROI": self.add_roi,
            "Next ROI": self.next_roi, "Delete label": self.delete_label,
            "Colour by depth": self.toggle_color, "Sensor view": lambda: self.camera_preset("sensor"),
            "Left view": lambda: self.camera_preset("left"), "Right view": lambda: self.camera_preset("right"),
            "Orbit tool": self.orbit_about_tool,
        }
        self.commands = {}
        for label, key, modifier, desc in HOTKEYS:
            cmd = gui.add_command(label, description=desc, hotkey=key, modifier=modifier)

            def make(action: Callable[[], Any]) -> Callable[[Any], Any]:
                async def trigger(event: Any) -> None:
                    self.submit(action)

                return trigger

            cmd.on_trigger(make(actions[label]))
            self.commands[label] = cmd

    def _build_agreement(self, gui: Any) -> None:
        """Inter-rater agreement of two label sets, by ``annotator.compare`` (the implementation
        behind ``annotator agreement``). Only in round 1: a blind round must not see it."""
        with gui.add_folder("Agreement", expand_by_default=False):
            self.agree_a = gui.add_text("Set A", initial_value="round=1", hint="round=K, annotator=NAME[,round=K], model=ID or reference")
            self.agree_b = gui.add_text("Set B", initial_value="round=2")
            self._button(gui, "Compare A and B", self.show_agreement)
            self.agree_md = gui.add_markdown("")
            self.agree_img: Any = None

    def show_agreement(self) -> None:
        from annotator.compare import compare, figure_to_rgb, histogram_figure

        a, b = str(self.agree_a.value).strip(), str(self.agree_b.value).strip()
        with self.app.lock:
            comp = compare(self.app.store, a, b)
        s = comp.summary
        lines = [
            f"**{a}** vs **{b}**: {comp.n} pairs" + (f" ({comp.only_a} only in A, {comp.only_b} only in B)" if comp.only_a or comp.only_b else ""),
            "",
            "| n | position MAE (std) m | angle MAE (std) ° |",
            "|---|---|---|",
            f"| {s.n} | {s.position_text()} | {s.angle_text()} |" if comp.n else "| 0 | - | - |",
        ]
        if comp.n:
            lines += ["", "Worst pairs:", "", "| frame | ROI | position mm | angle ° |", "|---|---|---|---|"]
            for i in comp.worst(5):
                r = comp.row(i)
                lines.append(f"| {r['frame_id']} | {r['roi_id']} | {r['position_m'] * 1000:.1f} | {r['angle_deg']:.2f} |")
        self.agree_md.content = "\n".join(lines)
        if comp.n:
            image = figure_to_rgb(histogram_figure(comp, width_in=5.0, row_height_in=2.0))
            if self.agree_img is None:
                self.agree_img = self.client.gui.add_image(image, label="errors", format="png", order=self.agree_md.order + 0.1)
            else:
                self.agree_img.image = image

    def _build_tool(self) -> None:
        scene = self.client.scene
        self.g_tool = scene.add_transform_controls(
            "/tool", scale=0.12, disable_rotations=True, depth_test=False, line_width=3.0,
        )
        self.g_rx = scene.add_transform_controls(
            "/tool/rx", scale=0.16, active_axes=(False, True, True), disable_axes=True, disable_sliders=True,
            depth_test=False, line_width=3.0,
        )
        self.g_ry = scene.add_transform_controls(
            "/tool/rx/ry", scale=0.13, active_axes=(True, False, True), disable_axes=True, disable_sliders=True,
            depth_test=False, line_width=3.0,
        )
        scene_draw.draw_tool(scene, "/tool/rx/ry/scissors")
        scene_draw.draw_plane(scene, "/tool/rx/ry/plane", np.zeros(3), np.array([0.0, 0.0, 1.0]), radius=0.05)
        for name, handle in (("tool", self.g_tool), ("rx", self.g_rx), ("ry", self.g_ry)):
            self.poses.set(name, GizmoPose(tuple(map(float, handle.position)), tuple(map(float, handle.wxyz))))

            def make(gizmo: str) -> Callable[[Any], Any]:
                async def on_update(event: Any) -> None:
                    if event.phase != "update":
                        return
                    # Stamp in arrival order, here on the event loop; apply possibly later.
                    seq = self.poses.ticket()
                    t = event.target
                    pose = GizmoPose(tuple(map(float, t.position)), tuple(map(float, t.wxyz)))
                    self.gizmo_update(seq, gizmo, pose)

                return on_update

            handle.on_update(make(name))

    # ---- the tool ----------------------------------------------------------------------------
    def tool_plane(self) -> tuple[np.ndarray, np.ndarray]:
        """(P0, nz) of the tool as the browser last showed it."""
        return plane_from_gizmos(self.poses.get("tool"), self.poses.get("rx"), self.poses.get("ry"))

    def gizmo_update(self, seq: int, gizmo: str, pose: GizmoPose) -> None:
        """A gizmo pose from the browser, queued behind earlier actions of this session; if it
        is applied after a newer one (higher ``seq``), it is dropped."""
        self.submit(self._apply_pose, seq, gizmo, pose)

    def _apply_pose(self, seq: int, gizmo: str, pose: GizmoPose) -> None:
        if self.poses.apply(seq, gizmo, pose):
            self._tool_moved()

    def _tool_moved(self) -> None:
        """Fold the latest gizmo poses into the selected ROI's working plane (if they changed
        since the server last placed the tool: a pose round trip is not bit-exact)."""
        if self.selected is None or self.selected not in self.working:
            return
        if all(self.poses.get(g) == self._placed.get(g) for g in ("tool", "rx", "ry")):
            return
        p0, nz = self.tool_plane()
        w = self.working[self.selected]
        if np.array_equal(p0, w.p0) and np.array_equal(nz, w.nz):
            return
        w.p0, w.nz = p0, nz
        if not w.dirty:
            w.dirty = True
            self._refresh_status()

    def _set_tool(self, p0: np.ndarray, nz: np.ndarray) -> None:
        """Put the tool at (p0, nz) on the browser and record it as the newest pose."""
        q_rx, q_ry = gimbal_quaternions(nz)
        p = tuple(float(v) for v in p0)
        with self.client.atomic():
            self.g_tool.position = p
            self.g_tool.wxyz = (1.0, 0.0, 0.0, 0.0)
            self.g_rx.position = (0.0, 0.0, 0.0)
            self.g_rx.wxyz = tuple(map(float, q_rx))
            self.g_ry.position = (0.0, 0.0, 0.0)
            self.g_ry.wxyz = tuple(map(float, q_ry))
        self._placed = {
            "tool": GizmoPose(p, (1.0, 0.0, 0.0, 0.0)),
            "rx": GizmoPose((0.0, 0.0, 0.0), tuple(map(float, q_rx))),
            "ry": GizmoPose((0.0, 0.0, 0.0), tuple(map(float, q_ry))),
        }
        for g, pose in self._placed.items():
            self.poses.set(g, pose)

    def _default_nz(self, center: np.ndarray) -> np.ndarray:
        """A starting normal for an unlabelled ROI: from the cloud centroid out through the ROI
        (an ear sticks out of the head, and its cut plane faces roughly that way)."""
        assert self.frame is not None
        v = np.asarray(center, dtype=np.float64) - self.frame.centroid
        n = float(np.linalg.norm(v))
        return v / n if n > 1e-3 else np.array([1.0, 0.0, 0.0])

    # ---- frames ------------------------------------------------------------------------------
    def show(self, index: int) -> None:
        """Switch to frame ``index`` of the order (autosaving the current one)."""
        t0 = time.perf_counter()
        n = len(self.app.order)
        index = max(0, min(int(index), n - 1))
        if self.frame_id is not None:
            self._autosave()
        self.app.refresh()
        fid = self.app.order[index]
        frame = self.app.prepared(fid)
        self.index, self.frame_id, self.frame = index, fid, frame
        scene = self.client.scene
        old = self._cloud
        if old is not None:
            old.remove()
        self._cloud = scene_draw.draw_cloud(scene, "/cloud", frame.points, frame.colors(self.color_mode), mode="rgb", point_size=self.point_size, assume_finite=True)
        self.working = {}
        for roi_id, center in self.app.rois(fid).items():
            self.working[roi_id] = self._working_from_store(fid, roi_id, center)
        del self.undo_stack[:-200]
        first = next((r for r, w in self.working.items() if w.status not in DECIDED), next(iter(self.working), None))
        self.last_click = None
        self.adding_roi = False
        self._select(first)
        self._gui_set(self.goto, index + 1)
        if self.follow.value and self.selected is not None and self._camera_ready:
            self.orbit_about_tool()
        self.switch_ms.append((time.perf_counter() - t0) * 1000.0)
        if index + 1 < n:
            self.app.prefetch(self.app.order[index + 1])

    def _working_from_store(self, fid: str, roi_id: str, center: np.ndarray) -> Working:
        d = self.app.my_label(fid, roi_id, self.annotator)
        if d is not None and d.status != "deleted":
            return Working(np.array(d.p0, dtype=np.float64), np.array(d.nz, dtype=np.float64), False, d.status, d.comment)
        return Working(np.asarray(center, dtype=np.float64).copy(), self._default_nz(center), False, None, "")

    def _select(self, roi_id: str | None) -> None:
        """Make ``roi_id`` the tool's ROI and redraw the frame's overlays."""
        self.selected = roi_id
        scene = self.client.scene
        scene_draw.remove_nodes(self._others)
        self._others = []
        for rid, w in self.working.items():
            if rid != roi_id and w.status in DECIDED:
                nodes = scene_draw.draw_plane(scene, f"/labels/{rid}", w.p0, w.nz, color=(240, 150, 150), radius=0.04, opacity=0.25)
                self._others += [nodes.dot, nodes.arrow, nodes.disc]
        if self._sphere is not None:
            self._sphere.remove()
            self._sphere = None
        if roi_id is not None:
            center = self.app.rois(self.frame_id).get(roi_id)
            if center is not None:
                self._sphere = scene_draw.draw_crop_sphere(scene, "/crop_sphere", center)
            w = self.working[roi_id]
            self._set_tool(w.p0, w.nz)
            self._gui_set(self.comment, w.comment)
        self.g_tool.visible = roi_id is not None
        options = tuple(self.working) or ("(none)",)
        with self.client.atomic():
            self.roi_dropdown.options = options
            self._gui_set(self.roi_dropdown, roi_id if roi_id is not None else "(none)")
        self._refresh_status()

    def _gui_set(self, handle: Any, value: Any) -> None:
        handle.value = value  # programmatic sets reach our callbacks with client_id None: ignored

    def _refresh_status(self) -> None:
        if self.frame_id is None:
            return
        done, total = self.app.progress(self.annotator)
        dirty = any(w.dirty for w in self.working.values())
        marker = "**● unsaved changes**" if dirty else "✓ saved"
        roi_txt = ", ".join(
            f"{'**' if r == self.selected else ''}{r}: {w.status or 'unlabeled'}{'*' if w.dirty else ''}{'**' if r == self.selected else ''}"
            for r, w in self.working.items()
        ) or "none yet: click an ear to add one"
        if self.adding_roi:
            roi_txt += "\n\n**Click the cloud to place the new ROI**"
        labeled = "labeled" if self.app.is_labeled(self.frame_id, self.annotator) else "not labeled"
        self.md_status.content = (
            f"### Frame {self.index + 1} / {total}\n`{self.frame_id}` · {labeled} · {marker}\n\nROIs: {roi_txt}"
        )
        self.md_progress.content = f"**{done} of {total} labeled** · annotator `{self.annotator}`, round {self.app.round}"

    def next_frame(self) -> None:
        self.show(min(self.index + 1, len(self.app.order) - 1))

    def prev_frame(self) -> None:
        self.show(max(self.index - 1, 0))

    def go_to(self, index: int) -> None:
        self.show(index)

    def next_unlabeled(self) -> None:
        self._autosave()
        n = len(self.app.order)
        for step in range(1, n + 1):
            i = (self.index + step) % n
            if not self.app.is_labeled(self.app.order[i], self.annotator):
                self.show(i)
                return
        self.notify("All labeled", f"every frame has a label by {self.annotator} in round {self.app.round}", color="green")

    # ---- editing ------------------------------------------------------------------------------
    def _write(self, roi_id: str, p0: np.ndarray, nz: np.ndarray, status: str, comment: str, provenance: str = PROVENANCE) -> None:
        assert self.frame_id is not None
        previous = self.app.my_label(self.frame_id, roi_id, self.annotator)
        self.app.write(self.frame_id, roi_id, p0, nz, status, comment, provenance, self.annotator)
        self.undo_stack.append((self.frame_id, roi_id, previous))
        w = self.working.get(roi_id)
        if w is not None:
            if status == "deleted":
                center = self.app.rois(self.frame_id)[roi_id]
                self.working[roi_id] = Working(np.asarray(center, dtype=np.float64).copy(), self._default_nz(center))
            else:
                w.p0, w.nz, w.dirty, w.status, w.comment = np.array(p0), np.array(nz), False, status, comment

    def _autosave(self) -> None:
        self._tool_moved()
        for roi_id, w in list(self.working.items()):
            if w.dirty:
                self._write(roi_id, w.p0, w.nz, "ok", w.comment)

    def save(self) -> None:
        """Save every changed ROI of the frame, and the selected one even if unchanged."""
        self._tool_moved()
        if not self.working:
            self.notify("Nothing to save", "this frame has no ROI yet: click an ear to add one")
            return
        comment = str(self.comment.value)
        for roi_id, w in list(self.working.items()):
            if w.dirty or roi_id == self.selected:
                self._write(roi_id, w.p0, w.nz, "ok", comment if roi_id == self.selected else w.comment)
        self._select(self.selected)

    def save_and_next(self) -> None:
        """Save; then select the frame's next ROI without a decision, or, with none left, go to
        the next frame not fully labeled: one key per ear."""
        self.save()
        ids = list(self.working)
        if self.selected in ids:
            ids = ids[ids.index(self.selected) + 1 :] + ids[: ids.index(self.selected)]
        todo = [r for r in ids if self.working[r].status not in DECIDED]
        if todo:
            self.select_roi(todo[0])
        elif self.working:
            self.next_unlabeled()

    def mark(self, status: str) -> None:
        """Save the selected ROI as ``skip`` or ``unsure`` with the comment box's text."""
        self._tool_moved()
        if self.selected is None:
            self.notify("No ROI selected", "add or select an ROI first")
            return
        w = self.working[self.selected]
        self._write(self.selected, w.p0, w.nz, status, str(self.comment.value))
        self._select(self.selected)

    def undo(self) -> None:
        """Revert unsaved edits on this frame; if there are none, step back one saved version."""
        self._tool_moved()
        assert self.frame_id is not None
        dirty = [r for r, w in self.working.items() if w.dirty]
        if dirty:
            for roi_id in dirty:
                self.working[roi_id] = self._working_from_store(self.frame_id, roi_id, self.app.rois(self.frame_id)[roi_id])
            self._select(self.selected if self.selected in self.working else dirty[0])
            return
        entry = None
        for i in range(len(self.undo_stack) - 1, -1, -1):
            if self.undo_stack[i][0] == self.frame_id:
                entry = self.undo_stack.pop(i)
                break
        if entry is None and self.selected is not None:
            # Nothing done in this session here: fall back to the stored history.
            hist = self.app.history(self.frame_id, self.selected, self.annotator)
            if hist:
                entry = (self.frame_id, self.selected, hist[-2] if len(hist) >= 2 else None)
        if entry is None:
            self.notify("Nothing to undo", "no change on this frame")
            return
        _, roi_id, previous = entry
        current = self.app.my_label(self.frame_id, roi_id, self.annotator)
        if previous is None:
            if current is not None and current.status != "deleted":
                self.app.write(self.frame_id, roi_id, current.p0, current.nz, "deleted", "", f"{PROVENANCE}: undo", self.annotator)
        else:
            self.app.write(
                self.frame_id, roi_id, previous.p0, previous.nz, previous.status, previous.comment, f"{PROVENANCE}: undo", self.annotator
            )
        if roi_id in self.working:
            self.working[roi_id] = self._working_from_store(self.frame_id, roi_id, self.app.rois(self.frame_id)[roi_id])
        self._select(roi_id if roi_id in self.working else self.selected)

    def click(self, origin: np.ndarray, direction: np.ndarray) -> None:
        """A click on the scene at the nearest cloud point to the ray: adds an ROI there if
        "Add ROI" is armed or the frame has none; otherwise moves the selected ROI's P0 there."""
        if self.frame is None:
            return
        i = nearest_point_on_ray(self.frame.points, origin, direction)
        if i is None:
            return
        point = self.frame.points[i].astype(np.float64)
        self.last_click = point
        if self.adding_roi or not self.working:
            self.adding_roi = False
            self._new_roi(point)
            return
        if self.selected is None:
            return
        self._tool_moved()
        w = self.working[self.selected]
        w.p0, w.dirty = point, True
        self._set_tool(point, w.nz)
        self._refresh_status()

    def orbit_about_ray(self, origin: np.ndarray, direction: np.ndarray) -> None:
        if self.frame is None:
            return
        i = nearest_point_on_ray(self.frame.points, origin, direction)
        if i is not None:
            self.client.camera.look_at = tuple(float(v) for v in self.frame.points[i])

    def _start_following(self) -> None:
        """The first frame opens in the sensor view; later frames follow the ROI (if chosen)."""
        self._camera_ready = True

    def orbit_about_tool(self) -> None:
        """Close-up: orbit about the tool's P0, seen from 0.5 m along the sensor's ray to it."""
        p0, _ = self.tool_plane()
        d = float(np.linalg.norm(p0))
        back = p0 * (1.0 - 0.5 / d) if d > 0.6 else p0 - np.array([0.0, 0.0, 0.5])
        with self.client.atomic():
            # viser's position setter drags look_at along: set position first.
            self.client.camera.position = tuple(float(v) for v in back)
            self.client.camera.look_at = tuple(float(v) for v in p0)

    def add_roi(self) -> None:
        """Arm "Add ROI": the next click on the cloud creates an ROI (an ear) there."""
        if self.frame is None:
            return
        self.adding_roi = True
        self._refresh_status()

    def _new_roi(self, point: np.ndarray) -> None:
        """A new ROI picked at cloud ``point``: centred on the local cloud around it, with the
        tool's P0 at the picked point."""
        assert self.frame_id is not None and self.frame is not None
        self._tool_moved()
        center = roi_center_near(self.frame.points, point)
        roi_id = self.app.add_roi(self.frame_id, center)
        self.working[roi_id] = Working(np.asarray(point, dtype=np.float64).copy(), self._default_nz(center), True)
        self._select(roi_id)

    def select_roi(self, roi_id: str) -> None:
        if roi_id not in self.working or roi_id == self.selected:
            return
        self._tool_moved()
        self._select(roi_id)

    def next_roi(self) -> None:
        ids = list(self.working)
        if ids:
            i = (ids.index(self.selected) + 1) % len(ids) if self.selected in ids else 0
            self.select_roi(ids[i])

    def delete_label(self) -> None:
        """Delete this annotator's label of the selected ROI (undoable); an ROI nobody has
        labelled is removed from the frame."""
        if self.selected is None or self.frame_id is None:
            return
        roi_id = self.selected
        current = self.app.my_label(self.frame_id, roi_id, self.annotator)
        if current is not None and current.status != "deleted":
            w = self.working[roi_id]
            self._write(roi_id, w.p0, w.nz, "deleted", "")
            self._select(roi_id)
        elif self.app.delete_empty_roi(self.frame_id, roi_id):
            del self.working[roi_id]
            self._select(next(iter(self.working), None))
        else:
            self.notify("Not deleted", f"{roi_id} has labels (by you in another state or by others); nothing changed")

    def set_annotator(self, name: str) -> None:
        """Label as ``name`` from now on in this browser (autosaving under the previous name);
        only ``name``'s labels of this round are shown from then on."""
        name = name.strip()
        if not name or name == self.annotator:
            self._gui_set(self.name_box, self.annotator)
            return
        self._autosave()
        self.annotator = name
        self.undo_stack.clear()
        self.frame_id = None  # nothing left to autosave: reload this frame as the new annotator
        self.show(self.index)
        self.notify("Annotator", f"labeling as {name!r}, round {self.app.round}")

    # ---- view --------------------------------------------------------------------------------
    def set_color_mode(self, mode: str) -> None:
        if mode == self.color_mode:
            return
        self.color_mode = mode
        self._gui_set(self.color_dropdown, "Depth" if mode == "depth" else "RGB")
        if self._cloud is not None and self.frame is not None:
            self._cloud.colors = self.frame.colors(mode)

    def toggle_color(self) -> None:
        self.set_color_mode("rgb" if self.color_mode == "depth" else "depth")

    def set_point_size(self, size_m: float) -> None:
        self.point_size = float(size_m)
        if self._cloud is not None:
            self._cloud.point_size = self.point_size

    def camera_preset(self, which: str) -> None:
        """``sensor``: at the camera origin looking +z with y down; ``left``/``right``: from -x/+x."""
        if self.frame is None:
            return
        c = self.frame.centroid
        cam = self.client.camera
        with self.client.atomic():
            cam.up_direction = (0.0, -1.0, 0.0)
            cam.fov = self.app.fov_rad
            if which == "sensor":  # position before look_at: its setter moves look_at along
                cam.position = (0.0, 0.0, 0.0)
                cam.look_at = (0.0, 0.0, float(max(c[2], 0.3)))
            else:
                d = float(max(np.linalg.norm(c), 0.5))
                side = -1.0 if which == "left" else 1.0
                cam.position = (float(c[0] + side * d), float(c[1]), float(c[2]))
                cam.look_at = tuple(float(v) for v in c)
