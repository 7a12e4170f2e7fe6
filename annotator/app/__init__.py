"""The web app: labeling (``labeling``), review (``review``) and the scene drawing they share
(``scene``). Import the submodules directly; this package imports nothing heavy."""
