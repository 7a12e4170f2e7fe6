"""The network's shape as plain data, torch-free: :class:`NetConfig` and the recommended network.

:class:`NetConfig`'s field defaults are the paper's network (Fig. 11), which is also what a
checkpoint written before a field existed was trained with (:meth:`NetConfig.from_dict`).
:meth:`NetConfig.recipe` is the recommended network (docs/model.md), the one
``annotator train`` and :class:`annotator.model.train.TrainConfig` build by default. The
network itself is :mod:`annotator.model.network` (torch).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace

from annotator.model.crop import DEFAULT_RADIUS_M

__all__ = ["ARCHS", "P0_HEADS", "NetConfig"]

ARCHS = ("full", "early", "late")
P0_HEADS = ("fc", "vote")


@dataclass
class NetConfig:
    """Network shape. ``mlp``: per-point layer widths; ``fc``: fully connected widths;
    ``scale``: the input scale in metres (a run sets it to its training set's crop radius);
    ``members``: networks of this shape in an ensemble, each trained as a run of its own seed,
    their predictions averaged (:class:`annotator.model.network.PlaneNet`); ``p0_draws``: at
    inference, P0 is the mean over this many random samples of the crop (the normal comes from
    the first; an inference setting, the training does not depend on it)."""

    arch: str = "full"
    mlp: tuple[int, ...] = (64, 64, 64, 128, 1024)
    fc: tuple[int, ...] = (512, 256)
    dropout: float = 0.3
    scale: float = DEFAULT_RADIUS_M
    p0_head: str = "fc"
    mirror_mean: bool = False
    members: int = 1
    p0_draws: int = 1

    def __post_init__(self) -> None:
        if self.arch not in ARCHS:
            raise ValueError(f"unknown arch {self.arch!r}; choose one of {', '.join(ARCHS)}")
        if self.p0_head not in P0_HEADS:
            raise ValueError(f"unknown p0_head {self.p0_head!r}; choose one of {', '.join(P0_HEADS)}")
        if not 0.0 <= self.dropout < 1.0:
            raise ValueError(f"dropout {self.dropout} is not in [0, 1)")
        if int(self.members) < 1:
            raise ValueError(f"members {self.members} is not a positive number of networks")
        self.members = int(self.members)
        if int(self.p0_draws) < 1:
            raise ValueError(f"p0_draws {self.p0_draws} is not a positive number of samples")
        self.p0_draws = int(self.p0_draws)
        self.mlp = tuple(int(w) for w in self.mlp)
        self.fc = tuple(int(w) for w in self.fc)
        if not self.mlp or not self.fc or min(self.mlp + self.fc) < 1:
            raise ValueError("mlp and fc need at least one positive width each")

    @classmethod
    def recipe(cls, **changes) -> "NetConfig":
        """The recommended network (docs/model.md), with ``changes`` (field=value) applied: the
        paper's layers and FC 512-256, but a last point layer of 256 (1024 is 0.2 mm / 0.2° more
        accurate on the real ears, 3.6x slower), the vote P0 head (21-43 % lower position error),
        the mirror mean and P0 from two samples of the crop."""
        return cls(**{"mlp": (64, 64, 64, 128, 256), "fc": (512, 256), "p0_head": "vote", "mirror_mean": True,
                      "p0_draws": 2, **changes})

    def with_width(self, width: int) -> "NetConfig":
        """This config with a last point layer ``width`` channels wide (``--width``)."""
        return replace(self, mlp=self.mlp[:-1] + (int(width),))

    def as_dict(self) -> dict:
        d = asdict(self)
        d["mlp"], d["fc"] = list(self.mlp), list(self.fc)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> "NetConfig":
        """The inverse of :meth:`as_dict` (keys a checkpoint lacks take their defaults)."""
        return cls(**{k: (tuple(v) if isinstance(v, list) else v) for k, v in d.items()})
