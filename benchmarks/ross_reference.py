"""Peer reference from ROSS 3.x: shaft matrices, modes, unbalance response, Campbell time.

Writes ``tests/data/ross_reference.json``, read by ``tests/shaft/test_vs_ross.py`` (which
never imports ROSS). ROSS (PyPI ``ross-rotordynamics``) is not a bladeshaft dependency; its
3.x releases need Python >= 3.13, so it gets a venv of its own::

    python3.13 -m venv ross-venv
    ross-venv/bin/pip install ross-rotordynamics==3.1.0 threadpoolctl
    ross-venv/bin/python benchmarks/ross_reference.py     # about 20 s

The script needs only ROSS and its dependencies (not bladeshaft). It records:

(a) ``rotor_a``: a hollow steel shaft of 11 elements (four diameters), three rigid disks,
    two anisotropic, cross-coupled, damped bearings (the second tabulated against speed,
    linear interpolation), in an Euler-Bernoulli (``shear_effects=False``) and a
    Timoshenko (``shear_effects=True``) variant, both with rotary inertia and gyroscopic
    matrices: one element's matrices, the global lateral ``M, K, C, G``, and
    ``run_modal`` (``wd``, ``wn``, ``log_dec``, mode type, whirl) at five speeds.
(b) ``unbalance``: ``run_unbalance_response`` of a two-disk rotor on anisotropic,
    cross-coupled, damped bearings at 60 speeds through its first criticals.
(c) ``campbell_timing``: wall time of ``run_campbell`` on rotor (a) over 100 speeds,
    best of 3, one BLAS thread.

Degrees of freedom. ROSS 3 has 6 per node, ``x, y, z, alpha, beta, theta`` (local indexes
0-5, global ``6 * node + local``); ``alpha`` is the rotation about ``x``, ``beta`` about
``y``. The lateral ones map one to one, without sign change, onto bladeshaft's
``u, v, phi_x, phi_y``: ``(x, y, alpha, beta)`` = local ``(0, 1, 3, 4)``. The script
checks both facts: the lateral block is exactly decoupled from axial and torsion, and
the shaft's lateral stiffness annihilates the rigid motions ``u = z, phi_y = 1`` and
``v = -z, phi_x = 1`` (so ``beta = du/dz``, ``alpha = -dv/dz``, our convention).
"""

from __future__ import annotations

import datetime
import json
import os
import platform
import sys
import time
import warnings
from pathlib import Path

import numpy as np
from threadpoolctl import threadpool_limits

# ROSS's dependency ccp loads CoolProp, whose C code prints a REFPROP notice on fd 1.
_stdout = os.dup(1)
os.dup2(os.open(os.devnull, os.O_WRONLY), 1)
with warnings.catch_warnings(action="ignore"):
    import ross as rs
os.dup2(_stdout, 1)

OUT = Path(__file__).resolve().parents[1] / "tests" / "data" / "ross_reference.json"
LATERAL = (0, 1, 3, 4)  # ROSS local x, y, alpha, beta = bladeshaft u, v, phi_x, phi_y
N_DOF = 6
N_MODES = 16  # run_modal entries kept per speed (lateral, axial and torsional together)

STEEL = {"density_kg_m3": 7810.0, "youngs_modulus_pa": 211e9, "shear_modulus_pa": 81.2e9}

