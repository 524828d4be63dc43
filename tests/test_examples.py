"""The shipped examples run as tests (the README's main job included)."""

import json
from pathlib import Path

import numpy as np
import pytest

from bladeshaft.cli import main

EXAMPLES = Path(__file__).parents[1] / "examples"


@pytest.mark.parametrize("name", ["lumped_fan", "e3_fan"])
def test_example_main_job(name, tmp_path):
    out = tmp_path / name
    assert main(["analyze", str(EXAMPLES / name / "model.toml"), "--out", str(out),
                 "--quiet"]) == 0
    doc = json.loads((out / "results.json").read_text())
    n = 4 + 2 * doc["model"]["n_mode_pairs"]
    assert np.shape(doc["frequency_hz"]) == (61, n)
    assert not any(any(row) for row in doc["unstable"])  # conservative: no instability
    assert doc["resonances"] and (out / "campbell.png").exists()


def test_e3_surrogate_meets_its_specification():
    """The surrogate's stated targets (examples/e3_fan/model.toml header, issue #3)."""
    from bladeshaft.io import load_model

    disk = load_model(EXAMPLES / "e3_fan" / "model.toml").rotor.disk
    tip = np.max(np.hypot(disk.nodes[:, 0], disk.nodes[:, 1]))
    assert 2.0 < 2 * tip < 2.2  # tip diameter about 2.1 m
    assert disk.frequency_hz[0] == pytest.approx(80.0, rel=0.05)  # first ND = 1 near 80 Hz


@pytest.fixture(scope="module")
def two_stage(tmp_path_factory):
    """The two-stage example's main job, its FE disks cached in a temporary folder."""
    from bladeshaft.io import load_model

    tmp = tmp_path_factory.mktemp("two_stage")
    model = EXAMPLES / "two_stage" / "model.toml"
    out = tmp / "out"
    assert main(["analyze", str(model), "--out", str(out), "--quiet",
                 "--cache-dir", str(tmp / "cache")]) == 0
    return (json.loads((out / "results.json").read_text()), out,
            load_model(model, cache_dir=tmp / "cache"))


def test_two_stage_main_job(two_stage):
    doc, out, spec = two_stage
    assert np.shape(doc["frequency_hz"]) == (61, 12)  # [analysis] n_modes = 12 of 56
    assert np.shape(doc["log_decrement"]) == (61, 12)
    for name in ("campbell.png", "critical_speed_map.png", "shaft_line_1.png"):
        assert (out / name).exists()
    # the stages alone, hub clamped at rest: the values stated in the model file's header
    fan, compressor = doc["model"]["disks"]
    np.testing.assert_allclose(fan["disk_frequency_hz"], [80.08, 218.1, 334.3, 540.8, 854.4,
                                                          959.8], rtol=1e-3)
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
    assert doc["critical_speed_map"]["forward_rad_s"]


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
