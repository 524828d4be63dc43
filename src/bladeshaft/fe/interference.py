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
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import eigsh
from threadpoolctl import threadpool_limits

from bladeshaft._validate import as_int
from bladeshaft.errors import ModelError

from .cyclic import cyclic_sector, cyclic_transform
from .geometry import BladedDiskParams, sector_mesh
from .prestress import sector_prestress, spin_softening_matrix

__all__ = ["InterferenceDiagram", "nodal_diameter_campbell"]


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

    sector = cyclic_sector(sector_mesh(params))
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
            for i, speed in enumerate(speeds):
                lam = eigsh(
                    (kk + speed**2 * gk).tocsc(),
                    k=n_modes,
                    M=mk,
                    sigma=sigma,
                    which="LM",
                    return_eigenvectors=False,
                )
                lam = np.sort(lam)
                if np.any(lam <= 0.0):
                    raise ModelError(
                        f"non-positive eigenvalue {lam.min()!r} (rad/s)^2 for nodal diameter "
                        f"{k} at {speed!r} rad/s: spin softening exceeds the stiffness"
                    )
                freq[i, j] = np.sqrt(lam) / (2.0 * math.pi)
                done += 1
                if progress is not None:
                    progress(done, total)
    return InterferenceDiagram(speeds_rad_s=speeds, nodal_diameters=nds, frequency_hz=freq,
                               n_blades=int(params.n_blades))