# (a) Three disks, two bearings; positions and diameters per element.
ROTOR_A = {
    "positions_m": [0.0, 0.08, 0.2, 0.33, 0.45, 0.58, 0.7, 0.82, 0.95, 1.07, 1.19, 1.3],
    "outer_diameter_m": [0.06, 0.06, 0.08, 0.09, 0.1, 0.1, 0.1, 0.09, 0.08, 0.06, 0.06],
    "inner_diameter_m": [0.02, 0.02, 0.03, 0.035, 0.04, 0.04, 0.04, 0.035, 0.03, 0.02, 0.02],
    "material": STEEL,
    "rigid_disks": [
        {"station": 3, "mass_kg": 15.0, "polar_inertia_kg_m2": 0.15,
         "diametral_inertia_kg_m2": 0.08},
        {"station": 6, "mass_kg": 30.0, "polar_inertia_kg_m2": 0.45,
         "diametral_inertia_kg_m2": 0.25},
        {"station": 8, "mass_kg": 10.0, "polar_inertia_kg_m2": 0.1,
         "diametral_inertia_kg_m2": 0.06},
    ],
    "bearings": [
        {"station": 1, "kxx": 8e7, "kxy": 2e7, "kyx": -1.5e7, "kyy": 1.2e8,
         "cxx": 1.2e3, "cxy": 1e2, "cyx": -8e1, "cyy": 1.8e3},
        {"station": 10, "speeds_rad_s": [0.0, 600.0, 1200.0, 1800.0, 2400.0, 3000.0],
         "kxx": [6e7, 7e7, 8.2e7, 9.5e7, 1.08e8, 1.2e8],
         "kxy": [0.0, 5e6, 1.1e7, 1.8e7, 2.4e7, 3e7],
         "kyx": [0.0, -4e6, -9e6, -1.5e7, -2e7, -2.5e7],
         "kyy": [9e7, 1.05e8, 1.2e8, 1.35e8, 1.5e8, 1.6e8],
         "cxx": [1e3, 1.2e3, 1.4e3, 1.6e3, 1.8e3, 2e3],
         "cxy": [0.0, 2e1, 4e1, 6e1, 8e1, 1e2],
         "cyx": [0.0, -2e1, -4e1, -6e1, -8e1, -1e2],
         "cyy": [1.5e3, 1.7e3, 1.9e3, 2.1e3, 2.3e3, 2.5e3]},
    ],
    # ROSS only (bladeshaft is lateral): an axial spring keeps ROSS's axial mode off zero
    "ross_axial_spring": {"station": 1, "kzz_n_m": 1e8},
    "speeds_rad_s": [0.0, 500.0, 1000.0, 2000.0, 3000.0],
    "element_index": 4,
}

# (b) Two disks on a uniform solid shaft, bearings at the ends.
ROTOR_B = {
    "positions_m": np.round(np.linspace(0.0, 1.0, 9), 12).tolist(),
    "outer_diameter_m": 0.05,
    "inner_diameter_m": 0.0,
    "material": STEEL,
    "shear": True,
    "rigid_disks": [
        {"station": 3, "mass_kg": 20.0, "polar_inertia_kg_m2": 0.2,
         "diametral_inertia_kg_m2": 0.11},
        {"station": 5, "mass_kg": 15.0, "polar_inertia_kg_m2": 0.12,
         "diametral_inertia_kg_m2": 0.07},
    ],
    "bearings": [
        {"station": 0, "kxx": 1e7, "kxy": 2e6, "kyx": -1.5e6, "kyy": 1.6e7,
         "cxx": 5e2, "cxy": 3e1, "cyx": -2e1, "cyy": 8e2},
        {"station": 8, "kxx": 1.2e7, "kxy": 1e6, "kyx": -1e6, "kyy": 1.8e7,
         "cxx": 6e2, "cxy": 0.0, "cyx": 0.0, "cyy": 9e2},
    ],
    "unbalance": {"stations": [3, 5], "magnitude_kg_m": [2e-4, 1.5e-4],
                  "phase_rad": [0.0, 1.5707963267948966]},
    "response_stations": [3, 4, 5],
    "n_speeds": 60,
}

CAMPBELL = {"variant": "timoshenko", "speeds_rad_s": "numpy.linspace(0.0, 3000.0, 100)",
            "frequencies": 12, "repeats": 3}


