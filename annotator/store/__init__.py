"""The HDF5 label store: frames, ROIs, demonstrations, references and predictions.

Durable (every add is fsynced before it returns and survives kill -9), safe for several
processes (an flock per write transaction) and threads, versioned (schema attribute), and
checked (every HDF5 file carries a checksum verified before it is parsed; a damaged store is
refused with the recovery command, ``recover_store``). The on-disk layout is documented in
docs/store.md.
"""

from annotator.store.engine import DEFAULT_CHECKPOINT_EVERY
from annotator.store.label_store import LabelStore
from annotator.store.layout import SCHEMA_VERSION
from annotator.store.records import STATUSES, Demonstration, FrameInfo, Prediction, PredictionIn, Reference, Roi
from annotator.store.recover import RecoveryReport, recover_store

__all__ = [
    "DEFAULT_CHECKPOINT_EVERY",
    "SCHEMA_VERSION",
    "STATUSES",
    "Demonstration",
    "FrameInfo",
    "LabelStore",
    "Prediction",
    "PredictionIn",
    "RecoveryReport",
    "Reference",
    "Roi",
    "recover_store",
]
