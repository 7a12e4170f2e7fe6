"""Every websocket message a browser sends to a viser app, checked before viser handles it
(:func:`~annotator.app.web.guard.secure_server` installs it). viser passes a 1-element
position on to other browsers, raises on strings where numbers belong and lets GUI updates set
any property; it also obeys a ``ShareUrlRequest`` (a public tunnel) from any client. Bad
messages are dropped with one log line (:class:`~annotator.app.web.security.RejectLog`); the
connection stays open."""

from __future__ import annotations

import gc
import math
from typing import Any, Callable, Iterable, Union, get_args, get_origin, get_type_hints



from annotator.app.web.security import RejectLog, _plain, _vector, valid_pose, valid_ray
from annotator.labeling.validate import MAX_COMMENT, BadMessage

__all__ = ["BLOCKED_MESSAGES", "MessageFilter", "UndecodableMessage", "filter_messages"]


# ---------------------------------------------------------------------------------------------
# Incoming websocket messages, before viser handles them
# ---------------------------------------------------------------------------------------------

#: Client messages the apps never want: a share request makes viser open a public tunnel to
#: share.viser.studio (any connected client could publish the labeler to the internet); the
#: apps have no upload buttons.
BLOCKED_MESSAGES = frozenset({"ShareUrlRequest", "ShareUrlDisconnect", "FileTransferStartUpload", "FileTransferPart"})
_MAX_ITEMS = 10_000
_MAX_STR = 10 * MAX_COMMENT


def _short_str(value: Any, what: str, cap: int = 1000) -> None:
    if not isinstance(value, str):
        raise BadMessage(f"{what}: expected text, got {type(value).__name__}")
    if len(value) > cap:
        raise BadMessage(f"{what}: {len(value)} characters, more than the {cap} allowed")


def _walk(value: Any, what: str, depth: int = 0) -> None:
    """Generic bounds on any field: finite numbers, strings and containers of sane size."""
    if depth > 6:
        raise BadMessage(f"{what}: nested too deep")
    if isinstance(value, float) and not math.isfinite(value):
        raise BadMessage(f"{what}: not finite ({value})")
    elif isinstance(value, str):
        if len(value) > _MAX_STR:
            raise BadMessage(f"{what}: {len(value)} characters, more than the {_MAX_STR} allowed")
    elif isinstance(value, (list, tuple)):
        if len(value) > _MAX_ITEMS:
            raise BadMessage(f"{what}: {len(value)} items, more than {_MAX_ITEMS}")
        for i, v in enumerate(value):
            _walk(v, f"{what}[{i}]", depth + 1)
    elif isinstance(value, dict):
        if len(value) > _MAX_ITEMS:
            raise BadMessage(f"{what}: {len(value)} items, more than {_MAX_ITEMS}")
        for k, v in value.items():
            if not isinstance(k, str):
                raise BadMessage(f"{what}: a key is {type(k).__name__}, not text")
            _walk(v, f"{what}.{k}", depth + 1)


def _screen_pos(value: Any, what: str) -> None:
    _vector(value, 2, what, limit=1e6)


def _check_transform_update(m: Any, _ctx: Any) -> None:
    _short_str(m.name, "name")
    _short_str(m.owner, "owner")
    p, q = valid_pose(m.position, m.wxyz)
    m.position, m.wxyz = tuple(float(v) for v in p), tuple(float(v) for v in q)


def _check_drag(m: Any, _ctx: Any) -> None:
    _short_str(m.name, "name")
    _short_str(m.owner, "owner")


def _check_node_drag(m: Any, _ctx: Any) -> None:
    """A drag of a scene node (the tool's handles): finite positions within MAX_COORD, screen
    positions of 2 finite numbers; the app computes the tool's pose from these."""
    _short_str(m.name, "name")
    _short_str(m.owner, "owner")
    _short_str(m.phase, "phase", 16)
    _short_str(m.button, "button", 16)
    if m.modifier is not None:
        _short_str(m.modifier, "modifier", 32)
    m.start_position = tuple(float(v) for v in _vector(m.start_position, 3, "start_position"))
    m.end_position = tuple(float(v) for v in _vector(m.end_position, 3, "end_position"))
    m.start_screen_pos = tuple(float(v) for v in _vector(m.start_screen_pos, 2, "start_screen_pos", limit=1e6))
    m.end_screen_pos = tuple(float(v) for v in _vector(m.end_screen_pos, 2, "end_screen_pos", limit=1e6))


