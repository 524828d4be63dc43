"""Cyclic-symmetry sector solve and expansion of ND = 1 (and ND = 0) modes to the full annulus.

Harmonic index (nodal diameter) ``k``: the DOFs of the right cyclic face
(``theta = beta``) are eliminated by

    u_right = exp(i k beta) R(beta) u_left,      beta = 2 pi / N,

``R(beta)`` the rotation about ``z`` acting on the Cartesian components of each point.
With ``u = T q`` (``q`` the free DOFs that are not on the right face) the sector problem
``T^H K T q = omega^2 T^H M T q`` is Hermitian (real for ``k = 0`` and ``k = N / 2``).
Sector copy ``j`` of the full annulus then carries ``exp(i k j beta) R(j beta) u``.

Full-annulus point order (used by every full-annulus array here): the sector points
without the right-face points, ``U`` (in the sector's point order), for copy ``j = 0,
..., N - 1``; global index ``j * len(U) + position in U``. A right-face point of copy
``j`` is the left-face point of copy ``j + 1`` (mod ``N``). The hub (clamped) points are
``r = hub_radius_m``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import eigsh
from scipy.spatial import cKDTree
from skfem import Basis, Mesh
from threadpoolctl import threadpool_limits

from bladeshaft._validate import as_int, readonly
from bladeshaft.errors import ModelError
from bladeshaft.symmetry import rotation_z

from .elasticity import (
    DEFAULT_INTORDER,
    lumped_masses,
    mass_matrix,
    scalar_basis,
    scalar_mass_matrix,
    stiffness_matrix,
    vector_basis,
)
from .geometry import BladedDiskParams, Material, SectorMesh, sector_mesh

__all__ = [
    "CyclicSector",
    "cyclic_sector",
    "parametric_sector",
    "cyclic_transform",
    "HarmonicModes",
    "solve_harmonic",
    "FullAnnulus",
    "full_annulus",
    "expand_harmonic",
    "expand_nd1_pairs",
    "expand_nd0_modes",
    "sector_shift",
]


def _face_points(basis: Basis, facets: np.ndarray) -> np.ndarray:
    dofs = basis.get_dofs(facets=facets).flatten()
    return np.unique(np.asarray(dofs) // 3)


@dataclass(frozen=True, eq=False)
class CyclicSector:
    """Assembled operators of one sector and its cyclic-face / hub point sets.

    Attributes
    ----------
    n_sectors
        ``N``.
    basis, basis_scalar
        Vector and scalar bases (same mesh and quadrature).
    material
        Material.
    stiffness, mass
        ``3 P_s x 3 P_s`` sector stiffness (N/m) and consistent mass (kg).
    scalar_mass
        ``P_s x P_s`` scalar consistent mass (kg).
    points
        ``(P_s, 3)`` DOF-point coordinates (m).
    hub_points
        Clamped points (inner cylindrical face).
    left_points, right_points
        Matched cyclic-face points, ``points[right] = R(beta) points[left]`` (hub points
        on the cyclic faces included).
    """

    n_sectors: int
    basis: Basis
    basis_scalar: Basis
    material: Material
    stiffness: sp.csr_matrix
    mass: sp.csr_matrix
    scalar_mass: sp.csr_matrix
    points: np.ndarray
    hub_points: np.ndarray
    left_points: np.ndarray
    right_points: np.ndarray

    def __post_init__(self) -> None:
        for name in ("points", "hub_points", "left_points", "right_points"):
            object.__setattr__(self, name, readonly(getattr(self, name)))

    @property
    def sector_angle_rad(self) -> float:
        """``beta = 2 pi / N``."""
        return 2.0 * math.pi / self.n_sectors

    @property
    def n_points(self) -> int:
        """``P_s``, points of the sector (both cyclic faces included)."""
        return self.points.shape[0]


def cyclic_sector(
    mesh: Mesh | SectorMesh,
    n_sectors: int | None = None,
    material: Material | None = None,
    hub_radius_m: float | None = None,
    intorder: int = DEFAULT_INTORDER,
) -> CyclicSector:
    """Assemble a sector and identify its hub and cyclic faces.

    Parameters
    ----------
    mesh
        A :class:`~bladeshaft.fe.geometry.SectorMesh` (then ``n_sectors``, ``material``
        and ``hub_radius_m`` default to its parameters) or any hexahedral mesh of a
        sector ``0 <= theta <= 2 pi / n_sectors`` with planar cyclic faces.
    n_sectors
        ``N >= 3``.
    material
        Material.
    hub_radius_m
        Boundary facets with all vertices at ``r <= hub_radius_m (1 + 1e-9)`` are
        clamped (the whole inner cylindrical face).
    intorder
        Quadrature order.

    Returns
    -------
    CyclicSector
    """
    if isinstance(mesh, SectorMesh):
        params = mesh.params
        n_sectors = params.n_blades if n_sectors is None else n_sectors
        material = params.material if material is None else material
        hub_radius_m = params.disk.hub_radius_m if hub_radius_m is None else hub_radius_m
        mesh = mesh.mesh
    if n_sectors is None or material is None or hub_radius_m is None:
        raise ModelError("n_sectors, material and hub_radius_m are required for a plain mesh")
    if int(n_sectors) != n_sectors or n_sectors < 3:
        raise ModelError(f"n_sectors must be an integer >= 3; got {n_sectors!r}")
    n_sectors = int(n_sectors)
    beta = 2.0 * math.pi / n_sectors
    basis = vector_basis(mesh, intorder)
    basis_s = scalar_basis(mesh, intorder)
    points = basis_s.doflocs.T.copy()
    size = float(np.max(np.linalg.norm(points, axis=1)))
    tol = 1e-9 * size

    bfacets = mesh.boundary_facets()
    fverts = mesh.p[:, mesh.facets[:, bfacets]]  # (3, 4, nf)
    r = np.hypot(fverts[0], fverts[1])
    hub_facets = bfacets[np.all(r <= hub_radius_m * (1 + 1e-9), axis=0)]
    left_facets = bfacets[np.all(np.abs(fverts[1]) <= tol, axis=0) & np.all(fverts[0] > 0, axis=0)]
    dist_right = -math.sin(beta) * fverts[0] + math.cos(beta) * fverts[1]
    along_right = math.cos(beta) * fverts[0] + math.sin(beta) * fverts[1]
    right_facets = bfacets[
        np.all(np.abs(dist_right) <= tol, axis=0) & np.all(along_right > 0, axis=0)
    ]
    if hub_facets.size == 0:
        raise ModelError(f"no boundary facets at the hub radius {hub_radius_m!r} m")
    if left_facets.size == 0 or right_facets.size == 0:
        raise ModelError("cyclic faces theta = 0 and theta = 2 pi / n_sectors not found")
    hub = _face_points(basis, hub_facets)
    left = _face_points(basis, left_facets)
    right = _face_points(basis, right_facets)
    if left.size != right.size:
        raise ModelError(
            f"cyclic faces do not match: {left.size} points at theta = 0, "
            f"{right.size} at theta = beta"
        )
    rotated_left = points[left] @ rotation_z(beta).T
    dist, idx = cKDTree(points[right]).query(rotated_left)
    if dist.max() > 1e-7 * size:
        raise ModelError(
            f"cyclic faces do not match: a rotated left point is {dist.max():.3g} m from the "
            "nearest right point"
        )
    right = right[idx]
    if np.unique(right).size != right.size:
        raise ModelError("cyclic faces do not match one to one")
    return CyclicSector(
        n_sectors=n_sectors,
        basis=basis,
        basis_scalar=basis_s,
        material=material,
        stiffness=stiffness_matrix(basis, material),
        mass=mass_matrix(basis, material.density_kg_m3),
        scalar_mass=scalar_mass_matrix(basis_s, material.density_kg_m3),
        points=points,
        hub_points=hub,
        left_points=left,
        right_points=right,
    )


@lru_cache(maxsize=1)
def parametric_sector(params: BladedDiskParams) -> CyclicSector:
    """The assembled sector of ``params``, assembled once per process for the same parameters.

    Every FE product of one job (the ND = 1 modes, the prestress, the interference solves,
    the strip breakdowns) starts from the same sector; this keeps the last one assembled
    (:func:`cyclic_sector` of :func:`~bladeshaft.fe.geometry.sector_mesh`), keyed by the
    frozen, hashable parameters. The sector's arrays are read-only and shared.
    """
    return cyclic_sector(sector_mesh(params))


def _check_harmonic(sector: CyclicSector, k: int) -> int:
    return as_int(k, name="nodal diameter", minimum=0, maximum=sector.n_sectors // 2)


def cyclic_transform(sector: CyclicSector, k: int) -> tuple[sp.csr_matrix, np.ndarray]:
    """Constraint matrix ``T`` with ``u = T q`` for harmonic index ``k``.

    Returns
    -------
    T : scipy.sparse.csr_matrix
        ``3 P_s x n_q`` (real for ``k = 0`` and, if ``N`` is even, ``k = N / 2``;
        complex otherwise).
    independent : numpy.ndarray
        The ``n_q`` sector DOFs that ``q`` holds (free, not on the right face).
    """
    k = _check_harmonic(sector, k)
    n_dofs = 3 * sector.n_points
    beta = sector.sector_angle_rad
    excluded = np.zeros(n_dofs, dtype=bool)
    for pts in (sector.hub_points, sector.right_points):
        excluded[(3 * pts[:, None] + np.arange(3)).ravel()] = True
    independent = np.flatnonzero(~excluded)
    column = -np.ones(n_dofs, dtype=np.int64)
    column[independent] = np.arange(independent.size)
    phase = np.exp(1j * k * beta)
    if 2 * k % sector.n_sectors == 0:
        phase = phase.real.round()
    rot = rotation_z(beta) * phase
    hub = np.zeros(sector.n_points, dtype=bool)
    hub[sector.hub_points] = True
    constrained = ~hub[sector.right_points]
    if np.any(hub[sector.left_points[constrained]]):
        raise ModelError("cyclic faces: a hub point is matched with a free point")
    left, right = sector.left_points[constrained], sector.right_points[constrained]
    rows = [independent]
    cols = [np.arange(independent.size)]
    vals = [np.ones(independent.size, dtype=complex if np.iscomplexobj(rot) else float)]
    for a in range(3):
        for b in range(3):
            if rot[a, b] == 0:
                continue
            rows.append(3 * right + a)
            cols.append(column[3 * left + b])
            vals.append(np.full(right.size, rot[a, b]))
    T = sp.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
        shape=(n_dofs, independent.size),
    )
    return T, independent


@dataclass(frozen=True, eq=False)
class HarmonicModes:
    """Sector modes of one harmonic index.

    Attributes
    ----------
    nodal_diameter
        ``k``.
    frequency_hz
        ``(n,)`` natural frequencies (Hz), ascending.
    shapes
        ``(n, P_s, 3)`` complex sector mode shapes (Cartesian components), unit sector
        modal mass ``u^H M u = 1``, phase such that the largest component is real.
    """

    nodal_diameter: int
    frequency_hz: np.ndarray
    shapes: np.ndarray

    def __post_init__(self) -> None:
        object.__setattr__(self, "frequency_hz", readonly(self.frequency_hz))
        object.__setattr__(self, "shapes", readonly(self.shapes))


def solve_harmonic(
    sector: CyclicSector,
    k: int,
    n_modes: int,
    sigma: float = 0.0,
    stiffness: sp.spmatrix | None = None,
) -> HarmonicModes:
    """Lowest modes of harmonic index ``k`` (``scipy.sparse.linalg.eigsh``, shift-invert).

    Parameters
    ----------
    sector
        Assembled sector.
    k
        Harmonic index / nodal diameter ``0 ... N // 2``.
    n_modes
        Number of modes (nearest to ``sigma``).
    sigma
        Shift in ``omega^2`` (rad^2/s^2); 0 (default) gives the lowest modes, valid
        because the hub clamp makes ``K`` positive definite.
    stiffness
        Sector stiffness to use instead of ``sector.stiffness`` (e.g. with prestress).

    Returns
    -------
    HarmonicModes
    """
    k = _check_harmonic(sector, k)
    T, _ = cyclic_transform(sector, k)
    K = sector.stiffness if stiffness is None else stiffness
    Th = T.conj().T.tocsr()
    Kk = (Th @ K @ T).tocsc()
    Mk = (Th @ sector.mass @ T).tocsc()
    Kk = ((Kk + Kk.conj().T) * 0.5).tocsc()
    Mk = ((Mk + Mk.conj().T) * 0.5).tocsc()
    n = Kk.shape[0]
    n_modes = as_int(n_modes, name="n_modes", minimum=1, maximum=n - 2)
    with threadpool_limits(1):
        lam, vec = eigsh(Kk, k=n_modes, M=Mk, sigma=sigma, which="LM")
    order = np.argsort(lam)
    lam, vec = lam[order], vec[:, order]
    if np.any(lam <= 0.0):
        raise ModelError(f"non-positive eigenvalue {lam.min()!r} for nodal diameter {k}")
    shapes = np.empty((vec.shape[1], sector.n_points, 3), dtype=complex)
    for i in range(vec.shape[1]):
        q = vec[:, i]
        q = q / np.sqrt(np.real(np.vdot(q, Mk @ q)))
        u = (T @ q).reshape(-1, 3)
        big = np.argmax(np.abs(u))
        u = u * (abs(u.flat[big]) / u.flat[big])
        shapes[i] = u
    return HarmonicModes(nodal_diameter=k, frequency_hz=np.sqrt(lam) / (2 * math.pi), shapes=shapes)


@dataclass(frozen=True, eq=False)
class FullAnnulus:
    """Full-annulus point set generated by the sector copies.

    Attributes
    ----------
    n_sectors
        ``N``.
    unique_points
        Sector points kept per copy (all but the right-face points), ``(P_u,)``.
    sector_to_global
        ``(N, P_s)``: global point index of sector point ``p`` in copy ``j``.
    nodes
        ``(N P_u, 3)`` positions (m).
    scalar_mass
        ``(N P_u) x (N P_u)`` scalar consistent mass (kg), CSR.
    mass
        ``(N P_u,)`` lumped masses (kg).
    hub
        ``(N P_u,)`` bool, the clamped points.
    """

    n_sectors: int
    unique_points: np.ndarray
    sector_to_global: np.ndarray
    nodes: np.ndarray
    scalar_mass: sp.csr_matrix
    mass: np.ndarray
    hub: np.ndarray

    def __post_init__(self) -> None:
        for name in ("unique_points", "sector_to_global", "nodes", "mass", "hub"):
            object.__setattr__(self, name, readonly(getattr(self, name)))

    def assemble(self, sector_matrix: sp.spmatrix) -> sp.csr_matrix:
        """Full-annulus assembly of a frame-invariant *scalar* sector matrix (``P_s x P_s``)."""
        return _assemble_copies(self.sector_to_global, self.nodes.shape[0], sector_matrix)


def _assemble_copies(sector_to_global: np.ndarray, n: int, sector_matrix) -> sp.csr_matrix:
    coo = sp.coo_matrix(sector_matrix)
    rows = sector_to_global[:, coo.row].ravel()
    cols = sector_to_global[:, coo.col].ravel()
    vals = np.tile(coo.data, sector_to_global.shape[0])
    return sp.csr_matrix((vals, (rows, cols)), shape=(n, n))


def full_annulus(sector: CyclicSector, lumping: str = "row_sum") -> FullAnnulus:
    """Full-annulus positions, lumped masses and scalar consistent mass.

    Parameters
    ----------
    sector
        Assembled sector.
    lumping
        Lumping method of :func:`~bladeshaft.fe.elasticity.lumped_masses`.
    """
    n, beta = sector.n_sectors, sector.sector_angle_rad
    ps = sector.n_points
    keep = np.ones(ps, dtype=bool)
    keep[sector.right_points] = False
    unique = np.flatnonzero(keep)
    pu = unique.size
    local = -np.ones(ps, dtype=np.int64)
    local[unique] = np.arange(pu)
    g = np.empty((n, ps), dtype=np.int64)
    nodes = np.empty((n * pu, 3))
    for j in range(n):
        g[j, unique] = j * pu + local[unique]
        g[j, sector.right_points] = ((j + 1) % n) * pu + local[sector.left_points]
        nodes[j * pu : (j + 1) * pu] = sector.points[unique] @ rotation_z(j * beta).T
    hub_sector = np.zeros(ps, dtype=bool)
    hub_sector[sector.hub_points] = True
    hub = np.tile(hub_sector[unique], n)
    m_full = _assemble_copies(g, n * pu, sector.scalar_mass)
    return FullAnnulus(
        n_sectors=n,
        unique_points=unique,
        sector_to_global=g,
        nodes=nodes,
        scalar_mass=m_full,
        mass=lumped_masses(m_full, lumping),
        hub=hub,
    )


def expand_harmonic(
    sector: CyclicSector, annulus: FullAnnulus, shape: np.ndarray, k: int
) -> np.ndarray:
    """Full-annulus complex field ``(N P_u, 3)`` of a sector mode ``(P_s, 3)``.

    Copy ``j`` carries ``exp(i k j beta) R(j beta) shape``.
    """
    n, beta = sector.n_sectors, sector.sector_angle_rad
    unique = annulus.unique_points
    out = np.empty((n * unique.size, 3), dtype=complex)
    for j in range(n):
        out[j * unique.size : (j + 1) * unique.size] = (
            np.exp(1j * k * j * beta) * shape[unique] @ rotation_z(j * beta).T
        )
    return out


def sector_shift(annulus: FullAnnulus, field: np.ndarray) -> np.ndarray:
    """The field of the assembly rotated by ``+beta``: ``(S f)(R x_p) = R f(x_p)``.

    ``field`` is ``(..., N P_u, 3)``; copy ``j`` moves to copy ``j + 1``.
    """
    n = annulus.n_sectors
    pu = annulus.unique_points.size
    beta = 2.0 * math.pi / n
    f = np.asarray(field)
    shaped = f.reshape(f.shape[:-2] + (n, pu, 3))
    return (np.roll(shaped, 1, axis=-3) @ rotation_z(beta).T).reshape(f.shape)


def expand_nd1_pairs(
    sector: CyclicSector, annulus: FullAnnulus, modes: HarmonicModes
) -> np.ndarray:
    """Real full-annulus cos/sin pairs of the ND = 1 sector modes.

    ``phic = Re(u)``, ``phis = Im(u)`` of the expanded complex field ``u``, each scaled to
    unit full-annulus modal mass ``phi^T kron(M_s, I_3) phi = 1``. With ``u_right =
    exp(i beta) R(beta) u_left`` the pair is oriented as docs/theory.md requires: rotating the
    deformed assembly by ``+beta`` maps ``phic`` to ``cos(beta) phic + sin(beta) phis``
    (checked here; :class:`ModelError` if violated).

    Returns
    -------
    numpy.ndarray
        ``(b, 2, N P_u, 3)``.
    """
    if modes.nodal_diameter != 1:
        raise ModelError(f"modes must be of nodal diameter 1; got {modes.nodal_diameter}")
    beta = sector.sector_angle_rad
    out = np.empty((modes.shapes.shape[0], 2, annulus.nodes.shape[0], 3))
    for i, shape in enumerate(modes.shapes):
        u = expand_harmonic(sector, annulus, shape, 1)
        for member, phi in enumerate((u.real, u.imag)):
            mm = np.einsum("pa,pa->", phi, annulus.scalar_mass @ phi)
            out[i, member] = phi / np.sqrt(mm)
        shifted = sector_shift(annulus, out[i, 0])
        expected = math.cos(beta) * out[i, 0] + math.sin(beta) * out[i, 1]
        err = np.abs(shifted - expected).max() / np.abs(out[i, 0]).max()
        if err > 1e-8:
            raise ModelError(f"ND = 1 mode {i}: pair orientation check failed ({err:.3g})")
    return out


def expand_nd0_modes(
    sector: CyclicSector, annulus: FullAnnulus, modes: HarmonicModes
) -> np.ndarray:
    """Real full-annulus fields of the ND = 0 (harmonic index 0) sector modes.

    Copy ``j`` carries ``R(j beta) u`` (:func:`expand_harmonic` at ``k = 0``); each field
    is scaled to unit full-annulus modal mass ``phi^T kron(M_s, I_3) phi = 1`` and checked
    sector-invariant (rotating the deformed assembly by ``+beta`` leaves it unchanged;
    :class:`ModelError` if not): the ND = 0 modes are single modes, the same in every
    sector.

    Returns
    -------
    numpy.ndarray
        ``(b, N P_u, 3)``.
    """
    if modes.nodal_diameter != 0:
        raise ModelError(f"modes must be of nodal diameter 0; got {modes.nodal_diameter}")
    out = np.empty((modes.shapes.shape[0], annulus.nodes.shape[0], 3))
    for i, shape in enumerate(modes.shapes):
        u = expand_harmonic(sector, annulus, shape, 0)
        # the k = 0 problem is real: the phase rule of solve_harmonic leaves u real
        if np.abs(u.imag).max() > 1e-12 * np.abs(u.real).max():
            raise ModelError(f"ND = 0 mode {i}: the sector mode is not real")
        phi = u.real
        mm = np.einsum("pa,pa->", phi, annulus.scalar_mass @ phi)
        out[i] = phi / np.sqrt(mm)
        err = np.abs(sector_shift(annulus, out[i]) - out[i]).max() / np.abs(out[i]).max()
        if err > 1e-8:
            raise ModelError(f"ND = 0 mode {i}: sector-invariance check failed ({err:.3g})")
    return out
