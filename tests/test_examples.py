"""The shipped examples run as tests (the README's main job included), asserting physics.

References: the closed-form overhung rigid rotor (:mod:`tests.reference.rigid_rotor`) for
the "rigid disk, flexible shaft" curves, built from the disk's own inertia; the isotropic
rotor's double roots at rest; Ritz monotonicity of the convergence study; for the two-stage
example's forced response, the energy balance of the unbalance (input power = power
dissipated in the bearings' dampers, at every speed), a direct solve of its dynamic
stiffness, the disk-frame definition of the blade amplitude and stress bounds, a dense
search of the crossing peak; for its critical speeds, a rigid-fan estimate and the
monotonicity of undamped frequencies in the support stiffness (the critical speed map).

The numbers the README and the model files print (hub-clamped ND = 1 frequencies, the 4EO
margin, the 93 um orbit, the 55 um tip, 0.0344 m per kg m) are kept as regression guards,
each beside the independent test of the same quantity named where it is asserted, so that
the README stays true. The FE cache goes to a temporary folder, so the test never depends on
what an earlier run left in ``examples/``.
"""

import json
from pathlib import Path

import numpy as np
import pytest

from bladeshaft.cli import main
from tests.reference.rigid_rotor import overhung_rotor_whirl

EXAMPLES = Path(__file__).parents[1] / "examples"

# documented in README.md and examples/e3_fan/model.toml (Hz, 4 significant digits there)
E3_ND1_HZ = [80.08, 218.1, 334.3, 540.8, 854.4, 959.8]


NAMES = ["lumped_fan", "e3_fan"]

# The examples' full main jobs with plots (about 22 s for these two, 20 s for the two-stage
# example) run in CI's slow pass: the default pass still runs lumped_fan and two_stage's
# main jobs end to end (tests/test_reliability.py::test_shipped_examples_verify, every
# eigenpair and response verified) and the README's first command runs e3_fan in CI; the
# physics asserted here is covered by faster tests of its own (the closed-form overhung
# rotor: tests/test_rigid_rotor.py; the responses: tests/test_response_*.py)
SLOW_JOB = pytest.mark.slow


@pytest.fixture(scope="module")
def jobs(tmp_path_factory):
    """Each example's main job, run once: ``name -> (output folder, results.json)``."""
    out = {}
    for name in NAMES:
        tmp = tmp_path_factory.mktemp(name)
        assert main(["analyze", str(EXAMPLES / name / "model.toml"), "--out", str(tmp / "out"),
                     "--quiet", "--cache-dir", str(tmp / "cache")]) == 0
        out[name] = tmp / "out", json.loads((tmp / "out" / "results.json").read_text())
    return out


@pytest.fixture(params=[pytest.param(n, marks=SLOW_JOB) for n in NAMES])
def main_job(request, jobs):
    return (request.param, *jobs[request.param])


def test_main_job_writes_its_outputs(main_job):
    name, out, doc = main_job
    n = 4 + 2 * doc["model"]["n_mode_pairs"]
    assert np.shape(doc["frequency_hz"]) == (61, n)
    for figure in ("campbell.png", "convergence_modes.png", "stiffness_400rad_s_b4.png"):
        assert (out / figure).stat().st_size > 10_000
    if name == "e3_fan":
        assert (out / "convergence_strips.png").exists()
        assert (out / "interference_400rad_s.png").exists()
    for data in ("campbell.nc", "campbell.csv", "report.html", "mode_shapes/index.csv"):
        assert (out / data).stat().st_size > 200, data
    assert len(list((out / "mode_shapes").glob("*.pvd"))) == (3 if name == "e3_fan" else 2)


def test_conservative_rotor_is_stable_with_double_roots_at_rest(main_job):
    _, _, doc = main_job
    assert not any(any(row) for row in doc["unstable"])
    assert np.all(np.array(doc["growth_rate_1_s"]) == 0.0)  # Hermitian solver: exact
    at_rest = np.array(doc["frequency_hz"][0])
    np.testing.assert_allclose(at_rest[0::2], at_rest[1::2], rtol=1e-9)


