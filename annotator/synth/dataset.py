"""Write synthetic scenes into a label store: frames, ROIs, reference planes, simulated demonstrations.

Each animal (scene) gives two frames, one per camera, added with ``group`` = the animal id so
that splits stay leakage-free. Per visible ear: an ROI at the ear's visible centroid (like a
detector's output), the anatomical reference plane (``add_reference``), and one demonstration
per simulated annotator (``add_demonstration`` with provenance ``synthetic``).

Presets (see datasets/README.md), each a set of split plans (:func:`preset_plans`), a default
dataset seed and default simulated annotators (:data:`PRESET_SEED`, :func:`preset_annotators`);
:func:`write_preset` writes one (what ``annotator synth --preset`` does):

- ``sample``: the bundled ``datasets/sample/sample.h5``: 12 animals = 24 frames (8 train, 2 val
  from the shifted viewpoint distribution, 2 test), seed 7, with a simulated annotator's two
  blind rounds (sim-expert rounds 1 and 2).
- ``paper``: the paper's Table 1 split sizes in ear samples (train 1632 / val 393 / test 220),
  the val split drawn from the shifted (movable-tripod) viewpoint distribution; seed 1, one
  simulated annotator (sim-expert round 1).
- ``none``: ``n_animals`` scenes (default 12) in one split; seed 0, no simulated annotator.
"""

from __future__ import annotations

import shutil
import time
from dataclasses import dataclass, field
from pathlib import Path

from annotator.errors import AnnotatorError
from annotator.store.provenance import SYNTHETIC
from annotator.synth.annotators import SimAnnotator
from annotator.synth.generator import SceneConfig, generate_scene

__all__ = ["SplitPlan", "DatasetSummary", "write_dataset", "write_preset", "write_splits", "preset_annotators",
           "preset_plans", "PRESETS", "PRESET_SEED", "DEFAULT_N_ANIMALS", "scene_seed", "remove_store"]

#: Scenes per dataset seed: animal i of dataset seed S is scene seed S * SEED_STRIDE + i.
SEED_STRIDE = 100_000
#: Per preset: the dataset seed it is written with unless told otherwise.
PRESET_SEED = {"sample": 7, "paper": 1, "none": 0}
PRESETS = tuple(PRESET_SEED)
#: Per preset: its simulated annotators ((name, round), each with the default noise).
_PRESET_ANNOTATORS = {"sample": (("sim-expert", 1), ("sim-expert", 2)), "paper": (("sim-expert", 1),), "none": ()}
#: Animals of the ``none`` preset unless told otherwise.
DEFAULT_N_ANIMALS = 12


@dataclass(frozen=True)
class SplitPlan:
    """One split: ``n_animals`` scenes, or as many as it takes to reach ``n_ears`` ear samples
    (ROIs) exactly (the last animal's surplus ears get no ROI), drawn with ``config``."""

    split: str
    config: SceneConfig = field(default_factory=SceneConfig)
    n_animals: int | None = None
    n_ears: int | None = None

    def __post_init__(self) -> None:
        if (self.n_animals is None) == (self.n_ears is None):
            raise ValueError("a split plan needs exactly one of n_animals and n_ears")


@dataclass
class DatasetSummary:
    """What a write added: counts overall and per split, the time it took (s), the store's size (bytes)."""

    path: str
    seed: int
    n_animals: int = 0
    n_frames: int = 0
    n_rois: int = 0
    n_references: int = 0
    n_demonstrations: int = 0
    n_partial: int = 0
    per_split: dict[str, dict[str, int]] = field(default_factory=dict)
    seconds: float = 0.0
    size_bytes: int = 0

    def as_dict(self) -> dict:
        return dict(self.__dict__)

    def __str__(self) -> str:
        splits = ", ".join(f"{k or '(none)'}: {v['frames']} frames / {v['rois']} ears" for k, v in self.per_split.items())
        return (f"{self.path}: {self.n_animals} animals, {self.n_frames} frames, {self.n_rois} ROIs, "
                f"{self.n_references} references, {self.n_demonstrations} demonstrations [{splits}]"
                f"{f', {self.n_partial} partly visible ears (ROIs without a reference)' if self.n_partial else ''} "
                f"in {self.seconds:.1f} s, {self.size_bytes / 1e6:.1f} MB")


