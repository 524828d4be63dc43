"""The drive-train example (``examples/drive_train``) end to end, against independent models.

``bladeshaft analyze`` on the shipped model file (``motion = "all"``), then:

- its torsional/axial curves against :func:`~bladeshaft.torsional_axial.
  torsional_axial_campbell` on the same rotor built by hand in Python (the fan's ND = 0
  set generated afresh from the truss, not read from ``disk.npz``): the model file, the
  main job and its writers add nothing;
- a rigid-fan variant of the file (the fan a rigid disk of its mass and polar inertia)
  through the main job against a train assembled here in numpy (two-node bar elements,
  consistent mass, the thrust bearing, the coupling, the inertias; state space with
  every damper): the frequencies, and the critical speeds ``Omega = omega_d`` (curves of
  rigid disks do not depend on the speed, so the 1x crossing is exact);
- the flexible fan's lowest train mode (fan against generator, about 35 Hz, far below
  the blades' 80 Hz) within 3 % below the rigid fan's, as blade flexibility lowers it;
- the blade-dominated mode (``fan ND0``) crossing the 120 Hz line where a direct solve
  puts it;
- the torque responses of the file (the 100 Hz air-gap torque at the generator, the 2x
  ripple at the gearbox) against ``(K + i w C - w^2 M) X = F`` solved here, and the
  README's numbers of them.
"""

import json
import re
import tomllib
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg

from bladeshaft import truss as lumped
from bladeshaft.cli import main
from bladeshaft.inputs import load_model
from bladeshaft.model import MountedDisk, RigidDisk, Rotor
from bladeshaft.shaft import BeamShaft, Bearing, TorsionalCoupling
from bladeshaft.torsional_axial import (
    assemble_torsional_axial,
    torsional_axial_campbell,
    torsional_axial_modes,
)

EXAMPLE = Path(__file__).parents[1] / "examples" / "drive_train"
SPEC = tomllib.loads((EXAMPLE / "model.toml").read_text())


@pytest.fixture(scope="module")
def job(tmp_path_factory):
    out = tmp_path_factory.mktemp("drive_train") / "out"
    assert main(["analyze", str(EXAMPLE / "model.toml"), "--out", str(out), "--quiet"]) == 0
    return out, json.loads((out / "results.json").read_text())


def _rotor(fan) -> Rotor:
    """The example's rotor from its model file's numbers, built in Python."""
    s = SPEC["shaft"]
    shaft = BeamShaft(positions_m=np.array(s["positions_m"]),
                      outer_diameter_m=np.array(s["outer_diameter_m"]),
                      inner_diameter_m=np.array(s["inner_diameter_m"]),
                      youngs_modulus_pa=s["youngs_modulus_pa"],
                      shear_modulus_pa=s["shear_modulus_pa"], density_kg_m3=s["density_kg_m3"])
    bearings = [Bearing(**{k: v for k, v in b.items() if k != "name"}, name=b["name"])
                for b in SPEC["bearing"]]
    g = SPEC["disk"][1]
    generator = RigidDisk(g["station"], g["mass"], g["polar_inertia"], g["diametral_inertia"])
    c = SPEC["torsional_coupling"][0]
    coupling = TorsionalCoupling(c["station_a"], c["station_b"], c["stiffness_n_m_rad"],
                                 c["damping_n_m_s_rad"], name=c["name"])
    return Rotor(shaft=shaft, bearings=bearings, disks=[fan, generator],
                 torsional_couplings=[coupling])


def test_the_job_writes_both_families(job):
    out, doc = job
    assert doc["status"] == "complete" and doc["motion"] == "all"
    assert "whirl" in doc and "critical_speeds" in doc  # the lateral job as ever
    for name in ("campbell.png", "torsional_axial_campbell.png", "campbell_all.png",
                 "torsional_axial_campbell.csv", "torsional_axial_resonances.csv",
                 "report.html"):
        assert (out / name).stat().st_size > 200, name
    family = doc["torsional_axial"]
    assert family["fixed_frequencies_hz"] == [100.0, 120.0]
    assert not family["any_unstable"]


