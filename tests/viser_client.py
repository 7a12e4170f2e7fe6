"""The tests' name for the websocket client that speaks viser's protocol; it lives in
annotator/_viser_client.py (one copy, shared with the benchmarks)."""

from annotator._viser_client import *  # noqa: F401,F403
from annotator._viser_client import CHROMIUM, CHROMIUM_ARGS, ViserTestClient, decode_frame, dismiss_notices, eventually, view_box  # noqa: F401
