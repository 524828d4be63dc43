"""Rotating (disk modal) damping: frame change and the classic supercritical instability.

References: (1) the rotating-frame equations with the damping acting there, built here from
the disk integrals, whose eigenvalues must be the fixed-frame ones shifted by -/+ i Omega
for forward / backward modes (isotropic shaft); (2) the energy argument for internal
damping (Kimball, Newkirk; e.g. Genta, Dynamics of Rotating Systems, 2005, sec. 6.2): on
an isotropic rotor with only rotating damping a forward-whirl mode grows when it whirls
slower than the spin (omega < Omega) and decays when faster; backward modes always decay.
"""

from pathlib import Path

import numpy as np
import pytest
import scipy.linalg as sla

from bladeshaft import BladedDisk, Rotor, Shaft, assemble, load_disk_npz, natural_modes

FAN = Path(__file__).parents[1] / "examples" / "lumped_fan" / "disk.npz"


@pytest.fixture(scope="module")
def damped_rotor():
    d = load_disk_npz(FAN)
    disk = BladedDisk(d.n_blades, d.nodes, d.mass, d.frequency_hz[:2], d.modes[:2],
                      geometric_stiffness=d.geometric_stiffness[:4, :4], damping_ratio=0.02)
    return Rotor(disk, Shaft.cantilever(1e5, 0.889))


@pytest.mark.parametrize("omega", [100.0, 300.0, 1200.0])
def test_rotating_damping_transforms_as_the_theory_note_says(damped_rotor, omega):
    ints = damped_rotor.disk.integrals
    m = ints.mass
    c = 2 * omega * ints.gyroscopic + ints.rotating_damping
    k = ints.elastic + omega**2 * (ints.softening + ints.geometric)
    k = k.copy()
    k[:4, :4] += damped_rotor.shaft.stiffness  # isotropic: the same in both frames
    n = m.shape[0]
    a = np.block([[np.zeros((n, n)), np.eye(n)], [-k, -c]])
    b = np.block([[np.eye(n), np.zeros((n, n))], [np.zeros((n, n)), m]])
    rotating = sla.eig(a, b, right=False)
    sol = natural_modes(assemble(damped_rotor, omega))
    assert sol.eigenvalues.real.min() < -1.0  # the damping is really there
    shifted = np.where(sol.forward_fraction > 0.5, sol.eigenvalues - 1j * omega,
                       sol.eigenvalues + 1j * omega)
    for lam in shifted:
        assert np.min(np.abs(rotating - lam)) < 1e-8 * np.abs(rotating).max()


@pytest.mark.parametrize("omega", [100.0, 300.0, 600.0, 1200.0])
def test_internal_damping_destabilizes_supercritical_forward_whirl(damped_rotor, omega):
    sol = natural_modes(assemble(damped_rotor, omega))
    w = 2 * np.pi * sol.frequency_hz
    forward = sol.forward_fraction > 0.5
    clear = np.abs(w - omega) > 0.01 * omega
    assert np.all(sol.growth_rate_1_s[~forward] < 0)
    np.testing.assert_array_equal(np.sign(sol.growth_rate_1_s[forward & clear]),
                                  np.sign(omega - w[forward & clear]))
    assert np.any(sol.unstable)  # at these speeds the shaft's forward mode is supercritical
