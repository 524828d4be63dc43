"""Mode tracking: curves against the sweep's resolution, old tracker against new.

Run: ``python -m benchmarks.tracking``. Two rotors over 0-600 rad/s:

- *veering*: the 8-sector lumped truss disk (``lumped.tiny_truss(8, 5)``, spring
  stiffness 2e6 N/m, all 15 ND = 1 pairs, geometric stiffness) on a cantilever tip
  stiffness (EI 1e5 N m^2, 0.6 m) with the ``v, phi_x`` block 1.5 times stiffer: 34
  coupled modes, stable, dozens of veerings;
- *fan*: the shipped lumped fan, 3 pairs, on the paper's isotropic cantilever: exact
  crossings of forward and backward curves.

For 41, 101, 401 speeds it prints the number of tracked points (speed x curve) whose
eigenvalue differs from the 4001-speed sweep's at the same speed, for today's tracker
(``tests.reference.neighbour_tracker``) and the new one (``bladeshaft.tracking.track``), the
refinement points the new one inserted, and the times in the same run: tracking alone
(old: from the solved points; new: from the solved points plus its own refinement
solves), and the whole sweep (the solves of the requested points included), as new/old
ratios (best of 3). Then the veering of modes 7 and 8 near 414 rad/s in detail.
"""

import time

import numpy as np
from tests.reference.neighbour_tracker import track_neighbours as old_track
from tests.tracking_models import MemoSolver, differing, fan_rotor, veering_rotor

from bladeshaft.solve import forward_fraction
from bladeshaft.tracking import track

FINE = np.linspace(0.0, 600.0, 4001)
COARSE = (41, 101, 401)


def best(fn, repeats=3):
    out, times = None, []
    for _ in range(repeats):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return out, min(times)


def old_curves(sols, mass):
    perms, _ = old_track(sols, mass)
    return np.array([s.eigenvalues[p] for s, p in zip(sols, perms, strict=True)])


def new_run(memo, speeds):
    """The new tracker with the requested points solved already, refinements not."""
    fresh = MemoSolver(memo.rotor, speed_rad_s=memo.speed, **memo.options)
    fresh.cache = {float(s): memo.cache[float(s)] for s in speeds}
    return track(fresh, speeds)


def table(name, rotor):
    memo = MemoSolver(rotor)
    t = time.perf_counter()
    memo.solutions(FINE)
    solve_one = (time.perf_counter() - t) / FINE.size
    ref_old = old_curves(memo.solutions(FINE), memo.mass)
    ref_new = new_run(memo, FINE)
    n = ref_new.n_modes
    print(f"\n{name}: {n} modes, one solve {1e3 * solve_one:.2f} ms")
    print(" speeds  points  differing vs 4001  inserted  smallest   track [ms]      "
          "new/old  new/old")
    print("                   old      new                step     old      new    "
          "track    sweep")
    for k in (*COARSE, FINE.size):
        rows = np.arange(0, FINE.size, (FINE.size - 1) // (k - 1))
        speeds = FINE[rows]
        sols = memo.solutions(speeds)
        cur_old, t_old = best(lambda sols=sols: old_curves(sols, memo.mass))
        cur_new, t_new = best(lambda speeds=speeds: new_run(memo, speeds))
        d_old = differing(cur_old, ref_old[rows]) if k < FINE.size else "-"
        d_new = differing(cur_new.eigenvalues, ref_new.eigenvalues[rows]) \
            if k < FINE.size else "-"
        sweep = (k * solve_one + t_new) / (k * solve_one + t_old)
        print(f" {k:6d}  {cur_new.eigenvalues.size:6d}  {d_old!s:>6}  {d_new!s:>6}  "
              f"{cur_new.n_inserted:8d}  {cur_new.smallest_step:8.3g}  {1e3 * t_old:7.1f}  "
              f"{1e3 * t_new:7.1f}  {t_new / t_old:6.2f}  {sweep:7.2f}"
              + (f"  warned: {len(cur_new.unresolved)}" if cur_new.unresolved else ""))
    return memo, ref_new


def veering_detail(memo):
    """Modes 7/8 near 414 rad/s: closest approach, whirl exchange, the old jump."""
    local = np.linspace(405.0, 420.0, 1501)  # 0.01 rad/s
    sols = memo.solutions(local)
    omega = np.array([s.eigenvalues.imag for s in sols])
    gap = omega[:, 7] - omega[:, 6]
    i = int(np.argmin(gap))
    print(f"\nveering of modes 7 and 8 (ascending): closest approach at {local[i]:.2f} rad/s, "
          f"{gap[i]:.3f} rad/s = {100 * gap[i] / omega[i, 6]:.3f} % of {omega[i, 6]:.1f} rad/s")
    for s in (405.0, 420.0):
        sol = memo.solutions([s])[0]
        print(f"  at {s:.0f} rad/s: forward fraction of mode 7 {sol.forward_fraction[6]:.3f}, "
              f"of mode 8 {sol.forward_fraction[7]:.3f}")
    coarse = np.linspace(0.0, 600.0, 41)
    rows = np.searchsorted(coarse, [405.0, 420.0])
    old = old_curves(memo.solutions(coarse), memo.mass)
    fine_rows = np.searchsorted(FINE, [405.0, 420.0])
    old_fine = old_curves(memo.solutions(FINE), memo.mass)
    new = new_run(memo, coarse)
    for label, cur, ref in (("old, 41 speeds", old[rows], old_fine[fine_rows]),
                            ("new, 41 speeds", new.eigenvalues[rows], None)):
        j = int(np.argmin(np.abs(cur[0].imag - omega[0, 6])))  # the curve on mode 7
        line = f"  {label}: the curve on mode 7 at 405 goes to {cur[1, j].imag:.2f} rad/s"
        if ref is not None:
            jf = int(np.argmin(np.abs(ref[0].imag - omega[0, 6])))
            line += f" (4001 speeds: {ref[1, jf].imag:.2f})"
        print(line)
    sol420 = memo.solutions([420.0])[0]
    print(f"  at 420 rad/s mode 7 is {sol420.eigenvalues[6].imag:.2f}, mode 8 "
          f"{sol420.eigenvalues[7].imag:.2f} rad/s; new tracker whirl along the branch: "
          f"{forward_fraction(new.vectors[rows[0]], memo.mass)[6]:.3f} -> "
          f"{forward_fraction(new.vectors[rows[1]], memo.mass)[6]:.3f}")


def main():
    memo, _ = table("veering (anisotropic support)", veering_rotor())
    veering_detail(memo)
    table("fan (isotropic support)", fan_rotor())


if __name__ == "__main__":
    main()