def scene_seed(seed: int, index: int) -> int:
    """Scene seed of animal ``index`` of dataset ``seed``."""
    if not 0 <= index < SEED_STRIDE:
        raise ValueError(f"animal index {index} outside 0..{SEED_STRIDE - 1}")
    return int(seed) * SEED_STRIDE + int(index)


def preset_plans(preset: str, n_animals: int | None = None, split: str = "",
                 partial_min_pixels: int = 0) -> list[SplitPlan]:
    """The split plans of a preset ("none": one split ``split`` of ``n_animals``, default
    :data:`DEFAULT_N_ANIMALS`); ``partial_min_pixels``: see :class:`annotator.synth.generator.SceneConfig`."""
    base = SceneConfig(partial_min_pixels=int(partial_min_pixels))
    if preset == "sample":
        return [SplitPlan("train", base, n_animals=8), SplitPlan("val", base.shifted(), n_animals=2),
                SplitPlan("test", base, n_animals=2)]
    if preset == "paper":
        return [SplitPlan("train", base, n_ears=1632), SplitPlan("val", base.shifted(), n_ears=393),
                SplitPlan("test", base, n_ears=220)]
    if preset == "none":
        return [SplitPlan(split, base, n_animals=DEFAULT_N_ANIMALS if n_animals is None else n_animals)]
    raise ValueError(f"unknown preset {preset!r}; choose one of {', '.join(PRESETS)}")


def preset_annotators(preset: str) -> list[SimAnnotator]:
    """The simulated annotators a preset is written with unless told otherwise."""
    if preset not in _PRESET_ANNOTATORS:
        raise ValueError(f"unknown preset {preset!r}; choose one of {', '.join(PRESETS)}")
    return [SimAnnotator(name, rnd) for name, rnd in _PRESET_ANNOTATORS[preset]]


def _store_files(path: Path) -> list[Path]:
    from annotator.store.layout import StorePaths

    p = StorePaths(path)
    return [q for q in (p.label, p.journal, p.frames, p.tmp) if q.exists()]


def remove_store(path: str | Path) -> None:
    """Delete the store at ``path`` (label file, journal, frame clouds). Used by ``--overwrite``."""
    from annotator.store.layout import StorePaths

    p = StorePaths(path)
    for q in (p.label, p.journal, p.tmp, p.lock):
        q.unlink(missing_ok=True)
    if p.frames.is_dir():
        shutil.rmtree(p.frames)


def _store_size(path: Path) -> int:
    total = 0
    for q in _store_files(path):
        if q.is_dir():
            total += sum(f.stat().st_size for f in q.rglob("*") if f.is_file())
        else:
            total += q.stat().st_size
    return total