def _check_pointer(m: Any, _ctx: Any) -> None:
    _short_str(m.event_type, "event_type", 32)
    if m.modifier is not None:
        _short_str(m.modifier, "modifier", 32)
    if m.ray_origin is None and m.ray_direction is None:
        pass
    else:
        o, d = valid_ray(m.ray_origin, m.ray_direction)
        m.ray_origin, m.ray_direction = tuple(float(v) for v in o), tuple(float(v) for v in d)
    if isinstance(m.screen_pos, (str, bytes)) or not isinstance(m.screen_pos, (list, tuple)) or len(m.screen_pos) > 16:
        raise BadMessage("screen_pos: expected up to 16 (x, y) pairs")
    for i, sp in enumerate(m.screen_pos):
        _screen_pos(sp, f"screen_pos[{i}]")


def _check_node_click(m: Any, _ctx: Any) -> None:
    _check_drag(m, _ctx)
    if m.instance_index is not None and (isinstance(m.instance_index, bool) or not isinstance(m.instance_index, int)):
        raise BadMessage(f"instance_index: expected an integer, got {type(m.instance_index).__name__}")
    if m.modifier is not None:
        _short_str(m.modifier, "modifier", 32)
    o, d = valid_ray(m.ray_origin, m.ray_direction)
    m.ray_origin, m.ray_direction = tuple(float(v) for v in o), tuple(float(v) for v in d)
    _screen_pos(m.screen_pos, "screen_pos")


def _check_camera(m: Any, _ctx: Any) -> None:
    _vector(m.wxyz, 4, "wxyz", limit=2.0)
    for f in ("position", "look_at", "up_direction"):
        _vector(getattr(m, f), 3, f, limit=1e6)
    for f in ("fov", "near", "far"):
        _vector([getattr(m, f)], 1, f, limit=1e9)
    for f in ("image_height", "image_width"):
        v = getattr(m, f)
        if isinstance(v, bool) or not isinstance(v, int) or not 0 <= v <= 100_000:
            raise BadMessage(f"{f}: expected an integer in [0, 100000]")


def _compatible(new: Any, old: Any, what: str) -> None:
    """``new`` has the type of the GUI value ``old`` (numbers interchangeable, not bools)."""
    if isinstance(old, bool):
        if not isinstance(new, bool):
            raise BadMessage(f"{what}: expected true/false, got {type(new).__name__}")
    elif isinstance(old, (int, float)):
        _vector([new], 1, what, limit=1e300)
    elif isinstance(old, str):
        if not isinstance(new, str):
            raise BadMessage(f"{what}: expected text, got {type(new).__name__}")
        if len(new) > MAX_COMMENT:
            raise BadMessage(f"{what}: {len(new)} characters, more than the {MAX_COMMENT} allowed")
    elif isinstance(old, tuple):
        if isinstance(new, (str, bytes)) or not isinstance(new, (list, tuple)):
            raise BadMessage(f"{what}: expected a list, got {type(new).__name__}")
        if old and len(new) != len(old):
            raise BadMessage(f"{what}: expected {len(old)} items, got {len(new)}")
        for i, v in enumerate(new):
            _compatible(v, old[0] if old else v, f"{what}[{i}]")


def _check_gui_update(m: Any, ctx: Any) -> None:
    _short_str(m.uuid, "uuid", 200)
    if not isinstance(m.updates, dict) or set(m.updates) != {"value"}:
        keys = sorted(map(str, m.updates)) if isinstance(m.updates, dict) else type(m.updates).__name__
        raise BadMessage(f"updates: a browser only sends {{'value': ...}}, got {keys}")
    handle = ctx.gui_handle(m.uuid)
    if handle is None:
        return  # viser ignores unknown uuids too
    state = handle._impl
    props = getattr(state, "props", None)
    if getattr(props, "disabled", False):
        raise BadMessage(f"value: the element {_plain(getattr(props, 'label', ''), 60)!r} is disabled")
    new = m.updates["value"]
    _compatible(new, state.value, "value")
    options = getattr(props, "options", None)
    if isinstance(options, tuple) and options and not isinstance(state.value, tuple) and new not in options:
        raise BadMessage(f"value: {_plain(new, 60)!r} is not one of the element's options")
    lo, hi = getattr(props, "min", None), getattr(props, "max", None)
    if isinstance(new, (int, float)) and not isinstance(new, bool):
        if (isinstance(lo, (int, float)) and new < lo) or (isinstance(hi, (int, float)) and new > hi):
            raise BadMessage(f"value: {new:g} is outside [{lo}, {hi}]")


