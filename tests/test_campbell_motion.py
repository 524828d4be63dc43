"""``campbell(..., motion=)``: the lateral family unchanged, the torsional/axial one, both.

- ``motion="lateral"`` (the default) is today's sweep, bit for bit;
- ``motion="all"`` on the ROSS shaft line (rigid disk, anisotropic lateral bearings, a
  thrust bearing): the lateral and torsional/axial families together are every eigenvalue
  of ROSS 3.2's coupled six-DOF model at 0 and 500 rad/s (41 modes,
  ``tests/data/ross/make_axial_torsion.py``; measured <= 1.9e-13 of ``|lambda|``,
  tolerance 1e-11): the families decouple, and nothing is lost between them;
- a flexible fan (its ND = 0 modes) on a drive train with a torsional coupling: the
  tracked curves follow the dense solves at each speed, the coupled modes are labelled
  (``fan ND0 + shaft torsion``), and the free rigid twist sits at zero frequency.
"""

import json
from pathlib import Path

import numpy as np
import pytest

from bladeshaft import campbell
from bladeshaft import truss as lumped
from bladeshaft.errors import ModelError
from bladeshaft.model import BladedDisk, MountedDisk, Rotor
from bladeshaft.shaft import BeamShaft, Bearing, RigidDisk, TorsionalCoupling
from bladeshaft.sweep import CampbellFamilies
from bladeshaft.torsional_axial import (
    TorsionalAxialSweep,
    assemble_torsional_axial,
    torsional_axial_modes,
)
from tests.shaft.test_axial_torsion import ross_rotor

ROSS = Path(__file__).parent / "data" / "ross" / "axial_torsion.json"


def test_lateral_is_the_default_bit_for_bit():
    rotor = ross_rotor()
    a = campbell(rotor, [0.0, 250.0, 500.0])
    b = campbell(rotor, [0.0, 250.0, 500.0], motion="lateral")
    for key in ("frequency_hz", "growth_rate_1_s", "forward_fraction", "vectors"):
        assert np.array_equal(getattr(a, key), getattr(b, key))


def test_all_is_every_mode_of_ross_six_dof_model():
    ref = json.loads(ROSS.read_text())
    both = campbell(ross_rotor(), ref["speeds_rad_s"], motion="all")
    assert isinstance(both, CampbellFamilies)
    assert isinstance(both.torsional_axial, TorsionalAxialSweep)
    for k, theirs in enumerate(ref["all_eigenvalues"]):
        theirs = np.array(theirs["real"]) + 1j * np.array(theirs["imag"])
        mine = np.concatenate([
            both.lateral.growth_rate_1_s[k] + 2j * np.pi * both.lateral.frequency_hz[k],
            both.torsional_axial.growth_rate_1_s[k]
            + 2j * np.pi * both.torsional_axial.frequency_hz[k]])
        mine = mine[mine.imag > 1e-6]             # the free rigid twist is not in ROSS's set
        assert mine.size == theirs.size == 41
        distance = np.abs(mine[:, None] - theirs[None, :])
        scale = np.abs(theirs)
        assert np.all(distance.min(axis=1) <= 1e-11 * np.abs(mine))
        assert np.all(distance.min(axis=0) <= 1e-11 * scale)


def drive_train():
    truss = lumped.fan_truss(12, n_radial=3, n_chord=2, n_disk_rings=2)
    data = lumped.hub_fixed_modes(truss, 2)
    disk = BladedDisk(**{k: v for k, v in data.items()
                         if k not in ("radial_strips", "tangential_strips")})
    nd0 = lumped.hub_fixed_nd0_modes(truss, 6)
    shaft = BeamShaft(positions_m=np.linspace(0.0, 1.2, 7), outer_diameter_m=0.16,
                      inner_diameter_m=0.12, youngs_modulus_pa=211e9, shear_modulus_pa=81.2e9,
                      density_kg_m3=7810.0)
    return Rotor(shaft=shaft,
                 bearings=[Bearing(0, kxx=2e8, kyy=2e8, kzz=1e9), Bearing(4, kxx=1e8, kyy=1e8)],
                 disks=[MountedDisk(6, disk, "fan", nd0=nd0),
                        RigidDisk(0, 20.0, 30.0, 0.0, name="turbine")],
                 torsional_couplings=[TorsionalCoupling(0, 1, 2e6, name="gearbox")])


def test_torsional_axial_sweep_of_a_flexible_fan_on_a_drive_train():
    rotor = drive_train()
    speeds = np.arange(0.0, 601.0, 50.0)
    sweep = campbell(rotor, speeds, motion="torsional_axial")
    assert sweep.coordinates[-6:] == tuple(f"fan.q0_{n}" for n in range(1, 7))
    assert sweep.n_modes == 7 * 2 + 6
    for k in (0, 6, 12):                          # the tracked curves are the point solves
        lam = torsional_axial_modes(assemble_torsional_axial(rotor, speeds[k])).eigenvalues
        np.testing.assert_allclose(np.sort(sweep.frequency_hz[k]),
                                   np.sort(lam.imag) / (2 * np.pi), rtol=1e-12, atol=1e-9)
    assert np.all(np.abs(sweep.frequency_hz[:, 0]) < 1e-6)     # the free twist
    labels = sweep.curve_labels
    assert labels[0] == "shaft torsion"
    assert any(x in ("fan ND0 + shaft torsion", "shaft torsion + fan ND0") for x in labels)
    assert "shaft axial" in labels
    assert all(isinstance(x, str) for x in labels)
    np.testing.assert_allclose(sweep.shares.sum(axis=1), 1.0, rtol=1e-12)
    # no speed dependence without a flexible disk: the rigid-disk family is flat
    flat = campbell(ross_rotor(), [0.0, 300.0, 600.0], motion="torsional_axial")
    assert np.array_equal(flat.frequency_hz[0], flat.frequency_hz[-1])


def test_other_motions_refuse_what_they_cannot_do():
    rotor = ross_rotor()
    with pytest.raises(ModelError, match="motion must be one of"):
        campbell(rotor, [0.0, 100.0], motion="torsion")
    # the band is tests/test_torsional_axial_band.py's; a frequency bound is its alone
    with pytest.raises(ModelError, match="max_frequency_hz is the band of solver = 'band'"):
        campbell(rotor, [0.0, 100.0], motion="torsional_axial", max_frequency_hz=300.0)
    with pytest.raises(ModelError, match="takes coriolis and centrifugal_stiffening"):
        campbell(rotor, [0.0, 100.0], motion="all", stiffening_source="strips")
