"""The review app: a model's predicted planes against demonstrated ones, in the browser.

A viser front end on :mod:`annotator.app.review_data` (what is shown and saved, free of viser)
and the shared app pieces: :mod:`annotator.app.web.shell` (the viser server, the per-browser
ordered worker), :mod:`annotator.app.web.server` (the warning, the URLs, serving until a
signal), :class:`annotator.app.editor.PlaneEditor` (the correction tool)
and :mod:`annotator.app.views` (camera fits). One :class:`ReviewApp` per process; each browser
gets a :class:`ReviewClient` with its own :class:`~annotator.app.review_data.ReviewView`.

Everything is drawn in the camera frame of the sample's cloud (metres, y down), the display
frame the labeling app uses too. Ordering: every callback is a coroutine on viser's event loop
that reads the event's value there and queues the work on the browser's
:class:`~annotator.app.web.shell.ClientWorker`, so clicks, hotkeys and drags apply in the order sent.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any, Callable

import numpy as np

from annotator.app import scene as scene_draw
from annotator.app import views
from annotator.app.camera import apply_view, view_shape
from annotator.app.editor import MESH_OPACITY, PlaneEditor
from annotator.app.palette import PALETTE
from annotator.labeling.frames import FrameCache
from annotator.app.review_data import (
    DISC_RADIUS_M, HOTKEYS, NO_SPLIT, SORTS, ReviewData, ReviewSample, ReviewView, key_text, sample_sphere,
)
from annotator.app.web.guard import parse_token_args, secure_server
from annotator.app.web.hosts import DEFAULT_HOST
from annotator.app.web.security import md_text
from annotator.app.web.server import AppServer, Page, people
from annotator.app.web.shell import ClientWorker, make_server, on_value
from annotator.errors import AnnotatorError
from annotator.geometry import angle_errors_deg, drawing_rotation, matrix_to_quaternion

__all__ = ["HOTKEYS", "ReviewApp", "ReviewClient", "ReviewData", "ReviewSample", "ReviewView", "serve_review", "SORTS"]

DEMO_COLOR = PALETTE["demonstrated"]   # a person's demonstrated plane: green
PRED_COLOR = PALETTE["predicted"]      # the model's predicted plane: blue
CORRECTED_COLOR = PALETTE["placed"]    # the reviewer's own plane, the saved correction: red
ARROW_LENGTH_M = 0.08


class ReviewClient:
    """One browser tab: its view over the data, GUI, scene nodes and ordered worker."""

    def __init__(self, app: "ReviewApp", client: Any, reviewer: str | None = None) -> None:
        self.app = app
        self.client = client
        self.reviewer = reviewer or app.data.reviewer  # who this browser's accepts / corrections are saved as
        self.view = ReviewView(app.data)
        self.worker = ClientWorker(client, f"review-client{client.client_id}")
        self.lock = threading.RLock()
        self.closed = False
        self.last_switch_ms = 0.0
        self.color_mode = "rgb"
        self.dpr = app.guard.device_pixel_ratio(client)
        self.point_size: float | None = None  # None: follow each cloud's point spacing
        self.planes: dict[str, Any] = {}
        self.cloud, self._cloud_frame = None, None
        self._viewed: int | None = None       # sample whose view was last fitted
        self._correcting: int | None = None   # sample index whose correction tool is out
        self.correction: tuple[np.ndarray, np.ndarray] | None = None  # the tool's pose once dragged
        self._build_gui()
        scene = client.scene
        self.root = scene.add_frame("/sample", show_axes=False)  # identity: the cloud's camera frame
        self.tool = scene_draw.draw_tool(scene, "/sample/tool", opacity=MESH_OPACITY) if app.has_scissor_mesh else None
        if self.tool is not None:
            self.tool.visible = False
        cam = client.camera
        self.editor = PlaneEditor(scene, "/correct", on_move=self._on_move, disc_radius=DISC_RADIUS_M,
                                  atomic=client.atomic, camera=lambda: (cam.position, cam.wxyz))
        self.editor.set_style(placed=False)
        self.editor.visible = False
        self.submit(self._do, lambda: None)

    # --- plumbing ---------------------------------------------------------------------------

    def submit(self, fn: Callable[..., Any], *args: Any) -> Any:
        return self.worker.submit(fn, *args)

    def _event(self, fn: Callable[[Any], Any]) -> Callable[[Any], Any]:
        return on_value(self.worker, fn)

    def wait_idle(self, timeout: float = 10.0) -> None:
        """Block until every queued action of this tab has run (tests, benchmarks)."""
        self.worker.wait_idle(timeout)

    def close(self) -> None:
        with self.lock:
            self.closed = True
        self.worker.end()

    def _do(self, fn: Callable[[], Any]) -> None:
        """Run ``fn`` (a change of the view), then draw the result; refusals go to the panel."""
        with self.lock:
            if self.closed:  # a callback that raced the browser closing
                return
            try:
                fn()
            except AnnotatorError as exc:
                self.review_status.content = f"**Not done:** {md_text(exc)}"
            self.render()

    def act(self, fn: Callable[[], Any]) -> Callable[..., None]:
        return lambda *_: self._do(fn)  # a queued action that ignores the event's value

    # --- GUI ------------------------------------------------------------------------------------

    def _build_gui(self) -> None:
        data, gui = self.app.data, self.client.gui
        gui.configure_theme(control_width="large", dark_mode=False, show_share_button=False)
        self.info = gui.add_markdown("")
        with gui.add_folder("Navigate"):
            self.b_prev_next = gui.add_button_group("Step", ["◀ prev", "next ▶"])
            self.b_jump = gui.add_button_group("Jump (Fig. 13)", ["best", "median", "worst"])
            self.b_worst_first = gui.add_button("Step through worst first")
            self.row_number = gui.add_number("Row", initial_value=1, min=1, step=1)
        with gui.add_folder("Table"):
            self.sort = gui.add_dropdown("Sort by", SORTS, initial_value="score")
            self.descending = gui.add_checkbox("Largest error first", initial_value=True)
            self.f_split = gui.add_dropdown("Split", ["all", *[s or NO_SPLIT for s in data.splits]], initial_value="all")
            self.f_annotator = gui.add_dropdown("Annotator", ["all", *data.annotators], initial_value="all")
            self.f_frame = gui.add_text("Frame contains", initial_value="")
            self.f_pos = gui.add_number("Min position (mm)", initial_value=0.0, min=0.0, step=0.5)
            self.f_ang = gui.add_number("Min angle (°)", initial_value=0.0, min=0.0, step=0.5)
            self.table = gui.add_html("")
        with gui.add_folder("Accept / correct"):
            self.b_accept = gui.add_button("Accept prediction", hint=f"(P) save it as {self.reviewer}'s demonstration")
            self.b_correct = gui.add_button("Correct: drag the tool", hint="(T) the tool at the prediction")
            self.b_save = gui.add_button("Save correction", disabled=True, hint="(Enter) save the dragged plane")
            self.b_cancel = gui.add_button("Cancel correction", disabled=True, hint="(Z)")
            self.review_status = gui.add_markdown("")
        with gui.add_folder("Display"):
            self.show_demo = gui.add_checkbox("Demonstrated (green)", initial_value=True)
            self.show_pred = gui.add_checkbox("Predicted (blue)", initial_value=True)
            self.show_corrected = gui.add_checkbox("Your correction (red)", initial_value=True)
            self.tool_at = gui.add_dropdown("Scissor mesh at", ["none", "demonstrated", "predicted"], initial_value="none",
                                            disabled=not self.app.has_scissor_mesh)
            self.show_cloud = gui.add_checkbox("Cloud", initial_value=True)
            self.color_dropdown = gui.add_dropdown("Colour", ("RGB", "Depth"), initial_value="RGB")
            self.size_slider = gui.add_slider("Point size (mm)", min=0.5, max=20.0, step=0.5, initial_value=2.5)
            self.show_scissors = gui.add_checkbox("Correction tool's scissors (H)", initial_value=True)
            self.follow = gui.add_checkbox("Frame each sample", initial_value=True,
                                           hint="on every switch, fit the view as key 1 does")
        with gui.add_folder("Statistics", expand_by_default=False):
            gui.add_markdown(data.summary_markdown())
            gui.add_image(self.app.histogram, label="errors per split (Fig. 12)", format="png")
        with gui.add_folder("Hotkeys", expand_by_default=False):
            rows = "\n".join(f"| {key_text(k, m)} | {label}: {desc} |" for label, k, m, desc in HOTKEYS)
            gui.add_markdown("| Key | Action |\n|---|---|\n" + rows
                             + "\n| Escape | leave a text box (back to the hotkeys) |"
                             + "\n| Drag arrows | move the correction's P0; drag the rings to tilt nz |")

        self.b_prev_next.on_click(self._event(lambda v: self._do(lambda: self.view.step(-1 if "prev" in v else 1))))
        self.b_jump.on_click(self._event(lambda v: self._do(lambda: self.view.jump(v))))
        self.b_worst_first.on_click(self._event(self.act(self._worst_first)))
        self.row_number.on_update(self._event(lambda v: self._do(lambda: self.view.select_row(int(v) - 1))))
        for h in (self.sort, self.descending, self.f_split, self.f_annotator, self.f_frame, self.f_pos, self.f_ang):
            h.on_update(self._event(self.act(self._apply_filters)))
        for h in (self.show_demo, self.show_pred, self.show_corrected, self.tool_at, self.show_cloud):
            h.on_update(self._event(self.act(lambda: None)))
        self.color_dropdown.on_update(self._event(lambda v: self._do(lambda: self.set_color_mode("depth" if v == "Depth" else "rgb"))))
        self.size_slider.on_update(self._event(lambda v: self._do(lambda: self.set_point_size(float(v) / 1000.0))))
        self.show_scissors.on_update(self._event(lambda v: self.editor.show_mesh(bool(v))))
        self.b_accept.on_click(self._event(self.act(self.accept)))
        self.b_correct.on_click(self._event(self.act(self.start_correction)))
        self.b_save.on_click(self._event(self.act(self.save_correction)))
        self.b_cancel.on_click(self._event(self.act(self.cancel_correction)))
        actions: dict[str, Callable[[], Any]] = {
            "Next sample": lambda: self.view.step(1), "Previous sample": lambda: self.view.step(-1),
            "Worst": lambda: self.view.jump("worst"), "Median": lambda: self.view.jump("median"),
            "Best": lambda: self.view.jump("best"), "Worst first": self._worst_first,
            "Accept prediction": self.accept, "Correct": self.start_correction,
            "Save correction": self.save_correction, "Cancel correction": self.cancel_correction,
            "Toggle scissors": self.toggle_scissors, "Colour by depth": self.toggle_color,
            "Sensor view": lambda: self.camera_preset("sensor"), "Left view": lambda: self.camera_preset("left"),
            "Right view": lambda: self.camera_preset("right"),
        }
        self.commands = {}
        for label, key, modifier, desc in HOTKEYS:
            cmd = gui.add_command(label, description=desc, hotkey=key, modifier=modifier)
            cmd.on_trigger(self._event(self.act(actions[label])))
            self.commands[label] = cmd

    # --- actions --------------------------------------------------------------------------------

    def _worst_first(self) -> None:
        self.sort.value = "score"
        self.descending.value = True
        self.view.worst_first()

    def _apply_filters(self) -> None:
        split = self.f_split.value
        self.view.set_filter(
            split=None if split == "all" else split,
            frame=self.f_frame.value,
            annotator=None if self.f_annotator.value == "all" else self.f_annotator.value,
            min_position_mm=float(self.f_pos.value or 0.0),
            min_angle_deg=float(self.f_ang.value or 0.0),
        )
        self.view.set_sort(self.sort.value, self.descending.value)

    def accept(self) -> Any:
        s = self.view.sample
        if s is None:
            return None
        demo = self.app.data.accept(s.index, self.reviewer)
        self.review_status.content = (f"Saved the prediction as {md_text(demo.annotator)}'s round-{demo.round} "
                                      f"label ({md_text(demo.provenance)}).")
        self._end_correction()
        return demo

    def start_correction(self) -> None:
        s = self.view.sample
        if s is None:
            return
        self.editor.place(s.predicted.p0, s.predicted.nz)
        self.editor.visible = True
        self._correcting, self.correction = s.index, None
        self.b_save.disabled = self.b_cancel.disabled = False
        self.review_status.content = "Drag the tool to the right cut, then **Save correction** (Enter)."

    def _on_move(self, p0: np.ndarray, nz: np.ndarray, phase: str) -> None:
        """A drag of the correction tool (on viser's event loop, in message order)."""
        self.submit(self._moved, np.asarray(p0, np.float64), np.asarray(nz, np.float64))

    def _moved(self, p0: np.ndarray, nz: np.ndarray) -> None:
        with self.lock:
            s = self.view.sample
            if self._correcting is None or s is None or s.index != self._correcting:
                return
            self.correction = (p0, nz)
            d = float(np.linalg.norm(p0 - s.predicted.p0)) * 1000.0
            a = float(angle_errors_deg(nz[None], np.asarray(s.predicted.nz, np.float64)[None])[0])
            self.review_status.content = (f"**● unsaved correction**: {d:.1f} mm, {a:.2f}° from the prediction. "
                                          "**Save correction** (Enter) or cancel (Z).")

    def save_correction(self) -> Any:
        if self._correcting is None:
            raise AnnotatorError("press 'Correct: drag the tool' (T) first")
        if self.correction is None:
            raise AnnotatorError("the tool was not moved: drag it to the right cut, or accept the prediction as it is (P)")
        p0, nz = self.correction
        demo = self.app.data.correct(self._correcting, p0, nz, self.reviewer)
        self.review_status.content = (f"Saved the corrected plane (green) as {md_text(demo.annotator)}'s "
                                      f"round-{demo.round} label ({md_text(demo.provenance)}).")
        self._end_correction()
        return demo

    def cancel_correction(self) -> None:
        if self._correcting is not None:
            self._end_correction()
            self.review_status.content = "Correction cancelled: nothing saved."

    def _end_correction(self) -> None:
        self._correcting, self.correction = None, None
        self.b_save.disabled = self.b_cancel.disabled = True
        self.editor.visible = False

    def toggle_scissors(self) -> None:
        self.editor.show_mesh(not self.editor.mesh_shown)
        self.show_scissors.value = self.editor.mesh_shown

    def set_color_mode(self, mode: str) -> None:
        self.color_mode = mode
        self.color_dropdown.value = "Depth" if mode == "depth" else "RGB"
        if self.cloud is not None and self._cloud_frame is not None:
            self.cloud.colors = self.app.frames.prepared(self._cloud_frame).colors(mode)

    def toggle_color(self) -> None:
        self.set_color_mode("rgb" if self.color_mode == "depth" else "depth")

    def set_point_size(self, size_m: float) -> None:
        if self._cloud_frame is not None and self.point_size is None:
            auto = self._auto_size(self.app.frames.prepared(self._cloud_frame))
            if abs(size_m - round(auto * 2000) / 2000.0) < 1e-9:
                return  # the slider echoing the automatic size
        self.point_size = float(size_m)
        if self.cloud is not None:
            self.cloud.point_size = self.point_size

    @staticmethod
    def _auto_size(frame: Any) -> float:  # the cloud's median point spacing, 0.5..20 mm
        return float(np.clip(frame.spacing, 0.0005, 0.02))

    # --- camera ---------------------------------------------------------------------------------

    def camera_preset(self, which: str) -> views.View | None:
        """``sensor``: fit the sample from the sensor's side; ``left`` / ``right``: from -x / +x;
        centred in the part of the view the panel leaves free."""
        s = self.view.sample
        if s is None:
            return None
        center, radius = sample_sphere(s)
        kw = view_shape(self.client, self.dpr)
        view = views.fit_sphere(center, radius, **kw) if which == "sensor" else views.side_view(center, radius, which, **kw)
        apply_view(self.client, view)
        self.last_view = view
        return view

    # --- drawing --------------------------------------------------------------------------------

    def render(self) -> None:
        """Push the current sample to this client: scene nodes, info, table, camera."""
        t0 = time.perf_counter()
        view = self.view
        s = view.sample
        if self._correcting is not None and (s is None or s.index != self._correcting):
            self._end_correction()
            self.review_status.content = "Correction dropped (another sample was selected): nothing saved."
        self.info.content = view.info_markdown()
        self.table.content = view.table_html()
        if view.position is not None and int(self.row_number.value) != view.position + 1:
            self.row_number.value = view.position + 1
        self.b_accept.disabled = self.b_correct.disabled = s is None
        if s is None:
            self.root.visible = False
            self.last_switch_ms = (time.perf_counter() - t0) * 1000
            return
        self.root.visible = True
        corrected = s.corrected
        with self.client.atomic():
            for kind, plane, shown, color in (
                ("demo", (s.demonstrated.p0, s.demonstrated.nz), self.show_demo.value, DEMO_COLOR),
                ("pred", (s.predicted.p0, s.predicted.nz), self.show_pred.value, PRED_COLOR),
                ("corrected", corrected, self.show_corrected.value and corrected is not None, CORRECTED_COLOR),
            ):
                old = self.planes.pop(kind, None)
                if shown:  # same node names: viser replaces the old nodes
                    self.planes[kind] = scene_draw.draw_plane(
                        self.client.scene, f"/sample/{kind}", plane[0], plane[1], color=color,
                        radius=DISC_RADIUS_M, arrow_length=ARROW_LENGTH_M)
                elif old is not None:
                    old.remove()
            if self.tool is not None:
                at = self.tool_at.value
                if at == "none":
                    self.tool.visible = False
                else:
                    lab = s.demonstrated if at == "demonstrated" else s.predicted
                    self.tool.position = tuple(float(v) for v in lab.p0)
                    self.tool.wxyz = tuple(float(v) for v in matrix_to_quaternion(drawing_rotation(lab.nz)))
                    self.tool.visible = True
        self._render_cloud(s)  # outside the batch: a 512x424 cloud is one big message of its own
        if s.index != self._viewed:
            self._viewed = s.index
            if self.follow.value:
                self.camera_preset("sensor")
        self.last_switch_ms = (time.perf_counter() - t0) * 1000
        if self.show_cloud.value:
            self.prefetch_neighbours()

    def _render_cloud(self, s: ReviewSample) -> None:
        want = s.frame_id if (s.has_cloud and self.show_cloud.value) else None
        if want == self._cloud_frame:
            return
        if self.cloud is not None:
            self.cloud.remove()
            self.cloud = None
        self._cloud_frame = want
        if want is None:
            return
        frame = self.app.frames.prepared(want)
        size = self.point_size if self.point_size is not None else self._auto_size(frame)
        if self.point_size is None:
            self.size_slider.value = round(size * 2000) / 2.0  # mm, on the slider's 0.5 mm steps
        rel, origin = frame.display
        self.cloud = scene_draw.draw_cloud(self.client.scene, "/sample/cloud", rel, frame.colors(self.color_mode),
                                           point_size=size, assume_finite=True, origin=origin)

    def prefetch_neighbours(self) -> None:
        """Read the clouds of the rows before and after the current one in the background."""
        pos = self.view.position
        if pos is None:
            return
        samples = self.app.data.samples
        for p in (pos + 1, pos - 1):
            if 0 <= p < len(self.view.rows) and samples[self.view.rows[p]].has_cloud:
                self.app.frames.prefetch(samples[self.view.rows[p]].frame_id)


class ReviewApp:
    """The review web app over a :class:`ReviewData`. ``clients`` maps client id -> its
    :class:`ReviewClient`. The server binds ``host`` (127.0.0.1 unless told otherwise) on
    ``port`` (0 = a free port; see :attr:`port` and :meth:`url`), behind the labeling app's
    Origin / token gate (:func:`annotator.app.web.guard.secure_server`: a network bind needs a
    token; ``tokens`` as ``--token`` takes them, a ``NAME=SECRET`` one saves that browser's
    accepts and corrections under NAME)."""

    def __init__(
        self, data: ReviewData, host: str = DEFAULT_HOST, port: int = 8080, *, verbose: bool = False,
        cache_frames: int = 6, hooks: tuple = (), tokens: tuple[str, ...] = (), allow_origins: tuple[str, ...] = (),
        compress: str = "remote",
    ) -> None:
        named, bare = parse_token_args(tokens)  # a bad --token is refused before anything opens
        self.data = data
        self.host = host
        self.histogram = data.histogram_image()
        self.has_scissor_mesh = scene_draw.SCISSOR_GLB.is_file()
        self.clients: dict[int, ReviewClient] = {}
        #: The prepared frames (an LRU cache with a prefetch thread).
        self.frames = FrameCache(self._read_frame, cache_frames, thread_name="review-prefetch")
        self.server = None
        try:
            self.server = make_server(host, port, verbose=verbose, hooks=hooks, compress=compress)
            self.guard = secure_server(self.server, host=host, allow_origins=allow_origins, tokens=named, token=bare)
            self.guard.check_default(data.reviewer)
        except BaseException:
            if self.server is not None:
                self.server.stop()
            self.frames.close()
            raise
        self.server.scene.set_up_direction((0.0, -1.0, 0.0))
        self.server.on_client_connect(self._on_connect)
        self.server.on_client_disconnect(self._on_disconnect)
        self.stopped = False

    @property
    def port(self) -> int:
        return int(self.server.get_port())

    def url(self, name: str | None = None) -> str:
        """What a browser on this machine opens (wildcard binds through loopback, IPv6
        bracketed), with ``?token=`` where one is needed (``name``: the token bound to it)."""
        return self.guard.url(name)

    def _on_connect(self, client: Any) -> None:
        name = self.guard.annotator_of(client, self.data.reviewer)
        if name is not None:  # None: gone before its token could be read
            self.clients[client.client_id] = ReviewClient(self, client, name)

    def _on_disconnect(self, client: Any) -> None:
        ui = self.clients.pop(client.client_id, None)
        if ui is not None:
            ui.close()

    def _read_frame(self, frame_id: str) -> Any:
        return self.data.store.load_frame(frame_id)

    def stop(self) -> None:
        """Stop serving. Accepted and corrected planes are already saved; a correction being
        dragged and not saved is dropped."""
        if self.stopped:
            return
        self.stopped = True
        for ui in list(self.clients.values()):
            ui.close()
        self.clients.clear()
        try:
            self.server.stop()
        finally:
            self.frames.close()


def serve_review(
    store_path: "str | Path",
    model_id: str,
    against: "Sequence[str] | None" = None,
    compare_models: Sequence[str] = (),
    *,
    reviewer: str = "reviewer",
    round: int = 1,
    host: str = DEFAULT_HOST,
    port: int = 8080,
    tokens: Sequence[str] = (),
    allow_origins: Sequence[str] = (),
) -> None:
    """Open the store, start the review app and serve until Ctrl+C or SIGTERM. ``tokens`` /
    ``allow_origins``: as ``annotator serve``'s ``--token`` / ``--allow-origin``."""
    from annotator.store import LabelStore

    if not Path(store_path).is_file():
        raise AnnotatorError(f"{store_path}: no such store file")
    with AppServer(host) as srv:  # stops the app (its edits are saved), then closes the store
        store = LabelStore(store_path)
        srv.add(store, stop=store.close)
        data = ReviewData(store, model_id, against or None, compare_models, reviewer=reviewer, round=round)
        app = srv.add(ReviewApp(data, host=host, port=port, tokens=tuple(tokens), allow_origins=tuple(allow_origins)))
        unbound = people(app.guard)[1]
        print(f"review: {data.primary.n} samples of model {model_id} against {data.against[0]}"
              + (f"; open {app.url()}" if unbound else "") + " (Ctrl+C to stop)", flush=True)
        srv.announce(app.guard, [Page(app.url, "review: {name}: open {url}")])  # one URL per name a token binds
        srv.serve(app.server)