def test_rigid_disk_curves_are_the_closed_form_overhung_rotor(main_job):
    _, _, doc = main_job
    model = doc["model"]
    rigid = doc["uncoupled"]["rigid disk, flexible shaft"]
    ip, i_d = model["polar_inertia_kg_m2"], model["diametral_inertia_kg_m2"]
    for k in (0, 30, 60):
        speed = rigid["speed_rad_s"][k]
        got = 2 * np.pi * np.array(rigid["frequency_hz"][k])
        forward = np.array(rigid["whirl"][k]) == "forward"
        want = overhung_rotor_whirl(model["shaft_EI_N_m2"], model["shaft_length_m"],
                                    model["disk_mass_kg"], model["disk_static_moment_kg_m"],
                                    i_d, ip, speed)
        # to the cyclic symmetry of the disk's points (1e-8 on the FE mesh)
        np.testing.assert_allclose(np.sort(got[forward]), np.sort(want[want > 0]), rtol=1e-7)
        np.testing.assert_allclose(np.sort(got[~forward]), np.sort(-want[want < 0]),
                                   rtol=1e-7)


def test_convergence_in_pairs_is_monotone(main_job):
    _, _, doc = main_job
    for table in doc["convergence"]["frequency_hz"].values():
        table = np.array(table, dtype=float)
        for n in range(1, table.shape[0]):
            assert np.all(table[n, : 2 * n] <= table[n - 1, : 2 * n] * (1 + 1e-9))


@SLOW_JOB
def test_e3_fan_meets_its_documented_figures(jobs):
    """The hub-clamped ND = 1 frequencies and the 4EO margin at 400 rad/s of the E3-like fan.

    Independent of the numbers printed in the README: the ND = 1 frequencies of the disk
    model (its sector solve) are those of the interference solve at rest (one factorization
    per nodal diameter and a Ritz refinement; that route is checked against a full
    360-degree solve in ``tests/fe/test_fe_cyclic.py``), measured 3.6e-10; the margin is
    recomputed here from the interference frequencies and the aliasing rule (order 4 on 24
    blades excites ND 4). The README's figures follow as regression guards."""
    _, doc = jobs["e3_fan"]
    inter = doc["interference"]
    f = np.array(inter["frequency_hz"])  # (speed, nodal diameter, family)
    at_rest = f[inter["speed_rad_s"].index(0.0), inter["nodal_diameter"].index(1)]
    np.testing.assert_allclose(doc["model"]["disk_frequency_hz"][:at_rest.size], at_rest,
                               rtol=1e-8)
    excitation_hz = 4 * 400.0 / (2 * np.pi)
    nd4 = f[inter["speed_rad_s"].index(400.0), inter["nodal_diameter"].index(4)]
    family = int(np.argmin(np.abs(nd4 - excitation_hz)))
    margins = [m for m in inter["margins"] if m["order"] == 4 and m["speed_rad_s"] == 400.0]
    assert len(margins) == 1
    m = margins[0]
    assert (m["nodal_diameter"], m["family"]) == (4, family + 1)
    assert m["excitation_hz"] == pytest.approx(excitation_hz, rel=1e-14)
    assert m["margin_percent"] == pytest.approx(
        100 * (nd4[family] - excitation_hz) / excitation_hz, rel=1e-12)
    # regression guards on the documented figures (README, examples/e3_fan/model.toml):
    # the frequencies to their 4 significant digits; "4EO lies 1.2 % below the second
    # family", i.e. the mode sits 1.2 % above the excitation
    np.testing.assert_allclose(doc["model"]["disk_frequency_hz"], E3_ND1_HZ, rtol=6e-4)
    assert (family, m["margin_percent"]) == (1, pytest.approx(1.2, abs=0.05))


@pytest.fixture(scope="module")
def two_stage(tmp_path_factory):
    """The two-stage example's main job, its FE disks cached in a temporary folder."""
    from bladeshaft.inputs import load_model

    tmp = tmp_path_factory.mktemp("two_stage")
    model = EXAMPLES / "two_stage" / "model.toml"
    out = tmp / "out"
    assert main(["analyze", str(model), "--out", str(out), "--quiet",
                 "--cache-dir", str(tmp / "cache")]) == 0
    return (json.loads((out / "results.json").read_text()), out,
            load_model(model, cache_dir=tmp / "cache"))


