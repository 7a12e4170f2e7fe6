"""The HDF5 label store: frames, ROIs, demonstrations, references and predictions.

Durable (every add is fsynced before it returns and survives kill -9), safe for several
processes (an flock per write transaction) and threads, versioned (schema attribute), and
checked (every HDF5 file carries a checksum verified before it is parsed; a damaged store is
refused with the recovery command, ``recover_store``). The on-disk layout is documented in
docs/store.md.

Modules: ``engine`` (durability: journal replay, write transactions, checkpoints) under
``label_store`` (the record API, ``LabelStore``), with ``records``, ``state``, ``layout``,
``journal``, ``lock``, ``integrity`` and ``migrate`` beneath them; getting labels in and out:
``cloud_import``, ``plane_rows``, ``selection``, ``row_export``, ``paper_export``; ``merge``,
``recover``; and the vocabularies: ``provenance`` (where a label came from) and ``status``. The everyday names of each are re-exported here.
"""

from annotator.store.cloud_import import ImportReport, import_clouds
from annotator.store.engine import DEFAULT_CHECKPOINT_EVERY
from annotator.store.label_store import LabelStore
from annotator.store.layout import SCHEMA_VERSION
from annotator.store.paper_export import export_paper
from annotator.store.plane_rows import import_planes
from annotator.store.records import Demonstration, FrameInfo, Prediction, PredictionIn, Reference, Roi
from annotator.store.recover import RecoveryReport, recover_store
from annotator.store.row_export import label_rows, write_rows
from annotator.store.selection import LabelConflictError, Selection, select_labels
from annotator.store.status import STATUSES, Status

__all__ = [
    "DEFAULT_CHECKPOINT_EVERY",
    "SCHEMA_VERSION",
    "STATUSES",
    "Demonstration",
    "FrameInfo",
    "ImportReport",
    "LabelConflictError",
    "LabelStore",
    "Prediction",
    "PredictionIn",
    "RecoveryReport",
    "Reference",
    "Roi",
    "Selection",
    "Status",
    "export_paper",
    "import_clouds",
    "import_planes",
    "label_rows",
    "recover_store",
    "select_labels",
    "write_rows",
]
