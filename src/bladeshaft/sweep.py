"""Sweeps over speed (Campbell diagram) and shaft stiffness, with mode tracking.

A sweep forms the matrices of every point at once (:class:`~bladeshaft.assembly.
MatrixPolynomial`), solves the stack (:func:`~bladeshaft.solve.solve_batch`) and follows
each eigenvalue branch by continuation (:mod:`bladeshaft.tracking`): eigenvector
correlation between neighbours, with adaptive refinement wherever the assignment is not
clear-cut, so the curves of a sweep equal those of a finer sweep at the shared points. A
curve keeps its identity through exact crossings and follows its branch through veerings,
where its whirl may change: whirl belongs to the points of a curve.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np
import scipy.linalg

from ._validate import as_array, as_choice, as_float, as_increasing, as_int, freeze
from .assembly import coefficients
from .coupled import coupled_coefficients
from .errors import ModelError, SolverError
from .limits import check_sweep, sweep_seconds
from .model import BladedDisk, Rotor, Shaft
from .model.scales import checks_scales, scale_problem
from .model.spools import CoupledRotor
from .shaft import Bearing
from .solve import (
    BatchSolution,
    damping_ratio,
    forward_fraction,
    log_decrement,
    single_threaded_blas,
    solve_batch,
)
from .solve.band import BACKWARD_ERROR_BOUND, BandTooWide, guard_modes, solve_band
from .tracking import Batch, track
from .units import is_forward, whirl_names

if TYPE_CHECKING:
    import pandas
    import xarray
    from matplotlib.axes import Axes

    from .character import EnergySplit

__all__ = ["BEARING_FREQUENCIES", "MOTIONS", "WHIRL_MAX_ITERATIONS", "WHIRL_RTOL", "Sweep",
           "CampbellFamilies",
           "WhirlNotConverged", "campbell", "stiffness_sweep", "matched_whirl",
           "modal_convergence", "ModalConvergence", "CriticalSpeedMap", "critical_speed_map"]


@dataclass(frozen=True, eq=False)
class Sweep:
    """Tracked natural modes over a sweep parameter (read-only arrays).

    Column ``j`` of every ``(K, n)`` array is one tracked curve ("mode j + 1", numbered by
    ascending frequency at the first sweep point). Whirl and stability belong to the
    points of a curve: a curve may change whirl through a veering, or lose stability.

    Attributes
    ----------
    parameter : (K,) array
        Swept values: the speed [rad/s] for a Campbell sweep, the shaft stiffness scale
        (dimensionless factor on the shaft stiffness matrix) for a stiffness sweep.
    parameter_name : {"speed_rad_s", "stiffness_scale"}
    speed_rad_s : (K,) array
        Spin speed at each point [rad/s].
    frequency_hz, growth_rate_1_s, forward_fraction : (K, n) arrays
        Damped natural frequency [Hz], ``Re(lambda)`` [1/s], forward-whirl share of the
        kinetic energy [-].
    growth_rate_tolerance_1_s : (K, n) array
        Error bound of each growth rate [1/s] (:mod:`bladeshaft.solve`).
    vectors : (K, n_dof, n) complex array
        Tracked eigenvectors (displacement part, unit mass norm).
    frame : str
    coordinates : tuple of str
    mass : (n_dof, n_dof) array or None
        The mass matrix the vectors are normalized with (for the energy split of
        :mod:`bladeshaft.character`; speed-independent in either frame).
    residual : (K, n) array or None
        Backward error of each eigenpair (:func:`bladeshaft.solve.band.backward_error`):
        the relative perturbation of ``M, C, K`` that makes it exact. A point above
        :data:`bladeshaft.solve.band.BACKWARD_ERROR_BOUND` is not verified
        (:attr:`verified`).
    count_method : (K,) str array or None
        How each point's number of modes was confirmed, one of
        :data:`bladeshaft.solve.band.COUNT_METHODS`: ``"every mode solved"`` (a dense
        solve: nothing can be missed), ``"Sylvester inertia"`` or ``"argument principle"``
        (a band solve, counted independently), ``"not counted"`` (a band solve between
        counted points, or of a rotor with rigid-body modes).
    """

    parameter: np.ndarray
    parameter_name: str
    speed_rad_s: np.ndarray
    frequency_hz: np.ndarray
    growth_rate_1_s: np.ndarray
    forward_fraction: np.ndarray
    growth_rate_tolerance_1_s: np.ndarray
    vectors: np.ndarray
    frame: str
    coordinates: tuple[str, ...]
    mass: np.ndarray | None = None
    residual: np.ndarray | None = None
    count_method: np.ndarray | None = None

    def __post_init__(self) -> None:
        freeze(self, "parameter", "speed_rad_s", "frequency_hz", "growth_rate_1_s",
               "forward_fraction", "growth_rate_tolerance_1_s", "vectors", "mass",
               "residual", "count_method")

    @property
    def verified(self) -> np.ndarray:
        """(K, n) mask of the points whose backward error is within the bound.

        NaN points (outside the reported band) count as verified: nothing is reported
        there. Without residuals every point counts as verified.
        """
        if self.residual is None:
            return np.ones(self.frequency_hz.shape, dtype=bool)
        return ~(self.residual > BACKWARD_ERROR_BOUND)

    @property
    def whirl(self) -> np.ndarray:
        """(K, n) ``"forward"`` / ``"backward"`` by majority of kinetic energy."""
        return whirl_names(self.forward_fraction)

    @property
    def unstable(self) -> np.ndarray:
        """(K, n) mask of the points that grow by more than the solve's error bound."""
        return self.growth_rate_1_s > self.growth_rate_tolerance_1_s

    @property
    def damping_ratio(self) -> np.ndarray:
        """(K, n) ``-Re(lambda) / |lambda|`` [-], NaN where a mode does not oscillate."""
        return damping_ratio(self.growth_rate_1_s + 2j * np.pi * self.frequency_hz)

    @property
    def log_decrement(self) -> np.ndarray:
        """(K, n) logarithmic decrement ``-2 pi Re(lambda) / Im(lambda)`` [-].

        ROSS's definition; NaN where a mode does not oscillate.
        """
        return log_decrement(self.growth_rate_1_s + 2j * np.pi * self.frequency_hz)

    @property
    def n_modes(self) -> int:
        """Number of tracked curves."""
        return self.frequency_hz.shape[1]

    def lowest(self, n_modes: int | None) -> Sweep:
        """The sweep with only the lowest ``n_modes`` modes of each point (``None``: all).

        A curve's points outside the lowest ``n_modes`` at their sweep point become NaN
        (frequency, growth rate, tolerance, forward fraction); curves never among them are
        dropped. Tracking is unchanged: the curves are those of the whole sweep.
        """
        if n_modes is None or n_modes >= self.n_modes:
            return self
        rank = np.argsort(np.argsort(self.frequency_hz, axis=1, kind="stable"), axis=1)
        return self.restricted(rank < n_modes)

    def restricted(self, inside: np.ndarray) -> Sweep:
        """The sweep with only the points ``inside`` (K, n) of each curve (others NaN).

        Curves with no point inside are dropped; tracking is unchanged.
        """
        inside = np.asarray(inside, dtype=bool) & np.isfinite(self.frequency_hz)
        cols = np.flatnonzero(inside.any(axis=0))
        inside = inside[:, cols]

        def keep(a):
            return None if a is None else np.where(inside, a[:, cols], np.nan)

        return replace(self, parameter=self.parameter.copy(),
                       speed_rad_s=self.speed_rad_s.copy(),
                       frequency_hz=keep(self.frequency_hz),
                       growth_rate_1_s=keep(self.growth_rate_1_s),
                       forward_fraction=keep(self.forward_fraction),
                       growth_rate_tolerance_1_s=keep(self.growth_rate_tolerance_1_s),
                       vectors=self.vectors[:, :, cols].copy(),
                       residual=keep(self.residual))

    @cached_property
    def energy_split(self) -> EnergySplit:
        """Kinetic-energy shares of the shaft and of each disk pair, (K, n, G).

        See :func:`bladeshaft.character.energy_split`; needs :attr:`mass`.
        """
        from .character import energy_split

        if self.mass is None:
            raise ModelError("this sweep carries no mass matrix: no energy split")
        return energy_split(self.vectors, self.mass, self.coordinates)

    @property
    def shaft_share(self) -> np.ndarray:
        """(K, n) share of the shaft coordinates in each mode's kinetic energy [-]."""
        return self.energy_split.shaft_share

    @cached_property
    def label(self) -> np.ndarray:
        """(K, n) what each mode is, e.g. ``"disk 2 FW"``, ``"shaft tilt BW"``.

        From the energy split and the whirl (:func:`bladeshaft.character.mode_labels`).
        """
        from .character import mode_labels

        out = mode_labels(self.energy_split, self.forward_fraction,
                          at_rest=self.speed_rad_s == 0.0)
        out.setflags(write=False)
        return out

    def curve_labels(self) -> list[str]:
        """One label per tracked curve, the one it has at most of its points."""
        from .character import curve_labels

        return curve_labels(self.label)

    def ascending(self) -> np.ndarray:
        """(K, n) curve indexes sorted by ascending frequency at each sweep point."""
        return np.argsort(self.frequency_hz, axis=1, kind="stable")

    def repeated_over(self, other: Sweep) -> Sweep:
        """A one-point sweep repeated at every parameter value of ``other``.

        For a quantity that does not depend on the swept parameter (the flexible disk on a
        rigid shaft does not depend on the shaft stiffness), drawn over ``other``.
        """
        if self.parameter.size != 1:
            raise ModelError("only a one-point sweep can be repeated over another")
        k = other.parameter.size

        def rep(a):
            return None if a is None else np.repeat(a, k, axis=0)

        return replace(self, parameter=other.parameter.copy(),
                       parameter_name=other.parameter_name,
                       speed_rad_s=rep(self.speed_rad_s), frequency_hz=rep(self.frequency_hz),
                       growth_rate_1_s=rep(self.growth_rate_1_s),
                       forward_fraction=rep(self.forward_fraction),
                       growth_rate_tolerance_1_s=rep(self.growth_rate_tolerance_1_s),
                       vectors=rep(self.vectors), residual=rep(self.residual))

    def to_xarray(self) -> xarray.Dataset:
        """The sweep as an :class:`xarray.Dataset`, dims ``(parameter_name, mode)``.

        See :func:`bladeshaft.labelled.sweep_to_xarray`.
        """
        from .labelled import sweep_to_xarray

        return sweep_to_xarray(self)

    def to_dataframe(self) -> pandas.DataFrame:
        """The sweep as a tidy :class:`pandas.DataFrame`, one row per point and curve.

        See :func:`bladeshaft.labelled.sweep_to_dataframe`.
        """
        from .labelled import sweep_to_dataframe

        return sweep_to_dataframe(self)

    def plot(self, **kwargs) -> Axes:
        """Draw the sweep (keywords pass on to the plotting function).

        :func:`bladeshaft.plot.campbell_diagram` for a speed sweep,
        :func:`bladeshaft.plot.stiffness_diagram` for a stiffness sweep.
        """
        from . import plot  # matplotlib only when a figure is asked for

        if self.parameter_name == "speed_rad_s":
            return plot.campbell_diagram(self, **kwargs)
        return plot.stiffness_diagram(self, **kwargs)


