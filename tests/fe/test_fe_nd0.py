"""The FE generator's ND = 0 modes: the sector at harmonic index 0 against full-order solves.

References, independent of the harmonic-0 sector solve and of the modal reduction:

- the ND = 0 frequencies against the full 360-degree annulus assembled from rotated copies
  of the sector *mesh* with skfem's own forms and the hub clamped (``test_fe_cyclic``'s
  reference), its ND = 0 modes picked by their symmetry (single frequencies whose mode is
  sector-invariant);
- the coupled disk, its rigid hub free in axial translation and twist on an axial and a
  torsional spring, against the direct full-order rotating-frame solve of every DOF of
  the full annulus (:mod:`tests.reference.fe_nd0_direct`; consistent mass, Coriolis,
  spin softening, centrifugal prestress), restricted exactly to its sector-invariant
  fields (its ND = 0 family). With
  every ND = 0 mode of the sector the reduced model spans the whole harmonic-0 space of
  the FE model, so it must agree to solver round-off; with a few it must converge.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.linalg as sla
from threadpoolctl import threadpool_limits

from bladeshaft import fe
from bladeshaft.disk_nd0 import ZeroNodalDiameterModes
from bladeshaft.errors import ModelError
from bladeshaft.fe.cyclic import (
    HarmonicModes,
    cyclic_sector,
    cyclic_transform,
    expand_nd0_modes,
    full_annulus,
    sector_shift,
)
from bladeshaft.fe.geometry import sector_mesh
from bladeshaft.fe.prestress import modal_geometric_stiffness, sector_prestress
from bladeshaft.inputs.disk_npz import disk_from_arrays
from bladeshaft.model import MountedDisk, Rotor
from bladeshaft.shaft import BeamShaft, Bearing
from bladeshaft.torsional_axial import assemble_torsional_axial, torsional_axial_modes
from tests.fe.test_fe_cyclic import _params as cyclic_params
from tests.reference.fe_direct import annulus_vector_matrix
from tests.reference.fe_nd0_direct import nd0_direct_eigenvalues

E_SHAFT, G_SHAFT = 2.0e9, 0.8e9       # a soft shaft: its springs sit among the disk's modes
LENGTH, D = 0.5, 0.02
K_THRUST, K_TORSION = 3.0e5, 40.0    # the bearing's thrust and torsional springs
K_AXIAL = E_SHAFT * math.pi * D**2 / 4 / LENGTH + K_THRUST
K_TWIST = G_SHAFT * math.pi * D**4 / 32 / LENGTH + K_TORSION
N_COMPARED = 6


def small_params():
    """The 3-blade disk of ``test_reduced_vs_direct`` (the ND = 1 full-order test)."""
    return fe.BladedDiskParams(
        n_blades=3,
        disk=fe.DiskGeometry(hub_radius_m=0.05, rim_radius_m=0.2, thickness_m=0.08,
                             axial_offset_m=0.02),
        blade=fe.BladeGeometry(span_m=0.25, chord_m=0.06, thickness_m=0.006,
                               stagger_rad=0.4),
        resolution=fe.MeshResolution(n_radial=1, n_span=2, n_chord=1),
    )


def every_nd0_mode(params):
    """All ND = 0 modes of the sector (a dense solve of the harmonic-0 problem)."""
    sector = cyclic_sector(sector_mesh(params))
    annulus = full_annulus(sector)
    _, _, k_sigma = sector_prestress(sector)
    t, _ = cyclic_transform(sector, 0)
    kk = (t.T @ sector.stiffness @ t).toarray()
    mk = (t.T @ sector.mass @ t).toarray()
    with threadpool_limits(1):
        lam, q = sla.eigh(0.5 * (kk + kk.T), 0.5 * (mk + mk.T))
    shapes = np.array([(t @ q[:, i]).reshape(-1, 3) for i in range(q.shape[1])])
    modes = HarmonicModes(nodal_diameter=0, frequency_hz=np.sqrt(lam) / (2 * np.pi),
                          shapes=shapes.astype(complex))
    psi = expand_nd0_modes(sector, annulus, modes)
    arrays = {"nd0_frequency_hz": modes.frequency_hz, "nd0_modes": psi,
              "nd0_geometric_stiffness": modal_geometric_stiffness(annulus, k_sigma,
                                                                   psi[:, None])}
    return arrays, sector, annulus, k_sigma


def nd0_set(disk_arrays, nd0_arrays):
    return ZeroNodalDiameterModes(
        disk_arrays["nodes"], disk_arrays["mass"], np.moveaxis(nd0_arrays["nd0_modes"], 0, -1),
        nd0_arrays["nd0_frequency_hz"], nd0_arrays.get("nd0_geometric_stiffness"),
        disk_from_arrays(disk_arrays).mass_matrix)


def rotor_of(disk_arrays, nd0):
    disk = disk_from_arrays(disk_arrays, source="generated FE disk")
    shaft = BeamShaft(positions_m=[0.0, LENGTH], outer_diameter_m=D, inner_diameter_m=0.0,
                      youngs_modulus_pa=E_SHAFT, shear_modulus_pa=G_SHAFT, density_kg_m3=0.0)
    return Rotor(shaft=shaft, bearings=[Bearing(0, clamped=True),
                                        Bearing(1, kxx=1e6, kyy=1e6, kzz=K_THRUST,
                                                torsional_stiffness_n_m_rad=K_TORSION)],
                 disks=[MountedDisk(1, disk, "fan", nd0=nd0)])


def reduced(rotor, speed, **options):
    lam = torsional_axial_modes(assemble_torsional_axial(rotor, speed, **options)).eigenvalues
    lam = np.r_[lam, lam.conj()]
    return np.sort(lam[lam.imag > 0].imag)[:N_COMPARED]


@pytest.fixture(scope="module")
def model():
    params = small_params()
    disk_arrays = fe.build_disk(params, 1)
    every, sector, annulus, k_sigma = every_nd0_mode(params)
    k_full = annulus_vector_matrix(sector, annulus, sector.stiffness)
    return params, disk_arrays, every, sector, annulus, k_sigma, k_full


def direct(model, speed, coriolis=True, stiffening=True):
    _, _, _, sector, annulus, k_sigma, k_full = model
    lam = nd0_direct_eigenvalues(sector, annulus, k_full, np.diag([K_AXIAL, K_TWIST]), speed,
                                 k_sigma_sector=k_sigma if stiffening else None,
                                 coriolis=coriolis)
    return np.sort(lam[lam.imag > 0].imag)[:N_COMPARED]


def test_nd0_frequencies_equal_the_full_annulus_solve():
    """Harmonic index 0 of the sector against the hub-clamped 360-degree FE solve."""
    from tests.fe.test_fe_cyclic import _full_annulus_frequencies

    params = cyclic_params(4)
    f_full, _ = _full_annulus_frequencies(params, 16)
    got = fe.build_nd0(params, 4, geometric_stiffness=False)["nd0_frequency_hz"]
    # the single (ND = 0 or N/2) full-annulus frequencies are those not in a close pair;
    # each ND = 0 one must be among them, to solver precision
    err = np.min(np.abs(f_full[None, :] / got[:, None] - 1), axis=1)
    print(f"ND = 0 sector vs full annulus: {err.max():.2e}")
    assert err.max() < 1e-8
    for f, e in zip(got, err, strict=True):
        near = np.sort(np.abs(f_full / f - 1))
        assert near[1] > 1e-6, f"{f} Hz is a pair member, not a single ND = 0 mode ({e})"


def test_nd0_modes_are_single_sector_invariant_unit_mass_and_hub_fixed(model):
    params, disk_arrays, *_ = model
    data = fe.build_nd0(params, 4)
    disk = disk_from_arrays(disk_arrays)
    annulus = full_annulus(cyclic_sector(sector_mesh(params)))
    psi = data["nd0_modes"]
    np.testing.assert_allclose(sector_shift(annulus, psi), psi, atol=1e-10 * np.abs(psi).max())
    gram = np.einsum("npa,mpa->nm", psi, np.stack([disk.mass_matrix @ p for p in psi]))
    np.testing.assert_allclose(gram, np.eye(4), atol=1e-10)
    assert np.all(psi[:, annulus.hub] == 0.0)
    assert np.all(np.diff(data["nd0_frequency_hz"]) > 0)
    np.testing.assert_allclose(data["nd0_geometric_stiffness"],
                               data["nd0_geometric_stiffness"].T, rtol=1e-12)
    # the hub block of the coupled set is the disk's rigid inertia: its mass axially and
    # its polar moment of the consistent mass in twist, independent of the modes
    nd0 = nd0_set(disk_arrays, data)
    pq = disk.nodes.copy()
    pq[:, 2] = 0.0
    ip = float(np.sum(pq * (disk.mass_matrix @ pq)))
    np.testing.assert_allclose(np.diag(nd0.integrals["mass"])[:2], [disk.total_mass_kg, ip],
                               rtol=1e-12)
    assert abs(nd0.integrals["softening"][1, 1]) <= 1e-12 * ip   # no rigid-twist stiffness


def test_nd0_geometric_stiffness_is_the_frequency_derivative():
    """d(omega^2)/d(Omega^2) of a stiffened sector solve equals the modal K_sigma (diag)."""
    params = small_params()
    sector = cyclic_sector(sector_mesh(params))
    data = fe.build_nd0(params, 3)
    _, _, k_sigma = sector_prestress(sector)
    import scipy.sparse as sp

    from bladeshaft.fe.cyclic import solve_harmonic

    speed = 30.0  # rad/s: small enough that the change is linear in Omega^2 to 1e-6
    stiff = sector.stiffness + speed**2 * sp.kron(k_sigma, sp.eye(3)).tocsr()
    f = solve_harmonic(sector, 0, 3, stiffness=stiff).frequency_hz
    slope = ((2 * np.pi * f) ** 2 - (2 * np.pi * data["nd0_frequency_hz"]) ** 2) / speed**2
    np.testing.assert_allclose(slope, np.diag(data["nd0_geometric_stiffness"]), rtol=1e-4)


@pytest.mark.parametrize("speed", [0.0, 300.0, 900.0])
def test_every_nd0_mode_equals_the_direct_full_order_solve(model, speed):
    _, disk_arrays, every, *_ = model
    rotor = rotor_of(disk_arrays, nd0_set(disk_arrays, every))
    err = np.max(np.abs(reduced(rotor, speed) / direct(model, speed) - 1))
    print(f"all ND = 0 modes at {speed} rad/s: {err:.2e}")
    assert err < 1e-8, err


def test_without_coriolis_and_stiffening_too(model):
    _, disk_arrays, every, *_ = model
    rotor = rotor_of(disk_arrays, nd0_set(disk_arrays, every))
    got = reduced(rotor, 300.0, coriolis=False, stiffening=False)
    err = np.max(np.abs(got / direct(model, 300.0, coriolis=False, stiffening=False) - 1))
    print(f"all ND = 0 modes, no Coriolis / stiffening: {err:.2e}")
    assert err < 1e-8, err


def test_the_generators_truncated_set_converges_to_the_direct_solve(model):
    params, disk_arrays, *_ = model
    ref = direct(model, 300.0)
    errors = []
    for b in (2, 6, 18):   # the lowest four roots (2 + b >= 4 of them)
        rotor = rotor_of(disk_arrays, nd0_set(disk_arrays, fe.build_nd0(params, b)))
        errors.append(float(np.max(np.abs(reduced(rotor, 300.0)[:4] / ref[:4] - 1))))
    print("truncated ND = 0 sets (2, 6, 18 modes):", errors)
    assert errors[-1] < errors[0] / 3 and errors[-1] < 1e-3, errors


def test_wrong_harmonic_is_refused():
    params = small_params()
    sector = cyclic_sector(sector_mesh(params))
    annulus = full_annulus(sector)
    from bladeshaft.fe.cyclic import solve_harmonic

    with pytest.raises(ModelError, match="nodal diameter 0"):
        expand_nd0_modes(sector, annulus, solve_harmonic(sector, 1, 2))


def test_a_bad_consistent_mass_of_the_set_is_named(model):
    import scipy.sparse as sp

    params, disk_arrays, *_ = model
    data = fe.build_nd0(params, 2, geometric_stiffness=False)
    nd0 = nd0_set(disk_arrays, data)
    args = (nd0.nodes, nd0.mass, nd0.modes, nd0.frequencies_hz, None)
    mm = nd0.mass_matrix
    p = mm.shape[0]
    with pytest.raises(ModelError, match=f"nd0.mass_matrix must have shape {p}x{p}"):
        ZeroNodalDiameterModes(*args, mm[:-1, :-1])
    skew = sp.csr_array(mm + sp.csr_array(([1e-3], ([0], [1])), shape=mm.shape))
    with pytest.raises(ModelError, match="nd0.mass_matrix must be symmetric"):
        ZeroNodalDiameterModes(*args, skew)
    with pytest.raises(ModelError, match="nd0.mass_matrix weighs .* kg, the point masses"):
        ZeroNodalDiameterModes(*args, 1.01 * mm)
    # the lumped masses do not normalize modes normalized against the consistent mass
    with pytest.raises(ModelError, match=r"unit modal mass \(sum m \|psi\|\^2 = 1\)"):
        ZeroNodalDiameterModes(*args)


def test_the_sector_size_reference_equals_the_full_annulus_one(model):
    """The harmonic-0 restriction (sector size, for the E3-like fan) against the full one."""
    from tests.reference.fe_nd0_direct import harmonic0_lowest

    _, _, _, sector, _, k_sigma, _ = model
    got = harmonic0_lowest(sector, np.diag([K_AXIAL, K_TWIST]), 300.0, N_COMPARED,
                           k_sigma_sector=k_sigma)
    np.testing.assert_allclose(got, direct(model, 300.0), rtol=1e-9)