@SLOW_JOB
def test_two_stage_main_job(two_stage):
    doc, out, spec = two_stage
    assert np.shape(doc["frequency_hz"]) == (61, 12)  # [analysis] n_modes = 12 of 56
    assert np.shape(doc["log_decrement"]) == (61, 12)
    for name in ("campbell.png", "critical_speed_map.png", "shaft_line_1.png"):
        assert (out / name).exists()
    # the stages alone, hub clamped at rest. The compressor's against the interference
    # solve at rest (another route to its sector problem, tests/fe/test_fe_cyclic.py),
    # measured 7.1e-11; the fan is the E3-like fan (test_e3_fan_meets_its_documented_figures)
    from bladeshaft.fe import nodal_diameter_campbell

    fan, compressor = doc["model"]["disks"]
    at_rest = nodal_diameter_campbell(spec.disk_fe_params[1], [0.0],
                                      len(compressor["disk_frequency_hz"]),
                                      nodal_diameters=[1]).frequency_hz[0, 0]
    np.testing.assert_allclose(compressor["disk_frequency_hz"], at_rest, rtol=1e-8)
    # regression guards: the values stated in the model file's header
    np.testing.assert_allclose(fan["disk_frequency_hz"], E3_ND1_HZ, rtol=1e-3)
    np.testing.assert_allclose(compressor["disk_frequency_hz"], [349.9, 1550, 1592, 1814],
                               rtol=1e-3)
    assert (fan["n_blades"], compressor["n_blades"]) == (24, 36)
    # damped bearings: nothing grows, and the modes at the critical speeds are damped
    assert not doc["any_unstable"]
    assert all(c["log_decrement"] > 1e-3 for c in doc["critical_speeds"])
    assert [c["whirl"] for c in doc["critical_speeds"]][:2] == ["backward", "forward"]
    assert set(doc["uncoupled"]) == {"flexible disk 0 (station 8), rigid shaft",
                                     "flexible disk 1 (station 3), rigid shaft",
                                     "rigid disks, flexible shaft"}


@SLOW_JOB
def test_two_stage_critical_speeds_lie_inside_the_map_of_the_bearing_stiffness(two_stage):
    """The critical speed map replaces both bearings by one undamped stiffness ``k``; the
    example's bearings (rear 2e8 N/m, front 1e8 N/m) lie between ``k = 1e8`` and ``2e8`` on
    both. Undamped synchronous frequencies rise with the support stiffness (with a positive
    definite stiffness the positive roots ``W^2`` of ``K - W^2 M_eff`` grow as ``K`` grows
    in the Loewner order, ``M_eff`` the mass with the gyroscopic term of either whirl), so
    the j-th critical speed of each whirl of the Campbell diagram (damped, log decrements
    below 0.25: a shift of order zeta^2 < 2e-3) lies between the map's j-th values at the
    grid stiffnesses bracketing 1e8 and 2e8 (measured: the closest is the second backward
    critical, 338.9 rad/s, 0.5 % above its lower bound)."""
    doc, _, _ = two_stage
    cmap = doc["critical_speed_map"]
    k = np.array(cmap["stiffness_n_m"])
    lo, hi = np.flatnonzero(k <= 1e8)[-1], np.flatnonzero(k >= 2e8)[0]
    crit = doc["critical_speeds"]
    assert len(crit) == 4
    for whirl in ("forward", "backward"):
        found = sorted(c["speed_rad_s"] for c in crit if c["whirl"] == whirl)
        branches = np.array(cmap[f"{whirl}_rad_s"], dtype=float)
        for j, speed in enumerate(found):
            assert branches[lo, j] <= speed <= branches[hi, j], (whirl, j, speed)


UNBALANCES = ((8, 1.6e-3, 0.0), (3, 3.6e-4, np.pi))  # the model file's (station, kg m, rad)
BEARINGS = ((2.0e8, 2.0e3), (1.0e8, 2.0e4))  # (k [N/m], c [N s/m]) at stations 0 and 6


def _complex(doc, key, station):
    j = doc["stations"].index(station)
    return (np.array(doc[f"{key}_amplitude_m"])[:, j]
            * np.exp(1j * np.array(doc[f"{key}_phase_rad"])[:, j]))