def _tracked_sweep(solve_points, parameter, parameter_name, speeds, mass, frame, coordinates,
                   spacing="linear", sparse_mass=None) -> Sweep:
    """Solve the requested points, track by continuation (:mod:`.tracking`).

    ``solve_points(values, first)`` gives the modes at parameter values (eigenvalues,
    vectors, growth-rate tolerances, residuals and, for a band, the modes of the band);
    ``first`` marks the requested points, where progress is reported. The tracker asks
    for refinement points where the assignment between neighbours is not clear-cut.
    ``sparse_mass``, the same mass as a sparse array, makes the correlations and the whirl
    linear in the order (a whole rotor's); the sweep keeps the dense ``mass``.
    """
    weight = mass if sparse_mass is None else sparse_mass
    requested = []

    def solve(values: np.ndarray) -> Batch:
        sol = solve_points(values, not requested)
        if not requested:
            requested.append(sol)
        return Batch(sol.eigenvalues, sol.vectors, weight,
                     strict=getattr(sol, "in_band", None))

    tracked = track(solve, parameter, spacing=spacing)
    perms = tracked.permutations
    lam = tracked.eigenvalues
    first = requested[0]

    def along(a):
        return np.take_along_axis(a, perms, axis=1)

    sweep = Sweep(
        parameter=np.array(parameter, dtype=float),
        parameter_name=parameter_name,
        speed_rad_s=np.array(speeds, dtype=float),
        frequency_hz=lam.imag / (2 * np.pi),
        growth_rate_1_s=lam.real,
        # from the tracked vectors: in a repeated block they define the whirl
        forward_fraction=forward_fraction(tracked.vectors, weight),
        growth_rate_tolerance_1_s=along(first.growth_rate_tolerance_1_s),
        vectors=tracked.vectors,
        frame=frame,
        coordinates=coordinates,
        mass=np.array(mass, dtype=float),
        residual=along(first.residual),
        count_method=np.array(getattr(first, "count_method",
                                      np.full(lam.shape[0], "every mode solved")), dtype=str),
    )
    in_band = getattr(first, "in_band", None)
    return sweep if in_band is None else sweep.restricted(along(in_band))


