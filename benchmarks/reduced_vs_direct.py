"""Reduced coupled model vs the direct full-order FE solve: error table against b.

Run from the repository root: ``python -m benchmarks.reduced_vs_direct``. Uses the 3-blade
FE rotor of ``tests/fe/test_reduced_vs_direct.py`` (rotating frame, isotropic cantilever
shaft, 300 rad/s, prestress included) and prints the largest relative error of the six
lowest coupled frequencies for b = 1, 2, 4, 6, 8, 16, 32 and all pairs, with the
consistent and the lumped mass, and the solve times; then the time per speed of each
(:func:`per_speed_times`: the direct eigensolve alone, the FE matrices assembled
beforehand, against one reduced solve at b = 6 and with every pair).
"""

import time

import numpy as np
from tests.fe.test_reduced_vs_direct import (
    K_SHAFT,
    SPEED,
    model,
    reduced_rotating,
    small_rotor_params,
)
from tests.reference.fe_direct import (
    annulus_vector_matrix,
    direct_rotating_eigen,
    every_nd1_pair_disk,
)

from benchmarks.timing import best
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
    print_per_speed(per_speed_times())




def per_speed_times() -> dict:
    """Seconds per speed: the direct full-order solve and the reduced solves (b = 6, all)."""
    disk, sector, annulus, k_sigma = every_nd1_pair_disk(small_rotor_params())
    k_full = annulus_vector_matrix(sector, annulus, sector.stiffness)
    t_direct = best(lambda: direct_rotating_eigen(sector, annulus, k_full, K_SHAFT, SPEED, 14,
                                                  k_sigma_sector=k_sigma), repeats=2)
    b6 = disk.truncated(6)
    _ = b6.integrals, disk.integrals
    return {"direct": t_direct, "dofs": k_full.shape[0] + 4,
            "reduced_b6": best(lambda: reduced_rotating(b6)),
            "reduced_all": best(lambda: reduced_rotating(disk)), "n_pairs": disk.n_modes}


def print_per_speed(times: dict) -> None:
    print(f"time per speed: direct full-order ({times['dofs']} DOFs) {times['direct']:.3f} s, "
          f"reduced b = 6 {1e3 * times['reduced_b6']:.2f} ms "
          f"({times['direct'] / times['reduced_b6']:.0f}x faster), reduced with all "
          f"{times['n_pairs']} pairs {1e3 * times['reduced_all']:.1f} ms")


if __name__ == "__main__":
    main()