def build_rotor(definition, shear):
    """The ROSS rotor of a definition (shear deformation on or off)."""
    mat = definition["material"]
    material = rs.Material("ref_steel", rho=mat["density_kg_m3"], E=mat["youngs_modulus_pa"],
                           G_s=mat["shear_modulus_pa"])
    positions = np.asarray(definition["positions_m"])
    lengths = np.diff(positions)
    n_el = lengths.size
    outer = np.broadcast_to(definition["outer_diameter_m"], (n_el,))
    inner = np.broadcast_to(definition["inner_diameter_m"], (n_el,))
    shaft = [rs.ShaftElement(L=float(lengths[e]), idl=float(inner[e]), odl=float(outer[e]),
                             material=material, shear_effects=shear, rotary_inertia=True,
                             gyroscopic=True) for e in range(n_el)]
    disks = [rs.DiskElement(n=d["station"], m=d["mass_kg"], Id=d["diametral_inertia_kg_m2"],
                            Ip=d["polar_inertia_kg_m2"]) for d in definition["rigid_disks"]]
    axial = definition.get("ross_axial_spring", {})
    bearings = []
    for b in definition["bearings"]:
        kw = {k: b[k] for k in ("kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy")}
        if "speeds_rad_s" in b:
            kw.update(speed=b["speeds_rad_s"], interpolation="linear")
        if axial.get("station") == b["station"]:
            kw["kzz"] = axial["kzz_n_m"]
        bearings.append(rs.BearingElement(n=b["station"], **kw))
    return rs.Rotor(shaft, disks, bearings)


def lateral_index(n_nodes):
    return np.array([N_DOF * i + j for i in range(n_nodes) for j in LATERAL])


def sparse(a, scale_tol=0.0):
    """Nonzero triplets of a matrix: {shape, row, col, value}."""
    rows, cols = np.nonzero(np.abs(a) > scale_tol)
    return {"shape": list(a.shape), "row": rows.tolist(), "col": cols.tolist(),
            "value": a[rows, cols].tolist()}


def check_dof_mapping(rotor, positions):
    """The lateral block decouples, and its rigid motions obey phi_y = du/dz, phi_x = -dv/dz."""
    lat = lateral_index(len(positions))
    other = np.setdiff1d(np.arange(rotor.ndof), lat)
    for name, a in (("M", rotor.M(0)), ("K", rotor.K(0)), ("C", rotor.C(0)), ("G", rotor.G())):
        coupling = np.max(np.abs(a[np.ix_(lat, other)]))
        assert coupling == 0.0, f"ROSS {name} couples lateral with axial/torsion: {coupling}"
    k0 = rotor.K0[np.ix_(lat, lat)]
    z = np.asarray(positions)
    for dof_t, dof_r, sign in ((0, 3, 1.0), (1, 2, -1.0)):  # (u, phi_y, +z), (v, phi_x, -z)
        q = np.zeros(lat.size)
        q[dof_t::4] = sign * z
        q[dof_r::4] = 1.0
        residual = np.linalg.norm(k0 @ q) / (np.linalg.norm(k0) * np.linalg.norm(q))
        assert residual < 1e-12, f"rigid-motion residual {residual:.1e}: sign convention?"
        q[dof_t::4] = -sign * z  # the opposite convention is not a rigid motion
        residual = np.linalg.norm(k0 @ q) / (np.linalg.norm(k0) * np.linalg.norm(q))
        assert residual > 1e-3


def modal_record(rotor, speed):
    modal = rotor.run_modal(speed=speed, num_modes=2 * N_MODES, sparse=False)
    whirl = modal.whirl_direction()
    return {
        "speed_rad_s": speed,
        "wd": modal.wd.tolist(),
        "wn": modal.wn.tolist(),
        "log_dec": modal.log_dec.tolist(),
        "damping_ratio": modal.damping_ratio.tolist(),
        "mode_type": [s.mode_type for s in modal.shapes],
        "whirl": [None if w is None else str(w) for w in whirl],
    }


