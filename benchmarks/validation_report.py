"""Print the measured agreement of every validation-ladder check (docs/theory.md).

Run from the repository root: ``python -m benchmarks.validation_report``. The tests
assert these figures with tolerances; this prints the numbers themselves.
"""


import numpy as np
from tests.disks import beam_rotor_disk, tiny_truss
from tests.reference.beam import rotating_beam_spectral
from tests.reference.full_order import full_order_matrices, rotating_eigenvalues
from tests.test_full_order import (
    _disk,
    _max_mismatch,
    _reduced_in_rotating_frame,
    general_isotropic_shaft,
)
from tests.test_limits import _expected_fixed
from tests.test_rigid_rotor import EI, LENGTH, closed_form, rigid_ring
from tests.test_rotating_beam import PUBLISHED_HUB0, _rotating_frequencies

from bladeshaft import truss as lumped
from bladeshaft.assembly import assemble
from bladeshaft.model import Rotor, Shaft, cantilever_stiffness
from bladeshaft.solve import natural_modes


def ladder1():
    worst = 0.0
    for omega in (150.0, 400.0, 1500.0):
        sol = natural_modes(assemble(Rotor(rigid_ring(), Shaft.cantilever(EI, LENGTH)), omega))
        fw, bw = closed_form(omega)
        f = 2 * np.pi * sol.frequency_hz
        for mask, ref in ((sol.whirl == "forward", fw), (sol.whirl == "backward", bw)):
            worst = max(worst, np.max(np.abs(np.sort(f[mask]) - ref) / ref))
    print(f"1. rigid overhung rotor vs closed-form quartic: max rel. error {worst:.1e}")


def ladder2():
    disk = beam_rotor_disk(n_blades=4, n_elements=30, n_modes=4, hub_radius=0.3, z_offset=0.2,
                           hub_mass=2.0)
    exp = _expected_fixed(disk, 7.0)
    print("2. stiff-shaft limit, max rel. distance to omega_r +/- Omega:")
    for s in (1e5, 1e6, 1e7, 1e8):
        sol = natural_modes(assemble(Rotor(disk, Shaft.cantilever(s, 1.0)), 7.0))
        w = np.sort(2 * np.pi * sol.frequency_hz)[: exp.size]
        print(f"   EI = {s:.0e}: {np.max(np.abs(w - exp) / exp):.2e}")
    fixed = natural_modes(assemble(Rotor(disk, Shaft.rigid()), 7.0))
    err = np.max(np.abs(2 * np.pi * fixed.frequency_hz - exp) / exp)
    print(f"   rigid shaft, fixed frame vs rotating +/- Omega: {err:.1e}")


def ladder3():
    print("3. reduced (all ND=1 pairs) vs full-order rotating-frame solve, max rel. error:")
    for n_blades, n_free in ((3, 2), (5, 3)):
        truss = tiny_truss(n_blades, n_free)
        for name, k in (("cantilever", cantilever_stiffness(2.0e4, 0.6)),
                        ("general isotropic", general_isotropic_shaft())):
            for geometric in (False, True):
                disk = _disk(truss, 3 * n_free, geometric)
                ks = lumped.geometric_stiffness_matrix(truss) if geometric else None
                worst = 0.0
                for omega in (0.0, 35.0, 120.0):
                    full = rotating_eigenvalues(*full_order_matrices(truss, omega, k, ks))
                    red = _reduced_in_rotating_frame(Rotor(disk, Shaft.matrix(k)), omega)
                    worst = max(worst, _max_mismatch(red, full))
                print(f"   N={n_blades}, {3 * n_free} pairs, {name:17s} shaft, "
                      f"{'geometric' if geometric else 'no prestress':12s}: {worst:.1e}")


def ladder4():
    print("4. rotating cantilever, strip method (60 lumped elements, 6 modes):")
    disk0 = beam_rotor_disk(hub_radius=0.0)
    disk1 = beam_rotor_disk(hub_radius=1.0)
    print("   lambda | hub 0: mode1 (table)  err   mode2 (table)  err | hub L: mode1 (ref) err")
    for lam, (t1, t2) in PUBLISHED_HUB0.items():
        w0 = _rotating_frequencies(disk0, lam)
        w1 = _rotating_frequencies(disk1, lam)
        r1 = rotating_beam_spectral(lam, 1.0, 1)[0]
        print(f"   {lam:6g} | {w0[0]:8.4f} ({t1:7.4f}) {abs(w0[0] / t1 - 1):.1e} "
              f"{w0[1]:8.4f} ({t2:7.4f}) {abs(w0[1] / t2 - 1):.1e} | "
              f"{w1[0]:8.4f} ({r1:8.4f}) {abs(w1[0] / r1 - 1):.1e}")


if __name__ == "__main__":
    ladder1()
    ladder2()
    ladder3()
    ladder4()
