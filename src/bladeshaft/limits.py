"""Resource limits: what bladeshaft refuses up front rather than run for hours or exhaust memory.

Every limit is checked before the expensive step it protects (array headers before an
array is inflated, the FE model's size before it is meshed, a sweep's cost before it is
solved), and the error names the input, its size and the limit. The values are generous
for real models on a workstation; a limit that stops a genuine model can be raised here.
"""

from __future__ import annotations

import numpy as np

from .errors import ModelError
from .units import RAD_S_PER_RPM

__all__ = ["MAX_ARRAY_FILE_BYTES", "MAX_SWEEP_POINTS", "MAX_STUDY_CASES", "MAX_ENGINE_ORDER",
           "MAX_ENGINE_ORDERS", "MAX_FIXED_FREQUENCIES",
           "MAX_FE_SECTOR_DOFS", "WARN_FE_SECTOR_DOFS", "MAX_SWEEP_SECONDS",
           "WARN_SWEEP_SECONDS", "MAX_SPEED_RAD_S", "sweep_seconds", "check_sweep",
           "band_sweep_seconds", "check_speeds"]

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

MAX_SPEED_RAD_S = 1e6
"""Fastest spin speed [rad/s] of an analysis (about 9.5 million rpm), a spool's own
(``|speed_ratio|`` times the reference speed) included.

The fastest rotating machines built turn at about 1e4 (turbomolecular pumps,
ultracentrifuges) to 1.3e5 rad/s (MEMS micro gas turbines, 1.2 million rpm); the bound is
almost ten times the latter. It is also a tip-speed bound without the radius: at 1e6 rad/s
a part 2 mm from the axis moves at 2 km/s, above ``sqrt(sigma / rho)`` of every structural
material (about 1.8 km/s for carbon fibre, 0.6 km/s for titanium), the speed at which a
spinning ring bursts under its own hoop stress. Speeds like 4e10 rad/s passed ``check``
and then ground through the sweep's mode tracking for hours."""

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


def check_speeds(values, *, name: str, unit: str = "rad/s", ratio: float = 1.0,
                 why: str = "") -> None:
    """Refuse a spin speed above :data:`MAX_SPEED_RAD_S`, naming the field and the entry.

    Parameters
    ----------
    values : float or array_like
        The speeds as given, in ``unit``.
    name : str
        The field named in the message (``analysis.speeds_rad_s``).
    unit : {"rad/s", "rpm"}
        The unit of ``values``.
    ratio : float
        The speed a shaft turns at over ``values`` (a spool's ``|speed_ratio|``; 1: the
        values themselves are the spin).
    why : str
        What ``ratio`` is, named in the message (``[[shaft]] #2 ('hp').speed_ratio = 1e9
        times``).
    """
    speeds = np.atleast_1d(np.asarray(values, dtype=float)).ravel()
    if not speeds.size:
        return
    to_rad_s = RAD_S_PER_RPM if unit == "rpm" else 1.0
    spin = np.abs(speeds) * to_rad_s * abs(ratio)  # either sense of spin
    i = int(np.argmax(spin))
    if not spin[i] > MAX_SPEED_RAD_S:  # NaN is the field's own validation's
        return
    entry = f"{name}[{i}]" if speeds.size > 1 else name
    if why:
        what = f"{why} {entry} = {speeds[i]:g} {unit} turns the shaft at {spin[i]:.3g} rad/s"
    elif unit == "rpm":
        what = f"{entry} = {speeds[i]:g} rpm ({spin[i]:.3g} rad/s)"
    else:
        what = f"{entry} = {speeds[i]:g} rad/s"
    raise ModelError(f"{what}; at most {MAX_SPEED_RAD_S:g} rad/s "
                     f"({MAX_SPEED_RAD_S / RAD_S_PER_RPM:.3g} rpm, "
                     "bladeshaft.limits.MAX_SPEED_RAD_S): ten times the fastest machines "
                     "built, and a tip speed no material survives 2 mm from the axis")