def _check_uuid(m: Any, _ctx: Any) -> None:
    _short_str(m.uuid, "uuid", 200)


_MESSAGE_CHECKS: dict[str, Callable[[Any, Any], None]] = {
    "TransformControlsUpdateMessage": _check_transform_update,
    "TransformControlsDragStartMessage": _check_drag,
    "TransformControlsDragEndMessage": _check_drag,
    "SceneNodeDragMessage": _check_node_drag,
    "ScenePointerMessage": _check_pointer,
    "SceneNodeClickMessage": _check_node_click,
    "ViewerCameraMessage": _check_camera,
    "GuiUpdateMessage": _check_gui_update,
    "CommandTriggerMessage": _check_uuid,
    "GuiButtonHoldMessage": _check_uuid,
    "GuiFormSubmitMessage": _check_uuid,
    "GuiFormDirtyMessage": _check_uuid,
}


class UndecodableMessage:
    """Stands in for a websocket frame viser could not decode into a message (unknown type,
    missing field, a string where viser casts to float, ...), so it is dropped and logged
    instead of ending the connection with a traceback."""

    def __init__(self, reason: str) -> None:
        self.reason = reason


def _bool_for_number(value: Any, annotation: Any) -> bool:
    """Whether ``value`` holds a boolean where ``annotation`` wants a number (viser's decoder
    would turn ``true`` into 1.0 before any check could see it)."""
    if isinstance(value, bool):
        return annotation in (float, int) or (get_origin(annotation) is Union and bool not in get_args(annotation)
                                              and any(a in (float, int) for a in get_args(annotation)))
    if isinstance(value, (list, tuple)):
        if get_origin(annotation) is Union:
            return any(_bool_for_number(value, a) for a in get_args(annotation) if get_origin(a) is tuple)
        if get_origin(annotation) is tuple:
            args = get_args(annotation)
            if len(args) == 2 and args[1] is Ellipsis:
                args = (args[0],) * len(value)
            return any(_bool_for_number(v, a) for v, a in zip(value, args))
    return False


class _SafeDecoder:
    """What viser's consumer loop calls ``deserialize`` on, for one server."""

    def __init__(self, inner: Any) -> None:
        self.inner = inner
        self._hints: dict[type, dict[str, Any]] = {}

    def _booleans(self, raw: bytes) -> str | None:
        """The first field of ``raw`` that holds a boolean where a number belongs, else None."""
        import msgspec

        mapping = msgspec.msgpack.decode(raw)
        cls = self.inner._subclass_from_type_string().get(mapping.get("type")) if isinstance(mapping, dict) else None
        if cls is None:
            return None
        hints = self._hints.get(cls)
        if hints is None:
            hints = self._hints[cls] = get_type_hints(cls)
        return next((k for k, v in mapping.items() if k in hints and _bool_for_number(v, hints[k])), None)

    def deserialize(self, raw: bytes) -> Any:
        try:
            field = self._booleans(raw)
            if field is not None:
                return UndecodableMessage(f"{field}: a boolean where a number belongs")
            return self.inner.deserialize(raw)
        except Exception as exc:
            return UndecodableMessage(_plain(f"{type(exc).__name__}: {exc}", 200))