def test_curves_are_the_core_sweep_of_the_rotor_built_by_hand(job):
    _, doc = job
    fan = lumped.fan_truss()
    disk = load_model(EXAMPLE / "model.toml").rotor.disks[0].disk  # its ND = 1 pairs
    nd0 = lumped.hub_fixed_nd0_modes(fan, 6, geometric_stiffness=True)
    rotor = _rotor(MountedDisk(0, disk, "fan", nd0=nd0))
    speeds = np.array(doc["torsional_axial"]["speed_rad_s"])
    sweep = torsional_axial_campbell(rotor, speeds)
    written = np.array(doc["torsional_axial"]["frequency_hz"], dtype=float)
    mine = np.sort(sweep.frequency_hz, axis=1)
    np.testing.assert_allclose(written[:, 1:], mine[:, 1:], rtol=1e-11)
    assert abs(written[0, 0]) < 1e-6  # the free twist of the train (no torsional restraint)


def _numpy_matrices(fan_mass, fan_ip):
    """``M, C, K`` of the train with a rigid fan, assembled here (w, theta per station)."""
    s = SPEC["shaft"]
    z = np.array(s["positions_m"])
    n = z.size
    m, c, k = (np.zeros((2 * n, 2 * n)) for _ in range(3))
    bar = np.array([[1.0, -1.0], [-1.0, 1.0]])
    consistent = np.array([[2.0, 1.0], [1.0, 2.0]]) / 6.0
    for e in range(n - 1):
        le = z[e + 1] - z[e]
        do, di = s["outer_diameter_m"][e], s["inner_diameter_m"][e]
        area = np.pi * (do**2 - di**2) / 4
        polar = np.pi * (do**4 - di**4) / 32
        for dof, stiff, inertia in ((0, s["youngs_modulus_pa"] * area,
                                     s["density_kg_m3"] * area),
                                    (1, s["shear_modulus_pa"] * polar,
                                     s["density_kg_m3"] * polar)):
            idx = np.ix_([2 * e + dof, 2 * e + 2 + dof], [2 * e + dof, 2 * e + 2 + dof])
            k[idx] += stiff / le * bar
            m[idx] += inertia * le * consistent
    g = SPEC["disk"][1]
    for station, mass, ip in ((0, fan_mass, fan_ip), (g["station"], g["mass"],
                                                      g["polar_inertia"])):
        m[2 * station, 2 * station] += mass
        m[2 * station + 1, 2 * station + 1] += ip
    for b in SPEC["bearing"]:
        w = 2 * b["station"]
        k[w, w] += b.get("kzz", 0.0)
        c[w, w] += b.get("czz", 0.0)
    cp = SPEC["torsional_coupling"][0]
    idx = np.ix_([2 * cp["station_a"] + 1, 2 * cp["station_b"] + 1],
                 [2 * cp["station_a"] + 1, 2 * cp["station_b"] + 1])
    k[idx] += cp["stiffness_n_m_rad"] * bar
    c[idx] += cp["damping_n_m_s_rad"] * bar
    return m, c, k


def _numpy_train(fan_mass, fan_ip):
    """Damped eigenvalues ``lambda`` (``Im > 0``, rising) of the rigid-fan train: state space."""
    m, c, k = _numpy_matrices(fan_mass, fan_ip)
    inv = np.linalg.inv(m)
    size = m.shape[0]
    state = np.block([[np.zeros_like(m), np.eye(size)], [-inv @ k, -inv @ c]])
    lam = scipy.linalg.eigvals(state)
    lam = lam[lam.imag > 1e-6]
    return lam[np.argsort(lam.imag)]