@SLOW_JOB
def test_two_stage_unbalance_response_balances_its_energy(two_stage):
    """Energy balance of the steady unbalance response, every one of the 121 speeds, from
    response.json alone: the power of the unbalance forces ``<x' . f> = 1/2 Re(F conj(i W
    X))`` (``F = m e W^2 e^{i phase} (1, -i)`` on ``u, v``) equals the power the bearings'
    dampers dissipate, ``1/2 W^2 c |X_b|^2`` per axis with ``|X_b| = |F_b| / |k + i W c|``
    from the reported bearing forces. Nothing else dissipates (no disk modal damping, no
    shaft damping in this model) and the gyroscopic and Coriolis terms do no work. The
    input is linear in the amplitudes, the dissipation quadratic: the balance fixes their
    scale. Measured 9.4e-16 of the peak power (5.4e-14 pointwise). An isotropic rotor under
    unbalance whirls forward on circles: minor = major semi-axis."""
    _, out, _ = two_stage
    doc = json.loads((out / "response.json").read_text())
    w = np.array(doc["speed_rad_s"])
    power_in = np.zeros_like(w)
    for station, me, phase in UNBALANCES:
        f = me * w**2 * np.exp(1j * phase)
        u, v = _complex(doc, "u", station), _complex(doc, "v", station)
        power_in += 0.5 * np.real(f * np.conj(1j * w * u) + (-1j * f) * np.conj(1j * w * v))
    dissipated = np.zeros_like(w)
    assert [b["station"] for b in doc["bearing_forces"]] == [0, 6]
    for bearing, (k, c) in zip(doc["bearing_forces"], BEARINGS, strict=True):
        for axis in "xy":
            force = np.array(bearing[f"f{axis}_amplitude_n"])
            dissipated += 0.5 * w**2 * c * force**2 / (k**2 + (w * c) ** 2)
    assert np.all(power_in[1:] > 0)
    assert np.max(np.abs(power_in - dissipated)) < 1e-12 * power_in.max()
    np.testing.assert_allclose(doc["minor_semi_axis_m"], doc["major_semi_axis_m"], rtol=1e-9)
    assert set(np.ravel(doc["whirl"])[3:]) == {"forward"}  # at rest: no orbit


