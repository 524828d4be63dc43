"""Sweeps over speed (Campbell diagram) and shaft stiffness, with mode tracking.

A sweep forms the matrices of every point at once (:class:`~bladeshaft.assembly.
MatrixPolynomial`), solves the stack (:func:`~bladeshaft.solve.solve_batch`) and tracks the
modes from one point to the next by eigenvector correlation (the mass-weighted modal
assurance criterion, optimal one-to-one assignment), never by sorting, so a curve keeps its
identity through crossings and veerings. Where the eigenvalues at a sweep point are
repeated (every ND = 1 pair at rest on an isotropic support) the eigenvectors are an
arbitrary basis of the repeated space; they are replaced by the projections of the
neighbouring point's vectors on that space first.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np
from scipy.optimize import linear_sum_assignment

from ._validate import as_increasing
from .assembly import coefficients
from .errors import ModelError
from .limits import check_sweep, sweep_seconds
from .model import BladedDisk, Rotor, Shaft
from .solve import BatchSolution, forward_fraction, mass_norms2, solve_batch

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = ["Sweep", "campbell", "stiffness_sweep", "track", "modal_convergence",
           "ModalConvergence", "REPEATED_TOLERANCE"]

REPEATED_TOLERANCE = 1e-7
"""Relative distance under which two eigenvalues count as repeated for tracking."""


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


def _m_inner(a: np.ndarray, b: np.ndarray, mass: np.ndarray) -> np.ndarray:
    return a.conj().T @ mass @ b


def _mac(a: np.ndarray, b: np.ndarray, mass: np.ndarray) -> np.ndarray:
    num = np.abs(_m_inner(a, b, mass)) ** 2
    na = mass_norms2(a, mass)
    nb = mass_norms2(b, mass)
    return num / np.outer(na, nb)


def _resolve_repeated(sol_vectors, eigenvalues, guide, mass):
    """Replace each repeated-eigenvalue block by the guide vectors projected onto it."""
    vectors = sol_vectors.copy()
    scale = max(float(np.max(np.abs(eigenvalues))), 1.0)
    n = eigenvalues.size
    done = np.zeros(n, dtype=bool)
    for i in range(n):
        if done[i]:
            continue
        block = np.flatnonzero(np.abs(eigenvalues - eigenvalues[i]) <= REPEATED_TOLERANCE * scale)
        done[block] = True
        if block.size < 2:
            continue
        basis = vectors[:, block]
        gram = _m_inner(basis, basis, mass)
        coeff = np.linalg.solve(gram, _m_inner(basis, guide, mass))  # (|block|, n_guide)
        proj = basis @ coeff
        weight = mass_norms2(proj, mass)
        pick = np.argsort(-weight)[: block.size]
        new = proj[:, pick]
        norm = np.sqrt(mass_norms2(new, mass))
        vectors[:, block] = new / norm
    return vectors


def _repeated_points(eigenvalues: np.ndarray) -> np.ndarray:
    """Mask of the sweep points that have a repeated eigenvalue (:data:`REPEATED_TOLERANCE`)."""
    scale = np.maximum(np.max(np.abs(eigenvalues), axis=1), 1.0)[:, None, None]
    close = np.abs(eigenvalues[:, :, None] - eigenvalues[:, None, :]) <= REPEATED_TOLERANCE * scale
    return np.any(np.sum(close, axis=2) > 1, axis=1)


def _compose(local: np.ndarray) -> np.ndarray:
    """Prefix compositions ``P[k] = local[k][P[k - 1]]`` with ``P[0] = local[0]``.

    A parallel prefix scan (``log2 K`` array steps, no loop per point).
    """
    perms = local.copy()
    shift = 1
    while shift < perms.shape[0]:
        perms[shift:] = np.take_along_axis(perms[shift:], perms[:-shift], axis=1)
        shift *= 2
    return perms


def track(eigenvalues: np.ndarray, vectors: np.ndarray, mass: np.ndarray):
    """Permutations that order each point's modes along continuous curves.

    Array operations over the whole sweep: the mass-weighted MAC between every pair of
    neighbouring points in one batched product, the optimal one-to-one assignment
    (``linear_sum_assignment``) only at the points where the row-wise best match is not
    already a permutation (where it is, it is the optimum), the permutations composed by
    a prefix scan. Repeated-eigenvalue blocks (module docstring) are resolved point by
    point, only at the points that have one.

    Parameters
    ----------
    eigenvalues : (K, n) complex array
        One row per sweep point, in sweep order.
    vectors : (K, n_dof, n) complex array
        The eigenvectors of each point.
    mass : (n_dof, n_dof) array
        Mass matrix used to weight the correlation.

    Returns
    -------
    perms : (K, n) int array
        ``perms[k, j]`` is the index, at point ``k``, of curve ``j``.
    tracked : (K, n_dof, n) complex array
        The vectors in curve order, repeated blocks resolved.
    """
    count, n = eigenvalues.shape
    resolved = vectors
    repeated = _repeated_points(eigenvalues) if count >= 2 else np.zeros(count, dtype=bool)
    if np.any(repeated):
        resolved = vectors.copy()
        for k in np.flatnonzero(repeated):
            # the projection depends on the guide's vectors as a set, not on their order
            guide = resolved[k - 1] if k > 0 else vectors[1]
            resolved[k] = _resolve_repeated(vectors[k], eigenvalues[k], guide, mass)
    local = np.broadcast_to(np.arange(n), (count, n)).copy()
    if count >= 2:
        mv = mass @ resolved  # (K, n_dof, n)
        norms = np.sum(resolved.conj() * mv, axis=-2).real  # (K, n)
        inner = np.swapaxes(resolved[:-1].conj(), -1, -2) @ mv[1:]  # (K-1, n, n)
        mac = np.abs(inner) ** 2 / (norms[:-1, :, None] * norms[1:, None, :])
        best = np.argmax(mac, axis=2)
        local[1:] = best
        unclear = np.flatnonzero(np.any(np.sort(best, axis=1) != np.arange(n), axis=1))
        for i in unclear:  # the row-wise best is no permutation: the optimal assignment
            rows, cols = linear_sum_assignment(-mac[i])
            local[i + 1] = cols[np.argsort(rows)]
    perms = _compose(local)
    tracked = np.take_along_axis(resolved, perms[:, None, :], axis=2)
    return perms, tracked


def _sweep(sol: BatchSolution, parameter, parameter_name, speeds, mass, frame,
           coordinates) -> Sweep:
    perms, tracked = track(sol.eigenvalues, sol.vectors, mass)
    take = lambda a: np.take_along_axis(a, perms, axis=1)  # noqa: E731
    lam = take(sol.eigenvalues)
    return Sweep(
        parameter=np.array(parameter, dtype=float),
        parameter_name=parameter_name,
        speed_rad_s=np.array(speeds, dtype=float),
        frequency_hz=lam.imag / (2 * np.pi),
        growth_rate_1_s=lam.real,
        # from the tracked vectors: in a repeated block they define the whirl
        forward_fraction=forward_fraction(tracked, mass),
        growth_rate_tolerance_1_s=take(sol.growth_rate_tolerance_1_s),
        vectors=tracked,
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
    sol = _solve_in_chunks(poly.batch(speeds), progress)
    return _sweep(sol, speeds, "speed_rad_s", speeds, poly.mass, poly.frame, poly.coordinates)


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
    stiffness = k + (factors[:, None, None] - 1.0) * shaft_k
    count = factors.size
    sol = _solve_in_chunks((np.broadcast_to(m, stiffness.shape),
                            np.broadcast_to(c, stiffness.shape), stiffness), progress)
    return _sweep(sol, factors, "stiffness_scale", np.full(count, float(speed_rad_s)), m,
                  poly.frame, poly.coordinates)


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
