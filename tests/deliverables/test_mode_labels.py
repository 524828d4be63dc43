"""Mode labels from the energy split, against a direct computation on cases whose answer
is known: a very stiff shaft (the low modes are disk modes, their energy in the pairs), a
rigid disk (every mode a shaft mode), a rigid shaft (only disk coordinates)."""

import numpy as np
import pytest

from bladeshaft import Rotor, Shaft, assemble, campbell, natural_modes
from bladeshaft.character import MIXED_RATIO
from tests.disks import beam_rotor_disk

SPEED = 120.0


@pytest.fixture(scope="module")
def disk():
    return beam_rotor_disk(n_blades=4, n_elements=12, n_modes=3, hub_radius=0.2, z_offset=0.1,
                           hub_mass=1.0, length=0.5, ei=2e3, rho_a=2.0)


def direct_shares(rotor, speed):
    """Restricted kinetic energies x_g^H M_gg x_g of every mode, written out by hand."""
    m = assemble(rotor, speed)
    modes = natural_modes(m)
    x, mm = modes.vectors, m.mass
    names = modes.coordinates
    groups = {"shaft translation": [0, 1], "shaft tilt": [2, 3]} if names[0] == "u" else {}
    first = 4 if names[0] == "u" else 0
    for n in range((len(names) - first) // 2):
        groups[f"disk {n + 1}"] = [first + 2 * n, first + 2 * n + 1]
    e = {g: np.array([np.real(x[i, j].conj() @ mm[np.ix_(i, i)] @ x[i, j])
                      for j in range(x.shape[1])]) for g, i in groups.items()}
    total = sum(e.values())
    return {g: v / total for g, v in e.items()}, modes


def test_stiff_shaft_low_modes_are_disk_modes(disk):
    rotor = Rotor(disk, Shaft.cantilever(2e12, 0.889))  # EI 1e8 times the example's
    sweep = campbell(rotor, [0.0, SPEED])
    shares, modes = direct_shares(rotor, SPEED)
    order = np.argsort(sweep.frequency_hz[1])
    np.testing.assert_allclose(sweep.frequency_hz[1][order],
                               modes.eigenvalues.imag / (2 * np.pi), rtol=1e-9)
    split = sweep.energy_split
    # the shaft is 1e8 times stiffer than the example's, so the eigenvector of a disk mode
    # is only as accurate as eps (omega_shaft / omega_disk)^2 ~ 1e-7: the two solves (a
    # batch of two speeds, and one speed alone) agree on the shares to that, not to 1e-9
    for g, name in enumerate(split.groups):
        np.testing.assert_allclose(split.share[1][order, g], shares[name], atol=1e-6)
    # the 2b = 6 lowest modes: pair n alone, forward and backward; shaft share ~0
    low = order[:6]
    assert np.all(sweep.shaft_share[1][low] < 1e-3)
    got = sorted(sweep.label[1][low])
    assert got == sorted(f"disk {n} {w}" for n in (1, 2, 3) for w in ("FW", "BW"))
    # and the whirl part of the label is the sweep's whirl
    for j in range(sweep.n_modes):
        assert sweep.label[1, j].endswith("FW" if sweep.whirl[1, j] == "forward" else "BW")


def test_rigid_disk_modes_are_all_shaft_modes(disk):
    rotor = Rotor(disk.truncated(0), Shaft.cantilever(2e4, 0.889))
    sweep = campbell(rotor, [0.0, SPEED])
    shares, _ = direct_shares(rotor, SPEED)
    np.testing.assert_allclose(sweep.shaft_share, 1.0, rtol=1e-12)
    assert all(str(label).startswith("shaft ") for label in sweep.label.ravel())
    # translation or tilt: the larger restricted energy names it
    order = np.argsort(sweep.frequency_hz[1])
    for j, mode in enumerate(order):
        kind = ("translation" if shares["shaft translation"][j] >= shares["shaft tilt"][j]
                else "tilt")
        assert sweep.label[1, mode].startswith(f"shaft {kind} ")


def test_rigid_shaft_modes_are_disk_modes(disk):
    sweep = campbell(Rotor(disk, Shaft.rigid()), [0.0, SPEED])
    np.testing.assert_array_equal(sweep.shaft_share, 0.0)
    assert all(str(label).startswith("disk ") for label in sweep.label.ravel())


def test_a_mixed_mode_names_both_groups(disk):
    # the example's shaft: some modes share their energy between shaft and a pair
    rotor = Rotor(disk, Shaft.cantilever(2e4, 0.889))
    sweep = campbell(rotor, [0.0, SPEED])
    shares, modes = direct_shares(rotor, SPEED)
    order = np.argsort(sweep.frequency_hz[1])
    for j, mode in enumerate(order):
        shaft = shares["shaft translation"][j] + shares["shaft tilt"][j]
        pairs = sorted((shares[g][j] for g in shares if g.startswith("disk")), reverse=True)
        ranked = sorted([shaft, *pairs], reverse=True)
        mixed = ranked[1] >= MIXED_RATIO * ranked[0]
        assert (" + " in sweep.label[1, mode]) == mixed