@SLOW_JOB
def test_two_stage_blade_bounds_are_the_disk_frame_peaks(two_stage):
    """At the unbalance peak (320 rad/s): the response is the direct solve of the dynamic
    stiffness ``(K - W^2 M + i W C) x = F`` formed here, and the blade bounds are the peaks
    of the definition. Forward synchronous whirl of an isotropic rotor is a static
    deformation in the disk frame (checked: the pair coordinates rotated back by ``-W t``
    are constant); its peak over every blade position is sampled by turning the pair
    coordinates through 720 angles: the disk fields give the tip displacement, the modal
    stress of one sector the von Mises stress (written out here). Measured: the sampled
    peaks lie 7.8e-6 (fan tip), 3.5e-7 (fan stress), 2.7e-8 and 9.7e-7 (compressor) below
    the bounds, the sampling of the angle (at most 1 - cos(pi / 720) = 9.5e-6); the 24 fan
    blades themselves reach 0.99956 of the tip bound (at least cos(pi / 24) = 0.991)."""
    from bladeshaft.analysis import modal_stresses
    from bladeshaft.assembly import assemble
    from bladeshaft.response import forced_response
    from bladeshaft.symmetry import sector_permutation

    _, out, spec = two_stage
    doc = json.loads((out / "response.json").read_text())
    w = 320.0
    k = doc["speed_rad_s"].index(w)
    stress = modal_stresses(spec)
    r = forced_response(spec.rotor, spec.excitations[0], [w], stations=doc["stations"],
                        stresses=stress)
    mats = assemble(spec.rotor, w)
    f = np.zeros(mats.n_dof, dtype=complex)
    for station, me, phase in UNBALANCES:
        f[mats.coordinates.index(f"u_{station}")] += me * w**2 * np.exp(1j * phase)
        f[mats.coordinates.index(f"v_{station}")] += -1j * me * w**2 * np.exp(1j * phase)
    direct = np.linalg.solve(mats.stiffness - w**2 * mats.mass + 1j * w * mats.damping, f)
    x = r.vector[0]
    got = np.array([x[r.coordinates.index(name)] for name in mats.coordinates])
    np.testing.assert_allclose(got, direct, rtol=0, atol=1e-10 * np.abs(direct).max())
    np.testing.assert_allclose(np.abs(r.u[0]), np.array(doc["u_amplitude_m"])[k], rtol=1e-12)
    for blade, reported in zip(r.blades, doc["blades"], strict=True):
        assert blade.tip_amplitude_m[0] == pytest.approx(reported["tip_amplitude_m"][k],
                                                         rel=1e-12)
        assert blade.max_stress_pa[0] == pytest.approx(reported["max_stress_pa"][k], rel=1e-12)
        disk = spec.rotor.disks[blade.index].disk
        q = x[[i for i, name in enumerate(r.coordinates)
               if name.startswith(f"disk{blade.index}.")]]
        t = np.linspace(0.0, 2 * np.pi / w, 13)
        fixed = (q[:, None] * np.exp(1j * w * t)).real
        c, s = np.cos(w * t), np.sin(w * t)
        rotated = np.empty_like(fixed)  # R(-W t) on every pair: the disk frame
        rotated[0::2] = c * fixed[0::2] + s * fixed[1::2]
        rotated[1::2] = -s * fixed[0::2] + c * fixed[1::2]
        assert np.max(np.abs(rotated - rotated[:, :1])) < 1e-11 * np.abs(rotated).max()
        q0 = rotated[:, 0]
        psi = np.linspace(0.0, 2 * np.pi, 721)[:-1]
        turned = np.empty((q0.size, psi.size))
        turned[0::2] = np.cos(psi) * q0[0::2, None] - np.sin(psi) * q0[1::2, None]
        turned[1::2] = np.sin(psi) * q0[0::2, None] + np.cos(psi) * q0[1::2, None]
        tip = np.linalg.norm(disk.fields[blade.tip_point][:, 4:] @ turned, axis=0).max()
        assert 1 - 2e-5 < tip / blade.tip_amplitude_m[0] <= 1 + 1e-12
        sxx, syy, szz, syz, sxz, sxy = np.einsum("mkq,mp->kpq", stress[blade.index].stress_pa,
                                                 turned)
        von_mises = np.sqrt(0.5 * ((sxx - syy)**2 + (syy - szz)**2 + (szz - sxx)**2)
                            + 3 * (syz**2 + sxz**2 + sxy**2))
        assert 1 - 2e-5 < von_mises.max() / blade.max_stress_pa[0] <= 1 + 1e-12
        # the blades themselves: every tip of the annulus in the static deformation
        perm = sector_permutation(disk.nodes, disk.n_blades, 1e-9)
        tips = [blade.tip_point]
        for _ in range(disk.n_blades - 1):
            tips.append(int(perm[tips[-1]]))
        blades = max(np.linalg.norm(disk.fields[p][:, 4:] @ q0) for p in tips)
        assert np.cos(np.pi / disk.n_blades) <= blades / blade.tip_amplitude_m[0] <= 1 + 1e-12