class MessageFilter:
    """Checks every message a client sends before viser (and so the app) sees it; a bad one is
    dropped, logged as one line, and the connection stays open. Made by :func:`filter_messages`.

    viser itself trusts what arrives: ``position=[0.1]`` becomes a (1,) array that it
    broadcasts to the other clients, a string where a number belongs raises inside viser's
    handlers (a traceback per message), a ``ShareUrlRequest`` opens a public tunnel."""

    def __init__(self, server: Any, log: RejectLog, blocked: Iterable[str] = BLOCKED_MESSAGES) -> None:
        self._server = server
        self.log = log
        self.blocked = frozenset(blocked)
        self.rejected = 0

    def gui_handle(self, uuid: str) -> Any:
        """The GUI input handle ``uuid`` (server-wide, else of any connected client)."""
        handle = self._server.gui._gui_input_handle_from_uuid.get(uuid)
        if handle is None:
            for client in list(self._server._connected_clients.values()):
                handle = client.gui._gui_input_handle_from_uuid.get(uuid)
                if handle is not None:
                    break
        return handle

    def check(self, message: Any) -> None:
        """Raise BadMessage if ``message`` (a decoded viser message) must not be handled;
        may replace fields by clean values (tuples of floats, a unit quaternion)."""
        if isinstance(message, UndecodableMessage):
            raise BadMessage(message.reason)
        name = type(message).__name__
        if name in self.blocked:
            raise BadMessage(f"{name} is not accepted by this server")
        fields = getattr(message, "__dataclass_fields__", None)
        if fields is not None:
            for f in fields:
                _walk(getattr(message, f, None), f)
        check = _MESSAGE_CHECKS.get(name)
        if check is not None:
            try:
                check(message, self)
            except BadMessage:
                raise
            except Exception as exc:  # a field of a type the check did not expect
                raise BadMessage(f"malformed ({type(exc).__name__})") from None

    def ok(self, client_id: Any, message: Any, log: bool) -> bool:
        try:
            self.check(message)
            return True
        except BadMessage as exc:
            if log:
                self.rejected += 1
                self.log.reject(client_id, type(message).__name__, exc)
            return False


def filter_messages(server: Any, log: RejectLog | None = None, blocked: Iterable[str] = BLOCKED_MESSAGES) -> MessageFilter:
    """Check every incoming message of a running ``viser.ViserServer`` before its handlers
    run (see :class:`MessageFilter`). :func:`secure_server` calls this; call it yourself only
    without ``secure_server``. Like it, call before any client connects."""
    ws = server._websock_server
    filt = MessageFilter(server, log or RejectLog(), blocked)
    # viser's connection handler decodes frames with the message class it closed over; give
    # it one whose failures become UndecodableMessage (only for this server).
    handler = _websockets_server_of(server).handler
    names = handler.__code__.co_freevars
    if "message_class" not in names:
        raise RuntimeError("annotator: cannot install the message filter in this viser (no message_class)")
    cell = handler.__closure__[names.index("message_class")]
    if not isinstance(cell.cell_contents, _SafeDecoder):
        cell.cell_contents = _SafeDecoder(cell.cell_contents)
    server_level = ws._handle_incoming_message

    async def checked_server(client_id: Any, message: Any) -> None:
        if filt.ok(client_id, message, log=True):
            await server_level(client_id, message)

    ws._handle_incoming_message = checked_server

    def wrap_connection(conn: Any) -> None:
        # Runs before the connection's first message is read (viser awaits connect
        # callbacks before it starts the consumer).
        client_level = conn._handle_incoming_message

        async def checked_client(client_id: Any, message: Any) -> None:
            if filt.ok(client_id, message, log=False):  # logged once, by the server level
                await client_level(client_id, message)

        conn._handle_incoming_message = checked_client

    ws.on_client_connect(wrap_connection)
    return filt


def _websockets_server_of(server: Any) -> Any:
    """The ``websockets.asyncio.server.Server`` running inside a ``viser.ViserServer``.

    viser builds it in a local variable of its server thread and keeps no reference, so find
    the one Server object whose connection handler is a closure over this viser server's
    ``WebsockServer``. Raises RuntimeError if there is not exactly one (viser changed): better
    no server than an unguarded one."""
    import websockets.asyncio.server as wss

    infra = server._websock_server
    found = []
    for obj in gc.get_objects():
        if type(obj) is wss.Server:
            handler = getattr(obj, "handler", None)
            cells = getattr(handler, "__closure__", None) or ()
            if any(_cell(c) is infra for c in cells):
                found.append(obj)
    if len(found) != 1:
        raise RuntimeError(
            f"annotator: cannot install the Origin/token check in this viser "
            f"(found {len(found)} websocket servers for it); refusing to serve unprotected"
        )
    return found[0]


def _cell(c: Any) -> Any:
    try:
        return c.cell_contents
    except ValueError:  # empty cell
        return None
