"""The desktop labeling app: a viser front end on :mod:`annotator.labeling.session`.

One :class:`LabelingApp` per process serves one store (a
:class:`~annotator.labeling.workspace.LabelingWorkspace`) to many browsers. Each browser gets a
:class:`DesktopClient`: its own :class:`~annotator.labeling.session.LabelingSession`, GUI, scene
nodes and ordered worker. The client only draws the session's state and turns browser events
into session calls; what is saved, and when, is the session's business.

Ordering: viser callbacks here are coroutines on viser's event loop, which queue their work on
the browser's single worker thread (:class:`~annotator.app.web.shell.ClientWorker`) in websocket
message order, so the pose that is saved is the last one the browser sent.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any, Callable

import numpy as np

from annotator.app import scene as scene_draw
from annotator.app.web.security import md_code, md_text
from annotator.app.camera import DesktopCamera
from annotator.app.editor import PlaneEditor
from annotator.app.frame_list import FrameList
from annotator.app.palette import PALETTE
from annotator.labeling.session import LabelingSession
from annotator.labeling.state import SessionState
from annotator.labeling.workspace import LabelingWorkspace
from annotator.app.web.hosts import DEFAULT_HOST
from annotator.app.web.shell import ClientWorker, make_server, on_event, on_value
from annotator.app.wording import desktop_text
from annotator.errors import AnnotatorError
from annotator.model.crop import DEFAULT_RADIUS_M
from annotator.model.detector import SAME_EAR_M
from annotator.store.status import DECIDED, Status

__all__ = ["HOTKEYS", "LabelingApp", "DesktopClient"]

#: (label, hotkey, modifier, description) of every command; listed in the GUI and the docs.
HOTKEYS: list[tuple[str, str, str | None, str]] = [
    ("Save", "enter", None, "save what you placed or moved on this frame (status ok)"),
    ("Save and next", "space", None, "save, then the frame's next unlabeled ROI, else the next unlabeled frame"),
    ("Next frame", "N", None, "next frame (autosaves)"),
    ("Previous frame", "B", None, "previous frame (autosaves)"),
    ("Next unlabeled", "U", None, "next frame with an ROI of the frame list's filter (default: unlabeled)"),
    ("Accept suggestion", "P", None, "save the model's suggested plane (blue) as it is"),
    ("Skip ROI", "K", None, "mark the selected ROI skip, with the comment"),
    ("Unsure", "I", None, "save the selected ROI as unsure, with the comment"),
    ("Undo", "Z", None, "undo your last edit or save on this frame"),
    ("Redo", "Y", None, "redo what Z undid"),
    ("Add ROI", "R", None, "the next click on the cloud adds an ROI (an ear) there"),
    ("Next ROI", "T", None, "select the next ROI of the frame"),
    ("Delete label", "delete", None, "delete the selected ROI's label (or the empty ROI)"),
    ("Toggle scissors", "H", None, "hide / show the scissor mesh (the plane, dot and arrow stay)"),
    ("Colour by depth", "C", None, "toggle RGB / depth colouring"),
    ("Sensor view", "1", None, "fit the cloud (or the ROI's crop sphere) from the sensor's side"),
    ("Left view", "2", None, "the selected ROI (or the cloud) from its left (-x) side"),
    ("Right view", "3", None, "the selected ROI (or the cloud) from its right (+x) side"),
    ("Orbit tool", "F", None, "close-up: orbit about the tool's P0"),
]

#: The other ROIs' saved planes on the frame: a person's demonstrations beside the one edited.
OTHER_LABEL = PALETTE["demonstrated"]
#: A detector's proposed ROIs (not in the store until accepted).
PROPOSAL = PALETTE["proposed"]


class LabelingApp:
    """Serve ``store_path`` for ``annotator`` in ``round`` on ``host:port`` (0 = a free port).

    ``app.port`` is the bound port; ``app.clients`` maps viser client ids to their
    :class:`DesktopClient`; ``app.stop()`` autosaves every browser's edits and closes the store.
    ``compress``: which browsers get a deflated websocket ("remote", "always", "never"; :mod:`annotator.app.web.shell`).
    """

    def __init__(
        self,
        store_path: str | Path,
        annotator: str,
        round: int = 1,
        *,
        host: str = DEFAULT_HOST,
        port: int = 8080,
        seed: int = 0,
        crop_radius_m: float = DEFAULT_RADIUS_M,
        cache_frames: int = 8,
        prefetch: bool = True,
        verbose: bool = False,
        hooks: tuple = (),
        tokens: tuple[str, ...] = (),
        allow_origins: tuple[str, ...] = (),
        suggestions: dict | None = None,
        order: str = "store",
        proposals: dict | None = None,
        compress: str = "remote",
    ) -> None:
        from annotator.app.web.guard import parse_token_args, secure_server

        if not annotator or not str(annotator).strip():
            raise AnnotatorError("--annotator must be a non-empty name")
        named, bare = parse_token_args(tokens)  # a bad --token is refused before anything opens
        self.workspace = LabelingWorkspace(
            store_path, round=round, seed=seed, crop_radius_m=crop_radius_m, cache_frames=cache_frames, prefetch=prefetch,
            suggestions=suggestions, order=order, proposals=proposals,
        )
        self.annotator = str(annotator).strip()
        self.clients: dict[int, DesktopClient] = {}
        try:
            LabelingSession(self.workspace, self.annotator)  # checks the name before serving
            self.server = make_server(host, port, verbose=verbose, hooks=hooks, compress=compress)
            #: The Origin / token gate (docs/security.md): foreign pages get no websocket, a
            #: network bind needs a token, a token bound to a name writes only under it.
            self.guard = secure_server(self.server, host=host, allow_origins=allow_origins, tokens=named, token=bare)
            self.guard.check_default(self.annotator)
            self.workspace.reserved_names = self.guard.bound_names  # no other browser may label under them
        except BaseException:
            if getattr(self, "server", None) is not None:
                self.server.stop()
            self.workspace.close()
            raise
        self.host = host
        self.port = self.server.get_port()
        self.server.scene.set_up_direction((0.0, -1.0, 0.0))
        self.server.on_client_connect(self._on_connect)
        self.server.on_client_disconnect(self._on_disconnect)
        self.stopped = False

    @property
    def round(self) -> int:
        return self.workspace.round

    @property
    def store_path(self) -> Path:
        return self.workspace.store_path

    def progress(self, annotator: str | None = None) -> tuple[int, int]:
        return self.workspace.progress(annotator or self.annotator)

    def _on_connect(self, client: Any) -> None:
        name = self.guard.annotator_of(client, self.annotator)
        if name is None:  # gone before its token could be read
            return
        bound = self.guard.who(self.guard.token_of(client)) is not None
        desk = DesktopClient(self, client, name, bound=bound)
        self.clients[client.client_id] = desk
        desk.start()

    def _on_disconnect(self, client: Any) -> None:
        """A browser went away: save its unsaved edits (as a frame switch would), then close."""
        desk = self.clients.pop(client.client_id, None)
        if desk is not None:
            desk.end()

    def url(self, name: str | None = None) -> str:
        """The URL to open (with ``?token=`` where one is needed; ``name``: a bound token's)."""
        return self.guard.url(name)

    def stop(self) -> None:
        """Autosave every browser's unsaved edits, then shut down and close the store."""
        if self.stopped:
            return
        self.stopped = True
        for desk in list(self.clients.values()):
            desk.end()
        self.clients.clear()
        try:
            self.server.stop()
        finally:
            self.workspace.close()

    def __enter__(self) -> "LabelingApp":
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()


class DesktopClient:
    """One browser: a session, its GUI and scene, and the worker that runs its events in order."""

    def __init__(self, app: LabelingApp, client: Any, annotator: str | None = None, *, bound: bool = False) -> None:
        self.app = app
        self.client = client
        self.worker = ClientWorker(client, f"annotator-client{client.client_id}")
        self.session: LabelingSession = LabelingSession(app.workspace, annotator or app.annotator, bound=bound)
        #: The browser's token binds its name: it cannot label as anyone else.
        self.bound = bound
        self.state: SessionState | None = None
        self.color_mode = "rgb"
        self.point_size: float | None = None  # None: follow each cloud's point spacing
        self.switch_ms: list[float] = []
        self.click_ms: list[float] = []
        self._drawn_frame: str | None = None
        self._cloud: Any = None
        self._others: list[Any] = []
        self._others_key: tuple | None = None
        self._sphere: Any = None
        self._sphere_key: tuple | None = None
        self._proposed: list[Any] = []  # a detector's proposed ROIs: orange 3 cm wire spheres
        self._proposed_key: tuple | None = None
        self._name_shown: str | None = self.session.annotator
        self.camera = DesktopCamera(client, lambda: self.state, dpr=app.guard.device_pixel_ratio(client))
        self._comment_for: tuple | None = None

    # ---- plumbing ---------------------------------------------------------------------------
    @property
    def annotator(self) -> str:
        return self.session.annotator

    def submit(self, fn: Callable[..., Any], *args: Any) -> Any:
        return self.worker.submit(fn, *args)

    def wait_idle(self, timeout: float = 10.0) -> None:
        self.worker.wait_idle(timeout)

    def notify(self, title: str, body: str, color: str = "blue") -> None:
        self.worker.notify(title, body, color)

    def end(self) -> None:
        """The browser went away or the server stops: autosave (queued GUI work is skipped)."""
        self.worker.end(self.session.close)

    def do(self, call: Callable[..., SessionState], *args: Any, place_tool: bool = True) -> SessionState:
        """Run a session call and draw the state it returns (on the worker). ``place_tool``
        False: the browser already shows the tool where the call put it (a drag)."""
        t0 = time.perf_counter()
        st = call(*args)
        switched = self.state is None or st.frame_id != self.state.frame_id or st.index != self.state.index
        self.draw(st, place_tool=place_tool)
        if switched:
            self.switch_ms.append((time.perf_counter() - t0) * 1000.0)
        return st

    def act(self, call: Callable[..., SessionState], *args: Any) -> Callable[[], SessionState]:
        return lambda: self.do(call, *args)

    # ---- setup -------------------------------------------------------------------------------
    def start(self) -> None:
        self._build_gui()
        cam = self.client.camera
        self.editor = PlaneEditor(
            self.client.scene, "/tool", on_move=self._on_move, disc_radius=0.05, atomic=self.client.atomic,
            camera=lambda: (cam.position, cam.wxyz),
        )
        scene = self.client.scene

        @scene.on_click()
        async def _(event: Any) -> None:
            if event.ray_origin is not None and event.ray_direction is not None:
                self.submit(self._clicked, np.asarray(event.ray_origin), np.asarray(event.ray_direction), time.perf_counter())

        @scene.on_click(modifier="shift")
        async def _(event: Any) -> None:
            if event.ray_origin is not None and event.ray_direction is not None:
                self.submit(self.camera.orbit_about_ray, np.asarray(event.ray_origin), np.asarray(event.ray_direction))

        self.submit(self.do, self.session.open, self.session.first_index())

    def _clicked(self, origin: np.ndarray, direction: np.ndarray, t_received: float) -> None:
        self.do(self.session.click, origin, direction)
        self.click_ms.append((time.perf_counter() - t_received) * 1000.0)  # message in -> tool pose queued

    def _on_move(self, p0: np.ndarray, nz: np.ndarray, phase: str) -> None:
        """A drag of the tool (called on viser's event loop, in message order)."""
        self.submit(self._moved, p0, nz, phase == "end")

    def _moved(self, p0: np.ndarray, nz: np.ndarray, end: bool) -> None:
        # Never place the tool back from here: the browser shows a newer pose than this one
        # whenever more drag events are queued behind it.
        self.do(lambda: self.session.move_tool(p0, nz, end=end), place_tool=False)

    def _button(self, label: str, action: Callable[[], Any], **kw: Any) -> Any:
        btn = self.client.gui.add_button(label, **kw)
        btn.on_click(on_event(self.worker, action))
        return btn

    def _build_gui(self) -> None:
        gui = self.client.gui
        s = self.session
        gui.configure_theme(control_width="large", dark_mode=False, show_share_button=False)
        self.md_status = gui.add_markdown("")
        self.md_message = gui.add_markdown("")
        self.md_progress = gui.add_markdown("")
        self.name_box = gui.add_text(
            "Annotator", initial_value=self.annotator, disabled=self.bound,
            hint="your token binds this name" if self.bound else "your name: labels are saved under it, and you see only yours",
        )
        if not self.bound:
            self._button("Label as this name", lambda: self.do(s.set_annotator, str(self.name_box.value)))
        with gui.add_folder("Frame"):
            self._button("Previous (B)", self.act(s.prev_frame))
            self._button("Next (N)", self.act(s.next_frame))
            self._button("Next unlabeled (U)", self.next_unlabeled)
            self.goto = gui.add_number("Go to #", initial_value=1, min=1, max=len(self.app.workspace.order), step=1)
            self.goto.on_update(lambda e: self.submit(self.do, s.open, int(e.target.value) - 1) if e.client_id is not None else None)
        self.frame_list = FrameList(self, gui)
        with gui.add_folder("ROI"):
            self.roi_dropdown = gui.add_dropdown("Selected ROI", options=("(none)",), initial_value="(none)")
            self.roi_dropdown.on_update(on_value(self.worker, lambda v: self.do(s.select_roi, str(v))))
            self._button("Add ROI (R), then click", self.act(s.arm_add_roi))
            self._button("Delete label (Del)", self.act(s.delete_label), color="red")
        with gui.add_folder("Label"):
            self.comment = gui.add_text("Comment", initial_value="", hint="Escape or Enter leaves the box; then K / I")
            self.comment.on_update(on_value(self.worker, lambda v: self.do(s.set_comment, str(v))))
            self._button("Save (Enter)", self.act(s.save), color="green")
            self._button("Save and next (Space)", self.act(s.save_and_next), color="green")
            if self.app.workspace.suggestions:
                self._button("Accept suggestion (P)", self.act(s.accept_suggestion), color="blue")
            self._button("Skip ROI (K)", lambda: self.mark(Status.SKIP))
            self._button("Unsure (I)", lambda: self.mark(Status.UNSURE))
            self._button("Undo (Z)", self.act(s.undo))
            self._button("Redo (Y)", self.act(s.redo))
        with gui.add_folder("View"):
            self.color_dropdown = gui.add_dropdown("Colour", options=("RGB", "Depth"), initial_value="RGB")
            self.color_dropdown.on_update(on_value(self.worker, lambda v: self.set_color_mode("depth" if v == "Depth" else "rgb")))
            self.size_slider = gui.add_slider("Point size (mm)", min=0.5, max=20.0, step=0.5, initial_value=2.5)
            self.size_slider.on_update(on_value(self.worker, lambda v: self.set_point_size(float(v) / 1000.0)))
            self.show_scissors = gui.add_checkbox("Scissor mesh (H)", initial_value=True)
            self.show_scissors.on_update(on_value(self.worker, lambda v: self.editor.show_mesh(bool(v))))
            self._button("Sensor view (1)", lambda: self.camera.preset("sensor"))
            self._button("Left view (2)", lambda: self.camera.preset("left"))
            self._button("Right view (3)", lambda: self.camera.preset("right"))
            self._button("Orbit about tool (F)", self.camera.orbit_about_tool)
            self.follow = gui.add_checkbox("Frame each new frame", initial_value=True, hint="on every frame switch, fit the view as key 1 does")
        if self.app.round == 1:
            from annotator.app.agreement import AgreementPanel

            self.agreement = AgreementPanel(self, gui)
        with gui.add_folder("Hotkeys", expand_by_default=False):
            rows = "\n".join(
                f"| {k.capitalize() if len(k) > 1 else k} | {label}: {desc} |" for label, k, m, desc in HOTKEYS
            )
            gui.add_markdown(
                "| Key | Action |\n|---|---|\n" + rows
                + "\n| Escape | leave a text box (back to the hotkeys) |"
                + "\n| Click | put the tool (P0) under the pointer, on the cloud it hit (also through the tool) |"
                + "\n| Shift+click | orbit about that point |"
                + "\n| Drag the amber dot | move P0 across the view; Shift+drag: nearer / farther |"
                + "\n| Drag the amber knob | aim nz (the tip of the arrow) |"
            )
        actions: dict[str, Callable[[], Any]] = {
            "Save": self.act(s.save), "Save and next": self.act(s.save_and_next), "Next frame": self.act(s.next_frame),
            "Previous frame": self.act(s.prev_frame), "Next unlabeled": self.next_unlabeled,
            "Accept suggestion": self.act(s.accept_suggestion), "Skip ROI": lambda: self.mark(Status.SKIP), "Unsure": lambda: self.mark(Status.UNSURE), "Undo": self.act(s.undo),
            "Redo": self.act(s.redo), "Add ROI": self.act(s.arm_add_roi), "Next ROI": self.act(s.next_roi),
            "Delete label": self.act(s.delete_label), "Toggle scissors": self.toggle_scissors,
            "Colour by depth": self.toggle_color, "Sensor view": lambda: self.camera.preset("sensor"),
            "Left view": lambda: self.camera.preset("left"), "Right view": lambda: self.camera.preset("right"),
            "Orbit tool": self.camera.orbit_about_tool,
        }
        self.commands = {}
        for label, key, modifier, desc in HOTKEYS:
            cmd = gui.add_command(label, description=desc, hotkey=key, modifier=modifier)
            cmd.on_trigger(on_event(self.worker, actions[label]))
            self.commands[label] = cmd

    # ---- actions that need the GUI's values ----------------------------------------------------
    def mark(self, status: str) -> SessionState:
        return self.do(self.session.mark, status, str(self.comment.value))

    def next_unlabeled(self) -> SessionState:
        return self.do(self.session.next_unlabeled, self.frame_list.seek_statuses())

    def toggle_scissors(self) -> None:
        show = not self.editor.mesh_shown
        self.editor.show_mesh(show)
        self.show_scissors.value = show

    # ---- drawing the session's state -------------------------------------------------------------
    def draw(self, st: SessionState, *, place_tool: bool = True) -> None:
        new_frame = st.frame_id != self._drawn_frame
        with self.client.atomic():
            if new_frame:
                self._draw_cloud(st)
            self._draw_rois(st)
            if st.tool_p0 is not None:
                if place_tool:
                    self.editor.place(st.tool_p0, st.tool_nz)
                self.editor.set_style(placed=st.tool_placed, suggested=st.suggestion is not None)
            self.editor.visible = st.tool_p0 is not None
            self._draw_panel(st)
        self.state = st
        if new_frame:
            self._drawn_frame = st.frame_id
            if self.follow.value:
                self.camera.preset("sensor")
        for m in st.messages:
            if m.level in ("warning", "error"):
                self.notify("Not done" if m.level == "warning" else "Error", desktop_text(m), color="orange" if m.level == "warning" else "red")
        self.frame_list.refresh()

    def _draw_cloud(self, st: SessionState) -> None:
        frame = st.frame
        size = self.point_size if self.point_size is not None else float(np.clip(frame.spacing, 0.0005, 0.02))
        if self.point_size is None:
            self.size_slider.value = round(size * 2000) / 2.0  # mm, on the slider's 0.5 mm steps
        if self._cloud is not None:
            self._cloud.remove()
        rel, origin = frame.display
        self._cloud = scene_draw.draw_cloud(
            self.client.scene, "/cloud", rel, frame.colors(self.color_mode), point_size=size, assume_finite=True, origin=origin
        )

    def _draw_rois(self, st: SessionState) -> None:
        scene = self.client.scene
        others = [r for r in st.rois if r.roi_id != st.selected and r.status in DECIDED and r.p0 is not None]
        key = (st.frame_id, tuple((r.roi_id, *r.p0.tolist(), *r.nz.tolist()) for r in others))
        if key != self._others_key:  # not on every drag update of the selected ROI
            self._others_key = key
            scene_draw.remove_nodes(self._others)
            self._others = []
            for r in others:
                nodes = scene_draw.draw_plane(scene, f"/labels/{r.roi_id}", r.p0, r.nz, color=OTHER_LABEL, radius=0.04, opacity=0.25)
                self._others += [nodes.dot, nodes.arrow, nodes.disc]
        key = (st.frame_id, tuple((r.roi_id, *r.center.tolist()) for r in st.rois if r.proposal is not None))
        if key != self._proposed_key:
            self._proposed_key = key
            scene_draw.remove_nodes(self._proposed)
            self._proposed = [scene_draw.draw_crop_sphere(scene, f"/proposals/{r.roi_id}", r.center, radius=SAME_EAR_M,
                                                          color=PROPOSAL) for r in st.rois if r.proposal is not None]
        key = None if st.crop_center is None else (st.frame_id, st.selected, st.crop_radius_m)
        if key != self._sphere_key:
            if self._sphere is not None:
                self._sphere.remove()
                self._sphere = None
            if st.crop_center is not None:
                self._sphere = scene_draw.draw_crop_sphere(scene, "/crop_sphere", st.crop_center, radius=st.crop_radius_m)
            self._sphere_key = key

    def _draw_panel(self, st: SessionState) -> None:
        marker = "**● unsaved changes**" if st.dirty else "✓ saved"
        parts = []
        for r in st.rois:
            status = f"proposed ({r.proposal.score:.2f})" if r.proposal is not None else r.status or Status.UNLABELED
            text = f"{md_text(r.roi_id)}: {status}{'*' if r.dirty else ''}"
            parts.append(f"**{text}**" if r.roi_id == st.selected else text)
        roi_txt = ", ".join(parts) or "none yet: click an ear to add one"
        if st.adding_roi:
            roi_txt += "\n\n**Click the cloud to place the new ROI**"
        sel = st.roi(st.selected) if st.selected else None
        if sel is not None and sel.proposal is not None:
            roi_txt += (f"\n\n**Proposed by {md_text(sel.proposal.model)}** (score {sel.proposal.score:.2f}, not saved): "
                        "P keeps it as an ROI, placing the tool labels it, Delete dismisses it.")
        if st.suggestion is not None:
            model, sm, sd = st.suggestion
            spread = "" if np.isnan(sm) else f" (spread {sm * 1000:.1f} mm, {sd:.1f}°)"
            roi_txt += f"\n\n**Suggested by {md_text(model)}**{spread}: P accepts it as it is; or move the tool."
        elif st.selected is not None and not st.tool_placed:
            roi_txt += "\n\nThe grey plane is a starting pose: click the ear or drag the amber dot or knob to place it."
        if st.outside_crop:
            roi_txt += f"\n\n⚠ P0 is outside the {st.crop_radius_m:.2f} m crop sphere the model sees."
        labeled = "labeled" if st.labeled else "not labeled"
        self.md_status.content = (
            f"### Frame {st.index + 1} / {st.n_frames}\n{md_code(st.frame_id)} · {labeled} · {marker}\n\nROIs: {roi_txt}"
        )
        self.md_message.content = "\n\n".join(f"{'⚠ ' if m.level != 'info' else ''}{md_text(desktop_text(m))}" for m in st.messages)
        self.md_progress.content = (
            f"**{st.done} of {st.total} labeled** · annotator {md_code(st.annotator)}, round {st.round}"
        )
        options = tuple(r.roi_id for r in st.rois) or ("(none)",)
        self.roi_dropdown.options = options
        self.roi_dropdown.value = st.selected if st.selected is not None else "(none)"
        self.goto.value = st.index + 1
        # Text boxes are written only when what they show changes owner (another ROI, another
        # name): a redraw must never overwrite what the labeler is typing.
        if st.annotator != self._name_shown:
            self.name_box.value = self._name_shown = st.annotator
        selected = st.roi(st.selected) if st.selected else None
        key = (st.frame_id, st.selected, None if selected is None else selected.status)
        if key != self._comment_for:
            self._comment_for = key
            comment = selected.comment if selected is not None else ""
            if self.comment.value != comment:
                self.comment.value = comment

    # ---- view ----------------------------------------------------------------------------------
    def set_color_mode(self, mode: str) -> None:
        if mode == self.color_mode:
            return
        self.color_mode = mode
        self.color_dropdown.value = "Depth" if mode == "depth" else "RGB"
        if self._cloud is not None and self.state is not None:
            self._cloud.colors = self.state.frame.colors(mode)

    def toggle_color(self) -> None:
        self.set_color_mode("rgb" if self.color_mode == "depth" else "depth")

    def set_point_size(self, size_m: float) -> None:
        if self.state is not None and self.point_size is None and abs(size_m - round(self.state.frame.spacing * 2000) / 2000.0) < 1e-9:
            return  # the slider echoing the automatic size
        self.point_size = float(size_m)
        if self._cloud is not None:
            self._cloud.point_size = self.point_size
