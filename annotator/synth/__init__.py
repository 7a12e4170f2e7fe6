"""Synthetic Kinect V2 pig-head scenes with known cutting planes (the project's own full frames).

- :func:`generate_scene` (seed, :class:`SceneConfig`) -> two :class:`SynthView` (cameras
  "left" and "right"), each an organized 424x512 Kinect V2 :class:`~annotator.clouds.Frame` in
  its camera frame (metres, x right, y down, z forward) with the visible ears' ground truth
  (:class:`SynthEar`: ROI centre, reference :class:`~annotator.geometry.CuttingPlane`).
- :func:`write_dataset` / :func:`write_splits`: scenes into a label store, with simulated
  annotators (:class:`SimAnnotator`); :func:`write_preset`: one of the named presets
  (``sample``, ``paper``, ``none``: their plans, seeds and annotators live in ``dataset``).

Modules: ``shapes`` (surface primitives), ``head`` (the procedural head, ears and their
anatomical cut), ``kinect`` (z-buffer renderer and time-of-flight noise), ``generator`` (cameras,
placement, ground truth), ``annotators``, ``dataset``. See docs/synthetic.md.
"""

from annotator.synth.annotators import DEFAULT_ANGLE_SIGMA_DEG, DEFAULT_POSITION_SIGMA_M, SimAnnotator
from annotator.synth.dataset import (PRESET_SEED, PRESETS, DatasetSummary, SplitPlan, preset_annotators, preset_plans,
                                     write_dataset, write_preset, write_splits)
from annotator.synth.kinect import NO_NOISE, KinectNoise
from annotator.synth.generator import CAMERAS, SceneConfig, SynthEar, SynthView, generate_scene

__all__ = [
    "CAMERAS",
    "DEFAULT_ANGLE_SIGMA_DEG",
    "DEFAULT_POSITION_SIGMA_M",
    "NO_NOISE",
    "PRESET_SEED",
    "PRESETS",
    "DatasetSummary",
    "KinectNoise",
    "SceneConfig",
    "SimAnnotator",
    "SplitPlan",
    "SynthEar",
    "SynthView",
    "generate_scene",
    "preset_annotators",
    "preset_plans",
    "write_dataset",
    "write_preset",
    "write_splits",
]
