"""Forced response through the coupled modes: unbalance, shaft-borne loads, blade amplitudes.

The fixed-frame coefficients are constant, so the steady state under a harmonic excitation
is exact for any support. Convention (that of ROSS): every quantity is
``x(t) = Re(X e^{i w t})`` at the excitation frequency ``w`` [rad/s]; the phase reported is
``angle(X)`` (a lead, in ``(-pi, pi]``). At spin speed ``Omega``

* an **unbalance** ``m e`` [kg m] at angle ``phase`` loads its station's ``u, v`` with
  ``(F_u, F_v) = m e Omega^2 e^{i phase} (1, -i)``, ``w = Omega`` (a force turning with the
  rotor);
* a **harmonic load** (:class:`HarmonicLoad`, fixed in space) is a force along ``X`` or
  ``Y`` [N] or a moment about ``X`` or ``Y`` [N m] at a station, ``F e^{i phase}`` on ``u``,
  ``v``, ``phi_x`` or ``phi_y``, at ``w = k Omega`` (an engine-order line of the fixed-frame
  Campbell diagram) or at a fixed frequency;

and the steady state is the **direct solve** of the complex dynamic stiffness,

    X = (K(Omega) + i w C(Omega) - w^2 M)^-1 F,

batched over the speeds, on every coordinate (clamped stations removed; coordinates without
mass kept, not condensed, so a load may act anywhere); a truncated complex-mode
superposition only if asked (``truncation``).

Outputs (:class:`ForcedResponse`): the complex amplitudes of ``u, v, phi_x, phi_y`` at
chosen stations; each orbit's semi-axes (with ``A = (U + i V) / 2`` and
``B = (U - i V) / 2``, the orbit ``x + i y = A e^{iwt} + conj(B) e^{-iwt}`` has semi-axes
``|A| + |B|`` and ``||A| - |B||`` and whirls forward when ``|A| > |B|``); the bearings'
forces on the shaft, ``-(K_b + i w C_b) X_uv``; and every flexible disk's blades
(:class:`BladeResponse`).

**Blades.** The disk's pair coordinates in the fixed frame are those of the disk frame
rotated by ``+Omega t``. A fixed-frame pair amplitude ``(Qc, Qs)`` splits into a forward part
``A = (Qc + i Qs) / 2`` and a backward part ``B = (Qc - i Qs) / 2``, which the disk frame sees
at ``w - Omega`` and ``w + Omega``:

    q_disk(t) = Re(A (1, -i) e^{i (w - Omega) t}) + Re(B (1, i) e^{i (w + Omega) t}),

so the elastic displacement of point ``p`` (relative to the hub frame) is
``d_p(t) = Re(D+_p e^{i (w - Omega) t}) + Re(D-_p e^{i (w + Omega) t})`` with
``D+_p = sum_n A_n (phic_n - i phis_n)``, ``D-_p = sum_n B_n (phic_n + i phis_n)``. Each
part traces an ellipse of major semi-axis ``a(D) = sqrt((|D|^2 + |D . D|) / 2)`` (``D . D``
without conjugation); the amplitude reported is the **peak bound**
``a(D+_p) + a(D-_p) >= max_t |d_p(t)|``, exact when the two ellipses' major axes are
parallel and their frequencies incommensurate. ``phic - i phis`` is a travelling wave of
the sector shift (eigenvalue ``e^{i 2 pi / N}``), so both ``a(D+)`` and ``a(D-)`` are the
same on every blade: the bound is evaluated on one sector's points and holds for each
blade. In a synchronous forward whirl (``w = Omega``) the forward part is static in the disk
frame (a fixed deflection, largest on the blade at the right angle). For a disk with a
:class:`ModalStress` the same bound is taken of the von Mises stress (its quadratic form
replaces ``|.|^2``): the largest stress amplitude, without the static centrifugal stress.

All SI: m, rad, N, N m, kg m, Pa, rad/s, Hz.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING
from weakref import WeakKeyDictionary

import numpy as np

from ._validate import as_array, as_choice, as_float, as_int, readonly
from .assembly import coefficients
from .disk import HUB_DOFS, BladedDisk, coordinate_names
from .errors import ModelError, SolverError
from .limits import check_sweep
from .model import Rotor, disk_coordinate_names
from .solve import single_threaded_blas
from .symmetry import sector_permutation

if TYPE_CHECKING:
    from .resonance import Resonance
    from .sweep import Sweep

__all__ = ["LOAD_DIRECTIONS", "RESPONSE_DOFS", "Unbalance", "HarmonicLoad", "Excitation",
           "ModalStress", "BladeResponse", "ForcedResponse", "FrequencyResponse", "DiskPeak",
           "CrossingPeak", "forced_response", "unbalance_response", "harmonic_response",
           "frequency_response", "crossing_peaks", "orbit_axes", "ellipse_peak",
           "von_mises_components"]

RESPONSE_DOFS = HUB_DOFS
"""Station coordinates of a response, in order: ``u``, ``v`` [m], ``phi_x``, ``phi_y`` [rad]."""

LOAD_DIRECTIONS = ("x", "y")
"""Axes of a harmonic load: a force along, or a moment about, ``X`` or ``Y``."""

_PEAK_SAMPLES = 33  # uniform samples of a crossing's bracket before the bounded search
_CHUNK_BYTES = 64 * 1024**2  # matrices of the points solved at once
_CANDIDATES = 32  # points followed by the peak search of the largest amplitude and stress


# -- excitations ---------------------------------------------------------------------------
def _station(value, what: str) -> int | None:
    return None if value is None else as_int(value, name=f"{what}.station", minimum=0)


@dataclass(frozen=True)
class Unbalance:
    """An unbalance ``m e`` at a station (at the hub of a single-station rotor).

    Parameters
    ----------
    magnitude_kg_m : float
        Mass times eccentricity [kg m], >= 0.
    phase_rad : float
        Angle of the unbalance in the rotor at ``t = 0`` [rad], from ``X`` towards ``Y``.
    station : int, optional
        Station index; ``None`` for the hub of a single-station rotor.
    """

    magnitude_kg_m: float
    phase_rad: float = 0.0
    station: int | None = None

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        set_(self, "magnitude_kg_m", as_float(self.magnitude_kg_m,
                                              name="unbalance.magnitude_kg_m",
                                              nonnegative=True))
        set_(self, "phase_rad", as_float(self.phase_rad, name="unbalance.phase_rad"))
        set_(self, "station", _station(self.station, "unbalance"))


@dataclass(frozen=True)
class HarmonicLoad:
    """A harmonic force and/or moment at a station, fixed in space (module docstring).

    Parameters
    ----------
    direction : {"x", "y"}
        The force acts along this axis, the moment about it: on ``u`` and ``phi_x``
        (``"x"``) or ``v`` and ``phi_y`` (``"y"``).
    force_n : float
        Force amplitude [N].
    moment_n_m : float
        Moment amplitude [N m].
    phase_rad : float
        Phase of both at ``t = 0`` [rad].
    station : int, optional
        Station index; ``None`` for the hub of a single-station rotor.
    """

    direction: str
    force_n: float = 0.0
    moment_n_m: float = 0.0
    phase_rad: float = 0.0
    station: int | None = None

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        as_choice(self.direction, name="harmonic_load.direction", choices=LOAD_DIRECTIONS)
        for key in ("force_n", "moment_n_m", "phase_rad"):
            set_(self, key, as_float(getattr(self, key), name=f"harmonic_load.{key}"))
        set_(self, "station", _station(self.station, "harmonic_load"))

    @property
    def entries(self) -> tuple[tuple[int, complex], ...]:
        """``(coordinate index 0..3 at the station, complex amplitude)`` of the load."""
        axis = LOAD_DIRECTIONS.index(self.direction)
        turn = np.exp(1j * self.phase_rad)
        return ((axis, self.force_n * turn), (2 + axis, self.moment_n_m * turn))


@dataclass(frozen=True, eq=False)
class Excitation:
    """Loads acting together at one frequency: unbalances, or harmonic loads.

    Build with :meth:`unbalance` or :meth:`harmonic`.

    Attributes
    ----------
    name : str
    unbalances : tuple of Unbalance
        Synchronous (``order = 1``); the force grows as ``Omega^2``.
    loads : tuple of HarmonicLoad
    order : float or None
        Excitation frequency ``w = order * Omega``, or
    frequency_hz : float or None
        a fixed frequency [Hz].
    """

    name: str
    unbalances: tuple[Unbalance, ...] = ()
    loads: tuple[HarmonicLoad, ...] = ()
    order: float | None = None
    frequency_hz: float | None = None

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        set_(self, "unbalances", tuple(self.unbalances))
        set_(self, "loads", tuple(self.loads))
        if not isinstance(self.name, str) or not self.name:
            raise ModelError("excitation.name must be a non-empty string")
        if not all(isinstance(u, Unbalance) for u in self.unbalances):
            raise ModelError(f"{self.name}: unbalances must be Unbalance objects")
        if not all(isinstance(u, HarmonicLoad) for u in self.loads):
            raise ModelError(f"{self.name}: loads must be HarmonicLoad objects")
        if not (self.unbalances or self.loads):
            raise ModelError(f"excitation {self.name!r} has no unbalance and no load")
        if (self.order is None) == (self.frequency_hz is None):
            raise ModelError(f"excitation {self.name!r}: give exactly one of order and "
                             "frequency_hz")
        if self.order is not None:
            set_(self, "order", as_float(self.order, name=f"{self.name}.order", positive=True))
        else:
            set_(self, "frequency_hz", as_float(self.frequency_hz,
                                                name=f"{self.name}.frequency_hz",
                                                nonnegative=True))
        if self.unbalances and self.order != 1.0:
            raise ModelError(f"excitation {self.name!r}: an unbalance is synchronous "
                             "(order = 1)")

    @classmethod
    def unbalance(cls, unbalances: Sequence[Unbalance] | Unbalance,
                  name: str = "unbalance") -> Excitation:
        """Unbalances acting together, synchronous with the spin."""
        if isinstance(unbalances, Unbalance):
            unbalances = (unbalances,)
        return cls(name, unbalances=tuple(unbalances), order=1.0)

    @classmethod
    def harmonic(cls, loads: Sequence[HarmonicLoad] | HarmonicLoad, *,
                 order: float | None = None, frequency_hz: float | None = None,
                 name: str | None = None) -> Excitation:
        """Harmonic loads at ``order`` times the speed or at ``frequency_hz``."""
        if isinstance(loads, HarmonicLoad):
            loads = (loads,)
        if name is None:
            name = (f"order {order:g}" if order is not None else
                    f"{frequency_hz:g} Hz" if isinstance(frequency_hz, int | float)
                    else "harmonic load")
        return cls(name, loads=tuple(loads), order=order, frequency_hz=frequency_hz)

    @property
    def is_unbalance(self) -> bool:
        """True for an unbalance excitation."""
        return bool(self.unbalances)

    @property
    def scale(self) -> float:
        """Its largest magnitude (kg m, N or N m): "per unit excitation" divides by it."""
        values = [u.magnitude_kg_m for u in self.unbalances]
        values += [abs(v) for load in self.loads for v in (load.force_n, load.moment_n_m)]
        return float(max(values))

    @property
    def unit(self) -> str:
        """Unit of :attr:`scale`: ``"kg m"``, ``"N"``, ``"N m"`` (or ``"N or N m"``)."""
        if self.unbalances:
            return "kg m"
        forces = any(load.force_n for load in self.loads)
        moments = any(load.moment_n_m for load in self.loads)
        return "N or N m" if forces and moments else "N m" if moments else "N"

    def frequency_rad_s(self, speeds_rad_s) -> np.ndarray:
        """Excitation frequency ``w`` [rad/s] at each spin speed."""
        speeds = np.asarray(speeds_rad_s, dtype=float)
        if self.order is not None:
            return self.order * speeds
        return np.full(speeds.shape, 2.0 * np.pi * self.frequency_hz)

    def stations(self) -> tuple[int | None, ...]:
        """The stations it loads (``None``: the hub of a single-station rotor)."""
        return tuple(x.station for x in (*self.unbalances, *self.loads))

    def forces(self, speeds_rad_s: np.ndarray, n_all: int) -> np.ndarray:
        """``(K, n_all)`` complex load amplitudes on the rotor's station coordinates.

        Station ``s`` owns coordinates ``4 s ... 4 s + 3`` (:attr:`MatrixPolynomial.
        all_coordinates`); ``None`` is station 0, the hub of a single-station rotor.
        """
        speeds = np.asarray(speeds_rad_s, dtype=float)
        out = np.zeros((speeds.size, n_all), dtype=complex)
        for u in self.unbalances:
            base = 4 * (u.station or 0)
            f = u.magnitude_kg_m * speeds**2 * np.exp(1j * u.phase_rad)
            out[:, base] += f
            out[:, base + 1] += -1j * f
        for load in self.loads:
            base = 4 * (load.station or 0)
            for dof, value in load.entries:
                out[:, base + dof] += value
        return out


# -- the solve -----------------------------------------------------------------------------
def _solve_direct(mass, damping, stiffness, omega, forces) -> np.ndarray:
    """``(K + i w C - w^2 M)^-1 F`` at every point; a zero load gives exactly zero."""
    out = np.zeros(forces.shape, dtype=complex)
    active = np.flatnonzero(np.any(forces != 0, axis=1))
    if active.size == 0:
        return out
    w = omega[active, None, None]
    dyn = stiffness[active] + 1j * w * damping[active] - w**2 * mass[active]
    try:
        with single_threaded_blas():
            out[active] = np.linalg.solve(dyn, forces[active][:, :, None])[:, :, 0]
    except np.linalg.LinAlgError:
        singular = [int(i) for i in active if np.linalg.matrix_rank(
            stiffness[i] + 1j * omega[i] * damping[i] - omega[i]**2 * mass[i]) < mass.shape[1]]
        i = singular[0] if singular else int(active[0])
        raise SolverError(f"the dynamic stiffness is singular at excitation frequency "
                          f"{omega[i]:g} rad/s: an undamped natural frequency there, or a "
                          "rigid-body mode at zero frequency") from None
    return out


def _solve_modal(mass, damping, stiffness, omega, forces, n_modes: int) -> np.ndarray:
    """Truncated complex-mode superposition: the ``n_modes`` pairs of smallest ``|lambda|``.

    First-order form ``y' = A y + b``, ``A = [[0, I], [-M^-1 K, -M^-1 C]]``,
    ``b = [0, M^-1 F]``; with ``A = V diag(lambda) V^-1``, ``Y = V_S (i w - lambda_S)^-1
    (V^-1)_S b``. All ``2n`` kept equals the direct solve (to round-off).
    """
    n = mass.shape[1]
    with single_threaded_blas():
        minv = np.linalg.inv(mass)
        a = np.zeros((mass.shape[0], 2 * n, 2 * n))
        a[:, :n, n:] = np.eye(n)
        a[:, n:, :n] = -minv @ stiffness
        a[:, n:, n:] = -minv @ damping
        lam, vec = np.linalg.eig(a)
        left = np.linalg.inv(vec)
    order = np.argsort(np.abs(lam), axis=1, kind="stable")[:, :2 * n_modes]
    out = np.zeros(forces.shape, dtype=complex)
    for i in range(mass.shape[0]):
        keep = order[i]
        b = np.concatenate([np.zeros(n), minv[i] @ forces[i]])
        coef = (left[i][keep] @ b) / (1j * omega[i] - lam[i, keep])
        out[i] = (vec[i][:, keep] @ coef)[:n]
    return out


class _Engine:
    """The rotor's response system, built once: polynomial, coordinate maps, outputs."""

    def __init__(self, rotor: Rotor, stations, stresses, options: dict) -> None:
        if not isinstance(rotor, Rotor):
            raise ModelError(f"rotor must be a Rotor; got {type(rotor).__name__}")
        if options.get("frame", "fixed") != "fixed":
            raise ModelError("a forced response is solved in the fixed frame (frame = "
                             "'fixed')")
        if rotor.is_single_station and rotor.shaft.is_rigid:
            raise ModelError("the hub is clamped (rigid shaft): a load there is carried by "
                             "the clamp and moves nothing; give the shaft flexibility")
        self.rotor = rotor
        self.poly = coefficients(rotor, condense=False, **options)
        names = self.poly.all_coordinates or self.poly.coordinates
        self.all_coordinates = tuple(names)
        self.n_all = len(names)
        expansion = (self.poly.expansion if self.poly.expansion is not None
                     else np.eye(self.poly.n_dof))
        self.where = np.full(self.n_all, -1)  # system index of each coordinate, -1: clamped
        rows, cols = np.nonzero(expansion)
        self.where[rows] = cols
        n_st = rotor.n_stations
        if stations is None:
            stations = range(n_st)
        self.stations = np.array([as_int(s, name="response station", minimum=0,
                                         maximum=n_st - 1) for s in stations], dtype=int)
        if self.stations.size == 0:
            raise ModelError("a response needs at least one station")
        self.bearings = tuple(b for b in rotor.bearings if not b.clamped)
        self.probes = tuple(_DiskProbe(i, station, disk, self.all_coordinates,
                                       (stresses or {}).get(i), rotor.is_single_station)
                            for i, station, disk in rotor.flexible_disks if disk.n_modes)

    def check_excitation(self, excitation: Excitation) -> None:
        n_st = self.rotor.n_stations
        for station in excitation.stations():
            if station is None:
                if not self.rotor.is_single_station:
                    raise ModelError(f"{excitation.name}: a whole rotor's unbalance or load "
                                     "needs its station")
                continue
            if station >= n_st:
                raise ModelError(f"{excitation.name}: station {station} is not a station "
                                 f"index 0..{n_st - 1}")
            if self.where[4 * station] < 0:
                raise ModelError(f"{excitation.name}: station {station} is clamped; a load "
                                 "there is carried by the clamp and moves nothing")

    def solve(self, speeds: np.ndarray, omega: np.ndarray, forces_all: np.ndarray,
              truncation: int | None = None) -> np.ndarray:
        """``(K, n_all)`` complex amplitudes of every coordinate (clamped ones zero)."""
        kept = self.where >= 0
        n = self.poly.n_dof
        forces = np.zeros((speeds.size, n), dtype=complex)
        forces[:, self.where[kept]] = forces_all[:, kept]
        x = np.empty_like(forces)
        chunk = max(1, _CHUNK_BYTES // (16 * 8 * n * n))  # the point's matrices in memory
        for start in range(0, speeds.size, chunk):
            part = slice(start, start + chunk)
            mass, damping, stiffness = self.poly.batch(speeds[part])
            if truncation is None:
                x[part] = _solve_direct(mass, damping, stiffness, omega[part], forces[part])
            else:
                x[part] = _solve_modal(mass, damping, stiffness, omega[part], forces[part],
                                       truncation)
        out = np.zeros((speeds.size, self.n_all), dtype=complex)
        out[:, kept] = x[:, self.where[kept]]
        return out

    def bearing_forces(self, speeds, omega, x_all) -> np.ndarray:
        """``(K, B, 2)`` forces of the (not clamped) bearings on the shaft, ``-(K + i w C) X``."""
        out = np.zeros((speeds.size, len(self.bearings), 2), dtype=complex)
        for j, b in enumerate(self.bearings):
            uv = x_all[:, 4 * b.station:4 * b.station + 2]
            for k, speed in enumerate(speeds):
                kb, cb = b.coefficients(float(speed))
                out[k, j] = -(kb + 1j * omega[k] * cb) @ uv[k]
        return out


# -- blades --------------------------------------------------------------------------------
def ellipse_peak(amplitude: np.ndarray, axis: int = -1) -> np.ndarray:
    """Major semi-axis of ``Re(D e^{i theta})``: ``sqrt((|D|^2 + |D . D|) / 2)`` over ``axis``."""
    d = np.asarray(amplitude)
    re, im = d.real, d.imag
    norm2 = np.sum(re * re + im * im, axis=axis)
    dot = np.hypot(np.sum(re * re - im * im, axis=axis), 2.0 * np.sum(re * im, axis=axis))
    return np.sqrt(0.5 * (norm2 + dot))


def von_mises_components(stress_voigt: np.ndarray) -> np.ndarray:
    """``T sigma`` with ``|T sigma|^2`` the squared von Mises stress, along axis 0.

    Voigt order ``xx, yy, zz, yz, xz, xy``; ``T sigma = ((xx - yy), (yy - zz), (zz - xx))
    / sqrt(2)`` and ``sqrt(3) (yz, xz, xy)``. Linear, so it applies to complex amplitudes.
    """
    s = np.asarray(stress_voigt)
    r2, r3 = np.sqrt(0.5), np.sqrt(3.0)
    return np.stack([r2 * (s[0] - s[1]), r2 * (s[1] - s[2]), r2 * (s[2] - s[0]),
                     r3 * s[3], r3 * s[4], r3 * s[5]])


@dataclass(frozen=True, eq=False)
class ModalStress:
    """The stress of each pair coordinate of a flexible disk at sample points (read-only).

    Attributes
    ----------
    stress_pa : (2b, 6, Q) array
        Cauchy stress per unit modal coordinate [Pa], Voigt order ``xx, yy, zz, yz, xz,
        xy`` (disk frame), coordinates ``qc_1, qs_1, ...`` of the disk's canonical modes,
        at ``Q`` points of one sector (by cyclic symmetry every sector has the same
        amplitude bound, module docstring).
    points_m : (Q, 3) array
        The sample points (disk frame) [m].
    """

    stress_pa: np.ndarray
    points_m: np.ndarray

    def __post_init__(self) -> None:
        stress = as_array(self.stress_pa, name="modal stress", shape=(None, 6, None))
        points = as_array(self.points_m, name="modal stress points",
                          shape=(stress.shape[2], 3))
        object.__setattr__(self, "stress_pa", stress)
        object.__setattr__(self, "points_m", points)

    @property
    def n_modes(self) -> int:
        """Number of pairs covered."""
        return self.stress_pa.shape[0] // 2

    def truncated(self, n_modes: int) -> ModalStress:
        """The first ``n_modes`` pairs."""
        return ModalStress(self.stress_pa[:2 * n_modes], self.points_m)


_REPRESENTATIVES: WeakKeyDictionary = WeakKeyDictionary()  # disk -> its sector's points


def sector_representatives(disk: BladedDisk) -> np.ndarray:
    """One point of each orbit of the sector shift (the smallest index), ascending.

    Kept for the lifetime of ``disk`` (a frozen object: its points never change).
    """
    root = disk.truncated_from or disk  # the same points
    if root not in _REPRESENTATIVES:
        perm = sector_permutation(disk.nodes, disk.n_blades, disk.cyclic_tolerance)
        orbit_min = np.arange(disk.n_points)
        image = perm.copy()
        for _ in range(disk.n_blades - 1):
            orbit_min = np.minimum(orbit_min, image)
            image = perm[image]
        _REPRESENTATIVES[root] = readonly(np.flatnonzero(orbit_min == np.arange(disk.n_points)))
    return _REPRESENTATIVES[root]


def _forward_backward(q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Disk-frame weights ``w+``, ``w-`` (K, 2b) of ``D+ = F w+``, ``D- = F w-``."""
    qc, qs = q[:, 0::2], q[:, 1::2]
    a, b = 0.5 * (qc + 1j * qs), 0.5 * (qc - 1j * qs)
    wp, wm = np.empty_like(q), np.empty_like(q)
    wp[:, 0::2], wp[:, 1::2] = a, -1j * a
    wm[:, 0::2], wm[:, 1::2] = b, 1j * b
    return wp, wm


class _DiskProbe:
    """One flexible disk's outputs: fields on one sector's points, the tip, the stress."""

    def __init__(self, index: int, station: int, disk: BladedDisk, all_coordinates,
                 stress: ModalStress | None, single: bool) -> None:
        self.index, self.station, self.disk = index, station, disk
        names = (coordinate_names(disk.n_modes, rigid_shaft=True) if single
                 else disk_coordinate_names(index, disk.n_modes))
        self.pairs = np.array([all_coordinates.index(n) for n in names])
        self.points = sector_representatives(disk)
        width = 2 * disk.n_modes
        # (P_r * 3, 2b): the displacement of each point and component per pair coordinate
        self.fields = np.ascontiguousarray(disk.fields[self.points][:, :, 4:]).reshape(-1, width)
        radius = np.hypot(disk.nodes[self.points, 0], disk.nodes[self.points, 1])
        self.tip = int(np.argmax(radius))  # into self.points
        self.tip_fields = self.fields[3 * self.tip:3 * self.tip + 3]
        self.stress = None
        if stress is not None:
            if not isinstance(stress, ModalStress):
                raise ModelError(f"the stress of disk {index} must be a ModalStress")
            if stress.n_modes < disk.n_modes:
                raise ModelError(f"the modal stress of disk {index} covers {stress.n_modes} "
                                 f"pairs; the disk has {disk.n_modes}")
            # von Mises components of each sample point, (Q * 6, 2b)
            vm = von_mises_components(stress.stress_pa[:width].transpose(1, 2, 0))
            self.stress = np.ascontiguousarray(vm.transpose(1, 0, 2)).reshape(-1, width)

    @staticmethod
    def _bound(basis: np.ndarray, wp: np.ndarray, wm: np.ndarray, size: int):
        """``a(D+)``, ``a(D-)`` (K, points) of ``basis`` (points * size, 2b).

        In chunks of speeds, so the complex fields in memory stay small.
        """
        k = wp.shape[0]
        chunk = max(1, _CHUNK_BYTES // 8 // (32 * basis.shape[0]))
        ap = np.empty((k, basis.shape[0] // size))
        am = np.empty_like(ap)
        for start in range(0, k, chunk):
            part = slice(start, start + chunk)
            n = wp[part].shape[0]
            d = (basis @ np.concatenate([wp[part], wm[part]]).T).reshape(-1, size, 2 * n)
            peak = ellipse_peak(d, axis=1).T
            ap[part], am[part] = peak[:n], peak[n:]
        return ap, am

    def _basis(self, key: str, subset: np.ndarray | None = None):
        """The rows of the fields (``"max"``) or of the stress (``"stress"``), and their size."""
        basis, size = (self.fields, 3) if key == "max" else (self.stress, 6)
        if subset is None:
            return basis, size
        rows = (size * np.asarray(subset)[:, None] + np.arange(size)).ravel()
        return basis[rows], size

    def bounds(self, x_all: np.ndarray, key: str, subset: np.ndarray | None = None
               ) -> np.ndarray:
        """``(K, points)`` peak bounds of ``"max"`` (displacement) or ``"stress"``.

        ``subset`` restricts them to some of the points (indexes into one sector's points,
        or into the stress samples).
        """
        wp, wm = _forward_backward(x_all[:, self.pairs])
        basis, size = self._basis(key, subset)
        ap, am = self._bound(basis, wp, wm, size)
        return ap + am

    def evaluate(self, x_all: np.ndarray, what: tuple[str, ...] = ("tip", "max", "stress")
                 ) -> dict:
        """Peak bounds at each point of ``x_all`` (K, n_all): the entries of ``what``."""
        wp, wm = _forward_backward(x_all[:, self.pairs])
        out = {"stress": None}
        if "tip" in what:
            ap, am = self._bound(self.tip_fields, wp, wm, 3)
            out.update(tip=ap[:, 0] + am[:, 0], forward_tip=ap[:, 0], backward_tip=am[:, 0])
        if "max" in what:
            ap, am = self._bound(self.fields, wp, wm, 3)
            bound = ap + am
            out.update(max=bound.max(axis=1), max_point=self.points[np.argmax(bound, axis=1)])
        if "stress" in what and self.stress is not None:
            ap, am = self._bound(self.stress, wp, wm, 6)
            out["stress"] = (ap + am).max(axis=1)
        return out


@dataclass(frozen=True, eq=False)
class BladeResponse:
    """Blade amplitudes of one flexible disk under one excitation (module docstring).

    Every amplitude is the peak bound ``a(D+) + a(D-)`` of the elastic displacement
    relative to the hub frame, in the disk frame; by cyclic symmetry it is the same on every
    blade.

    Attributes
    ----------
    index, station : int
        The disk's index in ``Rotor.disks`` (0 for the single-station disk) and station.
    n_blades : int
    tip_point : int
        The tip point: the point of largest radius (one sector; every blade's tip has the
        same bound).
    tip_position_m : (3,) array
        Its position in the disk frame [m].
    tip_amplitude_m : (K,) array
        Peak bound at the tip [m].
    forward_tip_amplitude_m, backward_tip_amplitude_m : (K,) arrays
        ``a(D+)`` and ``a(D-)`` at the tip [m]: the parts the disk frame sees at
        ``w - Omega`` and ``w + Omega``.
    max_amplitude_m : (K,) array
        The largest peak bound over every point of the disk (blades and disk) [m].
    max_point : (K,) int array
        Where (a point index of one sector).
    disk_frame_frequency_hz : (K, 2) array
        ``(w - Omega, w + Omega) / 2 pi`` [Hz]: frequencies of the forward and backward
        parts in the disk frame (a negative first entry: the forward part turns backward
        there; zero: static).
    max_stress_pa : (K,) array or None
        The largest von Mises stress amplitude bound [Pa] (disks with a
        :class:`ModalStress` only).
    """

    index: int
    station: int
    n_blades: int
    tip_point: int
    tip_position_m: np.ndarray
    tip_amplitude_m: np.ndarray
    forward_tip_amplitude_m: np.ndarray
    backward_tip_amplitude_m: np.ndarray
    max_amplitude_m: np.ndarray
    max_point: np.ndarray
    disk_frame_frequency_hz: np.ndarray
    max_stress_pa: np.ndarray | None = None

    def __post_init__(self) -> None:
        for key in ("tip_position_m", "tip_amplitude_m", "forward_tip_amplitude_m",
                    "backward_tip_amplitude_m", "max_amplitude_m", "max_point",
                    "disk_frame_frequency_hz", "max_stress_pa"):
            value = getattr(self, key)
            if value is not None:
                value.setflags(write=False)


# -- orbits --------------------------------------------------------------------------------
def orbit_axes(u: np.ndarray, v: np.ndarray):
    """Semi-axes, major-axis angle and whirl of the orbits ``(Re(U e^{iwt}), Re(V e^{iwt}))``.

    Returns
    -------
    major, minor : arrays
        ``|A| + |B|`` and ``||A| - |B||`` with ``A = (U + i V) / 2``, ``B = (U - i V) / 2``.
    angle_rad : array
        Angle of the major axis from ``X`` [rad], in ``(-pi/2, pi/2]``.
    forward : bool array
        ``|A| > |B|``: the orbit turns with the spin.
    """
    u, v = np.asarray(u, dtype=complex), np.asarray(v, dtype=complex)
    a = 0.5 * (u + 1j * v)
    b = 0.5 * (np.conj(u) + 1j * np.conj(v))  # |b| = |U - i V| / 2
    major, minor = np.abs(a) + np.abs(b), np.abs(np.abs(a) - np.abs(b))
    angle = 0.5 * (np.angle(a) + np.angle(b))
    angle = (angle + 0.5 * np.pi) % np.pi - 0.5 * np.pi
    angle = np.where(angle == -0.5 * np.pi, 0.5 * np.pi, angle)
    return major, minor, angle, np.abs(a) > np.abs(b)


# -- results -------------------------------------------------------------------------------
@dataclass(frozen=True, eq=False)
class ForcedResponse:
    """The steady state of a rotor under one excitation over a speed range (read-only).

    Attributes
    ----------
    excitation : Excitation
    speed_rad_s : (K,) array
        Spin speeds [rad/s].
    frequency_hz : (K,) array
        Excitation frequency at each speed [Hz].
    stations : (S,) int array
        Stations reported.
    station_z_m : (S,) array
        Their axial positions [m] (0 for the single-station hub).
    amplitude : (K, S, 4) complex array
        Complex amplitudes of ``u, v`` [m] and ``phi_x, phi_y`` [rad] at each station.
    bearing_stations : (B,) int array
        Stations of the bearings reported (clamps are not).
    bearing_force_n : (K, B, 2) complex array
        Force of each bearing on the shaft, ``(F_x, F_y)`` [N].
    blades : tuple of BladeResponse
        Every flexible disk with modes.
    coordinates : tuple of str
        Names of every station and disk coordinate (clamped ones included).
    vector : (K, N) complex array
        Amplitudes of all of them (clamped ones zero).
    """

    excitation: Excitation
    speed_rad_s: np.ndarray
    frequency_hz: np.ndarray
    stations: np.ndarray
    station_z_m: np.ndarray
    amplitude: np.ndarray
    bearing_stations: np.ndarray
    bearing_force_n: np.ndarray
    blades: tuple[BladeResponse, ...]
    coordinates: tuple[str, ...]
    vector: np.ndarray = field(repr=False)

    def __post_init__(self) -> None:
        for key in ("speed_rad_s", "frequency_hz", "stations", "station_z_m", "amplitude",
                    "bearing_stations", "bearing_force_n", "vector"):
            getattr(self, key).setflags(write=False)

    @property
    def u(self) -> np.ndarray:
        """``(K, S)`` complex amplitude of ``u`` [m]."""
        return self.amplitude[:, :, 0]

    @property
    def v(self) -> np.ndarray:
        """``(K, S)`` complex amplitude of ``v`` [m]."""
        return self.amplitude[:, :, 1]

    @cached_property
    def _orbits(self):
        return orbit_axes(self.u, self.v)

    @property
    def major_semi_axis_m(self) -> np.ndarray:
        """``(K, S)`` major semi-axis of each orbit [m]."""
        return self._orbits[0]

    @property
    def minor_semi_axis_m(self) -> np.ndarray:
        """``(K, S)`` minor semi-axis of each orbit [m]."""
        return self._orbits[1]

    @property
    def major_axis_angle_rad(self) -> np.ndarray:
        """``(K, S)`` angle of the major axis from ``X`` [rad]."""
        return self._orbits[2]

    @property
    def whirl(self) -> np.ndarray:
        """``(K, S)`` ``"forward"``, ``"backward"`` or ``"linear"`` (sense of each orbit).

        ``"linear"``: ``|A| = |B|``, a straight-line orbit (or none at all).
        """
        major, minor, _, forward = self._orbits
        return np.where(minor <= 1e-12 * major, "linear",
                        np.where(forward, "forward", "backward"))

    def per_unit(self) -> float:
        """``1 / excitation.scale``: the factor to an amplitude per unit excitation."""
        return 1.0 / self.excitation.scale

    def plot(self, kind: str = "bode", **kwargs):
        """Draw it: ``kind`` ``"bode"``, ``"polar"``, ``"orbit"`` or ``"blades"``.

        Delegates to :func:`bladeshaft.plot.bode_diagram`, :func:`~bladeshaft.plot.
        polar_diagram`, :func:`~bladeshaft.plot.orbit_diagram` or
        :func:`~bladeshaft.plot.blade_amplitude_diagram`.
        """
        from . import plot

        draw = {"bode": plot.bode_diagram, "polar": plot.polar_diagram,
                "orbit": plot.orbit_diagram, "blades": plot.blade_amplitude_diagram}
        as_choice(kind, name="kind", choices=tuple(draw))
        return draw[kind](self, **kwargs)

    def to_xarray(self):
        """An :class:`xarray.Dataset` (dims ``speed``, ``station``, ``bearing``, ...)."""
        import xarray as xr

        speed = {"speed": ("speed", self.speed_rad_s, {"units": "rad/s",
                                                       "long_name": "spin speed"})}
        coords = {**speed, "station": ("station", self.stations),
                  "station_z": ("station", self.station_z_m, {"units": "m"}),
                  "bearing": ("bearing", np.arange(self.bearing_stations.size)),
                  "bearing_station": ("bearing", self.bearing_stations)}
        data = {"frequency": ("speed", self.frequency_hz, {"units": "Hz"})}
        for j, dof in enumerate(RESPONSE_DOFS):
            unit = "m" if j < 2 else "rad"
            data[f"{dof}_amplitude"] = (("speed", "station"), np.abs(self.amplitude[:, :, j]),
                                        {"units": unit})
            data[f"{dof}_phase"] = (("speed", "station"), np.angle(self.amplitude[:, :, j]),
                                    {"units": "rad"})
        data["major_semi_axis"] = (("speed", "station"), self.major_semi_axis_m, {"units": "m"})
        data["minor_semi_axis"] = (("speed", "station"), self.minor_semi_axis_m, {"units": "m"})
        data["major_axis_angle"] = (("speed", "station"), self.major_axis_angle_rad,
                                    {"units": "rad"})
        for j, axis in enumerate("xy"):
            data[f"bearing_f{axis}_amplitude"] = (("speed", "bearing"),
                                                  np.abs(self.bearing_force_n[:, :, j]),
                                                  {"units": "N"})
            data[f"bearing_f{axis}_phase"] = (("speed", "bearing"),
                                              np.angle(self.bearing_force_n[:, :, j]),
                                              {"units": "rad"})
        for blade in self.blades:
            d = f"disk{blade.index}"
            data[f"{d}_tip_amplitude"] = ("speed", blade.tip_amplitude_m, {"units": "m"})
            data[f"{d}_max_amplitude"] = ("speed", blade.max_amplitude_m, {"units": "m"})
            if blade.max_stress_pa is not None:
                data[f"{d}_max_stress"] = ("speed", blade.max_stress_pa, {"units": "Pa"})
        attrs = {"excitation": self.excitation.name,
                 "convention": "x(t) = Re(X exp(i w t)); phase = angle(X)"}
        if self.excitation.order is not None:
            attrs["order"] = self.excitation.order
        else:
            attrs["frequency_hz"] = self.excitation.frequency_hz
        return xr.Dataset(data, coords=coords, attrs=attrs)


def _blade_results(probes, speeds, omega, x_all) -> tuple[BladeResponse, ...]:
    out = []
    for probe in probes:
        ev = probe.evaluate(x_all)
        disk = probe.disk
        out.append(BladeResponse(
            index=probe.index, station=probe.station, n_blades=disk.n_blades,
            tip_point=int(probe.points[probe.tip]),
            tip_position_m=np.array(disk.nodes[probe.points[probe.tip]]),
            tip_amplitude_m=ev["tip"], forward_tip_amplitude_m=ev["forward_tip"],
            backward_tip_amplitude_m=ev["backward_tip"], max_amplitude_m=ev["max"],
            max_point=ev["max_point"],
            disk_frame_frequency_hz=np.stack([omega - speeds, omega + speeds], axis=1)
            / (2.0 * np.pi),
            max_stress_pa=ev["stress"]))
    return tuple(out)


def _speeds(speeds_rad_s, name: str = "speeds_rad_s") -> np.ndarray:
    speeds = as_array(speeds_rad_s, name=name, nonnegative=True)
    speeds = np.atleast_1d(np.array(speeds, dtype=float))
    if speeds.ndim != 1 or speeds.size == 0:
        raise ModelError(f"{name} must be a non-empty list of speeds")
    return speeds


def forced_response(
    rotor: Rotor,
    excitation: Excitation,
    speeds_rad_s,
    *,
    stations: Sequence[int] | None = None,
    stresses: Mapping[int, ModalStress] | None = None,
    truncation: int | None = None,
    **assembly_options,
) -> ForcedResponse:
    """Steady state of ``rotor`` under ``excitation`` at each spin speed (module docstring).

    Parameters
    ----------
    rotor : Rotor
    excitation : Excitation
    speeds_rad_s : array_like
        Spin speeds [rad/s], >= 0.
    stations : sequence of int, optional
        Stations reported (default every station; the hub, 0, of a single-station rotor).
    stresses : mapping of int to ModalStress, optional
        Per flexible disk index, its modal stress: adds the largest stress amplitude.
    truncation : int, optional
        ``None`` (default): the direct solve, no truncation. An integer ``m``: a
        superposition of the ``m`` complex modes of smallest ``|lambda|`` (and their
        conjugates); needs mass on every coordinate and no rigid-body mode.
    **assembly_options
        ``coriolis``, ``centrifugal_stiffening``, ``stiffening_source`` of
        :func:`bladeshaft.assembly.assemble` (the frame is fixed).

    Returns
    -------
    ForcedResponse
    """
    if not isinstance(excitation, Excitation):
        raise ModelError(f"excitation must be an Excitation; got {type(excitation).__name__}")
    speeds = _speeds(speeds_rad_s)
    engine = _Engine(rotor, stations, stresses, assembly_options)
    engine.check_excitation(excitation)
    check_sweep(speeds.size, engine.poly.n_dof, name="response speeds_rad_s")
    if truncation is not None:
        truncation = as_int(truncation, name="truncation", minimum=1,
                            maximum=engine.poly.n_dof)
        if np.any(np.all(engine.poly.mass == 0.0, axis=1)):
            raise ModelError("a modal truncation needs mass on every coordinate; this rotor "
                             "has coordinates without mass: use the direct solve")
        if engine.poly.rigid_body_modes is not None:
            raise ModelError("a modal truncation cannot expand rigid-body modes (a free "
                             "rotor): use the direct solve")
    omega = excitation.frequency_rad_s(speeds)
    x_all = engine.solve(speeds, omega, excitation.forces(speeds, engine.n_all), truncation)
    return ForcedResponse(
        excitation=excitation, speed_rad_s=readonly(speeds),
        frequency_hz=omega / (2.0 * np.pi), stations=engine.stations.copy(),
        station_z_m=np.array(rotor.positions_m[engine.stations], dtype=float),
        amplitude=np.stack([x_all[:, 4 * s:4 * s + 4] for s in engine.stations], axis=1),
        bearing_stations=np.array([b.station for b in engine.bearings], dtype=int),
        bearing_force_n=engine.bearing_forces(speeds, omega, x_all),
        blades=_blade_results(engine.probes, speeds, omega, x_all),
        coordinates=engine.all_coordinates, vector=x_all)


def unbalance_response(rotor: Rotor, unbalances: Sequence[Unbalance] | Unbalance, speeds_rad_s,
                       **kwargs) -> ForcedResponse:
    """Synchronous response to unbalances: :func:`forced_response` of them together."""
    return forced_response(rotor, Excitation.unbalance(unbalances), speeds_rad_s, **kwargs)


def harmonic_response(rotor: Rotor, loads: Sequence[HarmonicLoad] | HarmonicLoad, speeds_rad_s,
                      *, order: float | None = None, frequency_hz: float | None = None,
                      **kwargs) -> ForcedResponse:
    """Response to harmonic loads at ``order`` times the speed or at ``frequency_hz``."""
    excitation = Excitation.harmonic(loads, order=order, frequency_hz=frequency_hz)
    return forced_response(rotor, excitation, speeds_rad_s, **kwargs)


# -- frequency response functions -----------------------------------------------------------
@dataclass(frozen=True, eq=False)
class FrequencyResponse:
    """Frequency response functions from a unit load at one station (read-only).

    Attributes
    ----------
    speed_rad_s : (P,) array
        Spin speeds [rad/s].
    frequency_hz : (F,) array
        Excitation frequencies [Hz].
    input_station : int
    input_coordinate : str
        ``u``, ``v`` (unit force, N) or ``phi_x``, ``phi_y`` (unit moment, N m).
    stations : (S,) int array
        Output stations.
    receptance : (P, F, S, 4) complex array
        ``u, v`` [m] and ``phi_x, phi_y`` [rad] per unit input.
    """

    speed_rad_s: np.ndarray
    frequency_hz: np.ndarray
    input_station: int
    input_coordinate: str
    stations: np.ndarray
    receptance: np.ndarray

    def __post_init__(self) -> None:
        for key in ("speed_rad_s", "frequency_hz", "stations", "receptance"):
            getattr(self, key).setflags(write=False)

    @property
    def input_unit(self) -> str:
        """``"N"`` for a force input, ``"N m"`` for a moment."""
        return "N" if self.input_coordinate in ("u", "v") else "N m"

    def plot(self, **kwargs):
        """Draw it: :func:`bladeshaft.plot.frf_diagram`."""
        from . import plot

        return plot.frf_diagram(self, **kwargs)

    def to_xarray(self):
        """An :class:`xarray.Dataset` (dims ``speed``, ``frequency``, ``station``)."""
        import xarray as xr

        coords = {"speed": ("speed", self.speed_rad_s, {"units": "rad/s"}),
                  "frequency": ("frequency", self.frequency_hz, {"units": "Hz"}),
                  "station": ("station", self.stations)}
        data = {}
        for j, dof in enumerate(RESPONSE_DOFS):
            unit = ("m" if j < 2 else "rad") + "/" + self.input_unit
            h = self.receptance[:, :, :, j]
            data[f"{dof}_amplitude"] = (("speed", "frequency", "station"), np.abs(h),
                                        {"units": unit})
            data[f"{dof}_phase"] = (("speed", "frequency", "station"), np.angle(h),
                                    {"units": "rad"})
        return xr.Dataset(data, coords=coords,
                          attrs={"input_station": self.input_station,
                                 "input_coordinate": self.input_coordinate})


def frequency_response(
    rotor: Rotor,
    speeds_rad_s,
    frequencies_hz,
    *,
    input_station: int | None = None,
    input_coordinate: str = "u",
    stations: Sequence[int] | None = None,
    **assembly_options,
) -> FrequencyResponse:
    """Receptances at ``stations`` per unit load at ``input_station``, fixed in space.

    Parameters
    ----------
    rotor : Rotor
    speeds_rad_s : array_like
        Spin speeds [rad/s] (one FRF each).
    frequencies_hz : array_like
        Excitation frequencies [Hz], >= 0.
    input_station : int, optional
        Where the unit load acts (``None``: the hub of a single-station rotor).
    input_coordinate : {"u", "v", "phi_x", "phi_y"}
        A unit force along ``X`` / ``Y`` or a unit moment about ``X`` / ``Y``.
    stations : sequence of int, optional
        Output stations (default every station).
    **assembly_options
        As :func:`forced_response`.
    """
    as_choice(input_coordinate, name="frf input coordinate", choices=RESPONSE_DOFS)
    speeds = _speeds(speeds_rad_s)
    freqs = _speeds(frequencies_hz, "frequencies_hz")
    engine = _Engine(rotor, stations, None, assembly_options)
    dof = RESPONSE_DOFS.index(input_coordinate)
    direction = LOAD_DIRECTIONS[dof % 2]
    unit = HarmonicLoad(direction, force_n=float(dof < 2), moment_n_m=float(dof >= 2),
                        station=input_station)
    excitation = Excitation.harmonic(unit, frequency_hz=1.0, name="frf input")
    engine.check_excitation(excitation)
    check_sweep(speeds.size * freqs.size, engine.poly.n_dof,
                name="frequency response (speeds x frequencies)")
    grid_speed = np.repeat(speeds, freqs.size)
    omega = np.tile(2.0 * np.pi * freqs, speeds.size)
    x_all = engine.solve(grid_speed, omega, excitation.forces(grid_speed, engine.n_all))
    out = np.stack([x_all[:, 4 * s:4 * s + 4] for s in engine.stations], axis=1)
    return FrequencyResponse(
        speed_rad_s=readonly(speeds), frequency_hz=readonly(freqs),
        input_station=int(input_station or 0), input_coordinate=input_coordinate,
        stations=engine.stations.copy(),
        receptance=out.reshape(speeds.size, freqs.size, engine.stations.size, 4))


# -- the crossing table --------------------------------------------------------------------
@dataclass(frozen=True)
class DiskPeak:
    """One flexible disk's peak amplitudes near a crossing, per unit excitation.

    Attributes
    ----------
    index, station : int
    tip_amplitude, max_amplitude : float
        Peak bound at the tip and the largest over the disk's points [m per unit].
    tip_speed_rad_s, max_speed_rad_s : float
        Spin speeds of those peaks [rad/s].
    max_stress : float or None
        Peak von Mises stress amplitude bound [Pa per unit] (FE disks).
    stress_speed_rad_s : float or None
    resonant : bool
        The largest-point amplitude peaks inside the bracket (a resonance); ``False``: it
        grows towards an end of the bracket, the crossing itself is not excited (e.g. a
        backward mode under an unbalance on isotropic supports) and the value is the
        flank of a neighbouring resonance.
    """

    index: int
    station: int
    tip_amplitude: float
    tip_speed_rad_s: float
    max_amplitude: float
    max_speed_rad_s: float
    max_stress: float | None = None
    stress_speed_rad_s: float | None = None
    resonant: bool = True


@dataclass(frozen=True)
class CrossingPeak:
    """One row of the crossing table: a Campbell crossing and how hard it drives the blades.

    Attributes
    ----------
    mode, order : int
        Tracked curve (1-based) and engine order of the crossing.
    speed_rad_s, frequency_hz : float
        The crossing (:func:`bladeshaft.resonance.resonances`).
    whirl : str
    excitation : str
        Name of the excitation of that order (per unit of its :attr:`Excitation.scale`).
    unit : str
        Unit of the excitation (``"kg m"``, ``"N"``, ``"N m"``).
    disks : tuple of DiskPeak
    """

    mode: int
    order: int
    speed_rad_s: float
    frequency_hz: float
    whirl: str
    excitation: str
    unit: str
    disks: tuple[DiskPeak, ...]


def _maximize(fun, grid: np.ndarray, values: np.ndarray) -> tuple[float, float]:
    """Largest value of ``fun`` near the best sample: a bounded search between its neighbours.

    A resonance peak is unimodal in its bracket, so the maximum lies between the
    neighbours of the best sample.
    """
    from scipy.optimize import minimize_scalar

    i = int(np.argmax(values))
    lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, grid.size - 1)]
    best = (float(grid[i]), float(values[i]))
    if hi <= lo:
        return best
    res = minimize_scalar(lambda s: -fun(s), bounds=(lo, hi), method="bounded",
                          options={"xatol": 1e-7 * (hi - lo), "maxiter": 200})
    if -res.fun > best[1]:
        return float(res.x), float(-res.fun)
    return best


def crossing_peaks(
    rotor: Rotor,
    sweep: Sweep,
    resonances: Sequence[Resonance],
    excitations: Sequence[Excitation],
    *,
    speed_range_rad_s: tuple[float, float] | None = None,
    reference_station: int | None = None,
    stresses: Mapping[int, ModalStress] | None = None,
    **assembly_options,
) -> tuple[CrossingPeak, ...]:
    """The crossing table: peak blade amplitudes per unit excitation near each crossing.

    For every crossing of an engine-order line (``resonances`` of ``sweep``) inside
    ``speed_range_rad_s``, and every excitation of that order (an unbalance for order 1,
    harmonic loads of that order; an order with none gets a unit force along ``X`` at
    ``reference_station``), each flexible disk's tip, largest-point and (with a
    :class:`ModalStress`) stress amplitude bound is maximized over the spin speed near the
    crossing: the bracket is one sweep step on either side, cut halfway to the neighbouring
    crossings of the same order, sampled uniformly, then searched (bounded Brent) between
    the neighbours of the best sample. Values are per unit of the excitation's
    :attr:`~Excitation.scale`.

    Parameters
    ----------
    rotor : Rotor
    sweep : Sweep
        The Campbell sweep the crossings come from (its speed step sets the brackets).
    resonances : sequence of Resonance
    excitations : sequence of Excitation
    speed_range_rad_s : (low, high), optional
        Crossings kept (default all).
    reference_station : int, optional
        Station of the unit force of an order without excitation (default the first
        flexible disk's station; the hub of a single-station rotor).
    stresses : mapping of int to ModalStress, optional
    **assembly_options
        As :func:`forced_response`.
    """
    with single_threaded_blas():
        return _crossing_peaks(rotor, sweep, resonances, excitations, speed_range_rad_s,
                               reference_station, stresses, assembly_options)


def _crossing_peaks(rotor, sweep, resonances, excitations, speed_range_rad_s,
                    reference_station, stresses, assembly_options):
    engine = _Engine(rotor, None, stresses, assembly_options)
    if not engine.probes:
        return ()
    if reference_station is None:
        reference_station = None if rotor.is_single_station else engine.probes[0].station
    low, high = speed_range_rad_s if speed_range_rad_s is not None else (-np.inf, np.inf)
    table_low, table_high = 0.0, np.inf
    for b in engine.bearings:
        if b.is_tabulated:
            table_low = max(table_low, float(b.speeds_rad_s[0]))
            table_high = min(table_high, float(b.speeds_rad_s[-1]))
    grid = np.asarray(sweep.speed_rad_s, dtype=float)
    rows = []
    for r in resonances:
        if not low <= r.speed_rad_s <= high:
            continue
        chosen = [e for e in excitations if e.order is not None and e.order == r.order]
        if not chosen:
            chosen = [Excitation.harmonic(HarmonicLoad("x", force_n=1.0,
                                                       station=reference_station),
                                          order=float(r.order),
                                          name=f"unit force x at station "
                                               f"{reference_station or 0}")]
        step = float(np.max(np.diff(grid), initial=0.0))
        if grid.size > 1:
            i = int(np.clip(np.searchsorted(grid, r.speed_rad_s), 1, grid.size - 1))
            step = float(grid[i] - grid[i - 1])
        lo, hi = r.speed_rad_s - step, r.speed_rad_s + step
        for other in resonances:
            gap = other.speed_rad_s - r.speed_rad_s
            if other.order != r.order or abs(gap) <= 1e-9 * max(r.speed_rad_s, 1.0):
                continue
            if gap > 0:
                hi = min(hi, r.speed_rad_s + 0.5 * gap)
            else:
                lo = max(lo, r.speed_rad_s + 0.5 * gap)
        lo, hi = max(lo, table_low, 0.0), min(hi, table_high)
        samples = np.linspace(lo, hi, _PEAK_SAMPLES) if hi > lo else np.array([lo])
        for excitation in chosen:
            engine.check_excitation(excitation)
            rows.append(_crossing_row(engine, r, excitation, samples))
    return tuple(rows)


def _crossing_row(engine: _Engine, r, excitation: Excitation, samples) -> CrossingPeak:
    def state(speeds):
        speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
        omega = excitation.frequency_rad_s(speeds)
        return engine.solve(speeds, omega, excitation.forces(speeds, engine.n_all))

    x_sampled = state(samples)
    scale = 1.0 / excitation.scale
    disks = []
    for probe in engine.probes:
        sampled = probe.evaluate(x_sampled, ("tip",))
        peaks = {}
        tip = lambda s, p=probe: float(p.evaluate(state(s), ("tip",))["tip"][0])  # noqa: E731
        speed, value = _maximize(tip, samples, sampled["tip"])
        peaks["tip"] = (speed, value * scale)
        for key in ("max", "stress"):
            if key == "stress" and probe.stress is None:
                peaks[key] = (None, None)
                continue
            # the search runs on the points largest near the best samples (the shape of a
            # resonance does not change across its peak); the value reported is the
            # largest over every point at the speed found
            every = probe.bounds(x_sampled, key)
            sampled[key] = every.max(axis=1)
            near = np.argsort(sampled[key])[-3:]
            candidates = np.unique(np.argsort(every[near], axis=1)[:, -_CANDIDATES:])
            fun = lambda s, key=key, p=probe, c=candidates: float(  # noqa: E731
                p.bounds(state(s), key, c).max())
            speed, _ = _maximize(fun, samples, sampled[key])
            peaks[key] = (speed, float(probe.bounds(state(speed), key).max()) * scale)
        best = int(np.argmax(sampled["max"]))
        disks.append(DiskPeak(
            index=probe.index, station=probe.station,
            tip_amplitude=peaks["tip"][1], tip_speed_rad_s=peaks["tip"][0],
            max_amplitude=peaks["max"][1], max_speed_rad_s=peaks["max"][0],
            max_stress=peaks["stress"][1], stress_speed_rad_s=peaks["stress"][0],
            resonant=bool(samples.size > 2 and 0 < best < samples.size - 1)))
    return CrossingPeak(mode=int(r.mode), order=int(r.order), speed_rad_s=float(r.speed_rad_s),
                        frequency_hz=float(r.frequency_hz), whirl=str(r.whirl),
                        excitation=excitation.name, unit=excitation.unit, disks=tuple(disks))