@SLOW_JOB
def test_two_stage_forced_response(two_stage):
    """The README's forced response of the two-stage example: the unbalance peak at the
    forward fan critical, the fan's blades, the crossing table of the operating range.

    The README's figures are regression guards, each beside the independent test of the
    same quantity: the orbit (9.34e-5 m) is fixed by the energy balance of
    :func:`test_two_stage_unbalance_response_balances_its_energy`, the fan's tip bound
    (5.50e-5 m) by :func:`test_two_stage_blade_bounds_are_the_disk_frame_peaks`, and the
    crossing peak (0.0344 m per kg m) by the dense search below."""
    from bladeshaft.response import forced_response

    _, out, spec = two_stage
    doc = json.loads((out / "response.json").read_text())
    speeds = np.array(doc["speed_rad_s"])
    # the model's 121 speeds, and the refinement around the criticals in the range
    assert np.all(np.isin(np.linspace(0.0, 600.0, 121), speeds)) and speeds.size > 121
    assert doc["stations"] == [3, 6, 8] and np.shape(doc["u_amplitude_m"]) == (speeds.size, 3)
    orbit = np.array(doc["major_semi_axis_m"])
    k, s = np.unravel_index(np.argmax(orbit), orbit.shape)
    (fw,) = [r for r in doc["critical_speeds"]["rows"] if r["status"] == "excited"]
    assert (fw["mode"], fw["whirl"], fw["station"]) == (2, "forward", 8)
    assert speeds[k] == fw["peak_speed_rad_s"] and doc["stations"][s] == 8
    assert orbit.max() == pytest.approx(fw["peak_amplitude_m"], rel=1e-12)  # a batch solve
    assert orbit[speeds == 320.0, 2][0] == pytest.approx(9.34e-5, rel=1e-3)  # on the grid
    assert orbit.max() == pytest.approx(9.355e-5, rel=1e-3)  # README: 93 um at the fan
    fan, compressor = doc["blades"]
    assert (fan["disk"], compressor["disk"]) == (0, 1)
    assert int(np.argmax(fan["tip_amplitude_m"])) == k  # the blades peak with the orbit
    assert max(fan["tip_amplitude_m"]) == pytest.approx(5.50e-5, rel=1e-3)  # README: 55 um
    rows = doc["crossings"]["rows"]
    assert doc["crossings"]["range_rad_s"] == [300.0, 500.0]
    assert [(r["mode"], r["order"]) for r in rows] == [(2, 1), (5, 2), (7, 4), (4, 1), (9, 4),
                                                       (6, 3), (8, 4), (7, 3), (12, 4)]
    # the first row's peak is the largest tip bound per unit unbalance (Excitation.scale,
    # the fan's 1.6e-3 kg m) near the crossing: a dense grid of 0.05 rad/s across 2 rad/s
    # around the crossing never exceeds it and comes within the grid's spacing of it
    # (measured 4.8e-6 below); the 5 rad/s sweep of response.json stays below it (4.6e-4)
    first = rows[0]["disks"][0]
    excitation = spec.excitations[0]
    assert excitation.scale == 1.6e-3
    grid = rows[0]["speed_rad_s"] + np.linspace(-1.0, 1.0, 41)
    dense = forced_response(spec.rotor, excitation, grid, stations=[8]).blades[0]
    peak = first["tip_amplitude_m_per_unit"]
    assert 1 - 2e-5 < dense.tip_amplitude_m.max() / excitation.scale / peak <= 1 + 1e-9
    assert max(fan["tip_amplitude_m"]) / excitation.scale <= peak * (1 + 1e-12)
    assert peak == pytest.approx(0.0344, rel=2e-3)  # README (regression guard)
    assert not rows[3]["disks"][0]["resonant"]  # the backward 1x crossing: not excited
    assert all(r["disks"][0]["resonant"] for i, r in enumerate(rows) if i != 3)
    for name in ("response_unbalance_bode.png", "response_unbalance_polar.png",
                 "response_order_2_blades.png", "response_order_2_stress.png", "crossings.png",
                 "response_unbalance_stress.png", "response.nc",
                 "crossings.csv"):
        assert (out / name).exists(), name


