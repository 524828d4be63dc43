"""Unbalance response of a coupled rotor: each spool's unbalance at its own frequency.

An unbalance on a spool turning at ``r Omega`` (``Omega`` the reference speed) is a force
``m e (r Omega)^2`` that turns with that spool: at the frequency ``|r| Omega``, forward
(with ``+Z``) when ``r > 0``, backward when ``r < 0``. With ``x(t) = Re(X e^(i w t))``,
``w = |r| Omega``, its amplitudes on the station's ``u, v`` are ``F, -i F`` with
``F = m e w^2 e^(i phase)`` for ``r > 0`` and ``F, +i F`` with ``F = m e w^2 e^(-i phase)``
for ``r < 0`` (the phase measured in the rotor from ``X`` towards ``Y`` at ``t = 0``, as
:class:`~bladeshaft.response.Unbalance`'s). The unbalances of two spools excite two
frequencies at each speed: the steady state is the sum of one response per spool (each
a :class:`SpoolUnbalanceResponse`), never one phasor. Each is solved directly on the
coupled rotor's sparse dynamic stiffness ``K + i w C - w^2 M`` at the reference speed
(:func:`bladeshaft.coupled.coupled_coefficients`, massless coordinates kept), with its
normwise backward error.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import scipy.sparse.linalg as spla

from .._validate import as_array, as_choice, as_int, freeze
from ..coupled import coupled_coefficients, spool_coordinate_names
from ..errors import ModelError
from ..limits import check_sweep
from ..model.scales import checks_scales
from ..model.spools import SPOOL_SEPARATOR, CoupledRotor
from .blades import BladeResponse, DiskProbe, blade_results
from .excitations import Excitation, Unbalance
from .steady_state import _speeds, orbit_axes
from .system import RESIDUAL_BOUND

__all__ = ["SpoolFrequencyResponse", "SpoolHarmonicResponse", "SpoolUnbalanceResponse",
           "spool_frequency_response", "spool_harmonic_response", "spool_unbalance_response"]

_DOFS = ("u", "v", "phi_x", "phi_y")


@dataclass(frozen=True, eq=False)
class SpoolUnbalanceResponse:
    """Steady state of one spool's unbalances over the reference speed (read-only arrays).

    Attributes
    ----------
    shaft : str
        The spool whose unbalances these are.
    speed_ratio : float
        Its speed ratio (the sign: the sense its unbalance turns).
    speed_rad_s : (K,) array
        Reference speeds [rad/s].
    frequency_hz : (K,) array
        The excitation frequency ``|r| Omega / 2 pi`` [Hz].
    coordinates : tuple of str
        Every coordinate of every spool (``lp.u_3``; clamped ones included, zero).
    vector : (K, N) complex array
        Amplitudes ``X``, ``x(t) = Re(X e^(i 2 pi f t))`` [m, rad, modal].
    relative_residual : (K,) array
        Normwise backward error of each point's solve.
    blades : dict of str to tuple of BladeResponse
        Per spool, the blade amplitudes of each of its flexible disks with modes
        (:class:`~bladeshaft.response.BladeResponse`; ``index`` counts into that spool's
        ``disks``; the disk-frame frequencies with that spool's own spin).
    """

    shaft: str
    speed_ratio: float
    speed_rad_s: np.ndarray
    frequency_hz: np.ndarray
    coordinates: tuple[str, ...]
    vector: np.ndarray
    relative_residual: np.ndarray
    blades: dict[str, tuple[BladeResponse, ...]]

    def __post_init__(self) -> None:
        freeze(self, "speed_rad_s", "frequency_hz", "vector", "relative_residual")

    @property
    def verified(self) -> np.ndarray:
        """(K,) mask of the points whose backward error is within the bound."""
        return self.relative_residual <= RESIDUAL_BOUND

    def station(self, shaft: str, station: int) -> np.ndarray:
        """(K, 4) complex amplitudes of ``u, v, phi_x, phi_y`` of a spool's station.

        Raises
        ------
        ModelError
            If the spool has no such station.
        """
        names = {n: i for i, n in enumerate(self.coordinates)}
        out = []
        for dof in ("u", "v", "phi_x", "phi_y"):
            index = names.get(f"{shaft}{SPOOL_SEPARATOR}{dof}_{station}",
                              names.get(f"{shaft}{SPOOL_SEPARATOR}{dof}")
                              if station == 0 else None)
            if index is None:
                raise ModelError(f"the response has no station {station} of spool "
                                 f"{shaft!r}")
            out.append(self.vector[:, index])
        return np.stack(out, axis=1)

    def orbit(self, shaft: str, station: int):
        """``(major, minor, angle_rad, forward)`` of a station's orbits at every speed.

        As :func:`bladeshaft.response.steady_state.orbit_axes`: semi-axes [m], the major
        axis's angle from ``X``, and whether the orbit turns with ``+Z``.
        """
        amp = self.station(shaft, station)
        return orbit_axes(amp[:, 0], amp[:, 1])


def _unbalance_forces(coupled: CoupledRotor, shaft: str, unbalances, speeds, names):
    spool = coupled.spool(shaft)
    rotor, r = spool.rotor, spool.speed_ratio
    w = np.abs(r) * speeds
    index = {n: i for i, n in enumerate(names)}
    out = np.zeros((speeds.size, len(names)), dtype=complex)
    layout = rotor.layout
    for k, u in enumerate(unbalances):
        if not isinstance(u, Unbalance):
            raise ModelError(f"unbalances[{shaft!r}][{k}] must be an Unbalance; got "
                             f"{type(u).__name__}")
        station = 0 if u.station is None else u.station
        if u.station is None and rotor.n_stations != 1:
            raise ModelError(f"unbalances[{shaft!r}][{k}]: spool {shaft!r} has "
                             f"{rotor.n_stations} stations: give the unbalance's station")
        if not 0 <= station < rotor.n_stations:
            raise ModelError(f"unbalances[{shaft!r}][{k}].station must be a station of "
                             f"spool {shaft!r}, 0..{rotor.n_stations - 1}; got {station}")
        if station in rotor.clamped_stations:
            raise ModelError(f"unbalances[{shaft!r}][{k}]: station {station} of spool "
                             f"{shaft!r} is clamped; the clamp carries the load")
        sense = 1.0 if r > 0 else -1.0  # the force turns with its spool
        with np.errstate(over="ignore", invalid="ignore"):
            f = u.magnitude_kg_m * w**2 * np.exp(1j * sense * u.phase_rad)
        if not np.all(np.isfinite(f)):
            raise ModelError(f"unbalances[{shaft!r}][{k}]: the force m e (r Omega)^2 is "
                             "beyond floating-point range: an impossible unbalance or speed")
        for dof, factor in (("u", 1.0), ("v", -1j * sense)):
            (name,) = spool_coordinate_names(spool, [layout.names[layout.dof(station, dof)]])
            out[:, index[name]] += factor * f
    return out


@checks_scales
def spool_unbalance_response(
    coupled: CoupledRotor,
    unbalances: Mapping[str, Sequence[Unbalance] | Unbalance],
    speeds_rad_s,
    **assembly_options,
) -> tuple[SpoolUnbalanceResponse, ...]:
    """Steady state of unbalances on several spools: one response per spool (module docstring).

    Parameters
    ----------
    coupled : CoupledRotor
    unbalances : mapping of str to Unbalance or sequence of Unbalance
        Per spool name, its unbalances (stations numbered on that spool).
    speeds_rad_s : array_like
        Reference speeds [rad/s], >= 0.
    **assembly_options
        ``coriolis``, ``centrifugal_stiffening``, ``stiffening_source`` (fixed frame).

    Returns
    -------
    tuple of SpoolUnbalanceResponse
        In the order of ``unbalances``.
    """
    if not isinstance(coupled, CoupledRotor):
        raise ModelError(f"spool_unbalance_response takes a CoupledRotor; got "
                         f"{type(coupled).__name__} (one rotor: unbalance_response)")
    if not isinstance(unbalances, Mapping) or not unbalances:
        raise ModelError("unbalances must map spool names to their unbalances, e.g. "
                         "{'lp': [Unbalance(1e-4, station=2)]}")
    speeds = _speeds(speeds_rad_s)
    poly = coupled_coefficients(coupled, condense=False, **assembly_options)
    check_sweep(speeds.size, poly.n_dof, name="response speeds_rad_s")
    names = poly.all_coordinates if poly.expansion is not None else poly.coordinates
    lift = poly.expansion  # (N, n): kept coordinates onto all, clamped ones zero
    probes = _probes(coupled, names)
    out = []
    for shaft, given in unbalances.items():
        if shaft not in coupled.names:
            raise ModelError(f"unbalances names {shaft!r}, which is not a spool; the spools "
                             f"are {list(coupled.names)}")
        given = (given,) if isinstance(given, Unbalance) else tuple(given)
        ratio = coupled.spool(shaft).speed_ratio
        forces_all = _unbalance_forces(coupled, shaft, given, speeds, names)
        forces = forces_all if lift is None else forces_all @ lift
        omega = abs(ratio) * speeds
        x_all, residual = _solve(poly, speeds, omega, forces)
        out.append(SpoolUnbalanceResponse(
            shaft=shaft, speed_ratio=ratio, speed_rad_s=speeds.copy(),
            frequency_hz=omega / (2.0 * np.pi), coordinates=tuple(names), vector=x_all,
            relative_residual=residual,
            blades={s.name: blade_results(probes[s.name], s.speed_ratio * speeds, omega,
                                          x_all) for s in coupled.spools}))
    return tuple(out)


def _solve(poly, speeds, omega, forces):
    """Amplitudes on every coordinate (clamped ones zero) and each point's backward error.

    ``forces`` (K, n) are on the kept coordinates; point ``k`` solves the sparse dynamic
    stiffness at reference speed ``speeds[k]`` and frequency ``omega[k]`` [rad/s].
    """
    x = np.empty_like(forces)
    residual = np.empty(speeds.size)
    for k, speed in enumerate(speeds):
        w = float(omega[k])
        m, c, kk = poly.sparse_at(float(speed), w)
        dyn = (kk + 1j * w * c - w * w * m).tocsc()
        try:
            x[k] = spla.spsolve(dyn, forces[k])
        except RuntimeError:  # exactly singular: an undamped resonance hit exactly
            x[k] = np.nan
        with np.errstate(all="ignore"):
            r = np.linalg.norm(forces[k] - dyn @ x[k])
            scale = (spla.norm(dyn) * np.linalg.norm(x[k]) + np.linalg.norm(forces[k]))
            residual[k] = r / scale if scale > 0 else 0.0
    residual = np.where(np.isfinite(residual), residual, np.inf)
    lift = poly.expansion
    return (x if lift is None else x @ lift.T.toarray()), residual


@dataclass(frozen=True, eq=False)
class SpoolHarmonicResponse(SpoolUnbalanceResponse):
    """Steady state of one spool's harmonic loads (fixed in space) over the reference speed.

    The attributes of :class:`SpoolUnbalanceResponse` (``shaft`` the spool the loads are
    on, ``frequency_hz`` theirs: ``order |r| Omega / 2 pi`` or the fixed frequency), and:

    Attributes
    ----------
    excitation : Excitation
        The loads (:meth:`~bladeshaft.response.Excitation.harmonic`), stations numbered on
        ``shaft``; its ``order`` counts that spool's speed ``|r| Omega``.
    """

    excitation: Excitation | None = None


@checks_scales
def spool_harmonic_response(
    coupled: CoupledRotor,
    shaft: str,
    excitation: Excitation,
    speeds_rad_s,
    **assembly_options,
) -> SpoolHarmonicResponse:
    """Steady state of harmonic loads fixed in space at one spool's stations.

    The one-rotor :class:`~bladeshaft.response.HarmonicLoad` semantics on the spool
    ``shaft`` turning at ``r Omega``: the loads act together at ``w = order |r| Omega``
    (``order`` times that spool's speed; its sense does not matter to a load fixed in
    space) or at a fixed ``frequency_hz``, and are solved directly on the coupled rotor's
    sparse dynamic stiffness at each reference speed ``Omega`` (as
    :func:`spool_unbalance_response`); the response is on every spool.

    Parameters
    ----------
    coupled : CoupledRotor
    shaft : str
        The spool the loads are on.
    excitation : Excitation
        Harmonic loads (:meth:`~bladeshaft.response.Excitation.harmonic`), their stations
        numbered on ``shaft``.
    speeds_rad_s : array_like
        Reference speeds [rad/s], >= 0.
    **assembly_options
        ``coriolis``, ``centrifugal_stiffening``, ``stiffening_source`` (fixed frame).

    Raises
    ------
    ModelError
        Not a coupled rotor, an unknown spool, an unbalance excitation, a load's station
        missing, off the spool or clamped, a negative speed.
    """
    if not isinstance(coupled, CoupledRotor):
        raise ModelError(f"spool_harmonic_response takes a CoupledRotor; got "
                         f"{type(coupled).__name__} (one rotor: harmonic_response)")
    if not isinstance(excitation, Excitation) or excitation.is_unbalance:
        raise ModelError("excitation must be Excitation.harmonic(...) loads (unbalances: "
                         "spool_unbalance_response)")
    spool = coupled.spool(shaft)  # names the spools when there is none such
    speeds = _speeds(speeds_rad_s)
    poly = coupled_coefficients(coupled, condense=False, **assembly_options)
    check_sweep(speeds.size, poly.n_dof, name="response speeds_rad_s")
    names = poly.all_coordinates if poly.expansion is not None else poly.coordinates
    index = {n: i for i, n in enumerate(names)}
    rotor, ratio = spool.rotor, spool.speed_ratio
    layout = rotor.layout
    load = np.zeros(len(names), dtype=complex)
    for k, item in enumerate(excitation.loads):
        station = 0 if item.station is None else item.station
        label = f"harmonic load {k} on spool {shaft!r}"
        if item.station is None and rotor.n_stations != 1:
            raise ModelError(f"{label}: the spool has {rotor.n_stations} stations: give "
                             "the load's station")
        if not 0 <= station < rotor.n_stations:
            raise ModelError(f"{label}: station must be 0..{rotor.n_stations - 1}; got "
                             f"{station}")
        if station in rotor.clamped_stations:
            raise ModelError(f"{label}: station {station} is clamped; the clamp carries "
                             "the load")
        for dof, amplitude in item.entries:
            (name,) = spool_coordinate_names(spool, [layout.names[layout.dof(station, dof)]])
            load[index[name]] += amplitude
    # an order counts this spool's own speed, as the one-rotor order counts the rotor's
    omega = (excitation.order * abs(ratio) * speeds if excitation.order is not None
             else np.full(speeds.shape, 2.0 * np.pi * excitation.frequency_hz))
    forces = np.tile(load, (speeds.size, 1))
    if poly.expansion is not None:
        forces = forces @ poly.expansion
    x_all, residual = _solve(poly, speeds, omega, forces)
    probes = _probes(coupled, names)
    return SpoolHarmonicResponse(
        shaft=shaft, speed_ratio=ratio, speed_rad_s=speeds.copy(),
        frequency_hz=omega / (2.0 * np.pi), coordinates=tuple(names), vector=x_all,
        relative_residual=residual,
        blades={s.name: blade_results(probes[s.name], s.speed_ratio * speeds, omega, x_all)
                for s in coupled.spools},
        excitation=excitation)


def _probes(coupled: CoupledRotor, names) -> dict[str, tuple[DiskProbe, ...]]:
    """Each spool's flexible disks with modes, their pairs among ``names``."""
    index = {n: i for i, n in enumerate(names)}
    out = {}
    for spool in coupled.spools:
        layout = spool.rotor.layout
        probes = []
        for i, station, disk in spool.rotor.flexible_disks:
            if not disk.n_modes:
                continue
            pairs = [index[n] for n in spool_coordinate_names(spool, layout.pair_names(i))]
            probes.append(DiskProbe(i, station, disk, np.array(pairs), None))
        out[spool.name] = tuple(probes)
    return out


@dataclass(frozen=True, eq=False)
class SpoolFrequencyResponse:
    """Receptances of a coupled rotor per unit load at one spool's station (read-only).

    Attributes
    ----------
    speed_rad_s : (P,) array
        Reference speeds [rad/s] (each spool at its ``speed_ratio`` times it).
    frequency_hz : (F,) array
        Excitation frequencies [Hz] (a load fixed in space).
    input_shaft : str
    input_station : int
        Numbered on ``input_shaft``.
    input_coordinate : str
        ``u``, ``v`` (unit force, N) or ``phi_x``, ``phi_y`` (unit moment, N m).
    stations : tuple of (str, int)
        Output stations, each ``(spool, station)``.
    receptance : (P, F, S, 4) complex array
        ``u, v`` [m] and ``phi_x, phi_y`` [rad] per unit input at each output station
        (a clamped one zero).
    relative_residual : (P, F) array
        Normwise backward error of each solve.
    """

    speed_rad_s: np.ndarray
    frequency_hz: np.ndarray
    input_shaft: str
    input_station: int
    input_coordinate: str
    stations: tuple[tuple[str, int], ...]
    receptance: np.ndarray
    relative_residual: np.ndarray

    def __post_init__(self) -> None:
        freeze(self, "speed_rad_s", "frequency_hz", "receptance", "relative_residual")

    @property
    def verified(self) -> np.ndarray:
        """(P, F) mask of the solves within their bound."""
        return self.relative_residual <= RESIDUAL_BOUND


def _station_index(coupled: CoupledRotor, names, shaft: str, station, label: str):
    """Positions of a spool station's ``u, v, phi_x, phi_y`` among ``names``."""
    rotor = coupled.spool(shaft).rotor
    station = as_int(station, name=f"{label} station", minimum=0,
                     maximum=rotor.n_stations - 1)
    index = {n: i for i, n in enumerate(names)}
    layout = rotor.layout
    spool = coupled.spool(shaft)
    return station, [index[spool_coordinate_names(spool, [layout.names[layout.dof(station, d)]]
                                                  )[0]] for d in _DOFS]


@checks_scales
def spool_frequency_response(
    coupled: CoupledRotor,
    speeds_rad_s,
    frequencies_hz,
    *,
    input_shaft: str,
    input_station: int,
    input_coordinate: str = "u",
    stations: Sequence[tuple[str, int]] | None = None,
    **assembly_options,
) -> SpoolFrequencyResponse:
    """Receptances of a coupled rotor per unit load fixed in space at one spool's station.

    At each reference speed ``Omega`` and frequency ``w`` the sparse dynamic stiffness
    ``K + i w C - w^2 M`` of the coupled rotor (:func:`~bladeshaft.coupled.coupled_coefficients`,
    massless coordinates kept, every spool at its own ``r Omega``) is solved directly for a
    unit force (``u``, ``v``) or moment (``phi_x``, ``phi_y``) at ``input_station`` of
    ``input_shaft``; the output stations may be on any spool (a transfer across the
    intershaft bearings).

    Parameters
    ----------
    coupled : CoupledRotor
    speeds_rad_s : array_like
        Reference speeds [rad/s], >= 0.
    frequencies_hz : array_like
        Excitation frequencies [Hz], >= 0.
    input_shaft : str
        The spool the load is on.
    input_station : int
        Its station (numbered on that spool), not clamped.
    input_coordinate : {"u", "v", "phi_x", "phi_y"}
    stations : sequence of (str, int), optional
        Output stations ``(spool, station)``; default every station of every spool.
    **assembly_options
        ``coriolis``, ``centrifugal_stiffening``, ``stiffening_source`` (fixed frame).

    Raises
    ------
    ModelError
        Naming the argument: not a coupled rotor, an unknown spool or station, a clamped
        input station, a negative speed or frequency.
    """
    if not isinstance(coupled, CoupledRotor):
        raise ModelError(f"spool_frequency_response takes a CoupledRotor; got "
                         f"{type(coupled).__name__} (one rotor: frequency_response)")
    as_choice(input_coordinate, name="frf input coordinate", choices=_DOFS)
    speeds = np.atleast_1d(np.array(as_array(speeds_rad_s, name="speeds_rad_s",
                                             nonnegative=True), dtype=float))
    freqs = np.atleast_1d(np.array(as_array(frequencies_hz, name="frequencies_hz",
                                            nonnegative=True), dtype=float))
    if speeds.ndim != 1 or speeds.size == 0 or freqs.ndim != 1 or freqs.size == 0:
        raise ModelError("speeds_rad_s and frequencies_hz must be non-empty lists")
    poly = coupled_coefficients(coupled, condense=False, **assembly_options)
    check_sweep(speeds.size * freqs.size, poly.n_dof,
                name="frequency response (speeds x frequencies)")
    names = poly.all_coordinates if poly.expansion is not None else poly.coordinates
    spool = coupled.spool(input_shaft)  # names the spools when there is none such
    station, where = _station_index(coupled, names, input_shaft, input_station, "input")
    if station in spool.rotor.clamped_stations:
        raise ModelError(f"input_station {station} of spool {input_shaft!r} is clamped; the "
                         "clamp carries the load")
    if stations is None:
        stations = [(s.name, i) for s in coupled.spools for i in range(s.rotor.n_stations)]
    out_stations, out_index = [], []
    for k, item in enumerate(stations):
        if isinstance(item, str) or not isinstance(item, Sequence) or len(item) != 2:
            raise ModelError(f"stations[{k}] must be (spool name, station); got {item!r}")
        coupled.spool(item[0])
        st, idx = _station_index(coupled, names, item[0], item[1], f"stations[{k}]")
        out_stations.append((item[0], st))
        out_index.append(idx)
    force = np.zeros(len(names), dtype=complex)
    force[where[_DOFS.index(input_coordinate)]] = 1.0
    lift = poly.expansion
    rhs = force if lift is None else lift.T @ force
    receptance = np.zeros((speeds.size, freqs.size, len(out_stations), 4), dtype=complex)
    residual = np.empty((speeds.size, freqs.size))
    for p, speed in enumerate(speeds):
        for q, f in enumerate(freqs):
            w = 2.0 * np.pi * float(f)
            m, c, kk = poly.sparse_at(float(speed), w)
            dyn = (kk + 1j * w * c - w * w * m).tocsc()
            try:
                x = spla.spsolve(dyn, rhs)
            except RuntimeError:  # exactly singular: an undamped resonance hit exactly
                x = np.full(rhs.shape, np.nan, dtype=complex)
            with np.errstate(all="ignore"):
                r = np.linalg.norm(rhs - dyn @ x)
                scale = spla.norm(dyn) * np.linalg.norm(x) + np.linalg.norm(rhs)
                residual[p, q] = r / scale if scale > 0 else 0.0
            full = x if lift is None else lift @ x
            receptance[p, q] = full[np.array(out_index)]
    residual = np.where(np.isfinite(residual), residual, np.inf)
    return SpoolFrequencyResponse(
        speed_rad_s=speeds, frequency_hz=freqs, input_shaft=input_shaft,
        input_station=station, input_coordinate=input_coordinate,
        stations=tuple(out_stations), receptance=receptance, relative_residual=residual)