def write_splits(store_path: str | Path, plans: list[SplitPlan], seed: int, *,
                 annotators: tuple[SimAnnotator, ...] | list[SimAnnotator] = (), progress: bool = True,
                 overwrite: bool = False) -> DatasetSummary:
    """Generate the ``plans`` (in order, animals numbered on across splits) into a new store.

    Refuses (AnnotatorError) to write into an existing store unless ``overwrite``, which
    deletes it first. Deterministic: the same plans, seed and annotators give the same frames,
    ROIs, references and demonstration planes.
    """
    from tqdm import tqdm

    from annotator.store import LabelStore

    path = Path(store_path)
    if not path.parent.is_dir():
        raise AnnotatorError(f"{path}: directory {path.parent} does not exist")
    if _store_files(path):
        if not overwrite:
            raise AnnotatorError(f"{path}: a store already exists there; pass --overwrite to replace it")
        remove_store(path)
    names = [(a.name, a.round) for a in annotators]
    if len(set(names)) != len(names):
        raise AnnotatorError(f"simulated annotators repeat a (name, round): {names}")
    t0 = time.perf_counter()
    summary = DatasetSummary(path=str(path), seed=int(seed))
    rngs = [a.rng(seed) for a in annotators]
    index = 0
    with LabelStore(path) as store:
        for plan in plans:
            counts = summary.per_split.setdefault(plan.split, {"animals": 0, "frames": 0, "rois": 0})
            total = plan.n_animals if plan.n_animals is not None else plan.n_ears
            unit = "animal" if plan.n_animals is not None else "ear"
            bar = tqdm(total=total, unit=unit, desc=f"synth {plan.split or 'scenes'}", disable=not progress, leave=False)
            while True:
                if plan.n_animals is not None and counts["animals"] >= plan.n_animals:
                    break
                if plan.n_ears is not None and counts["rois"] >= plan.n_ears:
                    break
                views = generate_scene(scene_seed(seed, index), plan.config)
                index += 1
                added = 0
                with store.batch():
                    for view in views:
                        fid = f"{view.group}_{view.frame.camera_id}"
                        store.add_frame(view.frame, frame_id=fid, group=view.group, split=plan.split)
                        counts["frames"] += 1
                        for ear in view.ears:
                            if plan.n_ears is not None and counts["rois"] >= plan.n_ears:
                                break
                            store.add_roi(fid, ear.roi_id, center=tuple(float(c) for c in ear.center))
                            store.add_reference(fid, ear.roi_id, ear.reference)
                            for ann, rng in zip(annotators, rngs):
                                demo = ann.demonstrate(ear.reference, rng)
                                store.add_demonstration(fid, ear.roi_id, demo.p0, demo.nz, annotator=ann.name,
                                                        round=ann.round, provenance=SYNTHETIC)
                                summary.n_demonstrations += 1
                            counts["rois"] += 1
                            added += 1
                        for ear in view.partial:  # an ROI without a reference: neither ear nor background
                            store.add_roi(fid, ear.roi_id, center=tuple(float(c) for c in ear.center))
                            summary.n_partial += 1
                counts["animals"] += 1
                bar.update(1 if plan.n_animals is not None else added)
            bar.close()
            summary.n_animals += counts["animals"]
            summary.n_frames += counts["frames"]
            summary.n_rois += counts["rois"]
    summary.n_references = summary.n_rois
    summary.seconds = time.perf_counter() - t0
    summary.size_bytes = _store_size(path)
    return summary


def write_dataset(store_path: str | Path, n_animals: int, seed: int, *, config: SceneConfig = SceneConfig(),
                  split: str = "", annotators: tuple[SimAnnotator, ...] | list[SimAnnotator] = (),
                  progress: bool = True, overwrite: bool = False) -> DatasetSummary:
    """``n_animals`` scenes (2 frames each) drawn with ``config`` into a new store at
    ``store_path``, all in ``split``; see :func:`write_splits`."""
    if int(n_animals) < 1:
        raise AnnotatorError(f"n_animals must be >= 1, got {n_animals}")
    return write_splits(store_path, [SplitPlan(split, config, n_animals=int(n_animals))], seed,
                        annotators=annotators, progress=progress, overwrite=overwrite)


def write_preset(store_path: str | Path, preset: str, *, seed: int | None = None,
                 annotators: tuple[SimAnnotator, ...] | list[SimAnnotator] | None = None,
                 n_animals: int | None = None, split: str = "", partial_min_pixels: int = 0,
                 progress: bool = True, overwrite: bool = False) -> DatasetSummary:
    """Write a preset (:func:`preset_plans`) into a new store at ``store_path``: with its seed
    (:data:`PRESET_SEED`) and simulated annotators (:func:`preset_annotators`) unless ``seed`` /
    ``annotators`` are given; see :func:`write_splits`."""
    plans = preset_plans(preset, n_animals, split, partial_min_pixels)
    sims = preset_annotators(preset) if annotators is None else annotators
    return write_splits(store_path, plans, PRESET_SEED[preset] if seed is None else seed, annotators=sims,
                        progress=progress, overwrite=overwrite)
