"""Reduced coupled model vs the direct full-order FE solve: error table against b.

Run from the repository root: ``python -m benchmarks.reduced_vs_direct``. Uses the 3-blade
FE rotor of ``tests/fe/test_reduced_vs_direct.py`` (rotating frame, isotropic cantilever
shaft, 300 rad/s, prestress included) and prints the largest relative error of the six
lowest coupled frequencies for b = 1, 2, 4, 6, 8, 16, 32 and all pairs, with the
consistent and the lumped mass, and the solve times.
"""

import time

import numpy as np
from tests.test_reduced_vs_direct import model, reduced_rotating

from bladeshaft import BladedDisk


def main():
    t = time.perf_counter()
    disk, direct = model.__wrapped__()
    t_direct = time.perf_counter() - t
    lumped = BladedDisk(disk.n_blades, disk.nodes, disk.mass, disk.frequency_hz, disk.modes,
                        geometric_stiffness=disk.geometric_stiffness)
    print(f"direct full-order rotating-frame solve (and model build): {t_direct:.1f} s; "
          f"ND = 1 frequencies [Hz]: {np.round(direct / (2 * np.pi), 4).tolist()}")
    print("   b   consistent mass   lumped mass   reduced solve [s]")
    for b in (1, 2, 4, 6, 8, 16, 32, disk.n_modes):
        row = []
        for d in (disk, lumped):
            t = time.perf_counter()
            err = np.max(np.abs(reduced_rotating(d.truncated(b)) / direct - 1))
            row.append((err, time.perf_counter() - t))
        print(f"{b:4d}   {row[0][0]:15.2e}   {row[1][0]:11.2e}   {row[0][1]:.3f}")


if __name__ == "__main__":
    main()