def rotor_a():
    out = {"definition": ROTOR_A, "variants": {}}
    positions = ROTOR_A["positions_m"]
    lat = lateral_index(len(positions))
    lat8 = np.r_[np.array(LATERAL), N_DOF + np.array(LATERAL)]
    for variant, shear in (("euler_bernoulli", False), ("timoshenko", True)):
        rotor = build_rotor(ROTOR_A, shear)
        check_dof_mapping(rotor, positions)
        el = rotor.shaft_elements[ROTOR_A["element_index"]]
        sub = np.ix_(lat8, lat8)
        record = {
            "shear": shear,
            "ross_options": {"shear_effects": shear, "rotary_inertia": True,
                             "gyroscopic": True, "shear_method_calc": "cowper"},
            "element": {
                "index": ROTOR_A["element_index"],
                "shear_parameter_phi": float(el.phi),
                "shear_coefficient_kappa": float(getattr(el, "kappa", np.nan))
                if shear else None,
                "poisson": el.material.Poisson,
                "mass": el.M()[sub].tolist(),
                "stiffness": el.K()[sub].tolist(),
                "gyroscopic": el.G()[sub].tolist(),
            },
            "matrices_speed_0": {
                "mass": sparse(rotor.M(0)[np.ix_(lat, lat)]),
                "stiffness_without_bearings": sparse(rotor.K0[np.ix_(lat, lat)]),
                "stiffness": sparse(rotor.K(0)[np.ix_(lat, lat)]),
                "damping": sparse(rotor.C(0)[np.ix_(lat, lat)]),
                "gyroscopic": sparse(rotor.G()[np.ix_(lat, lat)]),
            },
            "modal": [modal_record(rotor, float(s)) for s in ROTOR_A["speeds_rad_s"]],
        }
        out["variants"][variant] = record
    return out


def unbalance():
    rotor = build_rotor(ROTOR_B, ROTOR_B["shear"])
    modal = rotor.run_modal(speed=0.0, num_modes=12, sparse=False)
    lateral = [w for w, s in zip(modal.wd, modal.shapes, strict=True) if s.mode_type == "Lateral"]
    top = 1.25 * lateral[3]  # through the first two forward/backward pairs
    n = ROTOR_B["n_speeds"]
    speeds = np.linspace(top / n, top, n)
    ub = ROTOR_B["unbalance"]
    resp = rotor.run_unbalance_response(node=ub["stations"],
                                        unbalance_magnitude=ub["magnitude_kg_m"],
                                        unbalance_phase=ub["phase_rad"], speed_range=speeds)
    response = {}
    for s in ROTOR_B["response_stations"]:
        for axis, j in (("x", 0), ("y", 1)):
            x = resp.forced_resp[N_DOF * s + j]
            response[f"{axis}_{s}"] = {"amplitude_m": np.abs(x).tolist(),
                                       "phase_rad": np.angle(x).tolist()}
    return {
        "definition": ROTOR_B,
        "speeds_rad_s": speeds.tolist(),
        "lateral_wd_at_rest_rad_s": [float(w) for w in lateral[:6]],
        "response": response,
        "convention": (
            "Steady state x(t) = Re(X exp(i Omega t)) at spin speed Omega = excitation "
            "frequency; unbalance force on (x, y) of a station: m e Omega^2 exp(i phase) "
            "(1, -i) (ROSS Rotor._unbalance_force); X = (K + i Omega (C + Omega G) - "
            "Omega^2 M)^-1 F (ROSS Rotor.transfer_matrix); amplitude_m = |X|, phase_rad = "
            "numpy.angle(X) in (-pi, pi]."),
        "ross_call": ("rotor.run_unbalance_response(node=[3, 5], unbalance_magnitude=[2e-4, "
                      "1.5e-4], unbalance_phase=[0.0, pi/2], speed_range=speeds_rad_s); "
                      "forced_resp[6 * station + (0 for x, 1 for y)]"),
    }


def campbell_timing():
    """Best of 3, each on a freshly built rotor: ROSS caches ``run_modal`` per rotor."""
    speeds = np.linspace(0.0, 3000.0, 100)
    times, build = [], []
    with threadpool_limits(1), warnings.catch_warnings(action="ignore"):
        for _ in range(CAMPBELL["repeats"]):
            t0 = time.perf_counter()
            rotor = build_rotor(ROTOR_A, shear=True)
            t1 = time.perf_counter()
            rotor.run_campbell(speeds, frequencies=CAMPBELL["frequencies"])
            times.append(time.perf_counter() - t1)
            build.append(t1 - t0)
    return {**CAMPBELL, "wall_time_s": times, "best_s": min(times),
            "rotor_build_time_s": build,
            "note": ("run_campbell only, on a new rotor each time (Rotor.run_modal is "
                     "lru-cached per rotor, so a repeat on the same rotor measures the "
                     "cache); the rotor build is timed apart"),
            "ross_call": "rotor.run_campbell(numpy.linspace(0.0, 3000.0, 100), frequencies=12)",
            "machine": {"cpu_count": os.cpu_count(), "platform": platform.platform()}}


