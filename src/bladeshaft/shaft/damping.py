"""Rayleigh damping of the shaft itself: ``C_s = alpha M_s + beta K_s``.

``M_s`` and ``K_s`` are the shaft's own matrices (beam elements or the matrices of a
``shaft.npz``; for a single-station support its lumped inertia ``diag(m, m, Id, Id)`` and
4 x 4 stiffness), without bearings and disks. Two frames:

``"rotating"`` (the default: the shaft's material damping turns with the shaft)
    The damping force acts on the shaft's deformation rate seen in the rotating frame.
    For a shaft whose matrices commute with the pair rotation ``J`` (isotropic, as every
    beam shaft is) it enters the fixed frame as ``C_s x' - Omega C_s J x``: the classic
    circulatory term of internal damping, destabilizing forward whirl above a critical
    speed, and doing nothing in a synchronous forward whirl (a rotating shaft bent into a
    fixed shape).
``"stationary"``
    ``C_s x'`` in the fixed frame as it stands (the convention of ROSS's shaft-element
    ``alpha``, ``beta``).
"""

from __future__ import annotations

from dataclasses import dataclass

from .._validate import as_choice, as_float

__all__ = ["SHAFT_DAMPING_FRAMES", "RayleighDamping"]

SHAFT_DAMPING_FRAMES = ("rotating", "stationary")
"""Frames in which the shaft's Rayleigh damping acts (module docstring)."""


@dataclass(frozen=True)
class RayleighDamping:
    """Rayleigh damping of the shaft, ``alpha M_s + beta K_s`` (module docstring).

    Parameters
    ----------
    alpha_1_s : float
        Mass-proportional coefficient [1/s], >= 0.
    beta_s : float
        Stiffness-proportional coefficient [s], >= 0. A mode of the shaft alone at
        ``omega`` gets the damping ratio ``alpha / (2 omega) + beta omega / 2``.
    frame : {"rotating", "stationary"}
        Where the damping acts; ``"rotating"`` needs an isotropic shaft.
    """

    alpha_1_s: float = 0.0
    beta_s: float = 0.0
    frame: str = "rotating"

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        set_(self, "alpha_1_s", as_float(self.alpha_1_s, name="shaft.rayleigh_damping.alpha_1_s",
                                         nonnegative=True))
        set_(self, "beta_s", as_float(self.beta_s, name="shaft.rayleigh_damping.beta_s",
                                      nonnegative=True))
        as_choice(self.frame, name="shaft.rayleigh_damping.frame", choices=SHAFT_DAMPING_FRAMES)

    def matrix(self, mass, stiffness):
        """``alpha * mass + beta * stiffness``."""
        return self.alpha_1_s * mass + self.beta_s * stiffness