@SLOW_JOB
def test_two_stage_fan_critical_speeds_against_a_rigid_overhung_fan(two_stage):
    """Estimate: the fan as a rigid body on the static stiffness of the massless shaft and
    its (undamped) bearings at the fan station, whirling synchronously: in the (u, phi_y)
    plane ``det(K_tip - Omega^2 (M_fan -/+ Ip e e^T)) = 0`` (forward / backward, ``e`` the
    tilt). The pipeline reproduces the estimate on its own model exactly (to the Campbell
    crossing's interpolation); the example's flexible fan (first ND = 1 mode at 503 rad/s),
    shaft (82 kg) and compressor (71 kg) lower the two fan criticals by 3.2 % (backward) and
    3.5 % (forward)."""
    import scipy.linalg as sla

    from bladeshaft.model import MountedDisk, Rotor
    from bladeshaft.resonance import critical_speeds
    from bladeshaft.shaft import BeamShaft, Bearing, ShaftSystem
    from bladeshaft.sweep import campbell

    doc, _, spec = two_stage
    rotor = spec.rotor
    shaft = rotor.shaft
    massless = BeamShaft(shaft.positions_m, shaft.outer_diameter_m, shaft.inner_diameter_m,
                         shaft.youngs_modulus_pa, shaft.shear_modulus_pa, 0.0,
                         shear=shaft.shear)
    bearings = [Bearing(b.station, kxx=b.kxx, kyy=b.kyy) for b in rotor.bearings]
    system = ShaftSystem(massless, bearings)
    flexibility = np.linalg.inv(system.stiffness + system.bearing_matrices()[0])
    tip = [4 * 8, 4 * 8 + 3]  # u and phi_y of the fan's station
    k_tip = np.linalg.inv(flexibility[np.ix_(tip, tip)])
    fan = rotor.disks[0].disk
    inertia = fan.inertia_gram[np.ix_([0, 3], [0, 3])]
    tilt = np.diag([0.0, fan.polar_inertia_kg_m2])
    forward = np.sqrt(np.max(sla.eigvals(k_tip, inertia - tilt).real))
    backward = np.sqrt(np.min(sla.eigvals(k_tip, inertia + tilt).real))
    model = Rotor(shaft=massless, bearings=bearings, disks=[MountedDisk(8, fan.truncated(0))])
    found = critical_speeds(campbell(model, np.linspace(0.0, 800.0, 161)))
    assert [c.whirl for c in found][:2] == ["backward", "forward"]
    np.testing.assert_allclose([c.speed_rad_s for c in found][:2], [backward, forward],
                               rtol=1e-4)
    crit = doc["critical_speeds"]
    for c, estimate in zip(crit[:2], (backward, forward), strict=True):
        assert 0.95 * estimate < c["speed_rad_s"] < estimate


def test_readme_whole_rotor_snippet_runs(capsys, monkeypatch):
    """The README's whole-rotor Python example, as written (run from the repository root)."""
    import re

    readme = (EXAMPLES.parent / "README.md").read_text()
    snippet = next(b for b in re.findall(r"```python\n(.*?)```", readme, re.S)
                   if "MountedDisk" in b)
    monkeypatch.chdir(EXAMPLES.parent)
    exec(compile(snippet, "README.md", "exec"), {})
    lines = capsys.readouterr().out.splitlines()
    assert lines and all(line.split()[1] in ("forward", "backward") for line in lines)


def test_readme_response_snippet_runs(capsys, monkeypatch):
    """The README's forced-response Python example, as written (from the repository root).

    What it prints, against independent references: the speed of the largest orbit at the
    fan is the forward critical speed of the same rotor found by the eigen solve
    (:func:`bladeshaft.resonance.critical_speeds`; an unbalance drives forward whirl),
    within one 5 rad/s step of the speed grid (measured 2.0 rad/s: 470 against 468.0);
    the printed tip amplitude is the peak bound ``a(D+) + a(D-)`` of the blade tips, which
    the sampled disk-frame motion of the 24 tips over one revolution (the pair coordinates
    rotated back by ``-W t``) never exceeds and reaches to 0.9943 (the anisotropic bearing:
    forward and backward parts, not in phase on any one blade)."""
    import re

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from bladeshaft.resonance import critical_speeds
    from bladeshaft.sweep import campbell
    from bladeshaft.symmetry import sector_permutation

    readme = (EXAMPLES.parent / "README.md").read_text()
    snippet = next(b for b in re.findall(r"```python\n(.*?)```", readme, re.S)
                   if "unbalance_response" in b)
    monkeypatch.chdir(EXAMPLES.parent)
    names = {}
    exec(compile(snippet, "README.md", "exec"), names)
    plt.close("all")
    speed, tip = (float(v) for v in capsys.readouterr().out.split())
    rotor, speeds, r = names["rotor"], names["speeds"], names["r"]
    forward = [c.speed_rad_s for c in critical_speeds(campbell(rotor, speeds))
               if c.whirl == "forward"]
    assert min(abs(c - speed) for c in forward) < speeds[1] - speeds[0]
    # the tip bound against the sampled motion of every blade tip at that speed
    blade = r.blades[0]
    k = int(np.argmax(blade.tip_amplitude_m))
    assert tip == blade.tip_amplitude_m[k]
    disk = rotor.disks[0].disk
    w = speeds[k]
    q = r.vector[k][[i for i, name in enumerate(r.coordinates) if name.startswith("disk0.")]]
    t = np.linspace(0.0, 2 * np.pi / w, 721)[:-1]
    fixed = (q[:, None] * np.exp(1j * w * t)).real
    c, s = np.cos(w * t), np.sin(w * t)
    rotated = np.empty_like(fixed)  # R(-W t) on every pair: the disk frame
    rotated[0::2] = c * fixed[0::2] + s * fixed[1::2]
    rotated[1::2] = -s * fixed[0::2] + c * fixed[1::2]
    perm = sector_permutation(disk.nodes, disk.n_blades, 1e-9)
    tips = [blade.tip_point]
    for _ in range(disk.n_blades - 1):
        tips.append(int(perm[tips[-1]]))
    sampled = max(np.linalg.norm(disk.fields[p][:, 4:] @ rotated, axis=0).max() for p in tips)
    assert 0.98 * tip < sampled <= tip * (1 + 1e-12)


