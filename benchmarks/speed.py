"""Timings of the coupled reduced model on the shipped 24-blade lumped fan.

Run: ``python -m benchmarks.speed``. Prints, per number of disk mode pairs b, the order
of the coupled system, the time of one solve (assembly + eigenproblem + whirl) and of a
61-speed tracked Campbell sweep, best of 5 repeats in the same run.
"""

import time
from pathlib import Path

import numpy as np

from benchmarks.timing import best
from bladeshaft import Rotor, Shaft, campbell, load_disk_npz
from bladeshaft.assembly import assemble
from bladeshaft.solve import natural_modes, single_threaded_blas

FAN = Path(__file__).resolve().parents[1] / "examples" / "lumped_fan" / "disk.npz"




def main():
    t = time.perf_counter()
    full = load_disk_npz(FAN)
    _ = full.integrals  # computed once per disk
    print(f"load + integrals of the {full.n_points}-point disk: "
          f"{time.perf_counter() - t:.3f} s (once per disk)")
    speeds = np.linspace(0, 600, 61)
    print(" b  order  one solve [ms]  61-speed Campbell [ms]")
    for b in range(0, full.n_modes + 1):
        rotor = Rotor(full.truncated(b), Shaft.cantilever(5.6e6, 0.889))
        _ = rotor.disk.integrals

        def one(rotor=rotor):
            with single_threaded_blas():
                natural_modes(assemble(rotor, 400.0))

        t_one = best(one)
        t_sweep = best(lambda rotor=rotor: campbell(rotor, speeds), repeats=3)
        print(f"{b:2d}  {rotor.n_dof:5d}  {1e3 * t_one:14.2f}  {1e3 * t_sweep:22.1f}")


if __name__ == "__main__":
    main()