def dump(obj, indent=0):
    """JSON with dicts indented, lists of numbers on one line, lists of lists row by row."""
    pad = " " * indent
    if isinstance(obj, dict):
        items = [f'{pad} {json.dumps(k)}: {dump(v, indent + 1).lstrip()}' for k, v in obj.items()]
        return pad + "{\n" + ",\n".join(items) + "\n" + pad + "}"
    if isinstance(obj, list | tuple) and obj and all(isinstance(r, list) for r in obj):
        rows = [pad + " " + json.dumps(r) for r in obj]
        return pad + "[\n" + ",\n".join(rows) + "\n" + pad + "]"
    return pad + json.dumps(obj, allow_nan=False)


def main():
    started = time.perf_counter()
    with warnings.catch_warnings(action="ignore"), threadpool_limits(1):
        a = rotor_a()
        b = unbalance()
    data = {
        "description": "Peer reference from ROSS for bladeshaft.shaft (see the script).",
        "generated_by": "benchmarks/ross_reference.py",
        "regenerate": ("python3.13 -m venv ross-venv; ross-venv/bin/pip install "
                       f"ross-rotordynamics=={rs.__version__} threadpoolctl; "
                       "ross-venv/bin/python benchmarks/ross_reference.py"),
        "ross_version": rs.__version__,
        "python_version": sys.version.split()[0],
        "numpy_version": np.__version__,
        "date_utc": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "units": "SI: m, kg, s, rad, N; speeds and frequencies in rad/s",
        "dof_mapping": {
            "ross_node_dofs": ["x", "y", "z", "alpha", "beta", "theta"],
            "ross_global_index": "6 * node + local",
            "lateral_local_indexes": list(LATERAL),
            "bladeshaft_station_dofs": ["u", "v", "phi_x", "phi_y"],
            "signs": [1, 1, 1, 1],
            "note": ("ROSS alpha (about x) = phi_x = -dv/dz and beta (about y) = phi_y = "
                     "du/dz: no sign change. Matrices below are ROSS's restricted to the "
                     "lateral indexes, station-major u, v, phi_x, phi_y; checked exactly "
                     "decoupled from axial and torsion, and the rigid motions checked."),
        },
        "log_dec_definition": ("ROSS Rotor.run_modal: damping_ratio = -Re(lambda) / "
                               "|lambda|, log_dec = 2 pi damping_ratio / sqrt(1 - "
                               "damping_ratio^2) (= -2 pi Re(lambda) / |Im(lambda)|); wd = "
                               "Im(lambda), wn = |lambda| of the damped system"),
        "ross_calls": {
            "rotor": ("rs.Rotor([rs.ShaftElement(L, idl=inner, odl=outer, material="
                      "rs.Material('ref_steel', rho, E=E, G_s=G), shear_effects=shear, "
                      "rotary_inertia=True, gyroscopic=True) ...], [rs.DiskElement(n, m, "
                      "Id, Ip) ...], [rs.BearingElement(n, kxx=..., kxy=..., kyx=..., "
                      "kyy=..., cxx=..., cxy=..., cyx=..., cyy=..., [speed=table, "
                      "interpolation='linear'], [kzz]) ...])"),
            "modal": (f"rotor.run_modal(speed, num_modes={2 * N_MODES}, sparse=False); "
                      "mode_type = shape.mode_type, whirl = whirl_direction()"),
            "matrices": "rotor.M(0), rotor.K0, rotor.K(0), rotor.C(0), rotor.G()",
            "element": "rotor.shaft_elements[i].M(), .K(), .G()",
        },
        "rotor_a": a,
        "unbalance": b,
        "campbell_timing": campbell_timing(),
    }
    data["script_wall_time_s"] = round(time.perf_counter() - started, 1)
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(dump(data) + "\n")
    print(f"wrote {OUT} ({OUT.stat().st_size / 1e3:.0f} kB); ROSS campbell best "
          f"{data['campbell_timing']['best_s']:.2f} s")


if __name__ == "__main__":
    main()