def _html_tables(html: str) -> dict[str, list[list[str]]]:
    """The first table after each ``<h2>`` of a report, as cell texts."""
    import html as html_module
    import re

    out = {}
    for part in html.split("<h2")[1:]:
        heading = re.sub(r"<[^>]+>", "", part[part.index(">") + 1:part.index("</h2>")])
        if "<table" not in part:
            continue
        table = part[part.index("<table"):part.index("</table>")]
        out[heading.strip()] = [
            [html_module.unescape(re.sub(r"<[^>]+>", "", c)).strip()
             for c in re.findall(r"<t[hd][^>]*>(.*?)</t[hd]>", row, re.S)]
            for row in re.findall(r"<tr[^>]*>(.*?)</tr>", table, re.S)]
    return out


def _markdown_table(text: str, header_start: str) -> list[list[str]]:
    lines = text.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith(header_start))
    rows = []
    for line in lines[start:]:
        if not line.startswith("|"):
            break
        if set(line) <= set("|-"):
            continue
        cells = line.strip().strip("|").replace("\\|", "\x00").split("|")
        rows.append([c.replace("\x00", "|").strip() for c in cells])
    return rows


@SLOW_JOB
def test_readme_shows_the_report_tables_of_the_two_stage_example(two_stage):
    """The README's critical speed, response peak and bearing load tables are the two-stage
    report's, cell for cell (what a reader of the README sees is what the run writes)."""
    _, out, _ = two_stage
    report = _html_tables((out / "report.html").read_text())
    readme = (EXAMPLES.parent / "README.md").read_text()
    for heading, header in (("Critical speeds", "| mode | whirl | speed [rad/s] | speed [rpm]"),
                            ("Response peaks", "| excitation | station |"),
                            ("Bearing loads", "| excitation | bearing station |")):
        assert _markdown_table(readme, header) == report[heading], heading


def test_readme_stability_snippet_runs(capsys, monkeypatch):
    """The README's level I screening of the two-stage rotor, as written (from the
    repository root). The screening itself is tested on the closed form
    ``Q_0 = c sqrt(k / m)`` (tests/test_api_stability.py); here the README's printed line
    is a regression guard, and the level I verdict follows from the printed numbers by
    API 684's rule (ratio >= 2 and log decrement at Q_A >= 0.1)."""
    import re

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    readme = (EXAMPLES.parent / "README.md").read_text()
    snippet = next(b for b in re.findall(r"```python\n(.*?)```", readme, re.S)
                   if "stability_screening" in b)
    monkeypatch.chdir(EXAMPLES.parent)
    namespace = {}
    exec(compile(snippet, "README.md", "exec"), namespace)
    line = capsys.readouterr().out.strip().splitlines()[-1]
    assert f"prints `{line}`" in readme
    q0, at_qa, ratio, passes = line.split()
    assert float(ratio) == pytest.approx(float(q0) / 2e6, rel=1e-3)
    assert passes == str(float(ratio) >= 2.0 and float(at_qa) >= 0.1)
    plt.close("all")
