"""Mesh convergence of the built-in FE model against the references of ``tests/fe``.

Run: ``python -m benchmarks.fe_convergence`` (a few minutes on 2 cores). Prints relative
errors (FE / reference - 1) for

1. the clamped-free annular plate vs Kirchhoff (ND 0, 1, 2; h/a = 0.025),
2. the solid cantilever vs Euler-Bernoulli (flap 1, 2), Saint-Venant torsion, and with
   nu = 0 (no clamp Poisson restraint),
3. the rotating cantilever vs the flapwise Southwell table (Wright et al. 1982).
"""

from __future__ import annotations

import time

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import spsolve
from skfem import MeshHex
from tests.fe.fe_solid_helpers import cantilever_modes, clamped_x0_dofs, classify
from tests.fe.test_fe_plate import kirchhoff_lambda
from tests.fe.test_fe_prestress import TABLE
from threadpoolctl import threadpool_limits

from bladeshaft.fe import BladedDiskParams, DiskGeometry, Material, MeshResolution, sector_mesh
from bladeshaft.fe.cyclic import cyclic_sector, solve_harmonic
from bladeshaft.fe.elasticity import (
    constrained_modes,
    mass_matrix,
    scalar_basis,
    stiffness_matrix,
    vector_basis,
)
from bladeshaft.fe.prestress import (
    centrifugal_load,
    geometric_stiffness_matrix,
    spin_softening_matrix,
    stress_field,
)


def plate_table():
    mat = Material()
    a, b, h = 0.4, 0.12, 0.01
    nu = mat.poisson_ratio
    d = mat.youngs_modulus_pa * h**3 / (12 * (1 - nu**2))
    refs = [
        kirchhoff_lambda(n, b, a, nu) ** 2 * np.sqrt(d / (mat.density_kg_m3 * h)) / (2 * np.pi)
        for n in (0, 1, 2)
    ]
    print("\nAnnular plate, clamped inside / free outside, h/a = 0.025, N = 24 sectors")
    print(
        f"{'n_r':>4} {'n_t':>4} {'n_z':>4} {'curved':>7} "
        f"{'ND0':>10} {'ND1':>10} {'ND2':>10} {'s':>6}"
    )
    for nr, nt, nz, curved in [
        (6, 1, 1, True),
        (8, 2, 1, True),
        (12, 2, 1, True),
        (16, 2, 1, True),
        (24, 2, 1, True),
        (32, 3, 1, True),
        (16, 2, 2, True),
        (12, 2, 1, False),
    ]:
        t0 = time.perf_counter()
        params = BladedDiskParams(
            n_blades=24,
            disk=DiskGeometry(b, a, h),
            material=mat,
            resolution=MeshResolution(n_radial=nr, n_tangential=nt, n_axial=nz, curved=curved),
        )
        sector = cyclic_sector(sector_mesh(params))
        errs = [solve_harmonic(sector, n, 1).frequency_hz[0] / refs[n] - 1 for n in (0, 1, 2)]
        print(
            f"{nr:4d} {nt:4d} {nz:4d} {curved!s:>7} "
            + " ".join(f"{e:+10.5f}" for e in errs)
            + f" {time.perf_counter() - t0:6.1f}"
        )