def test_rigid_fan_variant_against_a_train_assembled_here(tmp_path):
    text = (EXAMPLE / "model.toml").read_text()
    fan = load_model(EXAMPLE / "model.toml").rotor.disks[0].disk
    rigid = (f'station = 0\nmass = {fan.total_mass_kg!r}\npolar_inertia = '
             f'{fan.polar_inertia_kg_m2!r}\ndiametral_inertia = {fan.diametral_inertia_kg_m2!r}'
             '\nname = "fan"')
    text = re.sub(r'station = 0\nmodes = "disk.npz"[^\n]*\nname = "fan"', rigid, text)
    text = text.replace('motion = "all"', 'motion = "torsional_axial"')
    (tmp_path / "model.toml").write_text(text)
    out = tmp_path / "out"
    assert main(["analyze", str(tmp_path / "model.toml"), "--out", str(out), "--quiet",
                 "--no-plots"]) == 0
    family = json.loads((out / "results.json").read_text())["torsional_axial"]
    lam = _numpy_train(fan.total_mass_kg, fan.polar_inertia_kg_m2)
    written = np.array(family["frequency_hz"], dtype=float)
    for row in written:  # every speed: rigid disks' curves do not depend on it
        np.testing.assert_allclose(row[1:], lam.imag / (2 * np.pi), rtol=1e-12)
    speeds = np.array(family["speed_rad_s"])
    below = lam.imag[lam.imag < speeds[-1]]
    criticals = [c["speed_rad_s"] for c in family["critical_speeds"]]
    np.testing.assert_allclose(criticals, below, rtol=1e-12)
    zeta = -lam.real / np.abs(lam)
    np.testing.assert_allclose([c["damping_ratio"] for c in family["critical_speeds"]],
                               zeta[:below.size], rtol=1e-10)


def test_blade_flexibility_lowers_the_train_mode_and_the_120_hz_crossing(job, tmp_path):
    _, doc = job
    fan = load_model(EXAMPLE / "model.toml").rotor.disks[0].disk
    rigid = _numpy_train(fan.total_mass_kg, fan.polar_inertia_kg_m2)[0].imag / (2 * np.pi)
    family = doc["torsional_axial"]
    first = np.array(family["frequency_hz"], dtype=float)[0, 1]
    assert family["label"][0][1] == "shaft torsion"
    assert first < rigid  # the blades lag the hub below their own frequency: more inertia
    # at rest, exactly: the fan's ND = 0 modes condensed onto its hub at the frequency
    # itself (M_hub(omega) = M_hh + M_hq diag(omega^2 / (omega_n^2 - omega^2)) M_qh),
    # the train above undamped, iterated to its fixed point
    nd0 = load_model(EXAMPLE / "model.toml").rotor.disks[0].nd0
    mass = nd0.integrals["mass"]
    coupling = mass[:2, 2:]
    omega_n2 = np.diag(nd0.elastic)[2:]
    m, _, k = _numpy_matrices(mass[0, 0], mass[1, 1])
    omega = 2 * np.pi * rigid
    for _ in range(50):
        added = coupling @ np.diag(omega**2 / (omega_n2 - omega**2)) @ coupling.T
        mw = m.copy()
        mw[:2, :2] += added
        roots = np.sqrt(np.clip(scipy.linalg.eigvalsh(k, mw), 0.0, None))
        omega = roots[np.argmin(np.abs(roots - omega))]
    # the written frequency is damped (the gearbox's 300 N m s/rad): zeta^2 / 2 ~ 1e-5
    np.testing.assert_allclose(first, omega / (2 * np.pi), rtol=1e-4)
    (blade,) = [r for r in family["resonances"] if r["line"] == "120 Hz"]
    assert blade["label"] == "fan ND0"
    model = load_model(EXAMPLE / "model.toml")
    modes = torsional_axial_modes(assemble_torsional_axial(model.rotor, blade["speed_rad_s"]))
    assert np.min(np.abs(modes.frequencies_hz - 120.0)) < 1e-4 * 120.0
    assert not [r for r in family["resonances"] if r["line"] == "100 Hz"]


def _direct_solve(rotor, speed, w, loads):
    """``X`` of ``(K + i w C - w^2 M) X = F`` on the assembled axial/torsional system."""
    mats = assemble_torsional_axial(rotor, speed)
    force = np.zeros(len(mats.coordinates), dtype=complex)
    for station, torque in loads:
        force[mats.coordinates.index(f"theta_z_{station}")] += torque
    dyn = mats.stiffness + 1j * w * mats.damping - w * w * mats.mass
    return mats.coordinates, np.linalg.solve(dyn, force)