BEARING_FREQUENCIES = ("matched", "synchronous")
"""How an eigen solve evaluates bearings tabulated against the whirl frequency
(``bearing_frequency``): ``"matched"``, each mode at its own whirl frequency (a fixed point,
:func:`matched_whirl`), or ``"synchronous"``, every mode at whirl frequency = speed (ROSS's
default). Both are the same for bearings that do not depend on the frequency."""

WHIRL_RTOL = 1e-10
"""Relative tolerance on a mode's whirl frequency in the matched iteration: it stops when
two iterates differ by at most this fraction of the larger (or of the point's largest
``|lambda|``, for modes at zero frequency)."""

WHIRL_MAX_ITERATIONS = 100
"""Iterations of the matched whirl per mode before :class:`WhirlNotConverged`."""


SOLVERS = ("auto", "dense", "band")
"""Eigen solvers of a Campbell sweep (:func:`campbell`)."""

BAND_MIN_ORDER = 120
"""With ``solver="auto"`` a band (``n_modes`` or ``max_frequency_hz``) is solved with the
sparse band solver (:mod:`bladeshaft.solve.band`) from this order on; below it, every mode
is solved densely and the band taken from them (faster at small orders)."""


@checks_scales
def campbell(
    rotor: Rotor,
    speeds_rad_s: Sequence[float],
    *,
    n_modes: int | None = None,
    max_frequency_hz: float | None = None,
    solver: str = "auto",
    progress: Callable[[int, int], None] | None = None,
    bearing_frequency: str = "matched",
    whirl_rtol: float = WHIRL_RTOL,
    motion: str = "lateral",
    **assembly_options,
) -> Sweep:
    """Tracked natural modes of ``rotor`` over spin speed (a Campbell diagram).

    Parameters
    ----------
    rotor : Rotor or CoupledRotor
        A coupled rotor of several spools (:mod:`bladeshaft.model.spools`): the speeds are
        its reference speed, each spool spinning at its ``speed_ratio`` times it; its
        matrices are :func:`bladeshaft.coupled.coupled_coefficients`.
    speeds_rad_s : sequence of float
        Strictly increasing spin speeds [rad/s], ``>= 0`` (the spin is about ``+z``, as in
        :func:`~bladeshaft.forced_response`).
    n_modes : int, optional
        Only the ``n_modes`` lowest modes of each speed (a band).
    max_frequency_hz : float, optional
        Only the modes below this frequency [Hz] (a band). With the band solver a mode's
        frequency here is its undamped natural frequency ``|lambda| / 2 pi``
        (:mod:`bladeshaft.solve.band`); with the dense one its damped frequency.
    solver : {"auto", "dense", "band"}
        ``"dense"``: every mode (:func:`bladeshaft.solve.solve_batch`), then the band;
        ``"band"``: only the band, sparse (:func:`bladeshaft.solve.band.solve_band`),
        which needs ``n_modes`` or ``max_frequency_hz``; ``"auto"`` (default): the band
        solver for a band of a rotor of order :data:`BAND_MIN_ORDER` or more that holds at
        most a third of its modes, else every mode densely and the band taken from them.
    progress : callable, optional
        ``progress(done, total)`` after each chunk of the requested points.
    bearing_frequency : {"matched", "synchronous"}
        Bearings tabulated against the whirl frequency (:data:`BEARING_FREQUENCIES`):
        ``"matched"`` (default) takes each mode at its own whirl frequency
        (:func:`matched_whirl`, dense solves: ``solver="band"`` is refused then and
        ``"auto"`` solves densely); ``"synchronous"`` takes every mode at whirl
        frequency = speed. Without such bearings both are today's single solve.
    whirl_rtol : float
        Tolerance of the matched iteration (:data:`WHIRL_RTOL`).
    motion : {"lateral", "torsional_axial", "all"}
        Which family (:data:`MOTIONS`): ``"lateral"`` (default; ``u, v, phi_x, phi_y`` and
        the ND = 1 pairs, this :class:`Sweep`, unchanged); ``"torsional_axial"`` (every
        station's ``w, theta_z`` and the flexible disks' ND = 0 modes:
        :func:`bladeshaft.torsional_axial.torsional_axial_campbell`, a
        :class:`~bladeshaft.torsional_axial.TorsionalAxialSweep`: dense solves, ``n_modes``
        the lowest curves, except with ``solver="band"``: the band of ``n_modes`` or
        ``max_frequency_hz``, sparse (:mod:`bladeshaft.torsional_axial_band`); only
        ``coriolis`` and ``centrifugal_stiffening`` of the assembly options apply);
        ``"all"``: both, as :class:`CampbellFamilies`. The families decouple exactly for
        an axisymmetric shaft without axial force or torque and tuned (cyclic) disks
        (theory note, section 12), so each is solved on its own.
    **assembly_options
        ``frame``, ``coriolis``, ``centrifugal_stiffening``, ``stiffening_source`` of
        :func:`bladeshaft.assembly.assemble`.

    Raises
    ------
    ModelError
        For a band solve without a band, or both bands given, or ``solver="band"`` with
        matched frequency-dependent bearings.
    WhirlNotConverged
        If a mode's matched whirl does not settle.
    """
    as_choice(motion, name="motion", choices=MOTIONS)
    if motion != "lateral":
        return _other_motions(rotor, speeds_rad_s, motion, n_modes=n_modes,
                              max_frequency_hz=max_frequency_hz, solver=solver,
                              progress=progress, bearing_frequency=bearing_frequency,
                              whirl_rtol=whirl_rtol, **assembly_options)
    speeds = as_increasing(speeds_rad_s, name="speeds_rad_s")
    as_array(speeds, name="speeds_rad_s", nonnegative=True)  # spin about +Z, as a response's
    as_choice(solver, name="solver", choices=SOLVERS)
    if n_modes is not None and max_frequency_hz is not None:
        raise ModelError("give n_modes or max_frequency_hz, not both")
    if n_modes is not None:
        n_modes = as_int(n_modes, name="n_modes", minimum=1)
    if max_frequency_hz is not None:
        max_frequency_hz = as_float(max_frequency_hz, name="max_frequency_hz", positive=True)
    banded = n_modes is not None or max_frequency_hz is not None
    if solver == "band" and not banded:
        raise ModelError("solver 'band' needs a band: n_modes or max_frequency_hz")
    as_choice(bearing_frequency, name="bearing_frequency", choices=BEARING_FREQUENCIES)
    poly = (coupled_coefficients(rotor, **assembly_options) if isinstance(rotor, CoupledRotor)
            else coefficients(rotor, **assembly_options))
    matched = bearing_frequency == "matched" and poly.is_frequency_dependent
    if matched and solver == "band":
        raise ModelError(f"{_frequency_dependent(poly)} depends on the whirl frequency: the "
                         "matched whirl (bearing_frequency = 'matched') iterates dense "
                         "solves; give solver = 'dense' or 'auto', or bearing_frequency = "
                         "'synchronous'")
    use_band = not matched and (solver == "band" or (solver == "auto" and banded
                                                     and poly.n_dof >= BAND_MIN_ORDER))
    if use_band and solver == "auto" and 3 * (n_modes or 0) > poly.n_dof:
        use_band = False  # the band holds most modes: solving them all is cheaper
    if use_band:
        check_sweep(speeds.size, poly.n_dof, name="speeds_rad_s",
                    band_modes=(n_modes or 24) + guard_modes(n_modes or 24))
        # "auto" solves a band wider than a third of the modes densely, as n_modes above
        max_count = poly.n_dof // 3 if solver == "auto" else None
        try:
            # here a frequency-dependent bearing was asked for at whirl frequency = speed
            return _tracked_sweep(_band_points(poly, n_modes, max_frequency_hz, progress,
                                               max_count, bearing_frequency),
                                  speeds, "speed_rad_s", speeds, poly.dense_mass,
                                  poly.frame, poly.coordinates, sparse_mass=poly.mass)
        except BandTooWide:
            if solver == "band":  # asked for by name: say why not, never switch silently
                raise
    check_sweep(speeds.size, poly.n_dof, name="speeds_rad_s")

    band_size = []  # the modes matched: the band and its guard modes, fixed at the first call

    def solve_points(values, first):
        sol = _solve_in_chunks(poly.batch(values), progress if first else None,
                               poly.rigid_body_modes)
        if not matched:
            return sol
        if not band_size:
            band_size.append(_matched_band(sol, n_modes, max_frequency_hz))
        return matched_whirl(poly, values, sol, n_modes=band_size[0], rtol=whirl_rtol)[0]

    sweep = _tracked_sweep(solve_points, speeds, "speed_rad_s", speeds, poly.dense_mass,
                           poly.frame, poly.coordinates)
    if max_frequency_hz is not None:
        sweep = sweep.restricted(sweep.frequency_hz <= max_frequency_hz)
    return sweep.lowest(n_modes)


