"""Band-limited solves: only the modes nearest zero of a large sparse rotor, each verified.

At each speed the quadratic eigenproblem ``(lambda^2 M + lambda C + K) x = 0`` of order
``n`` (sparse: a shaft of stations is block tridiagonal) is solved for the modes of
smallest ``|lambda|``, the band (:func:`solve_band`):

* ``n_modes = k``: the ``k`` modes of smallest ``|lambda|``; or
* ``max_frequency_hz = f``: every mode with ``|lambda| <= 2 pi f``.

``|lambda|`` is a mode's undamped natural frequency (``lambda = -zeta omega_n +/- i omega_n
sqrt(1 - zeta^2)``): for the light damping of rotors the band is the lowest damped
frequencies; a real root (overdamped) is a mode of frequency 0. Each mode is the member
with ``Im(lambda) >= 0`` of its pair, as in the dense solver (:mod:`bladeshaft.solve.dense`).

Method. The companion linearization ``A = [[0, I], [-M^-1 K, -M^-1 C]]`` is
shift-inverted at a small real shift ``sigma < 0``: one sparse LU of the ``n x n`` matrix
``Q(sigma) = sigma^2 M + sigma C + K`` applies ``(A - sigma)^-1`` (``x = -Q^-1 (M w + (C +
sigma M) u)``, ``y = u + sigma x``), whose largest eigenvalues ``1 / (lambda - sigma)``
are the band. ARPACK (``scipy.sparse.linalg.eigs``, implicitly restarted Arnoldi) finds
``2 p + 2`` of them (``p`` = the band plus guard modes, for the modes about to enter it;
both members of each conjugate pair), the states scaled by the eigenvalue scale ``gamma``
so that position and velocity weigh alike. Each speed starts from the sum of the previous
speed's modes, which holds every direction of the band; a speed whose band does not reach
the bound is solved again from a random start with a wider subspace.

Verification. Every reported eigenpair carries its backward error (:func:`backward_error`,
Tisseur 2000): the smallest relative perturbation of ``M, C, K`` that makes it exact. A
mode of the band whose backward error stays above the bound (:data:`BACKWARD_ERROR_BOUND`)
raises :class:`~bladeshaft.errors.SolverError`; none is reported as a number. Rigid-body
modes (``K N = 0``, from the assembly) are deflated exactly as in the dense solver: the
iteration runs on the complement of the states ``(N, 0)`` and they are reported at exactly
zero.

None missed. A Krylov method can converge to the wanted number of modes and still step
over one (a mode its start vector barely holds). The number of modes below a gap of the
spectrum just above the band is therefore counted independently
(:mod:`bladeshaft.solve.count`) and compared with the number found there:

* a conservative point (``C`` skew, ``K`` positive definite: an undamped gyroscopic rotor)
  at **every** speed, by the inertia of ``K - w^2 M + i w G`` (Sylvester; one sparse
  factorization);
* any other point (damped, circulatory, anisotropic bearings with damping) by the argument
  principle on ``|lambda| = R`` (a few hundred factorizations) at the first, middle and
  last requested speed (``contour_speeds``); the speeds between are not counted, and the
  solution says so (:attr:`BandSolution.count_method`).

A rotor with rigid-body modes is not counted (its zero roots are deflated, not found). A
mismatch is solved again from a random start with a wider subspace; if the count still
differs, :class:`~bladeshaft.errors.SolverError` names the speed.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from .._validate import as_choice, as_float, as_int, freeze
from ..errors import ModelError, SolverError
from .count import contour_count, positive_definite, sylvester_count
from .dense import STABILITY_SAFETY, mass_norms2, single_threaded_blas

__all__ = ["BACKWARD_ERROR_BOUND", "COUNT_METHODS", "BandSolution", "BandTooWide",
           "backward_error", "guard_modes", "solve_band"]

BACKWARD_ERROR_BOUND = 1e-8
"""Largest backward error of a reported eigenpair (relative, :func:`backward_error`)."""

COUNT_METHODS = ("Sylvester inertia", "argument principle", "every mode solved",
                 "not counted")
"""How a point's number of modes was confirmed (:attr:`BandSolution.count_method`;
``"every mode solved"`` is the dense solver's, where nothing can be missed)."""

