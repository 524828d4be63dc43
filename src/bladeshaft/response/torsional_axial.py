r"""Forced response of the axial/torsional coordinates: harmonic torque and thrust.

The loads (:class:`TorsionalAxialLoad`) are a harmonic axial force ``F`` [N] along ``+Z``
and/or a harmonic torque ``T`` [N m] about ``+Z`` (positive in the sense of the spin) at a
station, at a frequency ``w = k Omega`` (an engine order: a torque ripple of ``k`` per
revolution) or a fixed ``w = 2 pi f_0`` (the electrical torque of a generator at twice the
grid frequency). On the system of :func:`bladeshaft.torsional_axial.
assemble_torsional_axial` (every station's ``w, theta_z``, then each flexible disk's ND = 0
mode coordinates) the steady state at spin speed ``Omega`` is the direct solve

    X = (K(Omega) + i w C(Omega) - w^2 M)^-1 F,

with the convention of :mod:`bladeshaft.response` (``x(t) = Re(X e^{i w t})``, the phase
``angle(X)``). ``w``, ``theta_z`` and the ND = 0 fields are invariant under the spin
(theory note, section 12), so the fixed and rotating frames see the same amplitudes at the
same frequency ``w``: unlike the ND = 1 blades of the lateral response there is no forward
and backward part, and a fixed-frequency load meets a speed-independent system on a rotor
of rigid disks (the speed enters only through the flexible disks' Coriolis, spin softening
and centrifugal stiffening).

Outputs (:class:`TorsionalAxialResponse`): every station's ``w`` [m] and ``theta_z``
[rad]; the torque each shaft span carries, ``T = G J dtheta/dz`` summed over the span's
elements (``(G J / L) (theta_b - theta_a)``, its elastic, twist-induced part; positive for
a twist growing along ``+Z``), and each torsional coupling's ``(k + i w c)(theta_b -
theta_a)``; and for each flexible disk (:class:`NodalDiameterZeroBlades`) its ND = 0
modal amplitudes ``q_n`` and the elastic displacement of its points relative to the hub
frame, ``D_p = sum_n q_n psi_n[p]`` (disk frame, the mode shapes of
:class:`~bladeshaft.disk_nd0.ZeroNodalDiameterModes`), whose peak over a period is the
major semi-axis of the ellipse ``Re(D_p e^{i w t})``, ``sqrt((|D|^2 + |D . D|) / 2)``
(:func:`~bladeshaft.response.ellipse_peak`): exact (not a bound, as for ND = 1, since one
frequency only) and the same on every blade (the field is sector-invariant).

All SI: m, rad, N, N m, rad/s, Hz.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from .._validate import as_bool, as_float, as_int, readonly
from ..errors import ModelError, SolverError
from ..limits import MAX_ENGINE_ORDER, check_sweep
from ..model import MountedDisk, Rotor
from ..solve import single_threaded_blas
from .blades import ellipse_peak
from .steady_state import _speeds
from .system import RESIDUAL_BOUND

__all__ = ["TORSIONAL_AXIAL_LOAD_DIRECTIONS", "NodalDiameterZeroBlades", "TorsionalAxialLoad",
           "TorsionalAxialResponse", "torsional_axial_peak_speeds", "torsional_axial_response"]

PEAK_ZOOM_POINTS = 11
"""Speeds of each zoom of :func:`torsional_axial_peak_speeds` (the bracket shrinks 5-fold)."""

PEAK_RTOL = 1e-7
"""The zoom stops when the bracket is this narrow relative to its speed."""

_CHUNK_BYTES = 64 * 1024**2  # complex fields of the points evaluated at once

MAX_PEAKS = 50
"""Most peaks :func:`torsional_axial_peak_speeds` refines (the largest first)."""

TORSIONAL_AXIAL_LOAD_DIRECTIONS = ("axial", "torsion")
"""The model file's ``[[harmonic_load]] direction`` of these loads: an axial force
(``force_n``) or a torque (``moment_n_m``); ``"x"`` and ``"y"`` stay the lateral ones."""


@dataclass(frozen=True)
class TorsionalAxialLoad:
    """A harmonic axial force and/or torque at a station (module docstring).

    Parameters
    ----------
    station : int
        Station index (not clamped; checked against the rotor by the solve).
    axial_force_n : float
        Force amplitude along ``+Z`` [N], on the station's ``w``.
    torque_n_m : float
        Torque amplitude about ``+Z`` [N m], on the station's ``theta_z``.
    phase_rad : float
        Phase of both at ``t = 0`` [rad].
    order : float, optional
        Frequency ``w = order * Omega`` (an engine order, > 0, at most
        :data:`~bladeshaft.limits.MAX_ENGINE_ORDER`); or
    frequency_hz : float, optional
        a fixed frequency [Hz], > 0. Exactly one of the two.
    """

    station: int
    axial_force_n: float = 0.0
    torque_n_m: float = 0.0
    phase_rad: float = 0.0
    order: float | None = None
    frequency_hz: float | None = None

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        set_(self, "station", as_int(self.station, name="torsional_axial_load.station",
                                     minimum=0))
        for key in ("axial_force_n", "torque_n_m", "phase_rad"):
            set_(self, key, as_float(getattr(self, key), name=f"torsional_axial_load.{key}"))
        if self.axial_force_n == 0.0 and self.torque_n_m == 0.0:
            raise ModelError("torsional_axial_load: give a nonzero axial_force_n (N) or "
                             "torque_n_m (N m); a load of zero excites nothing")
        if (self.order is None) == (self.frequency_hz is None):
            raise ModelError("torsional_axial_load: give exactly one of order (times the "
                             "speed) and frequency_hz (fixed)")
        if self.order is not None:
            set_(self, "order", as_float(self.order, name="torsional_axial_load.order",
                                         positive=True, maximum=MAX_ENGINE_ORDER))
        else:
            set_(self, "frequency_hz", as_float(self.frequency_hz,
                                                name="torsional_axial_load.frequency_hz",
                                                positive=True))

    @property
    def line(self) -> str:
        """``"2x"`` or ``"100 Hz"``: the excitation line it lies on."""
        return f"{self.order:g}x" if self.order is not None else f"{self.frequency_hz:g} Hz"

    def frequency_rad_s(self, speeds_rad_s) -> np.ndarray:
        """Excitation frequency ``w`` [rad/s] at each spin speed."""
        speeds = np.asarray(speeds_rad_s, dtype=float)
        if self.order is not None:
            return self.order * speeds
        return np.full(speeds.shape, 2.0 * np.pi * self.frequency_hz)


@dataclass(frozen=True, eq=False)
class NodalDiameterZeroBlades:
    """The ND = 0 response of one flexible disk's blades (module docstring).

    Attributes
    ----------
    index, station : int
        The disk's index in ``Rotor.disks`` and its station.
    name : str
        Its coordinate prefix (``"fan"``, else ``"disk<index>"``).
    modal_amplitude : (K, b) complex array
        The ND = 0 mode coordinates ``q_n`` (unit modal mass: [kg^0.5 m]).
    tip_point : int
        The point of largest radius (the first such; every blade's tip has the same
        amplitude).
    tip_position_m : (3,) array
        Its position in the disk frame [m].
    tip_displacement_m : (K, 3) complex array
        Its elastic displacement relative to the hub frame, disk-frame components [m].
    tip_amplitude_m : (K,) array
        Its peak ``max_t |d(t)|`` [m].
    max_amplitude_m : (K,) array
        The largest peak over every point of the disk [m].
    max_point : (K,) int array
        Where.
    """

    index: int
    station: int
    name: str
    modal_amplitude: np.ndarray
    tip_point: int
    tip_position_m: np.ndarray
    tip_displacement_m: np.ndarray
    tip_amplitude_m: np.ndarray
    max_amplitude_m: np.ndarray
    max_point: np.ndarray

    def __post_init__(self) -> None:
        for key in ("modal_amplitude", "tip_position_m", "tip_displacement_m",
                    "tip_amplitude_m", "max_amplitude_m", "max_point"):
            getattr(self, key).setflags(write=False)


@dataclass(frozen=True, eq=False)
class TorsionalAxialResponse:
    """The axial/torsional steady state under loads of one frequency, over speed.

    Attributes
    ----------
    loads : tuple of TorsionalAxialLoad
    speed_rad_s : (K,) array
        Spin speeds [rad/s].
    frequency_hz : (K,) array
        Excitation frequency at each speed [Hz].
    stations : (S,) int array
        Every station of the rotor (clamped ones zero).
    station_z_m : (S,) array
        Their axial positions [m].
    axial_m : (K, S) complex array
        Complex amplitude of ``w`` [m].
    twist_rad : (K, S) complex array
        Complex amplitude of ``theta_z`` [rad].
    span_torque_n_m : (K, S - 1) complex array
        The shaft's torque in each span ``k`` (stations ``k``, ``k + 1``), ``(G J / L)
        (theta_{k+1} - theta_k)`` [N m] (module docstring).
    coupling_torque_n_m : (K, C) complex array
        Each torsional coupling's torque ``(k + i w c)(theta_b - theta_a)`` [N m], in the
        order of ``Rotor.torsional_couplings``.
    blades : tuple of NodalDiameterZeroBlades
        Every flexible disk (each has its ND = 0 set in this model).
    coordinates : tuple of str
        The solved coordinates (:func:`~bladeshaft.torsional_axial.
        assemble_torsional_axial`: clamped stations removed).
    vector : (K, N) complex array
        Their amplitudes.
    relative_residual : (K,) array
        Normwise backward error of each speed's solve
        (:data:`~bladeshaft.response.system.RESIDUAL_BOUND`); inf where an amplitude is not
        finite.
    """

    loads: tuple[TorsionalAxialLoad, ...]
    speed_rad_s: np.ndarray
    frequency_hz: np.ndarray
    stations: np.ndarray
    station_z_m: np.ndarray
    axial_m: np.ndarray
    twist_rad: np.ndarray
    span_torque_n_m: np.ndarray
    coupling_torque_n_m: np.ndarray
    blades: tuple[NodalDiameterZeroBlades, ...]
    coordinates: tuple[str, ...]
    vector: np.ndarray = field(repr=False)
    relative_residual: np.ndarray = field(repr=False)

    def __post_init__(self) -> None:
        for key in ("speed_rad_s", "frequency_hz", "stations", "station_z_m", "axial_m",
                    "twist_rad", "span_torque_n_m", "coupling_torque_n_m", "vector",
                    "relative_residual"):
            getattr(self, key).setflags(write=False)

    @property
    def order(self) -> float | None:
        """The loads' engine order (``None`` for a fixed frequency)."""
        return self.loads[0].order

    @property
    def fixed_frequency_hz(self) -> float | None:
        """The loads' fixed frequency [Hz] (``None`` for an engine order)."""
        return self.loads[0].frequency_hz

    @property
    def line(self) -> str:
        """``"2x"`` or ``"100 Hz"``."""
        return self.loads[0].line

    @property
    def verified(self) -> np.ndarray:
        """(K,) mask of the speeds whose solve is within its bound."""
        return self.relative_residual <= RESIDUAL_BOUND


