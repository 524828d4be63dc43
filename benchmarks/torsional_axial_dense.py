"""The dense torsional/axial Campbell sweep on a long shaft: what it costs, one core.

Run: ``OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 python -m benchmarks.torsional_axial_dense``
(about half a minute). A steel beam shaft of ``N_STATIONS`` stations (1.5 m, 60 mm), two
bearings with a thrust stiffness, three rigid disks; the axial/torsional order is two per
station (``w, theta_z``). Prints the order, the time of one assembly, of one dense solve
and of :func:`bladeshaft.torsional_axial_campbell` over ``N_SPEEDS`` speeds (tracking
included): the default, every mode solved densely. The band path (``solver = "band"``)
against it: ``benchmarks/torsional_axial_band.py``.
"""

import time

import numpy as np

from bladeshaft import BeamShaft, Bearing, RigidDisk, Rotor
from bladeshaft.solve import single_threaded_blas
from bladeshaft.torsional_axial import (
    assemble_torsional_axial,
    torsional_axial_campbell,
    torsional_axial_modes,
)

N_STATIONS = 300
N_SPEEDS = 21


def rotor(n_stations: int = N_STATIONS) -> Rotor:
    shaft = BeamShaft(np.linspace(0.0, 1.5, n_stations), 0.06, 0.0, 211e9, 81.2e9, 7810.0)
    last = n_stations - 1
    return Rotor(shaft=shaft,
                 bearings=[Bearing(0, kxx=1e8, kyy=1e8, kzz=5e8, czz=2e3),
                           Bearing(last, kxx=1e8, kyy=1e8)],
                 disks=[RigidDisk(k, 20.0, 0.3, 0.15)
                        for k in (last // 4, last // 2, 3 * last // 4)])


def timed(f, repeat: int = 3) -> tuple[float, object]:
    best, out = np.inf, None
    for _ in range(repeat):
        t = time.perf_counter()
        out = f()
        best = min(best, time.perf_counter() - t)
    return best, out


def main() -> None:
    r = rotor()
    speeds = np.linspace(0.0, 1000.0, N_SPEEDS)
    with single_threaded_blas():
        t_assemble, mat = timed(lambda: assemble_torsional_axial(r, 500.0))
        t_solve, _ = timed(lambda: torsional_axial_modes(mat))
        t_sweep, sweep = timed(lambda: torsional_axial_campbell(r, speeds), repeat=1)
    print(f"{N_STATIONS} stations: torsional/axial order {mat.mass.shape[0]}")
    print(f"one assembly {1e3 * t_assemble:.1f} ms, one dense solve {1e3 * t_solve:.1f} ms")
    print(f"torsional_axial_campbell, {N_SPEEDS} speeds: {t_sweep:.2f} s "
          f"({1e3 * t_sweep / N_SPEEDS:.0f} ms a speed, tracking included; "
          f"{sweep.frequency_hz.shape[1]} modes a speed)")


if __name__ == "__main__":
    main()