MOTIONS = ("lateral", "torsional_axial", "all")
"""The families of motion a Campbell sweep solves (``campbell(..., motion=)``)."""


@dataclass(frozen=True, eq=False)
class CampbellFamilies:
    """``campbell(..., motion="all")``: the lateral and the torsional/axial sweeps.

    Attributes
    ----------
    lateral : Sweep
        What ``motion="lateral"`` gives, bit for bit.
    torsional_axial : bladeshaft.torsional_axial.TorsionalAxialSweep
        What ``motion="torsional_axial"`` gives.
    """

    lateral: Sweep
    torsional_axial: object


def _other_motions(rotor, speeds_rad_s, motion, *, n_modes, max_frequency_hz, solver,
                   progress, bearing_frequency, whirl_rtol, **assembly_options):
    """``campbell`` for ``motion="torsional_axial"`` or ``"all"`` (its docstring)."""
    from .torsional_axial import torsional_axial_campbell

    if isinstance(rotor, CoupledRotor):
        raise ModelError("motion = 'torsional_axial' or 'all' is for a Rotor of one shaft; "
                         "a CoupledRotor's axial and torsional motion is not built yet")
    if solver != "band" and max_frequency_hz is not None:
        raise ModelError("the torsional/axial family's max_frequency_hz is the band of "
                         "solver = 'band'; the dense solver ('dense' or 'auto') solves every "
                         "mode (n_modes keeps the lowest curves)")
    unknown = sorted(set(assembly_options) - {"coriolis", "centrifugal_stiffening", "frame"})
    if unknown:
        raise ModelError(f"campbell(motion={motion!r}): the torsional/axial family takes "
                         f"coriolis and centrifugal_stiffening; got {unknown}")
    options = {"coriolis": assembly_options.get("coriolis", True),
               "stiffening": assembly_options.get("centrifugal_stiffening", True)}
    if solver == "band":  # the band's modes only, sparse (torsional_axial_band)
        family = torsional_axial_campbell(rotor, speeds_rad_s, solver="band",
                                          n_modes=n_modes, max_frequency_hz=max_frequency_hz,
                                          progress=progress, **options)
    else:
        family = torsional_axial_campbell(rotor, speeds_rad_s, **options)
        if n_modes is not None:
            family = family.lowest(as_int(n_modes, name="n_modes", minimum=1))
    if motion == "torsional_axial":
        return family
    lateral = campbell(rotor, speeds_rad_s, n_modes=n_modes, max_frequency_hz=max_frequency_hz,
                       solver=solver, progress=progress,
                       bearing_frequency=bearing_frequency, whirl_rtol=whirl_rtol,
                       **assembly_options)
    return CampbellFamilies(lateral, family)


