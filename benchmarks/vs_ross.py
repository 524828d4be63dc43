"""bladeshaft vs ROSS: rigid disk on a nearly massless cantilever shaft, accuracy and speed.

ROSS (PyPI ``ross-rotordynamics`` 3.x) is not a bladeshaft dependency. Its 3.x releases
declare ``Requires-Python >= 3.13``, so it gets a virtual environment of its own; from the
repository root, with any Python 3.13 or newer as ``python3.13``::

    python3.13 -m venv .venv-ross
    .venv-ross/bin/pip install "ross-rotordynamics==3.1.0" threadpoolctl
    .venv-ross/bin/pip install -e .
    .venv-ross/bin/python -m benchmarks.vs_ross      # about half a minute

The one case both codes model: a rigid disk (m, Ip, Id about its center) at the tip of a
uniform massless Euler-Bernoulli cantilever. Both are compared with the closed form
det([[k11 - m w^2, k14], [k14, k44 - Id w^2 + Ip Omega w]]) = 0 (w > 0 forward).
Timings: a full Campbell sweep, model built from scratch, one BLAS thread, best of 3.
"""

import os
import time
import warnings

import numpy as np
from tests.reference.rigid_rotor import overhung_rotor_whirl
from threadpoolctl import threadpool_limits

from bladeshaft.model import BladedDisk, Rotor, Shaft
from bladeshaft.sweep import campbell

# ROSS's dependency ccp loads CoolProp, whose C code prints a REFPROP notice on fd 1.
_stdout = os.dup(1)
os.dup2(os.open(os.devnull, os.O_WRONLY), 1)
with warnings.catch_warnings(action="ignore"):
    import ross as rs
os.dup2(_stdout, 1)

EI, L, M, IP, ID = 5.6e6, 0.889, 150.0, 40.0, 20.0  # N m^2, m, kg, kg m^2, kg m^2
SPEEDS = np.linspace(0.0, 600.0, 31)  # rad/s
STEEL_E, STEEL_RHO = 211e9, 7810.0
N_ELEMENTS = 4  # ROSS shaft elements; convergence is checked against 2x below


def closed_form(omega: float) -> tuple[np.ndarray, np.ndarray]:
    """|w| [Hz] ascending and whirl (True = forward) of the 2-DOF tip model."""
    roots = overhung_rotor_whirl(EI, L, M, 0.0, ID, IP, omega)
    order = np.argsort(np.abs(roots))
    return np.abs(roots[order]) / (2 * np.pi), roots[order] > 0


def bladeshaft_campbell():
    # Id about the center = sum m z^2 + Ip/2 = 20 = Ip/2 forces h = 0: the two rings of
    # the recipe coincide (bladeshaft rejects coincident points), so one ring at z = 0.
    n = 24
    theta = 2 * np.pi * np.arange(n) / n
    radius = np.sqrt(IP / M)
    nodes = np.column_stack([radius * np.cos(theta), radius * np.sin(theta), np.zeros(n)])
    disk = BladedDisk(n_blades=n, nodes=nodes, mass=np.full(n, M / n),
                      frequency_hz=np.zeros(0), modes=np.zeros((0, 2, n, 3)))
    sw = campbell(Rotor(disk, Shaft.cantilever(EI, L)), SPEEDS)
    return sw.frequency_hz, sw.whirl == "forward"


def ross_rotor(n_el=N_ELEMENTS, rho=1e-3 * STEEL_RHO, k_bearing=1e16, stub_factor=1e6):
    """ROSS model of the clamped cantilever with the disk at its tip.

    ROSS bearings act on translations only, so the clamp is two bearings of k_bearing
    at the ends of an a = 0.1 m stub of E x stub_factor ahead of the root: its rotation
    compliance 2/(k a^2) + a/(3 E_s I) is ~2e-7 of the shaft's l/EI. Shear deformation and
    shaft rotary inertia are off (Euler-Bernoulli, like the closed form). Torsion is
    left free (a rigid spin mode, which ROSS drops); axial is grounded, ~850 Hz.
    """
    diameter = (64 * EI / (np.pi * STEEL_E)) ** 0.25
    opts = dict(shear_effects=False, rotary_inertia=False)
    shaft = rs.Material("shaft", rho=rho, E=STEEL_E, Poisson=0.3)
    stub = rs.Material("stub", rho=rho, E=STEEL_E * stub_factor, Poisson=0.3)
    elements = [rs.ShaftElement(0.1, 0.0, diameter, material=stub, **opts)]
    elements += [rs.ShaftElement(L / n_el, 0.0, diameter, material=shaft, **opts)
                 for _ in range(n_el)]
    bearings = [rs.BearingElement(n=0, kxx=k_bearing, cxx=0.0, kzz=k_bearing),
                rs.BearingElement(n=1, kxx=k_bearing, cxx=0.0)]
    disk = rs.DiskElement(n=n_el + 1, m=M, Id=ID, Ip=IP)
    return rs.Rotor(elements, [disk], bearings)


