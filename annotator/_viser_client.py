"""A headless client that speaks viser's websocket protocol, for tests and benchmarks (private:
support code, not part of the annotator API; it imports viser's private ``_messages``).

It connects like the browser does (subprotocol ``viser-v<version>``), sends the first
``ViewerCameraMessage`` that makes the server treat it as connected, decodes every message the
server sends (zstd-compressed msgpack plus raw binary buffers) and keeps them all in
``client.received`` (a list of plain dicts, binary arrays decoded as numpy) so a test can inspect
exactly what reached the "browser". It tracks GUI elements, commands and scene nodes by label /
name, and sends what a user's clicks and drags would: ``GuiUpdateMessage`` (buttons, inputs),
``CommandTriggerMessage`` (hotkeys), ``TransformControlsUpdateMessage`` (transform-control
drags), ``SceneNodeDragMessage`` (drags of a scene node), ``ScenePointerMessage`` (clicks).

    with ViserTestClient(port) as c:
        c.wait_for(lambda: c.gui_by_label("Save (Enter)"))
        c.drag_node("/tool/p0", (0.0, 0.0, 0.9), [(0.1, 0.0, 0.8)])
        c.click_button("Save (Enter)")
"""

from __future__ import annotations

import collections
import threading
import time
from pathlib import Path
from typing import Any, Callable

import msgspec
import numpy as np
import zstandard
from websockets.sync.client import connect

import viser
from viser import _messages as vm

__all__ = ["CHROMIUM", "CHROMIUM_ARGS", "ViserTestClient", "eventually", "view_box"]

#: The browser tests' real browser: Debian's chromium (never a downloaded one), run with the
#: flags DEVELOPERS.md prescribes.
CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--enable-unsafe-swiftshader", "--disable-gpu",
                 "--disable-background-networking", "--no-first-run"]


def dismiss_notices(page: Any, timeout_ms: float = 15_000) -> int:
    """Close every Mantine notification on a Playwright ``page`` (e.g. viser's "software WebGL"
    notice, which covers part of the view) and wait until they have left the page; returns how
    many. Clicked from the page's own script: a Playwright click waits for the toast to be stable
    and retries for its whole timeout when the toast animates away or closes itself meanwhile."""
    closed = int(page.evaluate(
        "() => { const b = [...document.querySelectorAll('.mantine-Notification-closeButton')];"
        " b.forEach(x => x.click()); return b.length; }"
    ))
    if closed:
        page.wait_for_function("() => !document.querySelector('.mantine-Notification-closeButton')", timeout=timeout_ms)
    return closed


def view_box(page: Any, timeout: float = 120.0) -> dict[str, float]:
    """The bounding box (CSS pixels) of the page's largest canvas, viser's 3D view, once it is
    laid out (polls: a shared machine can take long to lay out a fresh page)."""
    deadline = time.monotonic() + timeout
    while True:
        box = page.evaluate(
            "() => { let best = null; for (const c of document.querySelectorAll('canvas')) {"
            " const r = c.getBoundingClientRect(); if (!best || r.width * r.height > best.width * best.height)"
            " best = {x: r.x, y: r.y, width: r.width, height: r.height}; } return best; }")
        if box and box["width"] > 0 and box["height"] > 0:
            return box
        if time.monotonic() > deadline:
            raise AssertionError(f"the 3D view's canvas has no size after {timeout:g} s: {box}")
        time.sleep(0.1)


