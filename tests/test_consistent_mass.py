"""The consistent (sparse) mass operator: every mass sum becomes its bilinear form."""

from pathlib import Path

import numpy as np
import scipy.sparse as sp

from bladeshaft import BladedDisk, Rotor, Shaft, assemble, load_disk_npz, natural_modes
from tests.disks import beam_rotor_disk

FAN = Path(__file__).parents[1] / "examples" / "lumped_fan" / "disk.npz"


def _with_mass_matrix(disk, mass_matrix):
    return BladedDisk(disk.n_blades, disk.nodes, disk.mass, disk.frequency_hz, disk.modes,
                      geometric_stiffness=disk.geometric_stiffness,
                      radial_strips=disk.radial_strips,
                      tangential_strips=disk.tangential_strips, mass_matrix=mass_matrix)


def test_diagonal_mass_matrix_reproduces_the_lumped_model():
    lumped = load_disk_npz(FAN)
    diag = _with_mass_matrix(lumped, sp.diags_array(lumped.mass, format="csr"))
    a, b = lumped.integrals, diag.integrals
    for name in ("mass", "gyroscopic", "softening", "geometric", "strips"):
        x, y = getattr(a, name), getattr(b, name)
        np.testing.assert_allclose(y, x, rtol=0, atol=1e-12 * np.abs(x).max(), err_msg=name)


def _bar_consistent_mass(disk, rho_a, n_elements):
    """Linear-element consistent mass rho A h / 6 [[2, 1], [1, 2]] along every blade."""
    h = 1.0 / n_elements
    rows, cols, vals = [], [], []
    for strip in disk.radial_strips:
        for a, b in zip(strip[:-1], strip[1:], strict=True):
            rows += [a, a, b, b]
            cols += [a, b, a, b]
            vals += list(rho_a * h / 6 * np.array([2.0, 1.0, 1.0, 2.0]))
    n = disk.n_points
    return sp.csr_array((vals, (rows, cols)), shape=(n, n))


def test_consistent_and_lumped_masses_agree_on_a_fine_model():
    """Both discretize the same beam mass: their coupled frequencies differ as h^2."""
    diffs = []
    sizes = (10, 20, 40, 80)
    for n in sizes:
        lumped = beam_rotor_disk(n_blades=3, n_elements=n, n_modes=3, hub_radius=0.5,
                                 z_offset=0.2)
        consistent = _with_mass_matrix(lumped, _bar_consistent_mass(lumped, 1.0, n))
        shaft = Shaft.cantilever(200.0, 1.0)
        f = [natural_modes(assemble(Rotor(d, shaft), 6.0)).frequency_hz
             for d in (lumped, consistent)]
        diffs.append(np.max(np.abs(f[1] / f[0] - 1)))
    slope = np.polyfit(np.log(1.0 / np.array(sizes)), np.log(diffs), 1)[0]
    assert diffs[-1] < 1e-3 and 1.8 < slope < 2.2, (diffs, slope)