def _check_loads(loads, rotor: Rotor) -> tuple[TorsionalAxialLoad, ...]:
    if isinstance(loads, TorsionalAxialLoad):
        loads = (loads,)
    loads = tuple(loads)
    if not loads:
        raise ModelError("a torsional/axial response needs at least one TorsionalAxialLoad")
    for i, load in enumerate(loads):
        if not isinstance(load, TorsionalAxialLoad):
            raise ModelError(f"loads[{i}] must be a TorsionalAxialLoad; got "
                             f"{type(load).__name__}")
        if load.station >= rotor.n_stations:
            raise ModelError(f"torsional_axial_load {i + 1}: station {load.station} is not a "
                             f"station index 0..{rotor.n_stations - 1}")
        if load.station in rotor.clamped_stations:
            raise ModelError(f"torsional_axial_load {i + 1}: station {load.station} is "
                             "clamped; a load there is carried by the clamp and moves nothing")
        if (load.order, load.frequency_hz) != (loads[0].order, loads[0].frequency_hz):
            raise ModelError(f"torsional_axial_load {i + 1} is on the {load.line} line, load 1 "
                             f"on {loads[0].line}: the loads of one response act at one "
                             "frequency (solve each line on its own)")
    return loads


def _relative_residual(dyn: np.ndarray, force: np.ndarray, x: np.ndarray) -> float:
    """``||F - D X|| / (||D|| ||X|| + ||F||)``, ``F`` and ``X`` scaled by ``max |F|``."""
    if not np.all(np.isfinite(x)):
        return float("inf")
    size = float(np.max(np.abs(force)))
    f, y = force / size, x / size
    with np.errstate(all="ignore"):
        r = np.linalg.norm(f - dyn @ y)
        scale = np.linalg.norm(dyn) * np.linalg.norm(y) + np.linalg.norm(f)
    return float(r / scale) if np.isfinite(r) else float("inf")