@pytest.mark.parametrize("line", ["100 Hz", "2x"])
def test_torque_responses_against_a_direct_solve(job, line):
    """The example's air-gap torque (100 Hz at the generator) and 2x coupling ripple:
    twist, span and coupling torque and the fan's ND = 0 tip amplitude from the main job
    against ``(K + i w C - w^2 M) X = F`` solved here, the tip from the stored ND = 0
    shapes (the largest-radius point, ``D = sum_n q_n psi_n``, its peak over a period the
    ellipse's major semi-axis ``sqrt((|D|^2 + |D . D|) / 2)``)."""
    _, doc = job
    (entry,) = [e for e in doc["torsional_axial_response"] if e["line"] == line]
    model = load_model(EXAMPLE / "model.toml")
    rotor = model.rotor
    tables = [t for t in SPEC["harmonic_load"]
              if (f"{t['frequency_hz']:g} Hz" if "frequency_hz" in t else f"{t['order']:g}x")
              == line]
    loads = [(t["station"], t["moment_n_m"]) for t in tables]
    nd0 = rotor.disks[0].nd0
    tip = int(np.argmax(np.hypot(nd0.nodes[:, 0], nd0.nodes[:, 1])))
    assert entry["blades"][0]["tip_point"] == tip
    psi = np.asarray(nd0.modes)[tip]                          # (3, b)
    s = SPEC["shaft"]
    z = np.array(s["positions_m"])
    gj_l = (s["shear_modulus_pa"] * np.pi * (np.array(s["outer_diameter_m"])**4
            - np.array(s["inner_diameter_m"])**4) / 32 / np.diff(z))
    cp = SPEC["torsional_coupling"][0]
    speeds = np.array(entry["speed_rad_s"])
    rpm_ = np.array(entry["speed_rpm"])
    span_written = np.array(entry["span_torque_amplitude_n_m"], dtype=float)
    assert rpm_[0] == 300.0 and rpm_[-1] == 4500.0
    for k in range(speeds.size):  # every speed written, the refined ones at the peaks too
        speed = speeds[k]
        w = (2 * np.pi * tables[0]["frequency_hz"] if "frequency_hz" in tables[0]
             else tables[0]["order"] * speed)
        names, x = _direct_solve(rotor, speed, w, loads)
        twist = np.array([x[names.index(f"theta_z_{j}")] for j in range(z.size)])
        np.testing.assert_allclose(entry["theta_z_amplitude_rad"][k], np.abs(twist),
                                   rtol=1e-12, atol=1e-14 * np.abs(twist).max())
        np.testing.assert_allclose(span_written[k], np.abs(gj_l * np.diff(twist)),
                                   rtol=1e-12)
        coupling = ((cp["stiffness_n_m_rad"] + 1j * w * cp["damping_n_m_s_rad"])
                    * (twist[cp["station_b"]] - twist[cp["station_a"]]))
        np.testing.assert_allclose(entry["coupling_torque_amplitude_n_m"][k][0],
                                   abs(coupling), rtol=1e-12)
        q = np.array([x[names.index(f"fan.q0_{n + 1}")] for n in range(nd0.n_modes)])
        d = psi @ q
        peak = np.sqrt((np.vdot(d, d).real + abs(d @ d)) / 2)
        np.testing.assert_allclose(entry["blades"][0]["tip_amplitude_m"][k], peak, rtol=1e-12)


