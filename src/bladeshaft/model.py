"""The rotor model: bladed disks (:mod:`bladeshaft.disk`) on their shaft and supports.

Two forms, one :class:`Rotor`:

* **single station** (the seed paper's configuration): ``Rotor(disk, Shaft.cantilever(...))``,
  one bladed disk on a 4 x 4 support (:class:`Shaft`: cantilever, matrix or rigid). The hub
  coordinates ``u, v, phi_x, phi_y`` (:data:`HUB_DOFS`) come first, then the disk's
  mode-pair coordinates ``qc_1, qs_1, ...``.
* **whole rotor**: ``Rotor(shaft=BeamShaft(...), bearings=[Bearing(...)], disks=[
  MountedDisk(station, disk), RigidDisk(station, ...)])``, a shaft of stations
  (:mod:`bladeshaft.shaft`) on bearings, carrying any number of flexible and rigid disks.
  The coordinates are every station's ``u_s, v_s, phi_x_s, phi_y_s`` (station-major),
  then each flexible disk's pairs ``disk<i>.qc_1, disk<i>.qs_1, ...`` (``i`` its index in
  ``disks``); clamped stations are removed and massless coordinates condensed
  (:mod:`bladeshaft.assembly`).

SI units; fixed frame for the shaft. Each disk's frame has its ``z`` along ``+Z`` from its
station; see :mod:`bladeshaft.disk` for the disk frame and the pair order.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ._validate import as_array, as_choice, as_int, as_positive_float
from .disk import HUB_DOFS, BladedDisk, coordinate_names
from .errors import ModelError
from .shaft import BeamShaft, Bearing, MatrixShaft, RayleighDamping, RigidDisk
from .symmetry import pair_rotation

__all__ = ["HUB_DOFS", "SHAFT_KINDS", "BladedDisk", "Shaft", "Rotor", "MountedDisk",
           "RigidDisk", "Bearing", "BeamShaft", "MatrixShaft", "RayleighDamping",
           "coordinate_names",
           "cantilever_stiffness", "disk_coordinate_names"]

SHAFT_KINDS = ("cantilever", "matrix", "rigid")
"""The kinds of single-station shaft support (``shaft.kind`` in the model file)."""


def cantilever_stiffness(ei_n_m2: float, length_m: float) -> np.ndarray:
    """Tip stiffness of a uniform cantilever, paper Eq. 8b, order (u, v, phi_x, phi_y).

    Units: N/m on translations, N/rad on the couplings, N m/rad on the tilts.
    """
    ei = as_positive_float(ei_n_m2, name="shaft.EI")
    ell = as_positive_float(length_m, name="shaft.length")
    # fmt: off
    k = np.array([
        [12.0,         0.0,          0.0,         -6.0 * ell],
        [0.0,          12.0,         6.0 * ell,    0.0],
        [0.0,          6.0 * ell,    4.0 * ell**2, 0.0],
        [-6.0 * ell,   0.0,          0.0,          4.0 * ell**2],
    ])
    # fmt: on
    with np.errstate(over="ignore", invalid="ignore", under="ignore"):
        k = ei / ell**3 * k
    if not np.all(np.isfinite(k)) or not np.any(k):
        raise ModelError(f"shaft.EI = {ei:g} N m^2 and shaft.length = {ell:g} m give a tip "
                         "stiffness beyond floating-point range (EI / length^3)")
    return k


@dataclass(frozen=True, eq=False)
class Shaft:
    """Support of the hub: a 4 x 4 stiffness (and damping) at the shaft tip, fixed frame.

    Build with :meth:`cantilever`, :meth:`matrix` or :meth:`rigid`.

    Attributes
    ----------
    kind : {"cantilever", "matrix", "rigid"}
    stiffness : (4, 4) array or None
        Hub stiffness in the order ``HUB_DOFS`` (N/m, N/rad, N m/rad); ``None`` for a rigid
        shaft (hub clamped, shaft coordinates removed). Its symmetric part must be positive
        semi-definite; a skew part is cross-coupled (circulatory) stiffness, as of a seal
        or a fluid-film bearing (force ``-K x``), which can destabilize the rotor.
    damping : (4, 4) array
        Stationary (fixed-frame) viscous damping, same order and units per (m/s, rad/s).
    ei_n_m2, length_m : float or None
        The cantilever's bending stiffness and length (metadata for plots and sweeps).
    mass_kg, diametral_inertia_kg_m2, polar_inertia_kg_m2 : float
        Shaft inertia lumped at the hub attachment point (default 0).
    """

    kind: str
    stiffness: np.ndarray | None
    damping: np.ndarray | None = None
    ei_n_m2: float | None = None
    length_m: float | None = None
    mass_kg: float = 0.0
    diametral_inertia_kg_m2: float = 0.0
    polar_inertia_kg_m2: float = 0.0

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        as_choice(self.kind, name="shaft.kind", choices=SHAFT_KINDS)
        for key in ("mass_kg", "diametral_inertia_kg_m2", "polar_inertia_kg_m2"):
            value = as_array(getattr(self, key), name=f"shaft.{key}", shape=(),
                             nonnegative=True)
            set_(self, key, float(value))
        if self.kind == "rigid":
            if self.stiffness is not None:
                raise ModelError("shaft.stiffness must not be given for a rigid shaft")
            set_(self, "damping", None)
            return
        k = as_array(self.stiffness, name="shaft.stiffness", shape=(4, 4))
        if np.linalg.eigvalsh(0.5 * (k + k.T))[0] < -1e-9 * np.max(np.abs(k)):
            raise ModelError("shaft.stiffness must have a positive semi-definite symmetric "
                             "part")
        set_(self, "stiffness", k)
        c = np.zeros((4, 4)) if self.damping is None else self.damping
        set_(self, "damping", as_array(c, name="shaft.damping", shape=(4, 4)))

    @classmethod
    def cantilever(cls, ei_n_m2: float, length_m: float, **kwargs) -> Shaft:
        """Uniform cantilever of bending stiffness ``EI`` [N m^2] and length [m], Eq. 8b."""
        return cls("cantilever", cantilever_stiffness(ei_n_m2, length_m),
                   ei_n_m2=float(ei_n_m2), length_m=float(length_m), **kwargs)

    @classmethod
    def matrix(cls, stiffness, damping=None, **kwargs) -> Shaft:
        """Any 4 x 4 hub stiffness (bearings, a reduced shaft model), see the class."""
        return cls("matrix", stiffness, damping, **kwargs)

    @classmethod
    def rigid(cls) -> Shaft:
        """Hub clamped: the four shaft coordinates are removed."""
        return cls("rigid", None)

    @property
    def is_rigid(self) -> bool:
        """True for a rigid shaft (hub clamped, no shaft coordinates)."""
        return self.kind == "rigid"

    @property
    def is_isotropic(self) -> bool:
        """True when stiffness and damping commute with the pair rotation ``J``."""
        if self.is_rigid:
            return True
        j = pair_rotation(2)
        return all(
            np.allclose(a @ j, j @ a, rtol=0, atol=1e-12 * max(np.max(np.abs(a)), 1e-300))
            for a in (self.stiffness, self.damping)
        )

    def scaled(self, factor: float) -> Shaft:
        """The shaft with its stiffness multiplied by ``factor`` (``EI`` likewise)."""
        if self.is_rigid:
            raise ModelError("a rigid shaft has no stiffness to scale")
        factor = as_positive_float(factor, name="stiffness scale")
        ei = None if self.ei_n_m2 is None else self.ei_n_m2 * factor
        return dataclasses.replace(self, stiffness=self.stiffness * factor, ei_n_m2=ei)


def disk_coordinate_names(index: int, n_modes: int) -> tuple[str, ...]:
    """Names of the pair coordinates of disk ``index`` of a whole rotor: ``disk<i>.qc_1``, ..."""
    return tuple(f"disk{index}.{name}" for name in coordinate_names(n_modes, rigid_shaft=True))


@dataclass(frozen=True, eq=False)
class MountedDisk:
    """A flexible bladed disk at a station of a whole rotor's shaft.

    Parameters
    ----------
    station : int
        0-based station index (checked against the shaft by :class:`Rotor`). The disk
        couples to that station's ``u, v, phi_x, phi_y`` exactly as to the single shaft tip;
        its frame's ``z`` runs along ``+Z`` from the station.
    disk : BladedDisk
    """

    station: int
    disk: BladedDisk

    def __post_init__(self) -> None:
        object.__setattr__(self, "station", as_int(self.station, name="disk.station",
                                                   minimum=0))
        if not isinstance(self.disk, BladedDisk):
            raise ModelError(f"MountedDisk.disk must be a BladedDisk; got "
                             f"{type(self.disk).__name__}")


def _as_items(items, kinds, what: str) -> tuple:
    if isinstance(items, kinds):
        items = (items,)
    if not isinstance(items, Sequence | tuple | list):
        raise ModelError(f"rotor.{what} must be a sequence; got {type(items).__name__}")
    items = tuple(items)
    for i, item in enumerate(items):
        if not isinstance(item, kinds):
            names = " or ".join(k.__name__ for k in kinds)
            raise ModelError(f"rotor.{what}[{i}] must be a {names}; got {type(item).__name__}")
    return items


@dataclass(frozen=True, eq=False)
class Rotor:
    """Bladed disks on a shaft: the single-station form or a whole rotor (module docstring).

    Parameters
    ----------
    disk : BladedDisk, optional
        The disk of the single-station form (with a :class:`Shaft`); ``None`` for a whole
        rotor.
    shaft : Shaft, BeamShaft or MatrixShaft
        A :class:`Shaft` (single station) or a shaft of stations (whole rotor).
    bearings : sequence of Bearing
        Whole rotor only: supports at stations (several at one station add; a clamped
        one fixes its station). None at all is a free-free rotor.
    disks : sequence of MountedDisk or RigidDisk
        Whole rotor only: the disks, each at a station (several at one station add).
    shaft_damping : RayleighDamping, optional
        Rayleigh damping of the shaft's own matrices, rotating (internal) or stationary
        (:mod:`bladeshaft.shaft.damping`); not for a rigid shaft.
    """

    disk: BladedDisk | None = None
    shaft: Shaft | BeamShaft | MatrixShaft | None = None
    bearings: tuple[Bearing, ...] = ()
    disks: tuple[MountedDisk | RigidDisk, ...] = ()
    shaft_damping: RayleighDamping | None = None

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        set_(self, "bearings", _as_items(self.bearings, (Bearing,), "bearings"))
        set_(self, "disks", _as_items(self.disks, (MountedDisk, RigidDisk), "disks"))
        if self.shaft_damping is not None:
            if not isinstance(self.shaft_damping, RayleighDamping):
                raise ModelError("rotor.shaft_damping must be a RayleighDamping; got "
                                 f"{type(self.shaft_damping).__name__}")
            if isinstance(self.shaft, Shaft) and self.shaft.is_rigid:
                raise ModelError("a rigid shaft has no matrices to damp: shaft damping needs "
                                 "a flexible shaft")
        if isinstance(self.shaft, Shaft):
            if not isinstance(self.disk, BladedDisk):
                raise ModelError("rotor.disk must be a BladedDisk")
            if self.bearings or self.disks:
                raise ModelError("a single-station Shaft carries its one disk as "
                                 "Rotor(disk, shaft); bearings and disks at stations need a "
                                 "shaft of stations (BeamShaft or MatrixShaft)")
            if self.shaft.is_rigid and self.disk.n_modes == 0:
                raise ModelError("a rigid disk on a rigid shaft has no degrees of freedom")
            return
        if not isinstance(self.shaft, BeamShaft | MatrixShaft):
            raise ModelError("rotor.shaft must be a Shaft, a BeamShaft or a MatrixShaft; got "
                             f"{type(self.shaft).__name__}")
        if self.disk is not None:
            raise ModelError("a shaft of stations carries its disks as disks=[MountedDisk("
                             "station, disk), RigidDisk(...)], not as rotor.disk")
        n = self.shaft.n_stations
        for what, items in (("bearings", self.bearings), ("disks", self.disks)):
            for i, item in enumerate(items):
                if not 0 <= item.station < n:
                    raise ModelError(f"rotor.{what}[{i}].station must be a station index "
                                     f"0..{n - 1}; got {item.station}")

    # -- the two forms ---------------------------------------------------------------------
    @property
    def is_single_station(self) -> bool:
        """True for ``Rotor(disk, Shaft)``, False for a whole rotor."""
        return isinstance(self.shaft, Shaft)

    @property
    def n_stations(self) -> int:
        """Number of shaft stations (1 for the single-station form)."""
        return 1 if self.is_single_station else self.shaft.n_stations

    @property
    def positions_m(self) -> np.ndarray:
        """Axial positions of the stations [m] (``[0.0]`` for the single-station form)."""
        return np.zeros(1) if self.is_single_station else self.shaft.positions_m

    @property
    def flexible_disks(self) -> tuple[tuple[int, int, BladedDisk], ...]:
        """``(index, station, disk)`` of every bladed disk.

        ``index`` counts into ``disks`` (0 for the single-station disk).
        """
        if self.is_single_station:
            return ((0, 0, self.disk),)
        return tuple((i, d.station, d.disk) for i, d in enumerate(self.disks)
                     if isinstance(d, MountedDisk))

    @property
    def rigid_disks(self) -> tuple[RigidDisk, ...]:
        """The :class:`RigidDisk` entries of a whole rotor."""
        return tuple(d for d in self.disks if isinstance(d, RigidDisk))

    @property
    def n_disks(self) -> int:
        """Number of disks, flexible and rigid."""
        return 1 if self.is_single_station else len(self.disks)

    @property
    def n_dof(self) -> int:
        """Order of the coupled system: 4 + 2b, or 2b on a rigid shaft (single station)."""
        return len(self.coordinates)

    @cached_property
    def coordinates(self) -> tuple[str, ...]:
        """Coordinate names in matrix order (module docstring)."""
        if self.is_single_station:
            return coordinate_names(self.disk.n_modes, rigid_shaft=self.shaft.is_rigid)
        from .assembly import coefficients  # the clamps and condensation decide

        return coefficients(self).coordinates

    # -- derived rotors --------------------------------------------------------------------
    def with_shaft(self, shaft: Shaft) -> Rotor:
        """The same disk on another shaft."""
        return dataclasses.replace(self, shaft=shaft)

    def with_bearings(self, bearings: Sequence[Bearing]) -> Rotor:
        """The same whole rotor on other bearings."""
        if self.is_single_station:
            raise ModelError("a single-station Shaft has no bearings; use with_shaft")
        return dataclasses.replace(self, bearings=tuple(bearings))

    def hub_clamped_disks(self) -> tuple[tuple[int, Rotor], ...]:
        """``(index, rotor)``: each bladed disk with modes alone, hub clamped (rigid shaft)."""
        return tuple((i, Rotor(disk, Shaft.rigid())) for i, _, disk in self.flexible_disks
                     if disk.n_modes > 0)

    def with_rigid_disks(self) -> Rotor | None:
        """Every bladed disk as the rigid body of its points, on this shaft.

        ``truncated(0)`` of each disk; ``None`` on a rigid single-station shaft (no
        coordinates left).
        """
        if self.is_single_station:
            return (None if self.shaft.is_rigid
                    else dataclasses.replace(self, disk=self.disk.truncated(0)))
        disks = tuple(MountedDisk(d.station, d.disk.truncated(0))
                      if isinstance(d, MountedDisk) else d for d in self.disks)
        return dataclasses.replace(self, disks=disks)

    def uncoupled(self) -> tuple[Rotor | None, Rotor | None]:
        """(flexible disk on a rigid shaft, rigid disk on this shaft), as the paper compares.

        Single-station form only (a whole rotor: :meth:`hub_clamped_disks` and
        :meth:`with_rigid_disks`). Either is ``None`` when it has no degrees of freedom.
        """
        if not self.is_single_station:
            raise ModelError("Rotor.uncoupled is for the single-station form; a whole rotor "
                             "has hub_clamped_disks() and with_rigid_disks()")
        flexible = None if self.disk.n_modes == 0 else Rotor(self.disk, Shaft.rigid())
        return flexible, self.with_rigid_disks()
