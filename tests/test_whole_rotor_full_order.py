"""Two flexible lumped bladed disks on a beam shaft: the reduced model is exact.

Reference: ``reference/full_order.py`` (:func:`whole_rotor_full_order`), the full-order
linearized equations of the whole lumped rotor in the rotating frame: every DOF of every
point of both trusses (built point by point from the exact derivatives of the kinematics,
independently of :mod:`bladeshaft.integrals`), on the shaft's station coordinates rotated
with the disks (``q = R(Omega t) x``: the shaft, its rigid disk and the isotropic damped
bearings in rotating coordinates). The reduced model (stations + all ND = 1 pairs of both
disks) is solved in the fixed frame; on an isotropic support each of its modes is a pure
whirl and appears in the rotating frame at ``lambda -/+ i Omega`` (forward / backward).
Those must be eigenvalues of the full-order system, to round-off. The two disks have 3 and
5 blades: each one's other nodal diameters stay in the full-order spectrum, uncoupled.

The full-order matrices are scaled to a unit mass diagonal before their eigen solve (an
exact congruence, ``D M D``, ``D G D``, ``D K D``): with damped bearings the unscaled
companion pencil loses a further digit to round-off (1e-10 instead of 2e-11).

Measured (this machine): largest distance to the full-order spectrum 1.8e-11 of its
largest eigenvalue (3.7e-13 at rest), at 0, 35 and 120 rad/s, with and without prestress
(geometric stiffness); with a disk truncated (the control) 1e-3.
"""

import numpy as np
import pytest

from bladeshaft import truss as lumped
from bladeshaft.assembly import assemble
from bladeshaft.model import BladedDisk, MountedDisk, Rotor
from bladeshaft.shaft import BeamShaft, Bearing, RigidDisk, ShaftSystem
from bladeshaft.solve import natural_modes
from tests.disks import tiny_truss
from tests.reference.full_order import rotating_eigenvalues, whole_rotor_full_order

STEEL = dict(youngs_modulus_pa=2.0e9, shear_modulus_pa=0.8e9, density_kg_m3=2000.0)
BEARINGS = [Bearing(0, kxx=4e5, kyy=4e5, cxx=60.0, cyy=60.0),
            Bearing(3, kxx=3e5, kyy=3e5, cxx=40.0, cyy=40.0)]
STAGES = ((1, (3, 2)), (3, (5, 3)))  # (station, (n_blades, n_free points per sector))


def _disk(truss, geometric):
    data = lumped.hub_fixed_modes(truss, 3 * int(np.sum(~truss.clamped)) // truss.n_blades,
                                  geometric_stiffness=geometric)
    return BladedDisk(**{k: v for k, v in data.items()
                         if k not in ("radial_strips", "tangential_strips")})


@pytest.fixture(scope="module")
def shaft():
    return BeamShaft([0.0, 0.25, 0.5, 0.8], 0.05, 0.01, **STEEL)


def _full_order_eigenvalues(*args):
    m, g, k = whole_rotor_full_order(*args)
    d = 1.0 / np.sqrt(np.diag(m))
    return rotating_eigenvalues(*(d[:, None] * a * d[None, :] for a in (m, g, k)))


def _max_mismatch(reduced_rot, full):
    scale = np.max(np.abs(full))
    return max(np.min(np.abs(full - lam)) / scale for lam in reduced_rot)


@pytest.mark.parametrize("geometric", [False, True], ids=["no prestress", "geometric"])
def test_two_disks_reduced_equals_full_order_rotating_frame(shaft, geometric):
    trusses = [(station, tiny_truss(n_blades, n_free)) for station, (n_blades, n_free)
               in STAGES]
    disks = [MountedDisk(station, _disk(t, geometric)) for station, t in trusses]
    rigid = RigidDisk(2, 1.5, 0.02, 0.012)
    rotor = Rotor(shaft=shaft, bearings=BEARINGS, disks=[*disks, rigid])
    assert [d.disk.n_modes for d in disks] == [6, 9]  # every ND = 1 pair of each truss
    system = ShaftSystem(shaft, BEARINGS, [rigid])
    _, c_b, k_s = system.at(0.0)  # no gyroscopic term at rest: c_b is the bearings' damping
    k_sigmas = ([lumped.geometric_stiffness_matrix(t) for _, t in trusses] if geometric
                else None)
    for omega in (0.0, 35.0, 120.0):
        full = _full_order_eigenvalues(trusses, omega, system.mass, system.gyroscopic, k_s,
                                       c_b, k_sigmas)
        sol = natural_modes(assemble(rotor, omega))
        fw = sol.forward_fraction
        if omega > 0:  # isotropic: every mode a pure whirl
            assert np.all(np.minimum(fw, 1 - fw) < 1e-9)
        lam = np.where(fw > 0.5, sol.eigenvalues - 1j * omega, sol.eigenvalues + 1j * omega)
        reduced = np.r_[lam, lam.conj()]
        assert reduced.size == 2 * (16 + 2 * (6 + 9))
        err = _max_mismatch(reduced, full)
        assert err < 1e-10, (omega, err)


def test_truncated_disk_is_not_exact(shaft):
    """Control: dropping pairs of one disk loses exactness, so the test above can fail."""
    trusses = [(station, tiny_truss(n_blades, n_free)) for station, (n_blades, n_free)
               in STAGES]
    disks = [MountedDisk(s, _disk(t, False)) for s, t in trusses]
    disks[1] = MountedDisk(disks[1].station, disks[1].disk.truncated(4))
    rotor = Rotor(shaft=shaft, bearings=BEARINGS, disks=disks)
    system = ShaftSystem(shaft, BEARINGS)
    _, c_b, k_s = system.at(0.0)
    omega = 120.0
    full = _full_order_eigenvalues(trusses, omega, system.mass, system.gyroscopic, k_s, c_b)
    sol = natural_modes(assemble(rotor, omega))
    lam = np.where(sol.forward_fraction > 0.5, sol.eigenvalues - 1j * omega,
                   sol.eigenvalues + 1j * omega)
    assert _max_mismatch(np.r_[lam, lam.conj()], full) > 1e-5
