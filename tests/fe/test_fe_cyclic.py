"""Cyclic symmetry: the sector solves equal an independent full 360-degree solve.

Both public routes to the per-nodal-diameter frequencies are checked: the nonrotating
:func:`~bladeshaft.fe.nodal_diameter_frequencies` and the interference data
:func:`~bladeshaft.fe.nodal_diameter_campbell` at rest.

Reference: the full annulus assembled here from rotated copies of the sector *mesh*
(vertices merged), with skfem's own forms and a plain eigsh, no cyclic code. The
discrete problems are identical, so frequencies agree to solver precision (1e-8
relative): ND 0 and N/2 once, 0 < ND < N/2 as degenerate pairs.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.sparse as sp
from scipy.sparse.linalg import eigsh
from scipy.spatial import cKDTree
from skfem import Basis, BilinearForm, ElementHex2, ElementVector, MeshHex
from skfem.helpers import dot
from skfem.models.elasticity import lame_parameters, linear_elasticity
from threadpoolctl import threadpool_limits

from bladeshaft.fe import (
    BladedDiskParams,
    BladeGeometry,
    DiskGeometry,
    MeshResolution,
    nodal_diameter_campbell,
    nodal_diameter_frequencies,
    sector_mesh,
)
from bladeshaft.fe.cyclic import cyclic_sector, solve_harmonic


def _params(n_blades):
    return BladedDiskParams(
        n_blades=n_blades,
        disk=DiskGeometry(
            hub_radius_m=0.04, rim_radius_m=0.12, thickness_m=0.03, axial_offset_m=0.01
        ),
        blade=BladeGeometry(
            span_m=0.1, chord_m=0.02, thickness_m=0.004, stagger_rad=0.4, twist_rad=0.3
        ),
        resolution=MeshResolution(
            n_radial=2, n_span=3, n_chord=1, n_blade_thickness=1, curved=False
        ),
    )


def _full_annulus_frequencies(params, n_modes):
    smesh = sector_mesh(params).mesh
    n = params.n_blades
    beta = 2 * math.pi / n
    pts, ts = [], []
    for j in range(n):
        c, s = math.cos(j * beta), math.sin(j * beta)
        rot = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
        pts.append(rot @ smesh.p)
        ts.append(smesh.t + j * smesh.p.shape[1])
    p = np.concatenate(pts, axis=1)
    t = np.concatenate(ts, axis=1)
    # merge coincident vertices of neighbouring copies
    tree = cKDTree(p.T)
    pairs = tree.query_pairs(1e-9)
    rep = np.arange(p.shape[1])
    for a, b in sorted(pairs):
        rep[max(a, b)] = min(rep[a], rep[b])
    rep = rep[rep]
    keep, inverse = np.unique(rep, return_inverse=True)
    mesh = MeshHex(p[:, keep], inverse[t])
    mat = params.material
    basis = Basis(mesh, ElementVector(ElementHex2()), intorder=5)
    lam, mu = lame_parameters(mat.youngs_modulus_pa, mat.poisson_ratio)
    K = linear_elasticity(lam, mu).assemble(basis)
    M = BilinearForm(lambda u, v, w: mat.density_kg_m3 * dot(u, v)).assemble(basis)
    r_hub = params.disk.hub_radius_m
    hub = basis.get_dofs(lambda x: np.hypot(x[0], x[1]) < r_hub * (1 + 1e-6)).flatten()
    free = np.setdiff1d(np.arange(basis.N), hub)
    Kf = sp.csc_matrix(K[free][:, free])
    Mf = sp.csc_matrix(M[free][:, free])
    with threadpool_limits(1):
        w2 = eigsh(Kf, k=n_modes, M=Mf, sigma=0.0, which="LM", return_eigenvectors=False)
    return np.sqrt(np.sort(w2)) / (2 * math.pi), mesh


@pytest.mark.parametrize("n_blades", [4, 5])
def test_sector_solve_equals_full_annulus(n_blades):
    params = _params(n_blades)
    n_full = 14
    f_full, mesh = _full_annulus_frequencies(params, n_full)
    per_k = 8
    by_nd = nodal_diameter_frequencies(params, per_k)
    at_rest = nodal_diameter_campbell(params, [0.0], per_k)
    assert list(by_nd) == list(range(n_blades // 2 + 1))
    np.testing.assert_allclose(at_rest.frequency_hz[0], np.array(list(by_nd.values())),
                               rtol=1e-9)
    union, highest = [], []
    for k, f in by_nd.items():
        mult = 1 if (k == 0 or 2 * k == n_blades) else 2
        union.extend(np.repeat(f, mult))
        highest.append(f[-1])
    union = np.sort(union)[:n_full]
    # the union is complete up to the lowest per_k-th frequency of any harmonic
    assert union[-1] < min(highest)
    err = np.abs(union / f_full - 1)
    print(f"N = {n_blades}: max relative difference sector vs full: {err.max():.2e}")
    # every physical vertex once: N copies minus the N shared cyclic faces
    sm = sector_mesh(params)
    n_face = sm.disk_vertices[:, 0, :].size
    assert mesh.p.shape[1] == n_blades * (sm.mesh.p.shape[1] - n_face)
    assert err.max() < 1e-8


def test_harmonic_index_out_of_range_is_refused():
    from bladeshaft.errors import ModelError

    sector = cyclic_sector(sector_mesh(_params(4)))
    with pytest.raises(ModelError, match="nodal diameter"):
        solve_harmonic(sector, 3, 2)
