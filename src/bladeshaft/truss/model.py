"""The lumped truss disk: points, masses, springs, clamp flags, checked cyclic-symmetric."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from bladeshaft._validate import as_array, as_int, as_strips, readonly
from bladeshaft.errors import ModelError
from bladeshaft.symmetry import sector_permutation

__all__ = ["POINT_DOFS", "SYMMETRY_RTOL", "TrussDisk"]

#: Degrees of freedom of one point, in storage order (3 p + i).
POINT_DOFS = ("x", "y", "z")

#: Relative tolerance (on the model size) of the cyclic-symmetry check of a TrussDisk.
SYMMETRY_RTOL = 1e-8


@dataclass(frozen=True, eq=False)
class TrussDisk:
    """A cyclic-symmetric pin-jointed truss of lumped masses (SI units).

    Attributes
    ----------
    n_blades : int
        Number of identical sectors N (>= 3); sector angle ``beta = 2 pi / N``.
    nodes : (P, 3) float
        Equilibrium positions in the disk frame, m (z along the shaft axis from the hub
        attachment point).
    mass : (P,) float
        Lumped masses, kg (>= 0; > 0 on every non-clamped point).
    springs : (E, 2) int
        Point indexes ``(a, b)`` of each axial spring.
    spring_stiffness : (E,) float
        Axial stiffness of each spring, N/m (> 0).
    clamped : (P,) bool
        Points held at zero displacement in the hub-fixed modal solve (the hub); they
        keep their masses (part of the rigid-disk inertia).
    radial_strips, tangential_strips : (S, L) int or None
        Optional point-index strips (root to tip, leading to trailing edge), padded with
        -1, for the strip form of the centrifugal stiffening.
    sector_perm : (P,) int, derived
        ``sector_perm[p]`` is the point at ``R_z(beta) nodes[p]``.
    """

    n_blades: int
    nodes: np.ndarray
    mass: np.ndarray
    springs: np.ndarray
    spring_stiffness: np.ndarray
    clamped: np.ndarray
    radial_strips: np.ndarray | None = None
    tangential_strips: np.ndarray | None = None
    sector_perm: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        n = as_int(self.n_blades, name="truss.n_blades", minimum=3)
        nodes = as_array(self.nodes, name="truss.nodes", shape=(None, 3))
        if nodes.shape[0] == 0:
            raise ModelError("truss.nodes must hold at least one point")
        p = nodes.shape[0]
        mass = as_array(self.mass, name="truss.mass", shape=(p,))
        clamped = as_array(self.clamped, name="truss.clamped", shape=(p,), dtype=bool)
        springs = np.asarray(self.springs)
        springs = as_array(springs if springs.size else np.zeros((0, 2), dtype=np.int64),
                           name="truss.springs", shape=(None, 2), dtype=np.int64)
        k = as_array(np.ravel(self.spring_stiffness), name="truss.spring_stiffness",
                     shape=(springs.shape[0],))
        if np.any(mass < 0) or np.any(mass[~clamped] <= 0):
            raise ModelError("mass must be >= 0, and > 0 on every non-clamped point")
        if np.any(k <= 0):
            raise ModelError("spring_stiffness must be > 0")
        if springs.size and (springs.min() < 0 or springs.max() >= p):
            raise ModelError(f"springs must index points in [0, {p})")
        if np.any(springs[:, 0] == springs[:, 1]):
            raise ModelError("a spring must join two different points")
        scale = max(float(np.max(np.abs(nodes))), 1e-300)
        lengths = np.linalg.norm(nodes[springs[:, 1]] - nodes[springs[:, 0]], axis=1)
        if np.any(lengths <= SYMMETRY_RTOL * scale):
            raise ModelError("zero-length spring (its direction is undefined)")
        perm = _sector_permutation(n, nodes, mass, clamped, springs, k, scale)
        for name, value in (("nodes", nodes), ("mass", mass), ("clamped", clamped),
                            ("springs", springs), ("spring_stiffness", k)):
            object.__setattr__(self, name, readonly(value))
        object.__setattr__(self, "n_blades", n)
        for key in ("radial_strips", "tangential_strips"):
            object.__setattr__(self, key, as_strips(getattr(self, key), n_points=p, name=key))
        object.__setattr__(self, "sector_perm", readonly(perm))

    @property
    def n_points(self) -> int:
        """Number P of points."""
        return int(self.nodes.shape[0])

    @property
    def sector_angle(self) -> float:
        """``beta = 2 pi / n_blades``, rad."""
        return 2.0 * np.pi / self.n_blades

    @property
    def free_dofs(self) -> np.ndarray:
        """Indexes (into the 3P DOFs) of the non-clamped points' translations."""
        return np.flatnonzero(np.repeat(~self.clamped, 3))


def _sector_permutation(n, nodes, mass, clamped, springs, k, scale) -> np.ndarray:
    """Point permutation of the rotation by 2 pi / n; ModelError if not cyclic symmetric."""
    radius = max(float(np.max(np.linalg.norm(nodes, axis=1), initial=0.0)), 1e-300)
    perm = sector_permutation(nodes, n, SYMMETRY_RTOL * scale / radius)
    if not np.allclose(mass[perm], mass, rtol=1e-12, atol=0.0):
        raise ModelError("mass is not cyclic symmetric (sector-rotated points differ)")
    if np.any(clamped[perm] != clamped):
        raise ModelError("clamped is not cyclic symmetric")
    if springs.shape[0]:
        def canonical(s):
            s = np.sort(s, axis=1)
            return s[:, 0] * nodes.shape[0] + s[:, 1]

        key0, key1 = canonical(springs), canonical(perm[springs])
        o0, o1 = np.argsort(key0, kind="stable"), np.argsort(key1, kind="stable")
        if np.any(key0[o0] != key1[o1]):
            raise ModelError("springs are not cyclic symmetric (the rotated spring set "
                             "differs from the spring set)")
        if not np.allclose(k[o0], k[o1], rtol=1e-9, atol=0.0):
            raise ModelError("spring_stiffness is not cyclic symmetric")
    return perm.astype(np.int64)
