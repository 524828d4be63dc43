"""The E3-like fan's ND = 0 family from the FE generator (issue 18's validation).

As for its ND = 1 pairs (``test_examples.test_e3_fan_meets_its_documented_figures``): the
generator's hub-clamped ND = 0 frequencies (:func:`bladeshaft.fe.build_nd0`, the sector's
harmonic-index-0 eigensolve) against the FE solve of the clamped sector at harmonic index 0
by the interference route (:func:`bladeshaft.fe.nodal_diameter_campbell`: one
factorization per nodal diameter and a Ritz refinement; that route is checked against a
full 360-degree solve in ``tests/fe/test_fe_cyclic.py``). Then the fan coupled, through its
hub's axial translation and twist, to axial and torsional springs at 400 rad/s (Coriolis,
spin softening, prestress) against the full-order FE system restricted exactly to harmonic
0 (:func:`tests.reference.fe_nd0_direct.harmonic0_rotating_matrices`, every sector DOF, no
modal truncation): the reduced model converges as ND = 0 modes are added. Slow (the E3
sector has 5 439 DOFs: about 40 s in all).
"""

import math
import tomllib
from pathlib import Path

import numpy as np
import pytest

from bladeshaft import fe
from bladeshaft.fe.cyclic import parametric_sector
from bladeshaft.fe.prestress import sector_prestress
from bladeshaft.inputs.disk_npz import disk_from_arrays, nd0_from_arrays
from bladeshaft.inputs.generated_disk import fe_params
from bladeshaft.model import MountedDisk, Rotor
from bladeshaft.shaft import BeamShaft, Bearing
from bladeshaft.torsional_axial import assemble_torsional_axial, torsional_axial_modes
from tests.reference.fe_nd0_direct import harmonic0_lowest

MODEL = Path(__file__).parents[1] / "examples" / "e3_fan" / "model.toml"
SPEED = 400.0                      # rad/s, in the example's operating range
K_AXIAL, K_TWIST = 1.2e8, 5.0e7   # N/m, N m/rad: hub modes near 100 and 150 Hz
N_COMPARED = 6

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def e3():
    params = fe_params(tomllib.loads(MODEL.read_text())["disk"])
    return params, fe.build_nd0(params, 24)


def test_e3_nd0_frequencies_equal_the_clamped_sector_solve_at_harmonic_0(e3):
    params, data = e3
    at_rest = fe.nodal_diameter_campbell(params, [0.0], 6,
                                         nodal_diameters=[0]).frequency_hz[0, 0]
    err = np.abs(data["nd0_frequency_hz"][:6] / at_rest - 1)
    print("E3 ND = 0 (Hz):", np.round(data["nd0_frequency_hz"][:6], 2), f"max {err.max():.1e}")
    assert err.max() < 1e-8      # measured 6e-11 to 2e-10 (ARPACK's random start)


def test_e3_coupled_to_axial_and_torsional_springs_converges_to_the_full_order(e3):
    params, data = e3
    sector = parametric_sector(params)
    _, _, k_sigma = sector_prestress(sector)
    ref = harmonic0_lowest(sector, np.diag([K_AXIAL, K_TWIST]), SPEED, N_COMPARED,
                           k_sigma_sector=k_sigma)
    arrays = fe.build_disk(params, 1, geometric_stiffness=False)
    disk = disk_from_arrays(arrays, source="E3-like fan")
    shaft = BeamShaft(positions_m=[0.0, 0.889], outer_diameter_m=0.1, inner_diameter_m=0.0,
                      youngs_modulus_pa=1.0, shear_modulus_pa=1.0, density_kg_m3=0.0)
    k_beam = 1.0 * math.pi * 0.1**2 / 4 / 0.889, 1.0 * math.pi * 0.1**4 / 32 / 0.889
    errors = []
    for b in (4, 8, 24):
        nd0 = nd0_from_arrays({**arrays, "nd0_frequency_hz": data["nd0_frequency_hz"][:b],
                               "nd0_modes": data["nd0_modes"][:b],
                               "nd0_geometric_stiffness":
                               data["nd0_geometric_stiffness"][:b, :b]})
        rotor = Rotor(shaft=shaft, bearings=[
            Bearing(0, clamped=True),
            Bearing(1, kxx=1e9, kyy=1e9, kzz=K_AXIAL - k_beam[0],
                    torsional_stiffness_n_m_rad=K_TWIST - k_beam[1])],
            disks=[MountedDisk(1, disk, "fan", nd0=nd0)])
        lam = torsional_axial_modes(assemble_torsional_axial(rotor, SPEED)).eigenvalues
        lam = np.r_[lam, lam.conj()]
        got = np.sort(lam[lam.imag > 0].imag)[:N_COMPARED]
        errors.append(float(np.max(np.abs(got / ref - 1))))
    print("E3 coupled ND = 0 at 400 rad/s, b = 4, 8, 24:", errors,
          "reference (Hz):", np.round(ref / (2 * np.pi), 3))
    assert errors[-1] < errors[0] / 3 and errors[-1] < 1e-3, errors