def guard_modes(band: int) -> int:
    """Modes solved beyond a band of ``band`` modes (for the modes about to enter it)."""
    return max(4, band // 4)


def _ritz_values(count: int, rigid: int) -> int:
    """Eigenvalues ARPACK is asked for to give ``count`` modes (``Im >= 0``).

    Both members of each pair, a spare, and, with ``rigid`` rigid-body modes deflated,
    their Jordan partners ``(0, N)``, which stay in the operator at ``lambda = 0`` (the
    largest ``1 / (lambda - sigma)``). ARPACK gives at most ``2 n - 2`` of the ``2 n``.
    """
    return 2 * count + 2 + rigid


_GAP = 1e-6  # relative gap in |lambda| where the count's circle may pass between two modes

_ARPACK_TOL = 1e-11  # relative accuracy asked of ARPACK's Ritz values (well inside the bound)
_EPS = np.finfo(float).eps


def _norm1(a) -> float:
    return float(spla.norm(a, 1)) if a.nnz else 0.0


def backward_error(mass, damping, stiffness, eigenvalues, vectors, norms=None) -> np.ndarray:
    """Backward errors of eigenpairs of ``(lambda^2 M + lambda C + K) x = 0``.

    ``eta = ||Q(lambda) x|| / ((|lambda|^2 ||M|| + |lambda| ||C|| + ||K||) ||x||)`` (1-norms
    of the matrices, 2-norm of the vectors; Tisseur, Linear Algebra Appl. 309, 2000): the
    smallest relative perturbation of the coefficients that makes the pair exact. Round-off
    leaves about ``n eps``.

    Parameters
    ----------
    mass, damping, stiffness : (n, n) dense or sparse arrays
    eigenvalues : (m,) complex array
    vectors : (n, m) complex array
    norms : (3,) array, optional
        ``||M||, ||C||, ||K||`` if known.
    """
    lam = np.asarray(eigenvalues)
    x = np.asarray(vectors)
    if norms is None:
        norms = [_norm1(sp.csr_array(a)) for a in (mass, damping, stiffness)]
    nm, nc, nk = norms
    r = (mass @ x) * lam**2 + (damping @ x) * lam + stiffness @ x
    scale = (np.abs(lam) ** 2 * nm + np.abs(lam) * nc + nk) * np.linalg.norm(x, axis=0)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(scale > 0, np.linalg.norm(r, axis=0) / scale, np.inf)


@dataclass(frozen=True, eq=False)
class BandSolution:
    """The band's modes at a stack of speeds (read-only arrays).

    Attributes
    ----------
    eigenvalues : (K, p) complex array
        ``p`` modes at each speed, ascending in ``|lambda|``: those of the band, then guard
        modes (just above it, solved and verified too, for tracking across its edge).
    vectors : (K, n, p) complex array
        Displacement part of each eigenvector, unit mass norm, largest entry real.
    residual : (K, p) array
        Backward error of each eigenpair (:func:`backward_error`).
    in_band : (K, p) bool array
        The modes of the band at each speed.
    growth_rate_tolerance_1_s : (K, p) array
        Error bound of each growth rate [1/s]: ``STABILITY_SAFETY kappa max(eta, n eps)
        |lambda|``, first-order perturbation theory with the eigenvalue's relative condition
        number ``kappa`` (:meth:`_Speed.condition`) where the growth rate is not negative
        (where a stability decision depends on it); 1 for a decaying mode, 0 at a
        conservative point (exactly stable).
    iterations : (K,) int array
        ARPACK runs at each speed (1 unless a retry with a wider subspace was needed).
    count_method : (K,) str array
        How the number of modes of the band was confirmed at each speed, one of
        :data:`COUNT_METHODS`: ``"Sylvester inertia"``, ``"argument principle"`` or
        ``"not counted"``.
    mass : (n, n) array
        The (speed-independent) mass matrix the vectors are normalized with, dense.
    """

    eigenvalues: np.ndarray
    vectors: np.ndarray
    residual: np.ndarray
    in_band: np.ndarray
    growth_rate_tolerance_1_s: np.ndarray
    iterations: np.ndarray
    count_method: np.ndarray
    mass: np.ndarray

    def __post_init__(self) -> None:
        freeze(self, "eigenvalues", "residual", "in_band", "growth_rate_tolerance_1_s",
               "iterations", "count_method")


def _untouched(damping, rigid: np.ndarray) -> np.ndarray:
    """(r,) mask of the rigid-body modes ``N_i`` no damping or gyroscopic term touches.

    ``C N_i = 0`` and ``C^T N_i = 0`` to 1e-12 of ``C``'s largest entry (exactly, for the
    terms that act on relative motion or on other coordinates).
    """
    c = sp.csr_array(damping)
    scale = max(float(abs(c).max()) if c.nnz else 0.0, 1e-300)
    out = np.zeros(rigid.shape[1], dtype=bool)
    for i in range(rigid.shape[1]):
        size = 1e-12 * scale * float(np.abs(rigid[:, i]).sum())
        out[i] = (np.abs(c @ rigid[:, i]).max(initial=0.0) <= size
                  and np.abs(c.T @ rigid[:, i]).max(initial=0.0) <= size)
    return out


class _Speed:
    """The shift-inverted operator of one speed and its Rayleigh-Ritz iteration."""

    def __init__(self, mass, damping, stiffness, sigma, gamma, rigid):
        self.m, self.c, self.k = mass, damping, stiffness
        self.n = mass.shape[0]
        self.sigma, self.gamma = sigma, gamma
        self.norms = [_norm1(a) for a in (mass, damping, stiffness)]
        q = sp.csc_array(stiffness + sigma * damping + (sigma * sigma) * mass)
        try:
            self.lu = spla.splu(q)
        except RuntimeError:  # the shift is an eigenvalue: exactly singular
            raise _Singular from None
        # the right-hand side of the solve in one product: M w + (C + sigma M) u
        self.rhs = sp.csr_array(sp.hstack([damping + sigma * mass, gamma * mass]))
        # the rigid states (N, 0), deflated: an orthonormal basis of them in scaled states;
        # and the Jordan partners (0, N_u) of the rigid-body modes that no damper or
        # gyroscopic term touches (C N_u = 0, C^T N_u = 0: A (0, N_u) = (N_u, 0), so both
        # span an invariant subspace): left in, such a partner stays at zero only to
        # sqrt(eps) of the eigenvalue scale, and on a long free shaft at rest that is past
        # the zero threshold, so it took the place of a flexible mode in the band
        self.rigid = None
        self.untouched = None
        self.deflated_partners = 0
        self.zero = 0.0
        if rigid is not None and rigid.shape[1]:
            untouched = rigid[:, _untouched(damping, rigid)]
            self.rigid = np.block([[rigid, np.zeros_like(untouched)],
                                   [np.zeros_like(rigid), untouched]])
            self.zero = 1e-9 * gamma
            if untouched.shape[1]:
                self.untouched = untouched
                self.deflated_partners = untouched.shape[1]

    def apply(self, z: np.ndarray) -> np.ndarray:
        """``D^-1 (A - sigma)^-1 D z`` of a block, scaled states ``z = [x; x' / gamma]``."""
        n = self.n
        x = -self.lu.solve(np.asarray(self.rhs @ z))
        return self._deflate(np.vstack([x, (z[:n] + self.sigma * x) / self.gamma]))

    def _deflate(self, z: np.ndarray) -> np.ndarray:
        if self.rigid is None:
            return z
        return z - self.rigid @ (self.rigid.T @ z)

    def displacement(self, lam: np.ndarray, states: np.ndarray) -> np.ndarray:
        """Eigenvectors of the quadratic problem from Ritz states (undoing the deflation)."""
        x = states[:self.n]
        if self.rigid is None:
            return x
        # a quotient eigenvector v of A: the eigenvector is v + S a, S a = S S^T (A v - l v) / l
        n = self.n
        v_pos, v_vel = x, self.gamma * states[n:]
        av_pos = v_vel
        s = self.rigid[:n, :self.rigid.shape[1] - self.deflated_partners]
        safe = np.where(lam == 0, 1.0, lam)
        a = s.T @ (av_pos - lam * v_pos) / safe
        x = x + s @ a
        if self.untouched is not None:
            # a mode off zero carries no momentum of an untouched rigid-body mode:
            # N_u^T Q(l) x = l^2 N_u^T M x = 0 (N_u^T K = 0, N_u^T C = 0)
            nu = self.untouched
            mn = self.m @ nu
            x = x - nu @ np.linalg.solve(nu.T @ mn, mn.T @ x)
        return x

    def residuals(self, lam, x) -> np.ndarray:
        return backward_error(self.m, self.c, self.k, lam, x, self.norms)

    def polish(self, lam, x, eta):
        """One step of inverse iteration on the pairs short of the bound (others as given).

        A Ritz pair of the shift-inverted operator carries ARPACK's error amplified by
        ``||A|| / |lambda|``; near-degenerate pairs of identical stages with rigid-body
        modes deflated can end just above :data:`BACKWARD_ERROR_BOUND`. ``x <- Q(lambda)^-1
        Q'(lambda) x`` (one complex factorization at the Ritz value) and the root of the
        quadratic Rayleigh quotient ``x^H Q(mu) x = 0`` nearest the Ritz value; kept only
        where the backward error falls.
        """
        todo = np.flatnonzero(~(eta <= 1e-2 * BACKWARD_ERROR_BOUND) & (lam != 0))
        if not todo.size:
            return lam, x, eta
        lam, x, eta = lam.copy(), x.copy(), eta.copy()
        for j in todo:
            mu = lam[j]
            q = sp.csc_array(self.k + mu * self.c + (mu * mu) * self.m, dtype=complex)
            try:
                v = spla.splu(q).solve((2.0 * mu) * (self.m @ x[:, j]) + self.c @ x[:, j])
            except RuntimeError:  # exactly singular at mu: mu is exact
                continue
            v = v / np.linalg.norm(v)
            a, b, c = (np.vdot(v, mat @ v) for mat in (self.m, self.c, self.k))
            roots = np.roots([a, b, c])
            new = roots[np.argmin(np.abs(roots - mu))]
            if mu.imag >= 0 and new.imag < 0:
                new, v = new.conj(), v.conj()
            e = self.residuals(np.array([new]), v[:, None])[0]
            if e < eta[j]:
                lam[j], x[:, j], eta[j] = new, v, e
        return lam, x, eta

    def condition(self, lam: complex, x: np.ndarray) -> float:
        """Relative condition number of the eigenvalue ``lam`` with right vector ``x``.

        ``kappa = (|l|^2 ||M|| + |l| ||C|| + ||K||) ||x|| ||y|| / (|l| |y^H Q'(l) x|)``
        (Tisseur 2000), the left vector ``y`` from one step of inverse iteration on
        ``Q(l)^H`` (a complex factorization at the eigenvalue itself).
        """
        q = sp.csc_array(self.k + lam * self.c + (lam * lam) * self.m, dtype=complex)
        try:
            lu = spla.splu(q)
        except RuntimeError:  # exactly singular at lam: its null vector
            return np.inf
        rng = np.random.default_rng(0)
        y = lu.solve(rng.standard_normal(self.n) + 0j, trans="H")
        dq = (2.0 * lam) * (self.m @ x) + self.c @ x
        nm, nc, nk = self.norms
        scale = (abs(lam) ** 2 * nm + abs(lam) * nc + nk) * np.linalg.norm(x) * np.linalg.norm(y)
        denominator = abs(lam) * abs(np.vdot(y, dq))
        return float(scale / denominator) if denominator > 0 else np.inf


class _Singular(Exception):
    pass


def _real_block(states: np.ndarray) -> np.ndarray:
    """Real and imaginary parts of complex states, as real columns."""
    return np.hstack([states.real, states.imag])


def _pick(lam: np.ndarray, states: np.ndarray, count: int, zero: float):
    """The ``count`` Ritz pairs of smallest ``|lambda|`` with ``Im >= 0``, and the zeros.

    A real root appears once, a complex pair's lower member is dropped; with rigid-body
    modes deflated, roots within ``zero`` of 0 (their Jordan partners) are dropped too and
    only counted: the third value returned is their number (both members of a pair).
    """
    finite = np.isfinite(lam)
    scale = max(float(np.max(np.abs(lam[finite]), initial=1.0)), 1.0)
    near_zero = int(np.sum(finite & (np.abs(lam) <= zero)))
    upper = finite & (lam.imag >= -1e-10 * scale) & (np.abs(lam) > zero)
    idx = np.flatnonzero(upper)
    idx = idx[np.argsort(np.abs(lam[idx]), kind="stable")][:count]
    out = lam[idx].copy()
    out.imag[np.abs(out.imag) <= 1e-10 * scale] = 0.0
    return out, states[:, idx], near_zero


def _zero_modes(rigid: int, partners: int) -> int:
    """Modes reported at exactly zero: half the zero roots, as the dense solver pairs them.

    The ``rigid`` deflated roots and their ``partners`` found at zero: a free-free rotor at
    rest has ``2 r`` zero roots (``r`` modes); spinning, its tilts' partners leave zero as
    the gyroscopic precession (a mode of its own) and ``r - 1`` remain. Reporting ``r``
    always would give the spinning rotor one mode more near zero than at rest, and no
    tracking could pair the two.
    """
    return min(rigid, (rigid + partners) // 2)


def _arpack(speed: _Speed, count: int, v0=None, wide: bool = False):
    """``count`` modes of the speed and the number of roots found at zero (:func:`_pick`).

    Implicitly restarted Arnoldi, ``v0`` its start.
    """
    size = 2 * speed.n
    want = min(_ritz_values(count, 0 if speed.rigid is None else speed.rigid.shape[1]),
               size - 2)
    op = spla.LinearOperator((size, size), matvec=lambda z: speed.apply(z[:, None])[:, 0],
                             matmat=speed.apply, dtype=float)
    ncv = min(size, (4 if wide else 2) * want + 1)
    try:
        nu, vec = spla.eigs(op, k=want, which="LM", v0=v0, ncv=ncv, tol=_ARPACK_TOL,
                            maxiter=50 * size)
    except spla.ArpackNoConvergence as exc:  # keep what converged; the check decides
        nu, vec = exc.eigenvalues, exc.eigenvectors
    with np.errstate(divide="ignore"):
        lam = speed.sigma + 1.0 / nu
    lam, vec, near_zero = _pick(lam, vec, count, speed.zero)
    return lam, vec, near_zero + speed.deflated_partners  # the deflated partners are at zero


def _normalize(x: np.ndarray, mass) -> np.ndarray:
    norm = np.sqrt(np.maximum(mass_norms2(x, mass), 1e-300))
    x = x / norm
    big = np.argmax(np.abs(x), axis=0)
    phase = x[big, np.arange(x.shape[1])]
    return x * (np.abs(phase) / np.where(phase == 0, 1.0, phase))


class BandTooWide(SolverError):
    """The band takes nearly every mode, or more than ``max_count``: solve them densely."""


def solve_band(poly, speeds_rad_s, *, n_modes: int | None = None,
               max_frequency_hz: float | None = None, guard: int | None = None,
               count: int | None = None, max_count: int | None = None,
               contour_speeds: str = "ends",
               progress: Callable[[int, int], None] | None = None,
               bearing_frequency: str | None = None,
               zero_modes: str = "paired") -> BandSolution:
    """The band's modes of ``poly`` (a :class:`~bladeshaft.assembly.MatrixPolynomial`).

    Parameters
    ----------
    poly : MatrixPolynomial
        Sparse coefficients; its mass must be positive definite (massless coordinates
        condensed).
    speeds_rad_s : (K,) array
        Spin speeds [rad/s], in sweep order (each speed starts from the previous one).
    n_modes : int, optional
        The band: the ``n_modes`` modes of smallest ``|lambda|``; or
    max_frequency_hz : float, optional
        every mode with ``|lambda| <= 2 pi max_frequency_hz``.
    guard : int, optional
        Modes solved beyond the band (default :func:`guard_modes`, two more for a
        ``max_frequency_hz`` band).
    count : int, optional
        Modes solved at each speed, band and guard together (default from ``guard``); a
        sweep's refinement points keep the count of its first call.
    contour_speeds : {"ends", "none"}
        Where a non-conservative band is counted by the argument principle: the first,
        middle and last speed (default), or nowhere (a sweep's refinement points, between
        counted ones). A conservative band is counted at every speed.
    progress : callable, optional
        ``progress(done, total)`` after each speed.
    bearing_frequency : {"synchronous"}, optional
        Bearings tabulated against the whirl frequency are taken at whirl frequency =
        speed only when asked for by name (``"synchronous"``); without it they are refused
        (:class:`~bladeshaft.errors.ModelError`): the band solver has no matched whirl
        (:func:`bladeshaft.sweep.matched_whirl` solves densely).
    zero_modes : {"paired", "rigid"}
        How many modes are reported at exactly zero for ``r`` rigid-body modes:
        ``"paired"`` (default, the lateral family's): half the zero roots
        (:func:`_zero_modes`; a spinning free rotor's tilt partners leave zero as the
        gyroscopic precession, a mode of its own); ``"rigid"``: ``r`` always, as the dense
        solver reports them, each ``K N = 0`` being a root at every speed, and a partner
        that leaves zero (a damped free rotor's real root near ``-alpha``) reported as a
        mode of its own (the torsional/axial family, :mod:`bladeshaft.torsional_axial_band`).

    Returns
    -------
    BandSolution

    Raises
    ------
    SolverError
        If a mode of the band does not converge to a backward error of
        :data:`BACKWARD_ERROR_BOUND` at some speed, or the band's count differs from an
        independent count (the speed is named).
    """
    speeds = np.atleast_1d(np.asarray(speeds_rad_s, dtype=float))
    as_choice(contour_speeds, name="contour_speeds", choices=("ends", "none"))
    as_choice(zero_modes, name="zero_modes", choices=("paired", "rigid"))
    if poly.is_frequency_dependent and bearing_frequency != "synchronous":
        names = ", ".join(t.label for t in poly.tables if t.is_frequency_dependent)
        raise ModelError(f"{names} depends on the whirl frequency: the band solver takes it "
                         "at whirl frequency = speed only with bearing_frequency = "
                         "'synchronous' (the matched whirl solves densely)")
    n = poly.n_dof
    if (n_modes is None) == (max_frequency_hz is None):
        raise SolverError("a band solve needs exactly one of n_modes and max_frequency_hz")
    if n_modes is not None:
        n_modes = as_int(n_modes, name="n_modes", minimum=1, maximum=n)
    else:
        max_frequency_hz = as_float(max_frequency_hz, name="max_frequency_hz", positive=True)
    rigid = poly.rigid_body_modes
    mass = poly.mass
    dense_mass = poly.dense_mass
    if n_modes is not None:
        band = n_modes
    else:  # sized at the top of the band below; start from a modest block
        band = min(n, 12)
    fixed = count is not None
    what = (f"the {n_modes} lowest modes" if n_modes is not None
            else f"every mode below {max_frequency_hz:g} Hz")
    while True:
        if not fixed:
            g = guard if guard is not None else guard_modes(band) + (2 if n_modes is None else 0)
            count = min(n, band + g)
        if _ritz_values(count, 0 if rigid is None else rigid.shape[1]) > 2 * n - 2:
            raise BandTooWide(
                f"the band ({what}) with its guard modes takes nearly every mode of this "
                f"rotor (order {n}): the band solver cannot solve it; solve every mode "
                "densely (solver 'dense', or 'auto', which does so by itself)")
        try:
            return _sweep(poly, speeds, count, band, n_modes, max_frequency_hz, rigid,
                          dense_mass, mass, progress, contour_speeds == "ends",
                          zero_modes == "rigid")
        except _BandTooSmall as exc:
            if fixed:
                raise SolverError(f"band solve: the band holds more than the {count} modes "
                                  "solved at the first speeds") from None
            band = min(n, max(exc.needed, 2 * band))
            if max_count is not None and band > max_count:
                raise BandTooWide(f"the band holds more than {max_count} modes") from None


class _BandTooSmall(Exception):
    def __init__(self, needed: int):
        super().__init__(needed)
        self.needed = needed


def _sweep(poly, speeds, count, band, n_modes, max_frequency_hz, rigid, dense_mass, mass,
           progress, contour, every_rigid=False) -> BandSolution:
    k_pts, n = speeds.size, poly.n_dof
    lam_out = np.zeros((k_pts, count), dtype=complex)
    vec_out = np.zeros((k_pts, n, count), dtype=complex)
    eta_out = np.zeros((k_pts, count))
    in_band = np.zeros((k_pts, count), dtype=bool)
    iterations = np.zeros(k_pts, dtype=int)
    methods = np.full(k_pts, COUNT_METHODS[-1], dtype=object)
    contour_at = {0, k_pts // 2, k_pts - 1} if contour else set()
    kappa_out = np.zeros((k_pts, count))
    top = None if max_frequency_hz is None else 2.0 * np.pi * max_frequency_hz
    start = None
    gamma = None
    with single_threaded_blas():
        for i, speed_rad_s in enumerate(speeds):
            m, c, k = poly.sparse_at(float(speed_rad_s))
            if gamma is None:  # the eigenvalue scale: the state is [x; x' / gamma]
                gamma = np.sqrt(max(_norm1(k), 1e-300) / max(_norm1(m), 1e-300))
            r = 0 if rigid is None else rigid.shape[1]
            conservative = _conservative(m, c, k)
            counting = ("Sylvester inertia" if conservative and not r else
                        "argument principle" if i in contour_at and not r else None)
            result = None
            for attempt in range(4):
                sigma = -gamma * 1e-6 * (1.0 + attempt)  # a shift off every eigenvalue
                try:
                    speed = _Speed(m, c, k, sigma, gamma, rigid)
                except _Singular:
                    continue
                # a retry starts afresh: the previous speed's modes may miss the one lost
                # the rigid-body modes are deflated, not solved: up to r more solved modes
                # fill the block where fewer than r are reported at zero (_zero_modes)
                lam, states, partners = _arpack(speed, count - r // 2,
                                                start if attempt == 0 else None,
                                                wide=attempt > 0)
                zeros = (r if every_rigid else _zero_modes(r, partners)) if r else 0
                n_solve = count - zeros
                lam, states = lam[:n_solve], states[:, :n_solve]
                if lam.size < n_solve:
                    continue
                required = (n_solve - 1 if n_modes is None
                            else min(max(n_modes - zeros, 0), n_solve))
                x = speed.displacement(lam, states)
                eta = speed.residuals(lam, x)
                lam, x, eta = speed.polish(lam, x, eta)
                tally = (None if counting is None else
                         _count(m, c, k, lam, required, counting, speed, start))
                result = (lam, x, eta, speed, attempt + 1, tally, zeros)
                if (np.all(eta[:required] <= BACKWARD_ERROR_BOUND)
                        and (tally is None or tally[0] == tally[1])):
                    break
            if result is None:
                raise SolverError(f"band solve at {speed_rad_s:g} rad/s: no shift off the "
                                  "eigenvalues was found")
            lam, x, eta, speed, its, tally, zeros = result
            if tally is not None:
                found, counted, radius = tally
                if found != counted:
                    raise SolverError(
                        f"band solve at {speed_rad_s:g} rad/s: {found} roots found below "
                        f"|lambda| = {radius:.6g} rad/s where the {counting} count gives "
                        f"{counted}: a mode was missed; solve densely (solver 'dense')")
                methods[i] = counting
            if conservative:  # stable: its growth rates are exactly zero
                lam = 1j * lam.imag
                kappa = np.zeros(lam.size)
            else:
                # a growth rate's bound matters only where it is not negative: there the
                # eigenvalue's own condition number; decaying modes take kappa = 1
                kappa = np.ones(lam.size)
                for j in np.flatnonzero(lam.real >= 0):
                    kappa[j] = speed.condition(lam[j], x[:, j])
            if rigid is not None and rigid.shape[1]:
                lam, x, eta, kappa = _with_rigid(lam, x, eta, kappa, rigid[:, :zeros], count)
            if top is not None:
                band_mask = np.abs(lam) <= top
                if band_mask[-1]:  # the block ends inside the band: it is too small
                    raise _BandTooSmall(int(np.sum(band_mask)) + 4)
            else:
                band_mask = np.arange(count) < n_modes
            bad = band_mask & ~(eta <= BACKWARD_ERROR_BOUND)
            if np.any(bad):
                j = int(np.flatnonzero(bad)[0])
                raise SolverError(
                    f"band solve at {speed_rad_s:g} rad/s: the mode at "
                    f"{lam[j].imag / (2 * np.pi):g} Hz has a backward error of {eta[j]:.2g}, "
                    f"above the bound {BACKWARD_ERROR_BOUND:g}: it is not reported")
            lam_out[i], vec_out[i], eta_out[i], in_band[i] = lam, x, eta, band_mask
            kappa_out[i] = kappa
            iterations[i] = its
            # the next speed starts from this one's modes (their sum, in scaled states)
            start = _real_block(np.vstack([x, (lam * x) / gamma])).sum(axis=1)
            if progress is not None:
                progress(i + 1, k_pts)
    vec_out = np.stack([_normalize(v, dense_mass) for v in vec_out])
    # first-order bound on a growth rate: kappa times the backward error, in the
    # eigenvalue's own scale; 0 where the point is conservative
    tolerance = STABILITY_SAFETY * kappa_out * np.maximum(eta_out, n * _EPS) * np.abs(lam_out)
    return BandSolution(eigenvalues=lam_out, vectors=vec_out, residual=eta_out,
                        in_band=in_band, growth_rate_tolerance_1_s=tolerance,
                        iterations=iterations, count_method=methods.astype(str),
                        mass=dense_mass)


def _count(mass, damping, stiffness, lam, required, method, speed=None, start=None):
    """The roots found below a gap above the band, and an independent count of them.

    The circle of the count passes through the first gap of the spectrum (relative
    :data:`_GAP` in ``|lambda|``) at or above the band's top (mode ``required``): the found
    modes below it are counted against :func:`~bladeshaft.solve.count.sylvester_count`
    (frequencies ``omega > 0``) or :func:`~bladeshaft.solve.count.contour_count` (every
    root: two for a complex pair, one for a real root). Returns ``(found, counted,
    radius)``, or ``None`` where no gap is found among the solved modes or a root lies on
    the circle after all (nothing counted).

    The argument principle divides out known roots up to :data:`_COUNT_MARGIN` times the
    radius (:func:`_roots_for_count`, solved again at ``speed`` with more modes where the
    band's own do not reach that far): a root the count does not know, just outside the
    circle, turns ``arg det Q`` by nearly ``pi`` where the circle passes it, and two at
    nearly the same angle (lightly damped modes all lie near the imaginary axis) turn it by
    a whole turn that no sampling of the circle sees.
    """
    size = np.abs(lam)
    cut = next((j for j in range(max(required, 1), lam.size)
                if size[j] - size[j - 1] > _GAP * size[j]), None)
    if cut is None:
        return None
    radius = 0.5 * (size[cut - 1] + size[cut])
    below = lam[:cut]
    try:
        if method == "Sylvester inertia":
            found = cut
            counted = sylvester_count(mass, damping, stiffness, radius)
        else:
            found = below.size + int(np.sum(below.imag > 0))
            known = _roots_for_count(lam, radius, speed, start)
            # every root known near the circle divided out, inside and outside
            roots = np.concatenate([known, known[known.imag > 0].conj()])
            counted = contour_count(mass, damping, stiffness, radius, known=roots)
    except SolverError:  # a root on the circle after all: no count at this gap
        return None
    return found, counted, radius


_COUNT_MARGIN = 1.3  # the argument principle knows every root below this times its radius


def _roots_for_count(lam, radius, speed, start):
    """Roots (``Im >= 0``) known up to :data:`_COUNT_MARGIN` ``radius``: the band's, or more.

    Where the band's solved modes stop short of the margin, the speed is solved again for
    more modes (for the count only: the reported modes are the band's), growing the block
    by the band's own density of modes in ``|lambda|``; a block that still falls short
    after three tries is used as it is (the count then may see a root just outside it as
    a missed one: a refusal, never a mode passed over).
    """
    top = _COUNT_MARGIN * radius
    known = lam
    for _ in range(3):
        if speed is None or np.max(np.abs(known)) >= top:
            break
        reach = max(float(np.max(np.abs(known))), 1e-300)
        more = int(np.ceil(1.2 * known.size * top / reach)) + 4
        if _ritz_values(more, 0 if speed.rigid is None else speed.rigid.shape[1]) > (
                2 * speed.n - 2):
            break
        known = _arpack(speed, more, start)[0]
    return known


def _with_rigid(lam, x, eta, kappa, rigid, count):
    """The rigid-body modes first, at exactly zero (the deflated states are not solved)."""
    r = rigid.shape[1]
    lam = np.concatenate([np.zeros(r, dtype=complex), lam])[:count]
    x = np.hstack([rigid.astype(complex), x])[:, :count]
    eta = np.concatenate([np.zeros(r), eta])[:count]
    kappa = np.concatenate([np.zeros(r), kappa])[:count]
    return lam, x, eta, kappa


def _conservative(mass, damping, stiffness) -> bool:
    """``C`` skew and ``K`` symmetric positive definite: a stable gyroscopic point."""
    def asym(a, sign):
        scale = _max_abs(a)
        return _max_abs(a + sign * a.T) <= 1e-12 * scale if scale else True

    if not (asym(damping, 1.0) and asym(stiffness, -1.0)):
        return False
    return positive_definite(stiffness)


def _max_abs(a) -> float:
    return float(abs(a).max()) if a.nnz else 0.0
