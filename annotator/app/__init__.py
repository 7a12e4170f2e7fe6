"""The web app: labeling (``labeling``), review (``review``), and what they share: scene drawing
(``scene``) and the frame cache (``frames``). Import the submodules directly; this package imports nothing heavy."""
