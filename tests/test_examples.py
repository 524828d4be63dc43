"""The shipped examples run as tests (the README's main job included), asserting physics.

References: the closed-form overhung rigid rotor (:mod:`tests.reference.rigid_rotor`) for
the "rigid disk, flexible shaft" curves, built from the disk's own inertia; the isotropic
rotor's double roots at rest; Ritz monotonicity of the convergence study; the values the
README and the model files document (hub-clamped ND = 1 frequencies, the 4EO margin of
the E3-like fan), so that they stay true. The FE cache goes to a temporary folder, so the
test never depends on what an earlier run left in ``examples/``.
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


@pytest.fixture(params=NAMES)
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


def test_e3_fan_meets_its_documented_figures(jobs):
    _, doc = jobs["e3_fan"]
    np.testing.assert_allclose(doc["model"]["disk_frequency_hz"], E3_ND1_HZ, rtol=6e-4)
    margins = [m for m in doc["interference"]["margins"]
               if m["order"] == 4 and m["speed_rad_s"] == 400.0]
    assert len(margins) == 1
    m = margins[0]
    assert (m["nodal_diameter"], m["family"]) == (4, 2)
    # "4EO lies 1.2 % below the second family": the mode sits 1.2 % above the excitation
    assert m["margin_percent"] == pytest.approx(1.2, abs=0.05)
