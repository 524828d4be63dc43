"""The torsional/axial Campbell sweep, dense against band, on long shafts: one core.

Run: ``OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 python -m benchmarks.torsional_axial_band``
(about five minutes: the dense sweeps dominate). The rotor of
``benchmarks/torsional_axial_dense.py`` (a 1.5 m, 60 mm steel shaft, two bearings, a
thrust stiffness, three rigid disks) with ``N_STATIONS`` stations (order two a station),
swept over ``N_SPEEDS`` speeds: :func:`bladeshaft.torsional_axial_campbell` with
``solver="dense"`` (every mode) and ``solver="band"`` (the ``N_MODES`` lowest, sparse), in
the same run; prints each time, the ratio and the band's largest difference from the dense
sweep (relative to ``|lambda|``). The dense sweep of the largest shaft is timed on
``DENSE_SPEEDS_LARGE`` speed only (a dense solve of order 2000 takes minutes; one speed has
no tracking, so its "per speed" is a lower bound of a sweep's); the ratio is then per
speed, and the band is compared with the dense solve at that speed.
"""

import time

import numpy as np

from benchmarks.torsional_axial_dense import rotor
from bladeshaft.solve import single_threaded_blas
from bladeshaft.torsional_axial import torsional_axial_campbell

SIZES = (300, 1000)
N_SPEEDS = 21
N_MODES = 12
DENSE_SPEEDS_LARGE = 1


def _worst(dense, band) -> float:
    """Largest ``|lambda_band - lambda_dense| / |lambda|`` over the band's points."""
    lam_d = 2j * np.pi * dense.frequency_hz + dense.growth_rate_1_s
    lam_b = 2j * np.pi * band.frequency_hz + band.growth_rate_1_s
    k = dense.speed_rad_s.size
    worst = 0.0
    for i in range(k):
        for value in lam_b[i][np.isfinite(lam_b[i])]:
            worst = max(worst, float(np.min(np.abs(lam_d[i] - value)) / max(abs(value), 1.0)))
    return worst


def main() -> None:
    speeds = np.linspace(0.0, 1000.0, N_SPEEDS)
    with single_threaded_blas():
        for n in SIZES:
            r = rotor(n)
            t = time.perf_counter()
            band = torsional_axial_campbell(r, speeds, solver="band", n_modes=N_MODES)
            t_band = time.perf_counter() - t
            dense_speeds = speeds if n <= 300 else speeds[:DENSE_SPEEDS_LARGE]
            t = time.perf_counter()
            dense = torsional_axial_campbell(r, dense_speeds)
            t_dense = time.perf_counter() - t
            per_dense = t_dense / dense_speeds.size
            per_band = t_band / speeds.size
            sub = band if n <= 300 else _first(band, dense_speeds.size)
            print(f"{n} stations (order {2 * n}): band {N_MODES} modes x {speeds.size} "
                  f"speeds {t_band:.2f} s ({1e3 * per_band:.0f} ms a speed); dense "
                  f"{dense_speeds.size} speeds {t_dense:.1f} s ({per_dense:.2f} s a speed); "
                  f"{per_dense / per_band:.0f} times faster a speed; band within "
                  f"{_worst(dense, sub):.1e} of the dense; counted: "
                  f"{sorted(set(band.count_method))}")


def _first(sweep, k):
    """The sweep's first ``k`` speeds (for the comparison with a shorter dense sweep)."""
    from dataclasses import replace

    return replace(sweep, speed_rad_s=sweep.speed_rad_s[:k],
                   frequency_hz=sweep.frequency_hz[:k],
                   growth_rate_1_s=sweep.growth_rate_1_s[:k])


if __name__ == "__main__":
    main()