def _static_on_free_rotor(mats, speed: float, force: np.ndarray, line: str):
    """A static (0 Hz) load on a rotor free in twist or axial translation.

    ``K`` is singular on the rigid-body modes ``R``: a load with a net torque or thrust
    (``R^T F`` not 0) accelerates the rotor without bound and has no steady state (refused
    by name; round-off would otherwise give a huge, "verified" twist); a self-equilibrated
    one deforms it, up to a rigid-body motion, taken as the one with no net mass-weighted
    rigid-body component (``R^T M X = 0``).
    """
    rigid = mats.rigid_body_modes
    net = np.abs(rigid.T @ force)
    scale = np.linalg.norm(force) * np.linalg.norm(rigid, axis=0)
    if np.any(net > 1e-9 * scale):
        raise SolverError(f"at {speed:g} rad/s the {line} load is static (0 Hz) and has a "
                          "net torque or thrust on a rotor free in twist or axial "
                          "translation (a rigid-body mode: nothing carries a steady load, "
                          "there is no steady state); start the response speeds above 0 or "
                          "restrain the rotor (a bearing's torsional_stiffness_n_m_rad or "
                          "kzz)")
    stiffness = mats.stiffness.astype(complex)
    x = np.linalg.lstsq(stiffness, force, rcond=None)[0]
    mr = mats.mass @ rigid
    x = x - rigid @ np.linalg.solve(rigid.T @ mr, mr.T @ x)
    return x, _relative_residual(stiffness, force, x)