def _band_points(poly, n_modes, max_frequency_hz, progress, max_count=None,
                 bearing_frequency=None):
    """The band solver as a sweep's point solver: one block size for every call."""
    count = []

    def solve_points(values, first):
        # the argument-principle count at the requested ends; refinement points between
        # them are not counted (a conservative band is counted at every point anyway)
        sol = solve_band(poly, values, n_modes=n_modes, max_frequency_hz=max_frequency_hz,
                         count=count[0] if count else None, max_count=max_count,
                         contour_speeds="ends" if first else "none",
                         progress=progress if first else None,
                         bearing_frequency=bearing_frequency)
        if not count:
            count.append(sol.eigenvalues.shape[1])
        return sol

    return solve_points


def _solve_in_chunks(stack, progress, rigid_body_modes=None) -> BatchSolution:
    """:func:`solve_batch` in chunks of about a second, reporting ``progress`` after each.

    One chunk for a normal sweep; a long one stays responsive to Ctrl-C and shows progress.
    """
    mass, damping, stiffness = stack
    count, n = mass.shape[0], mass.shape[1]
    size = max(1, int(count / max(sweep_seconds(count, n), 1e-9)))  # points per second
    parts = []
    for start in range(0, count, size):
        stop = min(start + size, count)
        parts.append(solve_batch(mass[start:stop], damping[start:stop], stiffness[start:stop],
                                 rigid_body_modes=rigid_body_modes))
        if progress is not None:
            progress(stop, count)
    if len(parts) == 1:
        return parts[0]
    return BatchSolution(*(np.concatenate([getattr(p, f) for p in parts])
                           for f in ("eigenvalues", "vectors", "growth_rate_tolerance_1_s",
                                     "mass", "residual")))

class WhirlNotConverged(SolverError):
    """A mode's whirl frequency did not reach a fixed point (:func:`matched_whirl`)."""


