"""Resource limits: what bladeshaft refuses up front rather than run for hours or exhaust memory.

Every limit is checked before the expensive step it protects (array headers before an
array is inflated, the FE model's size before it is meshed, a sweep's cost before it is
solved), and the error names the input, its size and the limit. The values are generous
for real models on a workstation; a limit that stops a genuine model can be raised here.
"""

from __future__ import annotations

from .errors import ModelError

__all__ = ["MAX_ARRAY_FILE_BYTES", "MAX_SWEEP_POINTS", "MAX_STUDY_CASES", "MAX_ENGINE_ORDER",
           "MAX_ENGINE_ORDERS", "MAX_FIXED_FREQUENCIES",
           "MAX_FE_SECTOR_DOFS", "WARN_FE_SECTOR_DOFS", "MAX_SWEEP_SECONDS",
           "WARN_SWEEP_SECONDS", "sweep_seconds", "check_sweep", "band_sweep_seconds"]

MAX_ARRAY_FILE_BYTES = 2 * 1024**3
"""Largest total of the arrays of one ``.npz`` file once inflated (2 GiB): a disk model of a
million points with six pairs takes about 0.3 GiB."""

MAX_SWEEP_POINTS = 100_000
"""Most points of one sweep (speeds, stiffness factors)."""

MAX_STUDY_CASES = 100_000
"""Most cases of one study; a ``[grid]`` is counted (the product of its lists' lengths)
before any case is built: four keys of 2000 values are 1.6e13 cases, which used to fill
memory while the grid was being listed."""

MAX_ENGINE_ORDER = 1_000
"""Largest engine order k: ten times the blade count of any fan or compressor stage."""

MAX_ENGINE_ORDERS = 1_000
"""Most engine orders of one analysis."""

MAX_FIXED_FREQUENCIES = 1_000
"""Most fixed-frequency excitation lines of one analysis (``[analysis]
fixed_frequencies_hz``: a grid's harmonics, a gear mesh, ...)."""

MAX_FE_SECTOR_DOFS = 100_000
"""Most degrees of freedom of the built-in FE sector model, counted on its mesh before the
build (the E3-like example has 5 439): past it the sparse factorization needs tens of GB."""

WARN_FE_SECTOR_DOFS = 30_000
"""An FE sector model larger than this is announced: its build takes minutes."""

MAX_SWEEP_SECONDS = 3600.0
"""A sweep estimated to take longer than this on one core is refused."""

WARN_SWEEP_SECONDS = 30.0
"""A sweep estimated to take longer than this is announced (progress is shown)."""

_FLOPS_PER_SECOND = 2e9  # one core, dense LAPACK on small matrices (measured order)


def sweep_seconds(n_points: int, n_dof: int) -> float:
    """Rough cost [s] of ``n_points`` quadratic eigenproblems of order ``n_dof`` (one core).

    The companion eigenproblem of order ``2 n`` costs about ``25 (2n)^3`` flops with its
    vectors and their inverse.
    """
    return n_points * 25.0 * (2.0 * n_dof) ** 3 / _FLOPS_PER_SECOND


_BAND_SECONDS = 15e-3 / (440 * 30**2)  # W1: order 440, 30 modes a speed, 15 ms (one core)


def band_sweep_seconds(n_points: int, n_dof: int, n_modes: int) -> float:
    """Rough cost [s] of ``n_points`` band solves of ``n_modes`` modes at order ``n_dof``.

    Shift-invert Arnoldi with a subspace of about four times the modes (both members of
    each pair, twice over): ``n_dof n_modes^2``, scaled to the W1 benchmark (order 440,
    30 modes with the guard modes, 15 ms a speed on one core); the tracker's refinement
    points come on top.
    """
    return n_points * _BAND_SECONDS * n_dof * n_modes**2


def check_sweep(n_points: int, n_dof: int, *, name: str,
                band_modes: int | None = None) -> float:
    """Refuse a sweep past :data:`MAX_SWEEP_POINTS` or :data:`MAX_SWEEP_SECONDS`.

    ``band_modes``: the modes a band solve finds at each speed (its cost model,
    :func:`band_sweep_seconds`); ``None``: every mode, densely (:func:`sweep_seconds`).
    Returns the estimated cost in seconds.
    """
    if n_points > MAX_SWEEP_POINTS:
        raise ModelError(f"{name} has {n_points} points; at most {MAX_SWEEP_POINTS} are "
                         "allowed (bladeshaft.limits.MAX_SWEEP_POINTS)")
    cost = (sweep_seconds if band_modes is None
            else lambda k, n: band_sweep_seconds(k, n, band_modes))
    seconds = cost(n_points, n_dof)
    if seconds > MAX_SWEEP_SECONDS:
        one = cost(1, n_dof)
        # fewer points helps only if one point fits: else the order itself must come down
        advice = ("fewer points, or fewer coordinates: shaft stations or disk pairs"
                  if one <= MAX_SWEEP_SECONDS else
                  f"one point alone would take about {one / 3600:.3g} h: fewer coordinates, "
                  "shaft stations or disk pairs")
        raise ModelError(f"{name}: {n_points} points of order {n_dof} would take about "
                         f"{seconds / 3600:.1f} h; the limit is {MAX_SWEEP_SECONDS / 3600:g} h "
                         f"({advice})")
    return seconds