def eventually(pred: Callable[[], Any], timeout: float = 8.0, what: str = "condition", interval: float = 0.02) -> Any:
    """Poll ``pred`` until it returns something truthy (returned); AssertionError after ``timeout`` s."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = pred()
        if value:
            return value
        time.sleep(interval)
    raise AssertionError(f"timed out waiting for {what}")


def _decode_binary(value: Any, buffers: list[memoryview]) -> Any:
    if isinstance(value, dict):
        if "__binary_index" in value and "dtype" in value:
            return np.frombuffer(buffers[value["__binary_index"]], dtype=np.dtype(value["dtype"])).copy()
        return {k: _decode_binary(v, buffers) for k, v in value.items()}
    if isinstance(value, list):
        return [_decode_binary(v, buffers) for v in value]
    return value


def decode_frame(raw: bytes) -> list[dict[str, Any]]:
    """One websocket frame from the server -> its messages as dicts (see viser.infra._infra)."""
    inner_len = int.from_bytes(raw[0:8], "little")
    comp_len = int.from_bytes(raw[8:16], "little")
    inner = zstandard.ZstdDecompressor().decompress(raw[16 : 16 + comp_len], max_output_size=inner_len)
    payload = msgspec.msgpack.decode(inner)
    offset = 16 + comp_len
    offset += (-offset) % 8
    buffers: list[memoryview] = []
    view = memoryview(raw)
    for n in payload.get("binaryBufferLengths", ()):
        buffers.append(view[offset : offset + n])
        offset += n
        offset += (-offset) % 8
    return [_decode_binary(m, buffers) for m in payload["messages"]]


class ViserTestClient:
    """A websocket client of a running viser server at ``ws://host:port``."""

    def __init__(
        self, port: int, host: str = "127.0.0.1", *, keep_binary: bool = True, record: bool = True, token: str | None = None,
        compression: str | None = "deflate",
    ) -> None:
        """``keep_binary=False`` drops node props from ``received``; ``record=False`` keeps no
        message history at all (only the tracked GUI/scene state), for long benchmarks;
        ``token``: sent as ``?token=`` (a server on a network bind asks for one);
        ``compression``: "deflate" offers permessage-deflate as browsers do, None offers nothing.

        ``bytes_received`` counts the messages' bytes (decompressed); ``wire_bytes`` the bytes
        read from the TCP socket (frame headers and compressed payloads: what crossed the wire).
        ``deflate`` says whether the server accepted permessage-deflate."""
        self.url = f"ws://{host}:{port}" + (f"/?token={token}" if token else "")
        self.keep_binary = keep_binary
        self.record = record
        self.received: list[dict[str, Any]] = []
        self.gui: dict[str, dict[str, Any]] = {}  # uuid -> latest props/value
        self.commands: dict[str, dict[str, Any]] = {}  # uuid -> props
        self.nodes: dict[str, dict[str, Any]] = {}  # scene name -> creation message (+ updates)
        self.notifications: list[dict[str, Any]] = []
        self.bytes_received = 0
        self.type_counts: collections.Counter[str] = collections.Counter()
        self._cond = threading.Condition()
        self._ws = connect(self.url, subprotocols=[f"viser-v{viser.__version__}"], max_size=None, open_timeout=10,
                           compression=compression)
        self.deflate = any(e.name == "permessage-deflate" for e in self._ws.protocol.extensions)
        self.wire_bytes = 0
        feed = self._ws.protocol.receive_data

        def counted(data: bytes) -> None:  # every read off the socket goes through here
            self.wire_bytes += len(data)
            feed(data)

        self._ws.protocol.receive_data = counted  # type: ignore[method-assign]
        self._closed = False
        self._thread = threading.Thread(target=self._reader, daemon=True)
        self._thread.start()
        self.send(
            vm.ViewerCameraMessage(
                wxyz=(1.0, 0.0, 0.0, 0.0), position=(0.0, 0.0, 0.0), fov=1.0, near=0.01, far=100.0,
                image_height=720, image_width=1280, look_at=(0.0, 0.0, 1.0), up_direction=(0.0, -1.0, 0.0),
            )
        )

    # ---- receiving -----------------------------------------------------------------------
    def _reader(self) -> None:
        try:
            while True:
                raw = self._ws.recv()
                if isinstance(raw, str):
                    continue
                self.bytes_received += len(raw)
                msgs = decode_frame(raw)
                with self._cond:
                    for m in msgs:
                        self.type_counts[m.get("type", "")] += 1
                        self._track(m)
                        if not self.record:
                            continue
                        if not self.keep_binary:
                            m = {k: v for k, v in m.items() if k != "props"} | {"props": "<dropped>"}
                        self.received.append(m)
                    self._cond.notify_all()
        except Exception:
            with self._cond:
                self._closed = True
                self._cond.notify_all()

    def _track(self, m: dict[str, Any]) -> None:
        t = m.get("type", "")
        if t.startswith("Gui") and "uuid" in m and "props" in m:
            entry = dict(m.get("props") or {})
            entry["_type"] = t
            if "value" in m:
                entry["value"] = m["value"]
            self.gui[m["uuid"]] = entry
        elif t == "GuiUpdateMessage" and m.get("uuid") in self.gui:
            self.gui[m["uuid"]].update(m["updates"])
        elif t == "GuiRemoveMessage":
            self.gui.pop(m.get("uuid"), None)
        elif t == "RegisterCommandMessage":
            self.commands[m["uuid"]] = dict(m["props"])
        elif t == "RemoveCommandMessage":
            self.commands.pop(m.get("uuid"), None)
        elif t == "NotificationShowMessage":
            self.notifications.append(m)
        elif "name" in m and t == "RemoveSceneNodeMessage":
            self.nodes.pop(m["name"], None)
        elif "name" in m and "props" in m and t.endswith("Message"):
            self.nodes[m["name"]] = {"type": t, "props": m["props"], "owner": m.get("owner", ""), "seq": len(self.received)}
        elif t in ("SetPositionMessage", "SetOrientationMessage") and m.get("name") in self.nodes:
            key = "position" if t == "SetPositionMessage" else "wxyz"
            self.nodes[m["name"]][key] = tuple(m[key])
        elif t == "SceneNodeUpdateMessage" and m.get("name") in self.nodes:
            self.nodes[m["name"]]["props"].update(m["updates"])

    def wait_for(self, predicate: Callable[[], Any], timeout: float = 10.0, what: str = "condition") -> Any:
        """Wait until ``predicate()`` is truthy (re-checked as messages arrive); return its value."""
        deadline = time.monotonic() + timeout
        with self._cond:
            while True:
                value = predicate()
                if value:
                    return value
                left = deadline - time.monotonic()
                if left <= 0 or self._closed:
                    raise TimeoutError(f"timed out waiting for {what}")
                self._cond.wait(min(left, 0.1))

    def count(self, message_type: str) -> int:
        """How many messages of ``message_type`` (e.g. "PointCloudMessage") arrived so far."""
        with self._cond:
            return self.type_counts[message_type]

    def message_count(self) -> int:
        with self._cond:
            return len(self.received)

    def messages_since(self, start: int) -> list[dict[str, Any]]:
        with self._cond:
            return list(self.received[start:])

    # ---- lookups -------------------------------------------------------------------------
    def gui_by_label(self, label: str) -> str | None:
        """uuid of the GUI element labelled ``label`` (None if absent)."""
        with self._cond:
            for uuid, props in self.gui.items():
                if props.get("label") == label:
                    return uuid
        return None

    def gui_value(self, label: str) -> Any:
        uuid = self.gui_by_label(label)
        if uuid is None:
            raise KeyError(label)
        return self.gui[uuid].get("value")

    def markdown(self) -> list[str]:
        """Contents of every markdown element, in creation order."""
        with self._cond:
            return [p.get("_markdown", "") for p in self.gui.values() if p["_type"] == "GuiMarkdownMessage"]

    def command_by_label(self, label: str) -> str | None:
        with self._cond:
            for uuid, props in self.commands.items():
                if props.get("label") == label:
                    return uuid
        return None

    def node(self, name: str) -> dict[str, Any] | None:
        with self._cond:
            return self.nodes.get(name)

    def cloud_points(self, name: str) -> np.ndarray | None:
        """The positions (N,3) float64 m a point-cloud node ``name`` shows: its points (float16
        or float32, relative to the node) plus the node's position. None if there is none."""
        with self._cond:
            node = self.nodes.get(name)
            if node is None:
                return None
            pts = np.asarray(node["props"]["points"]).reshape(-1, 3).astype(np.float64)
            return pts + np.asarray(node.get("position", (0.0, 0.0, 0.0)), dtype=np.float64)

    # ---- sending -------------------------------------------------------------------------
    def send(self, message: Any) -> None:
        self._ws.send(msgspec.msgpack.encode(message.as_serializable_dict()))

    def click_button(self, label: str) -> None:
        uuid = self.wait_for(lambda: self.gui_by_label(label), what=f"button {label!r}")
        self.send(vm.GuiUpdateMessage(uuid, {"value": True}))

    def set_value(self, label: str, value: Any) -> None:
        uuid = self.wait_for(lambda: self.gui_by_label(label), what=f"input {label!r}")
        self.send(vm.GuiUpdateMessage(uuid, {"value": value}))
        with self._cond:
            self.gui[uuid]["value"] = value

    def hotkey(self, label: str) -> None:
        """Trigger the command ``label`` as its hotkey would."""
        uuid = self.wait_for(lambda: self.command_by_label(label), what=f"command {label!r}")
        self.send(vm.CommandTriggerMessage(uuid))

    def drag(self, name: str, position: tuple[float, float, float] | None = None, wxyz: tuple[float, float, float, float] | None = None, *, start_end: bool = True) -> None:
        """Drag the transform controls ``name`` to a local pose (unchanged parts keep the last
        pose this client knows), with drag start/end around it as the browser sends."""
        node = self.wait_for(lambda: self.node(name), what=f"node {name!r}")
        owner = node.get("owner", "")
        pos = tuple(float(v) for v in (position if position is not None else node.get("position", (0.0, 0.0, 0.0))))
        rot = tuple(float(v) for v in (wxyz if wxyz is not None else node.get("wxyz", (1.0, 0.0, 0.0, 0.0))))
        if start_end:
            self.send(vm.TransformControlsDragStartMessage(name=name, owner=owner))
        self.send(vm.TransformControlsUpdateMessage(name=name, wxyz=rot, position=pos, owner=owner))
        if start_end:
            self.send(vm.TransformControlsDragEndMessage(name=name, owner=owner))
        with self._cond:
            node["position"], node["wxyz"] = pos, rot

    def drag_node(self, name: str, start: tuple[float, float, float], ends: list, *, modifier: str | None = None) -> None:
        """Drag the scene node ``name`` as the browser reports it: grabbed at ``start`` (world
        m), the pointer then at each of ``ends`` in turn (points on the drag plane, world m),
        released at the last; start, update ... and end messages."""
        node = self.wait_for(lambda: self.node(name), what=f"node {name!r}")
        owner = node.get("owner", "")
        start = tuple(float(v) for v in start)
        points = [start] + [tuple(float(v) for v in e) for e in ends]
        for i, end in enumerate(points):
            phase = "start" if i == 0 else "end" if i == len(points) - 1 else "update"
            self.send(vm.SceneNodeDragMessage(
                phase=phase, name=name, instance_index=None, start_position=start, start_screen_pos=(0.5, 0.5),
                end_position=end, end_screen_pos=(0.5, 0.5), button="left", modifier=modifier, owner=owner,
            ))

    def move_tool(self, p0: Any, nz: Any = None, *, camera: tuple[Any, Any] | None = None, name: str = "/tool",
                  arrow_length: float = 0.08, steps: int = 24, start: tuple[Any, Any] | None = None) -> None:
        """Move the labeling tool ``name`` (annotator.app.editor.PlaneEditor) to (p0, nz) with
        its handles, as a browser with ``camera`` = (position, wxyz), the server's view of it,
        would: drag the P0 dot to p0, then the knob at the tip of nz, turning it to nz (``nz``
        None: only p0). The tool's current pose is ``start`` = (p0, nz), else read
        from its node; each drag waits until the node shows its result."""
        node = self.wait_for(lambda: (n := self.node(name)) and "position" in n and "wxyz" in n and n, what=f"tool {name!r}")
        cur_p = np.asarray(node["position"], dtype=np.float64)
        w, x, y, z = (float(v) for v in node["wxyz"])
        cur_n = np.array([2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)])
        if start is not None:
            cur_p, cur_n = (np.asarray(v, dtype=np.float64).reshape(3) for v in start)
        target_p = np.asarray(p0, dtype=np.float64).reshape(3)
        target_n = cur_n if nz is None else np.asarray(nz, dtype=np.float64).reshape(3)
        target_n = target_n / np.linalg.norm(target_n)
        if not np.array_equal(cur_p, target_p):
            self.drag_node(f"{name}/p0", tuple(cur_p), [tuple(target_p)])
            self.wait_for(lambda: np.array_equal(self.node(name)["position"], target_p), what="the tool at p0")
        if nz is None:
            return
        if camera is None:
            raise ValueError("aiming nz needs the camera the server knows for this client")
        w, x, y, z = (float(v) for v in camera[1])
        fwd = np.array([2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)])
        grab = target_p + arrow_length * cur_n
        if np.allclose(cur_n, target_n, atol=1e-15):
            return
        # The knob turns nz like a trackball (annotator.app.editor.aim): about an axis across
        # the view, by the travel over the arm. Of the axes that take cur_n to target_n, the one
        # across the view: perpendicular to fwd and to cur_n - target_n.
        axis = np.cross(fwd, cur_n - target_n)
        if np.linalg.norm(axis) < 1e-12:
            axis = np.cross(fwd, cur_n)
        axis /= np.linalg.norm(axis)
        u, v = cur_n - (cur_n @ axis) * axis, target_n - (target_n @ axis) * axis
        angle = float(np.arctan2(np.cross(u, v) @ axis, u @ v))
        travel = np.cross(fwd, axis) * angle * arrow_length  # drag x fwd = axis
        path = [tuple(grab + travel * (k / steps)) for k in range(1, steps + 1)]
        self.drag_node(f"{name}/aim", tuple(grab), path)

        def aimed() -> bool:
            w, x, y, z = (float(v) for v in self.node(name)["wxyz"])
            return bool(np.allclose([2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)], target_n, atol=1e-9))

        self.wait_for(aimed, what="the tool aimed at nz")

    def click_scene(self, ray_origin: tuple[float, float, float], ray_direction: tuple[float, float, float], modifier: str | None = None) -> None:
        """A click in the 3D view along a ray (what the browser sends for ``scene.on_click``)."""
        self.send(
            vm.ScenePointerMessage(
                event_type="click", ray_origin=tuple(map(float, ray_origin)), ray_direction=tuple(map(float, ray_direction)),
                screen_pos=((0.5, 0.5),), modifier=modifier,
            )
        )

    def close(self) -> None:
        try:
            self._ws.close()
        finally:
            self._thread.join(timeout=5)

    def __enter__(self) -> "ViserTestClient":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
