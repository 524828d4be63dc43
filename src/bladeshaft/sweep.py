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
from typing import TYPE_CHECKING

import numpy as np

from ._validate import as_increasing
from .assembly import coefficients
from .errors import ModelError
from .limits import check_sweep, sweep_seconds
from .model import BladedDisk, Rotor, Shaft
from .solve import BatchSolution, forward_fraction, solve_batch
from .tracking import Batch, track

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = ["Sweep", "campbell", "stiffness_sweep", "modal_convergence", "ModalConvergence"]


def _readonly(*arrays):
    for a in arrays:
        a.setflags(write=False)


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

    def __post_init__(self) -> None:
        _readonly(self.parameter, self.speed_rad_s, self.frequency_hz, self.growth_rate_1_s,
                  self.forward_fraction, self.growth_rate_tolerance_1_s, self.vectors)

    @property
    def whirl(self) -> np.ndarray:
        """(K, n) ``"forward"`` / ``"backward"`` by majority of kinetic energy."""
        return np.where(self.forward_fraction >= 0.5, "forward", "backward")

    @property
    def unstable(self) -> np.ndarray:
        """(K, n) mask of the points that grow by more than the solve's error bound."""
        return self.growth_rate_1_s > self.growth_rate_tolerance_1_s

    @property
    def n_modes(self) -> int:
        """Number of tracked curves."""
        return self.frequency_hz.shape[1]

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
            return np.repeat(a, k, axis=0)

        return replace(self, parameter=other.parameter.copy(),
                       parameter_name=other.parameter_name,
                       speed_rad_s=rep(self.speed_rad_s), frequency_hz=rep(self.frequency_hz),
                       growth_rate_1_s=rep(self.growth_rate_1_s),
                       forward_fraction=rep(self.forward_fraction),
                       growth_rate_tolerance_1_s=rep(self.growth_rate_tolerance_1_s),
                       vectors=rep(self.vectors))

    def plot(self, **kwargs) -> Axes:
        """Draw the sweep (keywords pass on to the plotting function).

        :func:`bladeshaft.plot.campbell_diagram` for a speed sweep,
        :func:`bladeshaft.plot.stiffness_diagram` for a stiffness sweep.
        """
        from . import plot  # matplotlib only when a figure is asked for

        if self.parameter_name == "speed_rad_s":
            return plot.campbell_diagram(self, **kwargs)
        return plot.stiffness_diagram(self, **kwargs)


def _tracked_sweep(stack_of, parameter, parameter_name, speeds, mass, frame, coordinates,
                   progress, spacing="linear") -> Sweep:
    """Solve the requested points as one stack, track by continuation (:mod:`.tracking`).

    ``stack_of(values)`` gives the ``(M, C, K)`` stacks at parameter values; the tracker
    asks for refinement points where the assignment between neighbours is not clear-cut.
    """
    requested: list[BatchSolution] = []

    def solve(values: np.ndarray) -> Batch:
        sol = _solve_in_chunks(stack_of(values), progress if not requested else None)
        if not requested:
            requested.append(sol)
        return Batch(sol.eigenvalues, sol.vectors, mass)

    tracked = track(solve, parameter, spacing=spacing)
    perms = tracked.permutations
    lam = tracked.eigenvalues
    return Sweep(
        parameter=np.array(parameter, dtype=float),
        parameter_name=parameter_name,
        speed_rad_s=np.array(speeds, dtype=float),
        frequency_hz=lam.imag / (2 * np.pi),
        growth_rate_1_s=lam.real,
        # from the tracked vectors: in a repeated block they define the whirl
        forward_fraction=forward_fraction(tracked.vectors, mass),
        growth_rate_tolerance_1_s=np.take_along_axis(
            requested[0].growth_rate_tolerance_1_s, perms, axis=1),
        vectors=tracked.vectors,
        frame=frame,
        coordinates=coordinates,
    )


def campbell(
    rotor: Rotor,
    speeds_rad_s: Sequence[float],
    *,
    progress: Callable[[int, int], None] | None = None,
    **assembly_options,
) -> Sweep:
    """Tracked natural modes of ``rotor`` over spin speed (a Campbell diagram).

    Parameters
    ----------
    rotor : Rotor
    speeds_rad_s : sequence of float
        Strictly increasing spin speeds [rad/s].
    progress : callable, optional
        ``progress(done, total)`` after each chunk of the batched solve (one chunk unless
        the sweep takes more than about a second).
    **assembly_options
        ``frame``, ``coriolis``, ``centrifugal_stiffening``, ``stiffening_source`` of
        :func:`bladeshaft.assembly.assemble`.
    """
    speeds = as_increasing(speeds_rad_s, name="speeds_rad_s")
    poly = coefficients(rotor, **assembly_options)
    check_sweep(speeds.size, poly.mass.shape[0], name="speeds_rad_s")
    return _tracked_sweep(poly.batch, speeds, "speed_rad_s", speeds, poly.mass, poly.frame,
                          poly.coordinates, progress)


def _solve_in_chunks(stack, progress) -> BatchSolution:
    """:func:`solve_batch` in chunks of about a second, reporting ``progress`` after each.

    One chunk for a normal sweep; a long one stays responsive to Ctrl-C and shows progress.
    """
    mass, damping, stiffness = stack
    count, n = mass.shape[0], mass.shape[1]
    size = max(1, int(count / max(sweep_seconds(count, n), 1e-9)))  # points per second
    parts = []
    for start in range(0, count, size):
        stop = min(start + size, count)
        parts.append(solve_batch(mass[start:stop], damping[start:stop], stiffness[start:stop]))
        if progress is not None:
            progress(stop, count)
    if len(parts) == 1:
        return parts[0]
    return BatchSolution(*(np.concatenate([getattr(p, f) for p in parts])
                           for f in ("eigenvalues", "vectors", "forward_fraction",
                                     "growth_rate_tolerance_1_s")))


def stiffness_sweep(
    rotor: Rotor,
    scales: Sequence[float],
    speed_rad_s: float,
    *,
    progress: Callable[[int, int], None] | None = None,
    **assembly_options,
) -> Sweep:
    """Tracked natural modes over a factor on the shaft stiffness, at one speed.

    For a cantilever shaft the factor multiplies ``EI`` (paper Figs. 5-12).
    """
    if rotor.shaft.is_rigid:
        raise ModelError("a stiffness sweep needs a flexible shaft (kind 'cantilever' or "
                         "'matrix')")
    factors = as_increasing(scales, name="stiffness scale")
    if np.any(factors <= 0):
        raise ModelError("stiffness scale values must be > 0")
    poly = coefficients(rotor, **assembly_options)
    check_sweep(factors.size, poly.mass.shape[0], name="stiffness scale")
    m, c, k = (a[0] for a in poly.batch(np.array([speed_rad_s], dtype=float)))
    shaft_k = np.zeros_like(k)
    shaft_k[:4, :4] = rotor.shaft.stiffness

    def stack_of(values):
        stiffness = k + (np.asarray(values)[:, None, None] - 1.0) * shaft_k
        return (np.broadcast_to(m, stiffness.shape), np.broadcast_to(c, stiffness.shape),
                stiffness)

    return _tracked_sweep(stack_of, factors, "stiffness_scale",
                          np.full(factors.size, float(speed_rad_s)), m, poly.frame,
                          poly.coordinates, progress, spacing="log")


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
        _readonly(self.frequency_hz)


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