def test_torque_responses_say_what_the_readme_says(job):
    """The README's numbers of the drive train's torque responses, and where their peaks
    lie: the 2x span torque's at the 2x crossing of the train mode (``T2``, the written
    resonance), the 2x tip's at the top speed, where 2x meets the fan's ND = 0 family."""
    out, doc = job
    for name in ("100_hz", "2x"):
        assert (out / f"torsional_axial_response_{name}.png").stat().st_size > 10_000
    lo, hi = SPEC["analysis"]["operating_range_rpm"]
    got = {}
    for e in doc["torsional_axial_response"]:
        rpm_ = np.array(e["speed_rpm"])
        span = np.array(e["span_torque_amplitude_n_m"], dtype=float).max(axis=1)
        coupling = np.array(e["coupling_torque_amplitude_n_m"], dtype=float)[:, 0]
        tip = np.array(e["blades"][0]["tip_amplitude_m"], dtype=float)
        inside = (rpm_ >= lo) & (rpm_ <= hi)
        got[e["line"]] = {"span": span.max(), "span_rpm": rpm_[np.argmax(span)],
                          "coupling": coupling.max(), "tip_inside": tip[inside].max(),
                          "tip": tip.max(), "tip_rpm": rpm_[np.argmax(tip)]}
    hz, x2 = got["100 Hz"], got["2x"]
    # 100 Hz at the generator: its 150 kg m^2 carries the torque, ~4 % reaches the shaft
    assert f"{hz['span']:.3g} {hz['coupling']:.3g}" == "11.3 10.3"
    assert f"{hz['tip_inside'] * 1e6:.3g} {hz['tip'] * 1e6:.3g}" == "1.39 11"
    assert hz["tip_rpm"] == 300.0  # the lowest speed: fan ND0 (103.5 Hz at rest) nearest
    assert f"{x2['span']:.4g} {x2['coupling']:.4g}" == "3765 3533"
    assert f"{x2['tip_inside'] * 1e6:.3g} {x2['tip'] * 1e3:.3g}" == "20.6 1.24"
    assert x2["tip_rpm"] == 4500.0
    (t2,) = [r for r in doc["torsional_axial"]["resonances"]
             if r["line"] == "2x" and r["mode"] == 2]
    assert abs(x2["span_rpm"] / t2["speed_rpm"] - 1) < 1e-3


def test_report_table_of_the_torque_responses(job, tmp_path):
    """report.html's "Torsional/axial response peaks", rendered by headless Chromium (as
    tests/deliverables does): each line's cells the maxima of results.json's arrays."""
    from tests.deliverables.test_report import _dom

    out, doc = job
    dom = _dom(out / "report.html", tmp_path)
    part = dom[dom.index("<h3>Torsional/axial response peaks</h3>"):]
    table = part[:part.index("</table>")]
    rows = [[re.sub(r"<[^>]+>", "", c).strip()
             for c in re.findall(r"<t[hd][^>]*>(.*?)</t[hd]>", row, re.S)]
            for row in re.findall(r"<tr[^>]*>(.*?)</tr>", table, re.S)]
    assert rows[0][:3] == ["line", "loads", "largest twist [mrad]"]
    assert rows[0][-1] == "unstable speeds [rad/s]"
    entries = doc["torsional_axial_response"]
    assert [r[0] for r in rows[1:]] == [e["line"] for e in entries]
    for cells, e in zip(rows[1:], entries, strict=True):
        speeds = np.array(e["speed_rad_s"])
        twist = np.array(e["theta_z_amplitude_rad"], dtype=float)
        k, s = np.unravel_index(np.nanargmax(twist), twist.shape)
        assert cells[2:5] == [f"{twist[k, s] * 1e3:.4g}", str(e["stations"][s]),
                              f"{speeds[k]:.1f}"]
        torque = np.concatenate([np.array(e["span_torque_amplitude_n_m"], dtype=float),
                                 np.array(e["coupling_torque_amplitude_n_m"], dtype=float)],
                                axis=1)
        k, j = np.unravel_index(np.nanargmax(torque), torque.shape)
        where = (f"span {j} (stations {j}-{j + 1})" if j < len(e["stations"]) - 1
                 else e["couplings"][j - len(e["stations"]) + 1])
        assert cells[5:8] == [f"{torque[k, j]:.4g}", where, f"{speeds[k]:.1f}"]
        tip = np.array(e["blades"][0]["tip_amplitude_m"], dtype=float)
        k = int(np.nanargmax(tip))
        assert cells[8:11] == [f"{tip[k] * 1e6:.4g}", "fan", f"{speeds[k]:.1f}"]
        assert cells[11] == "none" and e["unstable_speeds_rad_s"] == []