def ross_campbell(**model):
    camp = ross_rotor(**model).run_campbell(SPEEDS, frequencies=4)
    # whirl_values: 0 forward, 0.5 mixed, 1 backward, NaN not lateral
    return camp.wd / (2 * np.pi), camp.whirl_values == 0.0


def best_of_3(fn):
    fn()  # warm-up: imports, numba and first-call caches stay out of the timing
    times = []
    for _ in range(3):  # each call builds a fresh model: ROSS caches run_modal per rotor
        start = time.perf_counter()
        with threadpool_limits(1):  # 2 busy cores: one BLAS thread in both codes
            fn()
        times.append(time.perf_counter() - start)
    return min(times)


def sorted_with_whirl(freq, forward):  # tracked curves -> ascending, as the closed form
    order = np.argsort(freq, axis=1, kind="stable")
    return np.take_along_axis(freq, order, 1), np.take_along_axis(forward, order, 1)


def main() -> None:
    ref, ref_fwd = map(np.array, zip(*(closed_form(w) for w in SPEEDS), strict=True))
    results = {"bladeshaft": sorted_with_whirl(*bladeshaft_campbell()),
               "ROSS": sorted_with_whirl(*ross_campbell())}

    coarse = results["ROSS"][0]
    fine = sorted_with_whirl(*ross_campbell(n_el=2 * N_ELEMENTS))[0]
    print(f"ROSS {N_ELEMENTS} -> {2 * N_ELEMENTS} elements: max |rel change| "
          f"{np.max(np.abs(fine / coarse - 1)):.1e}")

    print(f"\n{'Omega':>5} {'mode':>4} {'closed [Hz]':>12} {'bladeshaft':>12} {'rel err':>8}"
          f" {'ROSS':>12} {'rel err':>8}   whirl (closed, bladeshaft, ROSS)")
    for k in (0, len(SPEEDS) - 1):
        for j in range(4):  # whirl is arbitrary within the degenerate pairs at Omega = 0
            row = f"{SPEEDS[k]:5.0f} {j + 1:4d} {ref[k, j]:12.6f}"
            for freq, _ in results.values():
                row += f" {freq[k, j]:12.6f} {freq[k, j] / ref[k, j] - 1:8.1e}"
            print(row, "  ", *("FB"[int(not f[k, j])] for f in
                               (ref_fwd, *(fwd for _, fwd in results.values()))))
    for name, (freq, fwd) in results.items():
        wrong = int(np.sum(fwd[1:] != ref_fwd[1:]))  # Omega = 0: degenerate, whirl arbitrary
        print(f"{name}: max |rel err| over all {len(SPEEDS)} speeds "
              f"{np.max(np.abs(freq / ref - 1)):.1e}, whirl mismatches (Omega > 0) {wrong}")

    # Where ROSS's residual error comes from: the shaft's mass and the clamp's compliance.
    tiny = 1e-6 * STEEL_RHO
    for label, model in [("density 1e-3 x steel (table)", {}),
                         ("density 1e-6 x steel", dict(rho=tiny)),
                         ("and clamp bearings 1e15 N/m", dict(rho=tiny, k_bearing=1e15))]:
        wd = np.sort(ross_rotor(**model).run_modal(0.0, num_modes=12).wd[:4]) / (2 * np.pi)
        err = wd[[0, 2]] / ref[0, [0, 2]] - 1
        print(f"ROSS, Omega = 0, {label}: rel err modes 1, 3 = {err[0]:.1e}, {err[1]:.1e}")

    t_bs = best_of_3(bladeshaft_campbell)
    t_ross = best_of_3(ross_campbell)
    print(f"\n{len(SPEEDS)}-speed Campbell, best of 3, 1 BLAS thread: bladeshaft "
          f"{t_bs * 1e3:.1f} ms, ROSS ({N_ELEMENTS} elements) {t_ross * 1e3:.1f} ms, "
          f"ROSS / bladeshaft = {t_ross / t_bs:.1f}")
    print(f"ross {rs.__version__}, numpy {np.__version__}")  # bladeshaft: editable checkout


if __name__ == "__main__":
    main()