def _solve_one(mats, speed: float, w: float, force: np.ndarray, line: str):
    """``(X, relative residual)`` of ``(K + i w C - w^2 M) X = F`` at one speed."""
    with np.errstate(over="ignore", invalid="ignore"):
        dyn = mats.stiffness + 1j * w * mats.damping - w * w * mats.mass
    if not np.all(np.isfinite(dyn)):
        raise ModelError(f"at {speed:g} rad/s the excitation frequency {w:g} rad/s ({line}) "
                         "puts the dynamic stiffness beyond floating-point range: an "
                         "impossible order or frequency_hz")
    rigid = mats.rigid_body_modes
    if w == 0.0 and rigid is not None and rigid.shape[1]:
        return _static_on_free_rotor(mats, speed, force, line)
    try:
        x = np.linalg.solve(dyn, force)
    except np.linalg.LinAlgError:  # LAPACK met an exactly zero pivot
        raise SolverError(f"the torsional/axial dynamic stiffness is singular at {speed:g} "
                          f"rad/s, excitation frequency {w:g} rad/s ({line}): an undamped "
                          "natural frequency exactly there; give the rotor damping or move "
                          "the speed") from None
    return x, _relative_residual(dyn, force, x)


def _blades(rotor: Rotor, coordinates: tuple[str, ...], vectors: np.ndarray):
    from ..torsional_axial import _disk_prefix

    out = []
    for i, disk in enumerate(rotor.disks):
        if not isinstance(disk, MountedDisk):
            continue
        nd0 = disk.nd0
        prefix = _disk_prefix(i, disk)
        cols = [coordinates.index(f"{prefix}.q0_{n + 1}") for n in range(nd0.n_modes)]
        q = vectors[:, cols]                                   # (K, b)
        modes = np.asarray(nd0.modes)                          # (P, 3, b)
        radius = np.hypot(nd0.nodes[:, 0], nd0.nodes[:, 1])
        tip = int(np.argmax(radius))
        tip_d = q @ modes[tip].T                               # (K, 3)
        # every point's peak, in chunks of speeds: (K, P, 3) complex fields of a large FE
        # disk would not fit in memory at once
        peaks = np.empty((q.shape[0], modes.shape[0]))
        chunk = max(1, _CHUNK_BYTES // (16 * 3 * modes.shape[0]))
        for start in range(0, q.shape[0], chunk):
            part = slice(start, start + chunk)
            every = np.einsum("pib,kb->kpi", modes, q[part])   # (k, P, 3)
            peaks[part] = ellipse_peak(every, axis=2)
        out.append(NodalDiameterZeroBlades(
            index=i, station=disk.station, name=prefix, modal_amplitude=np.array(q),
            tip_point=tip, tip_position_m=np.array(nd0.nodes[tip], dtype=float),
            tip_displacement_m=np.array(tip_d), tip_amplitude_m=ellipse_peak(tip_d, axis=1),
            max_amplitude_m=peaks.max(axis=1), max_point=np.argmax(peaks, axis=1)))
    return tuple(out)


def _span_stiffness(rotor: Rotor) -> np.ndarray:
    """``(S - 1,)`` torsional stiffness ``G J / L`` of each span [N m/rad] (its elements')."""
    from ..shaft import shaft_axial_torsion

    k = shaft_axial_torsion(rotor.shaft).stiffness
    n = rotor.n_stations
    # the span's off-diagonal twist entry is minus the sum of its elements' G J / L
    return np.array([-float(k[2 * s + 1, 2 * s + 3]) for s in range(n - 1)])


def torsional_axial_response(rotor: Rotor, loads: Sequence[TorsionalAxialLoad] |
                             TorsionalAxialLoad, speeds_rad_s, *, coriolis: bool = True,
                             stiffening: bool = True) -> TorsionalAxialResponse:
    """Steady state of the axial/torsional coordinates under ``loads`` (module docstring).

    Parameters
    ----------
    rotor : Rotor
        As :func:`bladeshaft.torsional_axial.assemble_torsional_axial` (a shaft of beam
        elements; every flexible disk with its ``nd0`` set).
    loads : TorsionalAxialLoad or sequence of them
        Acting together: all on one line (the same ``order`` or ``frequency_hz``).
    speeds_rad_s : array_like
        Spin speeds [rad/s], >= 0.
    coriolis, stiffening : bool
        As :func:`~bladeshaft.torsional_axial.assemble_torsional_axial`.

    Returns
    -------
    TorsionalAxialResponse

    Raises
    ------
    ModelError
        For a load at a clamped station or one the rotor lacks, loads on different lines,
        or a dynamic stiffness beyond floating-point range (an impossible frequency).
    SolverError
        Where the dynamic stiffness is exactly singular: an undamped natural frequency at
        the excitation frequency. A nearly singular one gives finite, large amplitudes
        whose ``relative_residual`` says whether they can be trusted.
    """
    from ..torsional_axial import assemble_torsional_axial, torsional_axial_coordinate_names

    if not isinstance(rotor, Rotor):
        raise ModelError(f"rotor must be a Rotor; got {type(rotor).__name__}")
    loads = _check_loads(loads, rotor)
    speeds = _speeds(speeds_rad_s)
    coriolis, stiffening = (as_bool(coriolis, name="coriolis"),
                            as_bool(stiffening, name="stiffening"))
    omega = loads[0].frequency_rad_s(speeds)
    first = assemble_torsional_axial(rotor, float(speeds[0]), coriolis=coriolis,
                                     stiffening=stiffening)
    names = first.coordinates
    check_sweep(speeds.size, len(names), name="torsional/axial response speeds_rad_s")
    force = np.zeros(len(names), dtype=complex)
    for load in loads:
        turn = np.exp(1j * load.phase_rad)
        force[names.index(f"w_{load.station}")] += load.axial_force_n * turn
        force[names.index(f"theta_z_{load.station}")] += load.torque_n_m * turn
    # only the flexible disks' terms depend on the speed: a rotor of rigid disks is
    # assembled once (its matrices are the same at every speed, theory note section 12)
    depends = any(isinstance(d, MountedDisk) for d in rotor.disks)
    x = np.zeros((speeds.size, len(names)), dtype=complex)
    residual = np.zeros(speeds.size)
    with single_threaded_blas():  # small dense solves; the thread switch paid once
        for k, speed in enumerate(speeds):
            mats = (assemble_torsional_axial(rotor, float(speed), coriolis=coriolis,
                                             stiffening=stiffening) if depends and k else first)
            x[k], residual[k] = _solve_one(mats, float(speed), float(omega[k]), force,
                                           loads[0].line)
    n = rotor.n_stations
    full = np.zeros((speeds.size, 2 * n), dtype=complex)   # clamped stations stay zero
    station_index = {name: j for j, name in enumerate(torsional_axial_coordinate_names(n))}
    for j, name in enumerate(names):
        if name in station_index:
            full[:, station_index[name]] = x[:, j]
    axial, twist = full[:, 0::2], full[:, 1::2]
    span = _span_stiffness(rotor)[None, :] * np.diff(twist, axis=1)
    couplings = np.zeros((speeds.size, len(rotor.torsional_couplings)), dtype=complex)
    for j, c in enumerate(rotor.torsional_couplings):
        couplings[:, j] = ((c.stiffness_n_m_rad + 1j * omega * c.damping_n_m_s_rad)
                           * (twist[:, c.station_b] - twist[:, c.station_a]))
    return TorsionalAxialResponse(
        loads=loads, speed_rad_s=readonly(speeds), frequency_hz=omega / (2.0 * np.pi),
        stations=np.arange(n), station_z_m=np.array(rotor.positions_m, dtype=float),
        axial_m=axial, twist_rad=twist, span_torque_n_m=span, coupling_torque_n_m=couplings,
        blades=_blades(rotor, names, x), coordinates=names, vector=x,
        relative_residual=residual)


def _peak_quantities(r: TorsionalAxialResponse) -> np.ndarray:
    """``(K, Q)``: the largest ``|theta_z|``, the largest ``|w|``, each disk's tip peak."""
    cols = [np.abs(r.twist_rad).max(axis=1), np.abs(r.axial_m).max(axis=1)]
    cols += [b.tip_amplitude_m for b in r.blades]
    return np.stack(cols, axis=1)


def torsional_axial_peak_speeds(rotor: Rotor, response: TorsionalAxialResponse, *,
                                coriolis: bool = True, stiffening: bool = True) -> np.ndarray:
    """Speeds that resolve every peak of ``response`` between its sweep's speeds [rad/s].

    Each interior local maximum of the largest twist, the largest axial amplitude or a
    disk's blade tip amplitude (over ``response``'s speeds, which must increase) is
    bracketed by its two neighbours and zoomed on the direct solve: :data:`PEAK_ZOOM_POINTS`
    speeds across the bracket, the bracket then the two around the largest, until it is
    :data:`PEAK_RTOL` of the speed wide (at most :data:`MAX_PEAKS` peaks, the largest
    first; an undamped peak's zoom stops before the speed where the dynamic stiffness is
    exactly singular). Every speed solved on the way is returned (sorted, without those of
    ``response``), so a response over their union draws each peak as it is and holds its
    top to the zoom's precision, whatever the grid (the lateral response's refinement
    finds its peaks from the Campbell resonances instead, :mod:`bladeshaft.response.
    criteria`).

    Parameters
    ----------
    rotor : Rotor
        The rotor ``response`` was solved on.
    response : TorsionalAxialResponse
    coriolis, stiffening : bool
        As the response was solved.
    """
    if not isinstance(response, TorsionalAxialResponse):
        raise ModelError(f"response must be a TorsionalAxialResponse; got "
                         f"{type(response).__name__}")
    speeds = response.speed_rad_s
    if speeds.size < 3 or np.any(np.diff(speeds) <= 0):
        return np.zeros(0)
    values = _peak_quantities(response)
    values = np.where(response.verified[:, None], values, 0.0)
    found = []
    for j in range(values.shape[1]):
        v = values[:, j]
        inner = np.flatnonzero((v[1:-1] > v[:-2]) & (v[1:-1] >= v[2:])) + 1
        found += [(float(v[i]), int(i), j) for i in inner if v[i] > 0]
    found.sort(reverse=True)
    extra = []
    for _, i, j in found[:MAX_PEAKS]:
        lo, hi = float(speeds[i - 1]), float(speeds[i + 1])
        while hi - lo > PEAK_RTOL * max(abs(hi), 1.0):
            grid = np.linspace(lo, hi, PEAK_ZOOM_POINTS)
            try:
                zoom = torsional_axial_response(rotor, response.loads, grid,
                                                coriolis=coriolis, stiffening=stiffening)
            except SolverError:  # an undamped peak: its top is a singularity, kept unsolved
                break
            v = np.where(zoom.verified, _peak_quantities(zoom)[:, j], 0.0)
            m = int(np.argmax(v))
            extra.append(grid)
            lo, hi = float(grid[max(m - 1, 0)]), float(grid[min(m + 1, grid.size - 1)])
    if not extra:
        return np.zeros(0)
    return np.setdiff1d(np.unique(np.concatenate(extra)), speeds)
