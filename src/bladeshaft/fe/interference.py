"""Interference (ZZENF / SAFE) data: rotating-frame natural frequencies per nodal diameter.

For every nodal diameter ``k`` and speed ``Omega`` the hub-clamped sector eigenproblem

    T_k^H (K + Omega^2 (K_sigma - S)) T_k q = omega^2 T_k^H M T_k q

is solved, with ``K``, ``M`` the sector stiffness and consistent mass, ``K_sigma`` the
geometric stiffness of the centrifugal prestress per ``Omega^2``
(:func:`~bladeshaft.fe.prestress.sector_prestress`, vector form ``kron(K_sigma, I_3)``),
``S`` the spin-softening matrix (:func:`~bladeshaft.fe.prestress.spin_softening_matrix`,
entering as ``-Omega^2 S``) and ``T_k`` the cyclic constraint
(:func:`~bladeshaft.fe.cyclic.cyclic_transform`). The frequencies are in the rotating
(disk) frame. **Coriolis (gyroscopic) coupling is neglected**: it would split each pair of
travelling waves of ``k`` (``0 < k < N / 2``) into two frequencies; here they stay one
double frequency. The prestress is the linear (small-displacement) static solution at
``Omega = 1`` rad/s scaled by ``Omega^2``.

Solution: **one sparse factorization per nodal diameter**, reused at every speed. With
``L U = K_k - sigma M_k`` (SuperLU, symmetric mode), the modes at rest nearest ``sigma``
come from shift-invert Lanczos/Arnoldi on that factor; at each speed the lowest modes of
``K_k + Omega^2 G_k`` are then found by Rayleigh-Ritz refinement: the Ritz vectors of the
previous speed (``n_modes`` plus ``n_modes`` guard vectors) and the preconditioned
residuals ``(K_k - sigma M_k)^-1 r`` span the next trial space, until every requested mode
has a relative residual ``||r|| / (omega^2 ||M_k x||) <= RITZ_TOLERANCE``. The Ritz values
of a Hermitian pencil are upper bounds that converge quadratically in the residual, so
the frequencies agree with a fresh shift-invert solve per speed to round-off (measured on
the E3-like fan: 2e-12 relative at 400 rad/s; ``tests/fe/test_fe_interference.py``). A
speed at which the refinement does not converge in :data:`RITZ_MAX_ITERATIONS` steps is
solved directly (a new factorization at that speed), so the result never depends on the
refinement's success.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg as la
import scipy.sparse as sp
from scipy.sparse.linalg import LinearOperator, eigs, eigsh, splu
from threadpoolctl import threadpool_limits

from bladeshaft._validate import as_int
from bladeshaft.errors import ModelError

from .cyclic import cyclic_transform, parametric_sector
from .geometry import BladedDiskParams
from .prestress import sector_prestress, spin_softening_matrix

__all__ = ["InterferenceDiagram", "nodal_diameter_campbell", "RITZ_TOLERANCE",
           "RITZ_MAX_ITERATIONS"]

RITZ_TOLERANCE = 1e-8
"""Energy-norm residual under which a refined mode counts as converged (module docstring)."""

RITZ_MAX_ITERATIONS = 30
"""Refinement steps per speed before that speed is solved directly (module docstring)."""


@dataclass(frozen=True, eq=False)
class InterferenceDiagram:
    """Rotating-frame, hub-clamped natural frequencies per speed and nodal diameter.

    The data of a ZZENF (SAFE) interference diagram at each speed (read-only arrays).

    Attributes
    ----------
    speeds_rad_s : (n_speeds,) array
        Spin speeds [rad/s].
    nodal_diameters : (n_nd,) int array
    frequency_hz : (n_speeds, n_nd, n_modes) array
        Frequencies [Hz], ascending per ``(speed, nd)`` (family 1 first).
    n_blades : int
        Sector count N (engine order k excites nodal diameter ``k mod N``, folded).
    frame : str
        What the frequencies are: rotating frame, hub clamped, prestressed, no Coriolis.
    """

    speeds_rad_s: np.ndarray
    nodal_diameters: np.ndarray
    frequency_hz: np.ndarray
    n_blades: int
    frame: str = "rotating (hub clamped, prestress, Coriolis neglected)"

    def __post_init__(self) -> None:
        for a in (self.speeds_rad_s, self.nodal_diameters, self.frequency_hz):
            a.setflags(write=False)


def _speeds(speeds_rad_s) -> np.ndarray:
    speeds = np.array(speeds_rad_s, dtype=float, ndmin=1)  # a copy: made read-only below
    if speeds.ndim != 1 or speeds.size == 0 or not np.all(np.isfinite(speeds)):
        raise ModelError(
            f"speeds_rad_s must be a non-empty 1-D array of finite numbers; got {speeds_rad_s!r}"
        )
    return speeds


def nodal_diameter_campbell(
    params: BladedDiskParams,
    speeds_rad_s,
    n_modes: int,
    *,
    nodal_diameters=None,
    sigma: float = 0.0,
    progress=None,
) -> InterferenceDiagram:
    """Rotating-frame, hub-clamped natural frequencies per nodal diameter and speed.

    Centrifugal prestress (``Omega^2 K_sigma``) and spin softening (``-Omega^2 S``) are
    included, Coriolis coupling is neglected (module docstring). The sector matrices and
    the prestress are assembled once; each nodal diameter's projection is formed once and
    every ``(k, Omega)`` is one ``scipy.sparse.linalg.eigsh`` (shift-invert about
    ``sigma``, single-threaded BLAS).

    Parameters
    ----------
    params
        Bladed disk parameters.
    speeds_rad_s
        Rotation speeds ``Omega`` (rad/s), 1-D.
    n_modes
        Modes per nodal diameter and speed (the ``n_modes`` eigenvalues nearest
        ``sigma``).
    nodal_diameters
        Iterable of ``k`` in ``0 ... N // 2``; ``None`` (default) for all of them.
    sigma
        Shift in ``omega^2`` (rad^2/s^2); 0 (default) gives the lowest modes while the
        prestressed stiffness stays positive definite.
    progress : callable, optional
        ``progress(done, total)`` after the sector assembly and after each solve.

    Returns
    -------
    InterferenceDiagram

    Raises
    ------
    ModelError
        For invalid arguments, or if an eigenvalue ``omega^2 <= 0`` (the spin softening
        outweighs the stiffness: divergence, the frequencies are not defined).
    """
    if not isinstance(params, BladedDiskParams):
        raise ModelError(f"params must be a BladedDiskParams; got {type(params).__name__}")
    speeds = _speeds(speeds_rad_s)
    if nodal_diameters is None:
        nodal_diameters = range(params.n_blades // 2 + 1)
    nds = np.array([as_int(k, name="nodal diameters", minimum=0,
                           maximum=params.n_blades // 2) for k in nodal_diameters],
                   dtype=np.int64)
    if nds.size == 0:
        raise ModelError("nodal diameters must list at least one nodal diameter")
    n_modes = as_int(n_modes, name="n_modes", minimum=1)

    sector = parametric_sector(params)
    _, _, k_sigma = sector_prestress(sector)
    # rotating-frame stiffness per Omega^2 (vector form, interleaved DOF order)
    k_omega2 = (
        sp.kron(k_sigma, sp.eye(3), format="csr")
        - spin_softening_matrix(sector.basis, sector.material.density_kg_m3)
    ).tocsr()
    total, done = 1 + nds.size * speeds.size, 1
    if progress is not None:
        progress(done, total)

    freq = np.empty((speeds.size, nds.size, n_modes))
    with threadpool_limits(1):
        for j, k in enumerate(nds):
            T, _ = cyclic_transform(sector, int(k))  # validates k
            Th = T.conj().T.tocsr()
            kk, mk, gk = (Th @ a @ T for a in (sector.stiffness, sector.mass, k_omega2))
            kk, mk, gk = (((a + a.conj().T) * 0.5).tocsc() for a in (kk, mk, gk))
            if not n_modes < kk.shape[0] - 1:
                raise ModelError(
                    f"n_modes must be an integer 1 ... {kk.shape[0] - 2}; got {n_modes!r}"
                )
            lam = _nodal_diameter_eigenvalues(kk, mk, gk, speeds, n_modes, sigma)
            for i, speed in enumerate(speeds):
                if np.any(lam[i] <= 0.0):
                    raise ModelError(
                        f"non-positive eigenvalue {lam[i].min()!r} (rad/s)^2 for nodal "
                        f"diameter {k} at {speed!r} rad/s: spin softening exceeds the "
                        "stiffness"
                    )
            freq[:, j] = np.sqrt(lam) / (2.0 * math.pi)
            done += speeds.size
            if progress is not None:
                progress(done, total)
    return InterferenceDiagram(speeds_rad_s=speeds, nodal_diameters=nds, frequency_hz=freq,
                               n_blades=int(params.n_blades))


def _factor(a: sp.spmatrix):
    """SuperLU of a Hermitian matrix: symmetric ordering, diagonal pivots.

    Measured fastest for the sector matrices (4x faster than the default column ordering
    on the complex nodal diameters).
    """
    return splu(a.tocsc(), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                options={"SymmetricMode": True})


def _direct(a, mk, n_modes, sigma):
    """Lowest ``n_modes`` eigenvalues of ``(a, mk)`` nearest ``sigma`` by plain shift-invert."""
    n = a.shape[0]
    lu = _factor(a - sigma * mk)
    op = LinearOperator((n, n), matvec=lu.solve, matmat=lu.solve, dtype=a.dtype)
    solver = eigs if np.iscomplexobj(a) else eigsh
    lam = solver(a, k=n_modes, M=mk, sigma=sigma, OPinv=op, which="LM",
                 return_eigenvectors=False)
    return np.sort(lam.real)


def _m_norms(v: np.ndarray, mk) -> np.ndarray:
    return np.sqrt(np.abs(np.sum(v.conj() * (mk @ v), axis=0)))


def _extend(x: np.ndarray, w: np.ndarray, mk) -> np.ndarray:
    """The Ritz vectors ``x`` (``M``-orthonormal) and the new directions of ``w``.

    ``w`` is made ``M``-orthogonal to ``x`` and orthonormalized; directions lost to
    round-off are dropped.
    """
    w = w / np.maximum(_m_norms(w, mk), 1e-300)
    for _ in range(2):  # classical Gram-Schmidt, twice, against the Ritz vectors
        w = w - x @ (x.conj().T @ (mk @ w))
    norms = _m_norms(w, mk)
    w = w[:, norms > 1e-8] / norms[norms > 1e-8]
    if w.shape[1] == 0:
        return x
    gram = w.conj().T @ (mk @ w)
    ev, q = la.eigh(0.5 * (gram + gram.conj().T))
    keep = ev > 1e-10 * ev.max()
    return np.hstack([x, w @ (q[:, keep] / np.sqrt(ev[keep]))])


def _nodal_diameter_eigenvalues(kk, mk, gk, speeds, n_modes: int, sigma: float) -> np.ndarray:
    """``(n_speeds, n_modes)`` eigenvalues ``omega^2`` of ``(kk + Omega^2 gk, mk)``.

    One factorization of ``kk - sigma mk`` for every speed (module docstring).
    """
    n = kk.shape[0]
    if sigma != 0.0:  # the refinement finds the lowest modes, not those nearest a shift
        return np.array([_direct(kk + w**2 * gk, mk, n_modes, sigma) for w in speeds])
    lu = _factor(kk - sigma * mk)
    op = LinearOperator((n, n), matvec=lu.solve, matmat=lu.solve, dtype=kk.dtype)
    size = min(2 * n_modes, n - 2)  # requested modes and as many guard vectors
    if np.iscomplexobj(kk):  # ARPACK has no complex Hermitian driver: Arnoldi on the factor
        _, basis = eigs(kk, k=size, M=mk, sigma=sigma, OPinv=op, which="LM")
    else:
        _, basis = eigsh(kk, k=size, M=mk, sigma=sigma, OPinv=op, which="LM")
    out = np.empty((speeds.size, n_modes))
    for i in np.argsort(speeds**2, kind="stable"):  # continuation from the lowest speed
        a = (kk + speeds[i] ** 2 * gk).tocsr()
        lam, basis = _refine(a, mk, lu, basis, n_modes)
        out[i] = lam if lam is not None else _direct(a, mk, n_modes, sigma)
    return out


def _refine(a, mk, lu, basis: np.ndarray, n_modes: int):
    """Rayleigh-Ritz refinement of the lowest ``n_modes`` eigenpairs of ``(a, mk)``.

    Returns the eigenvalues (``None`` if not converged) and the Ritz vectors to start the
    next speed from.
    """
    size = basis.shape[1]
    v = basis
    for _ in range(RITZ_MAX_ITERATIONS):
        ar = v.conj().T @ (a @ v)
        br = v.conj().T @ (mk @ v)
        theta, y = la.eigh(0.5 * (ar + ar.conj().T), 0.5 * (br + br.conj().T))
        x, theta = v @ y[:, :size], theta[:size]  # M-orthonormal Ritz vectors
        r = a @ x - (mk @ x) * theta
        w = lu.solve(np.ascontiguousarray(r))
        # energy-norm residual ||r||_(K^-1) / sqrt(omega^2): a relative eigenvalue bound
        err = np.sqrt(np.abs(np.sum(r.conj() * w, axis=0))[:n_modes]
                      / np.abs(theta[:n_modes]))
        if np.all(err <= RITZ_TOLERANCE):
            return theta[:n_modes].copy(), x
        v = _extend(x, w, mk)
    return None, basis