def beam_table():
    length, width, height = 0.4, 0.02, 0.01
    print("\nSolid cantilever L/h = 40, b/h = 2 (errors vs Euler-Bernoulli / Saint-Venant)")
    print(
        f"{'nu':>6} {'nx':>4} {'ny':>4} {'nz':>4} {'grade':>6} "
        f"{'flap1':>10} {'flap2':>10} {'torsion':>10}"
    )
    n = np.arange(1, 400, 2)
    j = (
        width
        * height**3
        / 3
        * (
            1
            - 192
            * height
            / (np.pi**5 * width)
            * np.sum(np.tanh(n * np.pi * width / (2 * height)) / n**5)
        )
    )
    ip = width * height * (width**2 + height**2) / 12
    for nu, nx, ny, nz, grade in [
        (0.342, 8, 2, 1, 1.0),
        (0.342, 16, 2, 1, 1.0),
        (0.342, 32, 2, 1, 1.0),
        (0.342, 16, 2, 1, 1.5),
        (0.342, 32, 2, 1, 1.5),
        (0.342, 16, 4, 2, 1.0),
        (0.342, 16, 8, 4, 1.0),
        (0.0, 8, 2, 1, 1.0),
        (0.0, 16, 2, 1, 1.0),
        (0.0, 32, 2, 1, 1.0),
    ]:
        mat = Material(poisson_ratio=nu)
        mesh = MeshHex.init_tensor(
            length * np.linspace(0, 1, nx + 1) ** grade,
            np.linspace(-width / 2, width / 2, ny + 1),
            np.linspace(-height / 2, height / 2, nz + 1),
        )
        omega, shapes, points, _ = cantilever_modes(mesh, mat, 8)
        kinds = np.array([classify(s, points) for s in shapes])
        w0 = np.sqrt(mat.youngs_modulus_pa * height**2 / 12 / (mat.density_kg_m3 * length**4))
        flap = omega[kinds == "flap"]
        tors = omega[kinds == "torsion"]
        wt = np.pi / (2 * length) * np.sqrt(mat.shear_modulus_pa * j / (mat.density_kg_m3 * ip))
        t_err = f"{tors[0] / wt - 1:+10.5f}" if tors.size else f"{'-':>10}"
        print(
            f"{nu:6.3f} {nx:4d} {ny:4d} {nz:4d} {grade:6.1f} "
            f"{flap[0] / (1.8751**2 * w0) - 1:+10.5f} "
            f"{flap[1] / (4.6941**2 * w0) - 1:+10.5f} {t_err}"
        )


def prestress_table():
    length, width, height = 1.0, 0.04, 0.02
    mat = Material()
    print("\nRotating cantilever, flapwise mode 1 vs Wright et al. 1982 (hub radius 0)")
    print(f"{'nx':>4} {'grade':>6} " + " ".join(f"{'lam=' + str(k):>9}" for k in TABLE))
    for nx, grade in [(6, 1.5), (12, 1.5), (24, 1.5), (48, 1.5)]:
        mesh = MeshHex.init_tensor(
            length * np.linspace(0, 1, nx + 1) ** grade,
            np.linspace(-width / 2, width / 2, 2),
            np.linspace(-height / 2, height / 2, 2),
        )
        bv, bs = vector_basis(mesh), scalar_basis(mesh)
        k = stiffness_matrix(bv, mat)
        m = mass_matrix(bv, mat.density_kg_m3)
        fixed = clamped_x0_dofs(bs)
        free = np.setdiff1d(np.arange(bv.N), fixed)
        f = centrifugal_load(bv, mat.density_kg_m3)
        u = np.zeros(bv.N)
        with threadpool_limits(1):
            u[free] = spsolve(k[free][:, free].tocsc(), f[free])
        ks = sp.kron(
            geometric_stiffness_matrix(bs, stress_field(bv, mat, u)), sp.eye(3), format="csr"
        )
        msp = spin_softening_matrix(bv, mat.density_kg_m3)
        w0 = np.sqrt(mat.youngs_modulus_pa * height**2 / 12 / (mat.density_kg_m3 * length**4))
        errs = []
        for lam, ref in TABLE.items():
            omega, shapes = constrained_modes(k + (lam * w0) ** 2 * (ks - msp), m, fixed, 3)
            kinds = [classify(s.reshape(-1, 3), bs.doflocs.T) for s in shapes]
            errs.append(omega[kinds.index("flap")] / w0 / ref - 1)
        print(f"{nx:4d} {grade:6.1f} " + " ".join(f"{e:+9.5f}" for e in errs))


if __name__ == "__main__":
    t_start = time.perf_counter()
    plate_table()
    beam_table()
    prestress_table()
    print(f"\ntotal {time.perf_counter() - t_start:.0f} s")
