"""The one timing helper of the benchmarks: best wall time of a few calls."""

import time


def best(fn, repeats: int = 5) -> float:
    """Smallest wall time [s] of ``repeats`` calls of ``fn()`` (the least disturbed one)."""
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)
