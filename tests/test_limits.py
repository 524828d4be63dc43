"""Validation ladder 2: the stiff-shaft limit, and the fixed/rotating frame relation.

Reference: the hub-fixed rotating frequencies ``omega_r`` of the flexible disk, from the
rotating-frame equations on a rigid shaft (no frame transformation involved). Seen from
the fixed frame they must appear at ``omega_r + Omega`` (forward) and
``|omega_r - Omega|`` (backward) exactly on a rigid shaft, and be approached as
``1 / k`` by the coupled rotor as the shaft stiffness ``k`` grows.
"""

import numpy as np
import pytest

from bladeshaft.assembly import assemble
from bladeshaft.model import Rotor, Shaft
from bladeshaft.solve import natural_modes
from tests.disks import beam_rotor_disk

OMEGA = 7.0  # nondimensional beam units: rad/s with EI = rho A = L = 1


@pytest.fixture(scope="module")
def disk():
    # hub ring mass and an axial offset so that the flap modes couple with hub tilt
    return beam_rotor_disk(n_blades=4, n_elements=30, n_modes=4, hub_radius=0.3,
                           z_offset=0.2, hub_mass=2.0)


def _expected_fixed(disk, omega):
    rot = natural_modes(assemble(Rotor(disk, Shaft.rigid()), omega, frame="rotating"))
    w_r = 2 * np.pi * rot.frequency_hz[::2]  # pairs: each rotating frequency twice
    return np.sort(np.r_[w_r + omega, np.abs(w_r - omega)])


def test_rigid_shaft_fixed_frame_is_rotating_plus_minus_speed(disk):
    fixed = natural_modes(assemble(Rotor(disk, Shaft.rigid()), OMEGA))
    np.testing.assert_allclose(2 * np.pi * fixed.frequency_hz, _expected_fixed(disk, OMEGA),
                               rtol=1e-11)
    # forward whirl is the + branch
    w = 2 * np.pi * fixed.frequency_hz
    rot = natural_modes(assemble(Rotor(disk, Shaft.rigid()), OMEGA, frame="rotating"))
    w_r = 2 * np.pi * rot.frequency_hz[::2]
    for wf in w[fixed.whirl == "forward"]:
        assert np.min(np.abs(wf - OMEGA - w_r)) < 1e-9 * wf


def test_stiff_shaft_limit_converges_like_one_over_stiffness(disk):
    expected = _expected_fixed(disk, OMEGA)
    n = expected.size
    errors = []
    scales = np.array([1e5, 1e6, 1e7, 1e8])  # shaft modes above the disk modes
    for s in scales:
        sol = natural_modes(assemble(Rotor(disk, Shaft.cantilever(s, 1.0)), OMEGA))
        w = np.sort(2 * np.pi * sol.frequency_hz)
        # the four shaft modes go to infinity; the disk modes are the n lowest
        errors.append(np.max(np.abs(w[:n] - expected) / expected))
    errors = np.array(errors)
    assert errors[-1] < 2e-6
    slope = np.polyfit(np.log(scales), np.log(errors), 1)[0]
    assert -1.15 < slope < -0.85, (errors, slope)
