r"""The band path of the torsional/axial family: sparse coefficients, the lowest modes only.

The dense path (:func:`bladeshaft.torsional_axial.torsional_axial_campbell`, ``solver =
"dense"``) solves every mode of the ``2 n`` station coordinates (plus the flexible disks'
ND = 0 modes) at each speed: cubic in the order, seconds a speed on a 300-station shaft.
The matrices are banded (bar elements couple neighbouring stations only; a disk's ND = 0
block, a bearing, a torsional coupling touch one or two stations), so the band solver of
the lateral family (:func:`bladeshaft.solve.band.solve_band`: shift-invert Arnoldi of the
linearized quadratic problem on sparse LU factors, every pair checked by its backward
error, the band's number of modes counted independently) applies as it is, on the
coefficients of this module:

``M``, ``C(Omega) = C0 + Omega C1 + Omega^2 C2``, ``K(Omega) = K0 + Omega^2 K2``

- ``C1 = 2 G``, the flexible disks' Coriolis matrix (``coriolis``);
- ``K2``, their spin softening and, with ``stiffening``, the centrifugal stiffening of
  their ND = 0 modes;
- ``C2 = beta K2`` on the station block, the rotor's Rayleigh damping ``beta K`` of the
  hubs' speed-dependent stiffness (zero without ``RotorRayleighDamping`` or without
  flexible disks).

Each term is assembled sparse in the order of the dense assembly
(:func:`~bladeshaft.torsional_axial.assemble_torsional_axial`), which these coefficients
reproduce at every speed to round-off.

Counting. The band solver counts the modes below its bound at every speed of a
conservative point (``C`` skew, ``K`` positive definite: Sylvester's inertia) and by the
argument principle at the first, middle and last speed otherwise; it does not count a
rotor with rigid-body modes (a free axial translation or twist). For such a rotor without
any damping or Coriolis term (``C = 0``: rigid disks, no dampers) the count is made here
by the inertia of ``K - omega^2 M`` (``K`` positive semi-definite, its null space the
rigid-body modes, which count as modes below any ``omega > 0``): one sparse
factorization a speed. A free damped rotor is counted by the argument principle at the
first, middle and last speed on the rotor with its rigid-body roots divided out
(:func:`_deflated`); a free gyroscopic one spinning is reported ``"not counted"`` (its
twist's Jordan partner stays at zero but Coriolis touches it), as the lateral band path
reports every free rotor.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from ._validate import freeze, readonly
from .errors import ModelError, SolverError
from .model import Rotor
from .shaft import shaft_axial_torsion

__all__ = ["BandModes", "TorsionalAxialPolynomial", "band_modes", "sparse_coefficients"]


@dataclass(frozen=True, eq=False)
class TorsionalAxialPolynomial:
    """The axial/torsional coefficients as sparse functions of the spin speed ``Omega``.

    ``M``, ``C(Omega) = C0 + Omega C1 + Omega^2 C2``, ``K(Omega) = K0 + Omega^2 K2``
    (module docstring), on the coordinates of
    :func:`~bladeshaft.torsional_axial.assemble_torsional_axial` (clamped stations
    removed). It carries what :func:`bladeshaft.solve.band.solve_band` reads of a
    :class:`~bladeshaft.assembly.MatrixPolynomial`.

    Attributes
    ----------
    mass : (n, n) csr_array
        [kg, kg m^2].
    damping : tuple (C0, C1, C2) of (n, n) csr_array
        [N s/m, ...], per unit speed [rad/s] and per unit speed squared.
    stiffness : tuple (K0, K2) of (n, n) csr_array
        [N/m, ...] and per unit speed squared.
    coordinates : tuple of str
    rigid_body_modes : (n, r) array or None
        The unrestrained uniform translation and/or twist (orthonormal columns).
    """

    mass: sp.csr_array
    damping: tuple[sp.csr_array, sp.csr_array, sp.csr_array]
    stiffness: tuple[sp.csr_array, sp.csr_array]
    coordinates: tuple[str, ...]
    rigid_body_modes: np.ndarray | None = None

    tables = ()  # no bearing tables: kzz, czz and the torsional supports are constants
    is_frequency_dependent = False
    frame = "fixed"

    def __post_init__(self) -> None:
        freeze(self, "rigid_body_modes")

    @property
    def n_dof(self) -> int:
        """Number of coordinates."""
        return self.mass.shape[0]

    @property
    def dense_mass(self) -> np.ndarray:
        """``M`` as a dense read-only array."""
        return readonly(self.mass.toarray())

    def sparse_at(self, speed_rad_s: float) -> tuple[sp.csr_array, sp.csr_array, sp.csr_array]:
        """``(M, C, K)`` at one speed [rad/s], sparse."""
        w = float(speed_rad_s)
        c0, c1, c2 = self.damping
        k0, k2 = self.stiffness
        with np.errstate(over="ignore", invalid="ignore"):
            c = sp.csr_array(c0 + w * c1 + (w * w) * c2)
            k = sp.csr_array(k0 + (w * w) * k2)
        if not (np.all(np.isfinite(c.data)) and np.all(np.isfinite(k.data))):
            raise ModelError(f"speed {w:g} rad/s overflows the torsional/axial matrices")
        return self.mass, c, k

    def undamped(self) -> bool:
        """``C(Omega) = 0`` at every speed: no damper, no Coriolis term."""
        return all(a.count_nonzero() == 0 for a in self.damping)


class _Terms:
    """COO triplets of one coefficient on the full coordinate set (clamped ones too)."""

    def __init__(self, size: int):
        self.size = size
        self.rows, self.cols, self.vals = [], [], []

    def add(self, index, block) -> None:
        block = sp.coo_array(block)
        index = np.asarray(index, dtype=np.int64)
        self.rows.append(index[block.row])
        self.cols.append(index[block.col])
        self.vals.append(block.data.astype(float))

    def array(self) -> sp.csr_array:
        if not self.rows:
            return sp.csr_array((self.size, self.size))
        return sp.csr_array((np.concatenate(self.vals),
                             (np.concatenate(self.rows), np.concatenate(self.cols))),
                            shape=(self.size, self.size))


def sparse_coefficients(rotor: Rotor, flexible, coriolis: bool, stiffening: bool):
    """``(M, (C0, C1, C2), (K0, K2))`` on every station (clamped ones too), then the modes.

    Sparse, each term added in the order of the dense assembly
    (:func:`bladeshaft.torsional_axial.assemble_torsional_axial`); ``flexible`` its
    checked ``(index, MountedDisk)`` pairs. The coordinates are kept and checked by
    :func:`bladeshaft.torsional_axial.torsional_axial_polynomial`.
    """
    shaft = shaft_axial_torsion(rotor.shaft)
    ns = 2 * rotor.n_stations
    size = ns + sum(d.nd0.n_modes for _, d in flexible)
    m, c0, c1, c2, k0, k2 = (_Terms(size) for _ in range(6))
    stations = np.arange(ns)
    m.add(stations, shaft.mass)
    k0.add(stations, shaft.stiffness)
    if rotor.shaft_damping is not None:  # on the shaft's own matrices, as the dense one
        c0.add(stations, rotor.shaft_damping.matrix(sp.csr_array(shaft.mass),
                                                    sp.csr_array(shaft.stiffness)))
    for d in rotor.rigid_disks:
        m.add([2 * d.station, 2 * d.station + 1],
              np.diag([d.mass_kg, d.polar_inertia_kg_m2]))
    offset = ns
    for _, d in flexible:
        nd0, b = d.nd0, d.nd0.n_modes
        ints = nd0.integrals
        idx = np.r_[2 * d.station, 2 * d.station + 1, offset:offset + b]
        m.add(idx, ints["mass"])
        k0.add(idx, nd0.elastic)
        k2.add(idx, ints["softening"])
        if stiffening and nd0.geometric is not None:
            k2.add(idx[2:], nd0.geometric)
        if coriolis:
            c1.add(idx, 2.0 * np.asarray(ints["gyroscopic"]))
        offset += b
    for cp in rotor.torsional_couplings:
        kc, cc = cp.matrices()
        idx = [2 * cp.station_a + 1, 2 * cp.station_b + 1]
        k0.add(idx, kc)
        c0.add(idx, cc)
    mass, stiff0, stiff2 = m.array(), k0.array(), k2.array()
    if rotor.rayleigh_damping is not None:
        # of everything but the bearings (the dense assembly's order: after the couplings),
        # on the station block; a flexible hub's stiffness depends on the speed, so does its
        # beta K term
        def station_block(a):
            a = sp.coo_array(a)
            on = (a.row < ns) & (a.col < ns)
            return sp.csr_array((a.data[on], (a.row[on], a.col[on])), shape=a.shape)

        ray = rotor.rayleigh_damping
        c0.add(np.arange(size), ray.matrix(station_block(mass), station_block(stiff0)))
        c2.add(np.arange(size), ray.beta_s * station_block(stiff2))
    for bearing in rotor.active_bearings:
        w, t = 2 * bearing.station, 2 * bearing.station + 1
        k0.add([w, t], np.diag([bearing.kzz, bearing.torsional_stiffness_n_m_rad]))
        c0.add([w, t], np.diag([bearing.czz, bearing.torsional_damping_n_m_s_rad]))
    return m.array(), (c0.array(), c1.array(), c2.array()), (k0.array(), stiff2)


@dataclass(frozen=True, eq=False)
class BandModes:
    """The band's tracked modes over the requested speeds (read-only arrays).

    Attributes
    ----------
    eigenvalues : (K, p) complex array
        ``p`` tracked curves (the band and its guard modes), columns numbered by ascending
        ``|lambda|`` at the first speed.
    vectors : (K, n, p) complex array
        Unit mass norm.
    residual : (K, p) array
        Backward error of each eigenpair.
    in_band : (K, p) bool array
        The points of the band (the guard modes are solved for tracking only).
    count_method : (K,) str array
        As :attr:`bladeshaft.solve.band.BandSolution.count_method`.
    mass : (n, n) array
        Dense ``M``.
    growth_rate_tolerance_1_s : (K, p) array
        The band solver's error bound on each growth rate [1/s]
        (:attr:`bladeshaft.solve.band.BandSolution.growth_rate_tolerance_1_s`): above it a
        growth rate is an instability, not round-off.
    """

    eigenvalues: np.ndarray
    vectors: np.ndarray
    residual: np.ndarray
    in_band: np.ndarray
    count_method: np.ndarray
    mass: np.ndarray
    growth_rate_tolerance_1_s: np.ndarray

    def __post_init__(self) -> None:
        freeze(self, "eigenvalues", "vectors", "residual", "in_band", "count_method", "mass",
               "growth_rate_tolerance_1_s")


def band_modes(poly: TorsionalAxialPolynomial, speeds: np.ndarray, *, n_modes=None,
               max_frequency_hz=None, progress=None) -> BandModes:
    """The band's modes of ``poly`` at ``speeds``, tracked by continuation.

    :func:`bladeshaft.solve.band.solve_band` (rigid-body modes reported ``r`` at zero, as
    the dense solver), each pair of the band refined (:func:`_refined`), a free undamped
    rotor counted here (module docstring), then :func:`bladeshaft.tracking.track` with
    the guard modes not strict (as the lateral band sweep).
    """
    from .solve.band import solve_band
    from .solve.count import sylvester_count
    from .tracking import Batch, track

    if n_modes is not None and n_modes > poly.n_dof:
        raise ModelError(f"n_modes must be <= the {poly.n_dof} torsional/axial modes; got "
                         f"{n_modes}")
    # a free rotor the band solver does not count: counted here where K is the shaft's,
    # the bearings' and the couplings' alone (positive semi-definite, whatever the speed)
    count_here = (poly.rigid_body_modes is not None and poly.undamped()
                  and poly.stiffness[1].count_nonzero() == 0)
    block = []
    first = {}

    def solve(values: np.ndarray) -> Batch:
        requested = not first
        sol = solve_band(poly, values, n_modes=n_modes, max_frequency_hz=max_frequency_hz,
                         count=block[0] if block else None,
                         contour_speeds="ends" if requested else "none",
                         progress=progress if requested else None, zero_modes="rigid")
        if not block:
            block.append(sol.eigenvalues.shape[1])
        lam, vectors, residual = _refined(poly, values, sol)
        methods = np.array(sol.count_method, dtype=object)
        if count_here:
            for i, speed in enumerate(values):
                methods[i] = _count_free(poly, float(speed), lam[i], sol.in_band[i],
                                         sylvester_count)
        elif poly.rigid_body_modes is not None and requested:
            # a free damped or gyroscopic rotor: the argument principle on the rotor with
            # its rigid-body roots divided out, at the first, middle and last speed
            for i in {0, values.size // 2, values.size - 1}:
                methods[i] = _count_free_contour(poly, float(values[i]), lam[i],
                                                 sol.in_band[i])
        if requested:
            first.update(sol=sol, methods=methods, residual=residual)
        return Batch(lam, vectors, poly.mass, strict=sol.in_band)

    tracked = track(solve, speeds)
    perms = tracked.permutations
    sol = first["sol"]
    return BandModes(tracked.eigenvalues, tracked.vectors,
                     np.take_along_axis(first["residual"], perms, axis=1),
                     np.take_along_axis(np.asarray(sol.in_band), perms, axis=1),
                     np.array(first["methods"], dtype=str), np.array(sol.mass),
                     np.take_along_axis(np.asarray(sol.growth_rate_tolerance_1_s), perms,
                                        axis=1))


def _refined(poly, speeds, sol):
    """The band's eigenpairs after inverse iteration at each eigenvalue.

    The band solver's pairs meet its backward-error bound, but the backward error is
    relative to ``||K||``, and a bar's stiffness is large against ``omega^2 M`` of the
    lowest modes, and near-degenerate modes (a 300-station shaft's torsional and axial
    modes within 1 % of each other) mix in the Ritz vectors: measured, frequencies good to
    only 1e-8 .. 2e-6 (a dense solve, to about 1e-12). A step ``x <- Q(mu)^-1 Q'(mu) x``
    at the current eigenvalue ``mu`` (one complex sparse LU; converging at the ratio of its
    error to its distance from the next mode) and the root of the quadratic Rayleigh
    quotient ``x^H Q(mu) x = 0`` nearest it, repeated up to :data:`_REFINE_STEPS` times
    until ``mu`` moves by less than 1e-13 of itself, give them to round-off. The result
    is kept only where it stays verified (backward error within the bound) and nearer the
    eigenvalue it started from than half the distance to any other solved one (it did not
    slide to a neighbour); the band's modes only (the guard modes, reported nowhere, are
    left as solved); rigid-body zeros are exact already.
    """
    import scipy.sparse.linalg as spla

    from .solve.band import BACKWARD_ERROR_BOUND, _normalize, backward_error

    lam = np.array(sol.eigenvalues)
    vectors = np.array(sol.vectors)
    residual = np.array(sol.residual)
    for i, speed in enumerate(speeds):
        m, c, k = poly.sparse_at(float(speed))
        norms = [float(spla.norm(a, 1)) if a.nnz else 0.0 for a in (m, c, k)]
        start = lam[i].copy()
        for j in np.flatnonzero(np.asarray(sol.in_band[i]) & (lam[i] != 0)):
            others = np.abs(np.delete(start, j) - start[j])
            reach = 0.5 * float(others.min()) if others.size else np.inf
            mu, v = start[j], vectors[i, :, j]
            for _ in range(_REFINE_STEPS):
                q = sp.csc_array(k + mu * c + (mu * mu) * m, dtype=complex)
                try:
                    v = spla.splu(q).solve((2.0 * mu) * (m @ v) + c @ v)
                except RuntimeError:  # exactly singular at mu: mu is an eigenvalue
                    break
                v = v / np.linalg.norm(v)
                roots = np.roots([np.vdot(v, a @ v) for a in (m, c, k)])
                new = roots[np.argmin(np.abs(roots - mu))]
                if start[j].imag >= 0 > new.imag:
                    new, v = new.conj(), v.conj()
                if start[j].imag == 0.0 and abs(new.imag) <= 1e-10 * abs(new):
                    new = complex(new.real, 0.0)  # a real root stays real
                moved = abs(new - mu)
                mu = new
                if moved <= 1e-13 * abs(mu):
                    break
            eta = backward_error(m, c, k, np.array([mu]), v[:, None], norms)[0]
            if eta <= BACKWARD_ERROR_BOUND and abs(mu - start[j]) < reach:
                lam[i, j], vectors[i, :, j], residual[i, j] = mu, v, eta
        vectors[i] = _normalize(vectors[i], sol.mass)
    return lam, vectors, residual


_REFINE_STEPS = 3  # inverse-iteration steps of a band pair at most (two are usually enough)

def _deflated(poly, speed):
    """``(M^, C^, K^)`` with ``det Q^(lambda) = c lambda^z det Q(lambda)``, no root at 0.

    ``T = [N, e_j (j not a pivot)]`` (each rigid-body mode ``N_i`` in place of one
    coordinate where it is not zero, the pivot): the rows of ``Q T`` of the kept unit
    vectors stay, the row ``N_i^T Q T`` is divided by ``lambda`` (``N_i^T K = 0``) and, for
    a mode no damper or Coriolis term touches (``C N_i = 0``, ``C^T N_i = 0``: its Jordan
    partner stays at zero), by ``lambda`` again. ``Q^(0)`` is then regular where
    ``N_B^T C N_B`` is, ``B`` the touched modes (their partners leave zero as real roots,
    modes of their own): ``None`` where it is not (nothing is counted).
    """
    m, c, k = poly.sparse_at(speed)
    rigid = poly.rigid_body_modes
    n = m.shape[0]
    pivots = [int(np.argmax(np.abs(rigid[:, i]))) for i in range(rigid.shape[1])]
    t = sp.lil_array(sp.eye_array(n, format="lil"))
    for i, p in enumerate(pivots):
        t[:, [p]] = rigid[:, [i]]
    t = sp.csr_array(t)
    mt, ct, kt = (sp.csr_array(a @ t) for a in (m, c, k))
    scale = max(float(abs(c).max()) if c.nnz else 0.0, 1e-300)
    touched = [i for i in range(rigid.shape[1])
               if max(np.abs(c @ rigid[:, i]).max(), np.abs(c.T @ rigid[:, i]).max())
               > 1e-12 * scale * np.abs(rigid[:, i]).sum()]
    if touched:
        nb = rigid[:, touched]
        block = nb.T @ (c @ nb)
        if np.linalg.cond(block) > 1e12:
            return None
    rows_m, rows_c, rows_k = sp.lil_array((n, n)), sp.lil_array((n, n)), sp.lil_array((n, n))
    keep = np.setdiff1d(np.arange(n), pivots)
    rows_m[keep] = mt[keep]
    rows_c[keep] = ct[keep]
    rows_k[keep] = kt[keep]
    for i, p in enumerate(pivots):
        ni = rigid[:, i]
        nm, nc = ni @ mt, ni @ ct                            # rows N_i^T M T, N_i^T C T
        if i in touched:                                     # lambda N^T M T + N^T C T
            rows_c[[p]] = nm[None]
            rows_k[[p]] = nc[None]
        else:                                                # N^T M T
            rows_k[[p]] = nm[None]
    return tuple(sp.csr_array(a) for a in (rows_m, rows_c, rows_k))


def _count_free_contour(poly, speed, lam, in_band) -> str:
    """Count a free damped or gyroscopic rotor's band by the argument principle.

    On :func:`_deflated` (the rigid-body roots at zero divided out), around a circle in
    the first gap of the solved ``|lambda|`` at or above the band, the solved roots
    divided out (:func:`bladeshaft.solve.count.contour_count`): the roots inside must be
    the solved ones that are not zero (both members of a pair, a real root once).
    """
    from .solve.count import contour_count

    size = np.abs(lam)
    cut = _first_gap(size, in_band)
    if cut is None:
        return "not counted"
    radius = 0.5 * (size[cut - 1] + size[cut])
    deflated = _deflated(poly, speed)
    if deflated is None:
        return "not counted"
    below = lam[:cut][lam[:cut] != 0]
    known = lam[lam != 0]
    found = below.size + int(np.sum(below.imag > 0))
    try:
        counted = contour_count(*deflated, radius,
                                known=np.concatenate([known, known[known.imag > 0].conj()]))
    except SolverError:  # a root on the circle after all: no count here
        return "not counted"
    if counted != found:
        raise SolverError(f"band solve at {speed:g} rad/s: {found} roots found below "
                          f"|lambda| = {radius:.6g} rad/s where the argument principle "
                          f"gives {counted}: a mode was missed; solve densely (solver "
                          "'dense')")
    return "argument principle"


_GAP = 1e-6  # as the band solver's: a relative gap in |lambda| the count's circle passes


def _first_gap(size: np.ndarray, in_band: np.ndarray) -> int | None:
    """Where a count's circle (or frequency) can pass: the first gap in ``size``.

    ``size`` the solved ``|lambda|`` ascending; the number of roots below the first
    relative gap at or above the band, ``None`` if there is none.
    """
    top = max(int(np.sum(in_band)), 1)
    return next((j for j in range(top, size.size)
                 if size[j] - size[j - 1] > _GAP * size[j]), None)


def _count_free(poly, speed, lam, in_band, sylvester_count) -> str:
    """Count an undamped free rotor's band by the inertia of ``K - omega^2 M``.

    ``K`` positive semi-definite, ``M`` positive definite: the negative eigenvalues of
    ``K - omega^2 M`` are the modes (rigid-body ones included, at zero) below ``omega``.
    ``omega`` is put in the first gap of the solved frequencies at or above the band.
    """
    freq = np.abs(lam)
    cut = _first_gap(freq, in_band)
    if cut is None:
        return "not counted"
    omega = 0.5 * (freq[cut - 1] + freq[cut])
    m, c, k = poly.sparse_at(speed)
    try:
        counted = sylvester_count(m, sp.csr_array(c.shape), k, omega)
    except SolverError:  # omega an eigenfrequency after all: no count at this gap
        return "not counted"
    if counted != cut:
        raise SolverError(f"band solve at {speed:g} rad/s: {cut} modes found below "
                          f"{omega / (2 * np.pi):.6g} Hz where the Sylvester inertia count "
                          f"gives {counted}: a mode was missed; solve densely (solver "
                          "'dense')")
    return "Sylvester inertia"