def _mac(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Modal assurance criterion of vector ``a`` (n,) with each column of ``b`` (n, m)."""
    num = np.abs(np.conj(a) @ b) ** 2
    den = np.real(np.vdot(a, a)) * np.real(np.sum(np.conj(b) * b, axis=0))
    return num / np.where(den > 0, den, 1.0)


def _matched_band(sol: BatchSolution, n_modes, max_frequency_hz) -> int | None:
    """How many of the lowest modes a banded Campbell sweep matches (``None``: all).

    The band's modes and its guard modes (:func:`~bladeshaft.solve.band.guard_modes`): the
    modes of interest and a margin for the tracker, never the spurious top of a
    discretization, whose whirl can lie far outside any bearing's table.
    """
    if n_modes is not None:
        return n_modes + guard_modes(n_modes)
    if max_frequency_hz is not None:
        inside = np.abs(sol.eigenvalues) <= 1.5 * 2 * np.pi * max_frequency_hz
        count = int(np.max(np.sum(inside, axis=1), initial=0))
        return count + guard_modes(max(count, 1))
    return None


def _frequency_dependent(poly) -> str:
    """How messages name the bearings that depend on the whirl frequency."""
    return ", ".join(t.label for t in poly.tables if t.is_frequency_dependent)


def _clusters(values: np.ndarray, rtol: float, floor: float) -> tuple[np.ndarray, np.ndarray]:
    """Values within ``rtol`` (relative, or ``floor``) of a cluster's lowest: one point each.

    Returns the points (each cluster's lowest value) and each value's cluster index.
    """
    order = np.argsort(values, kind="stable")
    where = np.empty(values.size, dtype=int)
    points: list[float] = []
    for k in order:
        x = float(values[k])
        if not points or x - points[-1] > rtol * max(x, floor) + floor:
            points.append(x)
        where[k] = len(points) - 1
    return np.array(points), where


def matched_whirl(poly, speeds_rad_s, synchronous: BatchSolution | None = None, *,
                  n_modes: int | None = None, rtol: float = WHIRL_RTOL,
                  max_iterations: int = WHIRL_MAX_ITERATIONS,
                  ) -> tuple[BatchSolution, np.ndarray, np.ndarray]:
    """Every mode with its frequency-dependent bearings at its own whirl frequency.

    The eigenproblem ``(lambda^2 M(w) + lambda C(w) + K(w)) x = 0`` is nonlinear in the
    whirl frequency ``w`` of the bearings' tables. Starting from the synchronous solution
    (``w`` = speed), each mode is iterated to a fixed point on ``w = |Im(lambda)|`` (as
    ROSS 3.2's ``run_modal(matched_whirl=True)``): the matrices at the current ``w``, every
    mode solved (dense), the mode followed by its modal assurance criterion against the
    previous iterate, its new ``|Im lambda|`` the next ``w``, until two iterates agree to
    ``rtol``; from the second iterate on, each step is a secant step on
    ``g(w) = |Im lambda(w)| - w`` (superlinear, and it also reaches a fixed point that the
    plain iteration is repelled from; where both converge, the root is the same). The modes
    of a point iterate together (one stacked solve per iteration);
    modes at one ``w`` share a solve and are assigned one to one, and a mode that lands on
    another's root is iterated again from its start with that root excluded, so no root is
    reported twice.

    Parameters
    ----------
    poly : MatrixPolynomial
    speeds_rad_s : (K,) array
    synchronous : BatchSolution, optional
        The synchronous solution at these speeds (solved here when not given).
    n_modes : int, optional
        Match only the ``n_modes`` modes of smallest synchronous ``|lambda|`` at each point
        (and return only them, in that order); default every mode.
    rtol : float
        :data:`WHIRL_RTOL`.
    max_iterations : int
        :data:`WHIRL_MAX_ITERATIONS`.

    Returns
    -------
    solution : BatchSolution
        The matched modes (``mass``: the synchronous mass, the weight of the whirl and of
        tracking).
    whirl_rad_s : (K, n) array
        The whirl frequency [rad/s] at which each mode's bearings were evaluated.
    iterations : (K, n) int array
        Solves each mode took.

    Raises
    ------
    WhirlNotConverged
        If a mode's whirl frequency has not settled to ``rtol`` after ``max_iterations``
        solves (the speed, the mode's frequency and the last relative change named).
    """
    speeds = np.atleast_1d(np.asarray(speeds_rad_s, dtype=float))
    rtol = as_float(rtol, name="whirl_rtol", positive=True)
    max_iterations = as_int(max_iterations, name="whirl_max_iterations", minimum=1)
    rigid = poly.rigid_body_modes
    if synchronous is None:
        synchronous = _solve_in_chunks(poly.batch(speeds), None, rigid)
    size = np.where(np.isfinite(synchronous.eigenvalues), np.abs(synchronous.eigenvalues),
                    np.inf)
    n = size.shape[1] if n_modes is None else min(as_int(n_modes, name="n_modes", minimum=1),
                                                  size.shape[1])
    keep = np.argsort(size, axis=1, kind="stable")[:, :n]
    along = lambda a: np.take_along_axis(a, keep, axis=1)  # noqa: E731
    lam = along(synchronous.eigenvalues)
    vec = np.take_along_axis(synchronous.vectors, keep[:, None, :], axis=2)
    tol = along(synchronous.growth_rate_tolerance_1_s)
    res = along(synchronous.residual)
    count = np.zeros(lam.shape, dtype=int)
    whirl = np.broadcast_to(speeds[:, None], lam.shape).copy()
    if not poly.is_frequency_dependent:
        return BatchSolution(lam, vec, tol, np.asarray(synchronous.mass), res), whirl, count
    for i, speed in enumerate(speeds):
        point = _MatchedPoint(poly, float(speed), lam[i], vec[i], rtol, max_iterations)
        point.run()
        lam[i], vec[i], tol[i], res[i] = point.lam, point.vec, point.tol, point.res
        whirl[i], count[i] = point.whirl, point.count
    return BatchSolution(lam, vec, tol, np.asarray(synchronous.mass), res), whirl, count


class _MatchedPoint:
    """The matched-whirl iteration of the modes of one speed (:func:`matched_whirl`)."""

    _RESTARTS = 3  # restarts of a mode that landed on another's root

    def __init__(self, poly, speed, lam, vec, rtol, max_iterations) -> None:
        self.poly, self.speed, self.rtol, self.max_iterations = poly, speed, rtol, max_iterations
        self.start_lam, self.start_vec = np.array(lam), np.array(vec)
        self.lam, self.vec = np.array(lam), np.array(vec)
        self.tol = np.zeros(lam.size)
        self.res = np.zeros(lam.size)
        self.whirl = np.abs(self.lam.imag)
        self.count = np.zeros(lam.size, dtype=int)
        finite = np.isfinite(lam)
        self.floor = 1e-12 * float(np.max(np.abs(lam[finite]), initial=1.0))
        self.excluded: dict[int, list[complex]] = {}
        # the whirl frequencies the refusing tables hold: where a secant step may go
        self.low, self.high = 0.0, np.inf
        for t in poly.tables:
            b = t.bearing
            if t.is_frequency_dependent and b.outside == "refuse":
                self.low = max(self.low, float(b.frequencies_rad_s[0]))
                self.high = min(self.high, float(b.frequencies_rad_s[-1]))

    def run(self) -> None:
        active = np.flatnonzero(np.isfinite(self.lam))
        restarts = np.zeros(self.lam.size, dtype=int)
        while active.size:
            self._iterate(active)
            active = self._collisions()
            for j in active:
                restarts[j] += 1
                if restarts[j] > self._RESTARTS:
                    raise WhirlNotConverged(
                        f"matched whirl at {self.speed:g} rad/s: the mode starting at "
                        f"{abs(self.start_lam[j].imag):.6g} rad/s keeps landing on another "
                        "mode's root; the bearings' frequency tables may be too steep "
                        "there, or give bearing_frequency = 'synchronous'")
                self.lam[j], self.vec[:, j] = self.start_lam[j], self.start_vec[:, j]

    def _collisions(self) -> np.ndarray:
        """Modes that converged onto the root of another (a lower-index mode keeps it)."""
        again = []
        finite = np.flatnonzero(np.isfinite(self.lam))
        for a_pos, a in enumerate(finite):
            for b in finite[a_pos + 1:]:
                if b in again:
                    continue
                close = abs(self.lam[a] - self.lam[b]) <= 1e3 * self.rtol * max(
                    abs(self.lam[a]), self.floor)
                if close and _mac(self.vec[:, a], self.vec[:, b][:, None])[0] > 0.99:
                    self.excluded.setdefault(int(b), []).append(complex(self.lam[a]))
                    again.append(int(b))
        return np.array(sorted(again), dtype=int)

    def _iterate(self, active: np.ndarray) -> None:
        w = np.abs(self.lam.imag)
        change = np.zeros(self.lam.size)
        # the previous point and residual g = F(w) - w of each mode's secant steps
        w_prev = np.full(self.lam.size, np.nan)
        g_prev = np.full(self.lam.size, np.nan)
        for _ in range(self.max_iterations):
            if active.size == 0:
                return
            points, where = _clusters(w[active], self.rtol, self.floor)
            stack = self.poly.batch(np.full(points.size, self.speed), points)
            sol = solve_batch(*stack, rigid_body_modes=self.poly.rigid_body_modes)
            still = []
            for p in range(points.size):
                slots = active[where == p]
                mac = np.stack([_mac(self.vec[:, j], sol.vectors[p]) for j in slots])
                for row, j in enumerate(slots):  # roots another mode holds: not for this one
                    for root in self.excluded.get(int(j), ()):
                        near = np.abs(sol.eigenvalues[p] - root) <= 1e3 * self.rtol * max(
                            abs(root), self.floor)
                        mac[row, near] = -1.0
                taken = np.zeros(mac.shape[1], dtype=bool)
                for row in np.argsort(-mac.max(axis=1), kind="stable"):
                    j = slots[row]
                    pick = int(np.argmax(np.where(taken, -2.0, mac[row])))
                    taken[pick] = True
                    new = abs(float(sol.eigenvalues[p, pick].imag))
                    self.count[j] += 1
                    self.lam[j] = sol.eigenvalues[p, pick]
                    self.vec[:, j] = sol.vectors[p][:, pick]
                    self.tol[j] = sol.growth_rate_tolerance_1_s[p, pick]
                    self.res[j] = sol.residual[p, pick]
                    self.whirl[j] = points[p]
                    change[j] = abs(new - w[j]) / max(w[j], new, self.floor)
                    if change[j] > self.rtol:
                        still.append(j)
                    g = new - w[j]
                    step = new
                    if np.isfinite(g_prev[j]) and g != g_prev[j]:
                        # secant on g(w) = 0: superlinear, and it reaches a fixed point the
                        # plain iteration is repelled from (|dF/dw| > 1)
                        secant = w[j] - g * (w[j] - w_prev[j]) / (g - g_prev[j])
                        if np.isfinite(secant) and self.low <= secant <= self.high:
                            step = secant  # else the plain step: never off a table's end
                    w_prev[j], g_prev[j] = w[j], g
                    w[j] = step
            active = np.array(sorted(still), dtype=int)
        if active.size:
            j = int(active[np.argmax(change[active])])
            raise WhirlNotConverged(
                f"matched whirl at {self.speed:g} rad/s: the mode at "
                f"{abs(self.lam[j].imag):.6g} rad/s did not settle in {self.max_iterations} "
                f"solves (last relative change {change[j]:.2g} > {self.rtol:g}); the "
                "bearings' frequency tables may be too steep there (a band, n_modes or "
                "max_frequency_hz, matches only the modes of interest), or give "
                "bearing_frequency = 'synchronous'")


@checks_scales
def stiffness_sweep(
    rotor: Rotor,
    scales: Sequence[float],
    speed_rad_s: float,
    *,
    progress: Callable[[int, int], None] | None = None,
    shaft: str | None = None,
    **assembly_options,
) -> Sweep:
    """Tracked natural modes over a factor on the shaft's stiffness matrix, at one speed.

    The factor multiplies the shaft's own stiffness (``EI`` of a cantilever, paper Figs.
    5-12; ``E`` and ``G`` of beam elements; a matrix shaft's stiffness); bearings and disks
    keep theirs. Where no coordinate is condensed the stiffness is linear in the factor and
    every point is formed from two assemblies; otherwise each point is assembled with its
    own scaled shaft (the condensation is not linear in it). A :class:`CoupledRotor`
    (several spools) needs ``shaft``, the name of the spool whose shaft is scaled;
    ``speed_rad_s`` is then its reference speed.

    Bearings tabulated against the whirl frequency are refused (the matched whirl of
    :func:`campbell` is not implemented here), unless ``bearing_frequency="synchronous"``
    is passed: every mode then takes them at whirl frequency = speed.
    """
    bearing_frequency = assembly_options.pop("bearing_frequency", "matched")
    as_choice(bearing_frequency, name="bearing_frequency", choices=BEARING_FREQUENCIES)
    if isinstance(rotor, CoupledRotor):
        if shaft is None:
            raise ModelError("a stiffness sweep of a coupled rotor scales one spool's shaft: "
                             f"give shaft = one of {list(rotor.names)}")
        spool = rotor.spool(shaft)

        def scaled(factor):
            return rotor.with_spool_rotor(shaft, spool.rotor.with_shaft(
                spool.rotor.shaft.scaled(factor)))

        def polynomial(r):
            return coupled_coefficients(r, **assembly_options)

        flexible = spool.rotor.has_shaft_coordinates
    else:
        if shaft is not None:
            raise ModelError("shaft names a spool of a CoupledRotor; a Rotor has one shaft")

        def scaled(factor):
            return rotor.with_shaft(rotor.shaft.scaled(factor))

        def polynomial(r):
            return coefficients(r, **assembly_options)

        flexible = rotor.has_shaft_coordinates
    if not flexible:
        raise ModelError("a stiffness sweep needs a flexible shaft (kind 'cantilever' or "
                         "'matrix', or a shaft of stations)")
    factors = as_increasing(scales, name="stiffness scale")
    if np.any(factors <= 0):
        raise ModelError("stiffness scale values must be > 0")
    for factor in dict.fromkeys((float(factors[0]), float(factors[-1]))):  # the ends
        try:
            problem = scale_problem(scaled(factor))
        except ModelError as error:  # the scaled modulus itself beyond range
            problem = str(error)
        if problem is not None:
            raise ModelError(f"stiffness scale {factor:g} puts the shaft out of scale: "
                             f"{problem}")
    speed = np.array([speed_rad_s], dtype=float)
    poly = polynomial(rotor)
    if poly.is_frequency_dependent and bearing_frequency == "matched":
        raise ModelError(f"{_frequency_dependent(poly)} depends on the whirl frequency: a "
                         "stiffness sweep has no matched whirl; give bearing_frequency = "
                         "'synchronous' (every mode at whirl frequency = speed) or use "
                         "campbell")
    check_sweep(factors.size, poly.mass.shape[0], name="stiffness scale")
    m, c, k = (a[0] for a in poly.batch(speed))
    if poly.n_condensed == 0:
        doubled = polynomial(scaled(2.0))
        shaft_k = doubled.batch(speed)[2][0] - k

        def stack_of(values):
            stiffness = k + (np.asarray(values)[:, None, None] - 1.0) * shaft_k
            return (np.broadcast_to(m, stiffness.shape), np.broadcast_to(c, stiffness.shape),
                    stiffness)
    else:
        def stack_of(values):
            stacks = [polynomial(scaled(float(v))).batch(speed) for v in values]
            return tuple(np.concatenate(parts) for parts in zip(*stacks, strict=True))

    def solve_points(values, first):
        return _solve_in_chunks(stack_of(values), progress if first else None,
                                poly.rigid_body_modes)

    return _tracked_sweep(solve_points, factors, "stiffness_scale",
                          np.full(factors.size, float(speed_rad_s)), m, poly.frame,
                          poly.coordinates, spacing="log")


@dataclass(frozen=True, eq=False)
class ModalConvergence:
    """Fixed-hub rotating frequencies against the number of disk pairs kept (paper Fig. 4).

    Attributes
    ----------
    speed_rad_s : float
    frequency_hz : (b, 2b) array
        Row ``n - 1``: the ``2n`` ascending rotating-frame frequencies [Hz] of the model
        truncated to ``n`` pairs (rigid shaft; Coriolis splits each pair into a forward
        and a backward travelling wave), padded with NaN.
    stiffening_source : str
        Source of the centrifugal stiffening used.
    """

    speed_rad_s: float
    frequency_hz: np.ndarray
    stiffening_source: str

    def __post_init__(self) -> None:
        freeze(self, "frequency_hz")


def modal_convergence(disk: BladedDisk, speed_rad_s: float, *, stiffening_source: str = "auto",
                      **assembly_options) -> ModalConvergence:
    """Fixed-hub rotating frequencies [Hz] against the number of pairs kept (paper Fig. 4).

    ``assembly_options`` (``coriolis``, ``centrifugal_stiffening``) pass to the assembly.
    """
    b = disk.n_modes
    out = np.full((b, 2 * b), np.nan)
    for n in range(1, b + 1):
        sw = campbell(Rotor(disk.truncated(n), Shaft.rigid()), [speed_rad_s],
                      frame="rotating", stiffening_source=stiffening_source,
                      **assembly_options)
        out[n - 1, : 2 * n] = np.sort(sw.frequency_hz[0])
    return ModalConvergence(speed_rad_s=float(speed_rad_s), frequency_hz=out,
                            stiffening_source=stiffening_source)


@dataclass(frozen=True, eq=False)
class CriticalSpeedMap:
    """Undamped synchronous critical speeds against a common bearing stiffness.

    Every bearing that is not a clamp is replaced by an isotropic, undamped one of stiffness
    ``k`` (``kxx = kyy = k``, no cross terms), every damping term is dropped, and the
    critical speeds are the spin speeds ``Omega`` at which a mode whirls at ``Omega``:
    ``(K0 - Omega^2 (M - K2 - i C1)) x = 0`` with the fixed-frame coefficients of
    :mod:`bladeshaft.assembly`, a linear eigenproblem in ``Omega^2`` (gyroscopic and
    disk terms at the critical speed included).

    Attributes
    ----------
    stiffness_n_m : (S,) array
        The common bearing stiffness [N/m].
    forward_rad_s, backward_rad_s : (S, m) arrays
        Forward / backward synchronous critical speeds [rad/s] at each stiffness,
        ascending, NaN-padded; only those up to ``max_speed_rad_s``.
    max_speed_rad_s : float
    bearings : tuple of Bearing
        The rotor's own bearings (for the overlay of their actual stiffness).
    """

    stiffness_n_m: np.ndarray
    forward_rad_s: np.ndarray
    backward_rad_s: np.ndarray
    max_speed_rad_s: float
    bearings: tuple[Bearing, ...]

    def __post_init__(self) -> None:
        freeze(self, "stiffness_n_m", "forward_rad_s", "backward_rad_s")

    def to_xarray(self) -> xarray.Dataset:
        """The map as an :class:`xarray.Dataset`, dims ``(stiffness_n_m, branch)``.

        See :func:`bladeshaft.labelled.critical_speed_map_to_xarray`.
        """
        from .labelled import critical_speed_map_to_xarray

        return critical_speed_map_to_xarray(self)

    def plot(self, **kwargs) -> Axes:
        """Draw the map: :func:`bladeshaft.plot.critical_speed_map_diagram`."""
        from . import plot

        return plot.critical_speed_map_diagram(self, **kwargs)


@checks_scales
def critical_speed_map(rotor: Rotor, stiffness_n_m: Sequence[float], max_speed_rad_s: float,
                       **assembly_options) -> CriticalSpeedMap:
    """Undamped critical speeds of a whole rotor against a common bearing stiffness.

    Parameters
    ----------
    rotor : Rotor
        A whole rotor with at least one bearing that is not a clamp.
    stiffness_n_m : sequence of float
        Increasing, positive common bearing stiffnesses [N/m].
    max_speed_rad_s : float
        Critical speeds above it are left out.
    **assembly_options
        ``coriolis``, ``centrifugal_stiffening``, ``stiffening_source`` (fixed frame).

    See :class:`CriticalSpeedMap` for the definition.
    """
    if not rotor.active_bearings:
        raise ModelError("a critical speed map needs a rotor with at least one bearing that "
                         "is not a clamp")
    ks = as_increasing(stiffness_n_m, name="stiffness_n_m")
    if np.any(ks <= 0):
        raise ModelError("stiffness_n_m values must be > 0")
    top = float(max_speed_rad_s)
    if assembly_options.get("frame", "fixed") != "fixed":
        raise ModelError("a critical speed map is computed in the fixed frame")
    assembly_options = {k: v for k, v in assembly_options.items() if k != "frame"}
    forward, backward = [], []
    with single_threaded_blas():
        for k in ks:
            bearings = [b if b.clamped else Bearing(b.station, kxx=float(k), kyy=float(k))
                        for b in rotor.bearings]
            poly = coefficients(rotor.with_bearings(bearings), **assembly_options)
            m = poly.dense_mass
            c1, k0, k2 = (a.toarray() for a in (poly.damping[1], *poly.stiffness[::2]))
            w2, vec = scipy.linalg.eig(k0, m - k2 - 1j * c1)
            finite = np.isfinite(w2)
            w2, vec = w2[finite], vec[:, finite]
            scale = max(float(np.max(np.abs(w2), initial=0.0)), 1e-300)
            real = (np.abs(w2.imag) <= 1e-8 * np.abs(w2.real)) & (w2.real > 1e-12 * scale)
            speed = np.sqrt(w2.real[real])
            fw = is_forward(forward_fraction(vec[:, real], m))
            below = speed <= top
            forward.append(np.sort(speed[below & fw]))
            backward.append(np.sort(speed[below & ~fw]))

    def pad(rows):
        width = max((r.size for r in rows), default=0)
        out = np.full((len(rows), width), np.nan)
        for i, r in enumerate(rows):
            out[i, :r.size] = r
        return out

    return CriticalSpeedMap(stiffness_n_m=ks.copy(), forward_rad_s=pad(forward),
                            backward_rad_s=pad(backward), max_speed_rad_s=top,
                            bearings=tuple(rotor.bearings))
