"""examples/two_spool runs as a test (tests/test_examples.py style), asserting physics.

References: a dense solve of the coupled rotor's state-space matrices written here
(``scipy.linalg.eig`` of ``[[0, I], [-M^-1 K, -M^-1 C]]`` from
:func:`bladeshaft.coupled.assemble_coupled`), against which the main job's band solve is
checked at three speeds; each resonance and critical speed on its own shaft's line
``k |speed_ratio| Omega / 2 pi`` (closed form). The unbalance response of each shaft: a
dense direct solve of the dynamic stiffness written here, with the unbalance force
written here; on this isotropic rotor every orbit a forward circle (closed form); its
peaks at the forward critical speeds of the unbalanced shaft's own 1x line (the Campbell
diagram, within the response's speed step). The order (156), the band and the count
of resonances per shaft are the numbers the README gives, kept as regression guards.
"""

import json
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg

from bladeshaft.cli import main
from bladeshaft.coupled import assemble_coupled
from bladeshaft.inputs import load_model

MODEL = Path(__file__).parents[1] / "examples" / "two_spool" / "model.toml"


# the full main job (about 12 s) runs in CI's slow pass; the default pass keeps the dense
# direct solve of the response below and the coupled band = dense solve of
# tests/test_spools.py (test_band_solver_equals_dense_on_a_coupled_rotor)
SLOW_JOB = pytest.mark.slow


@pytest.fixture(scope="module")
def job(tmp_path_factory):
    out = tmp_path_factory.mktemp("two_spool") / "out"
    assert main(["analyze", str(MODEL), "--out", str(out), "--quiet"]) == 0
    return out, json.loads((out / "results.json").read_text())


@SLOW_JOB
def test_two_spool_main_job(job):
    out, doc = job
    assert doc["status"] == "complete" and not doc["any_unstable"]
    assert doc["band"]["solver"] == "band"  # order 156 >= 120: the band solve
    assert len(doc["coordinates"]) == 156
    assert doc["model"]["rotor"] == "coupled"
    assert [(s["name"], s["speed_ratio"]) for s in doc["model"]["spools"]] == [
        ("lp", 1.0), ("hp", 3.3)]
    assert doc["model"]["spool_engine_orders"] == {"lp": [1, 2], "hp": [1]}
    for name in ("campbell.png", "report.html", "resonances.csv", "campbell.csv"):
        assert (out / name).stat().st_size > 1000
    ratio = {"lp": 1.0, "hp": 3.3}
    for r in doc["resonances"]:
        assert r["frequency_hz"] == pytest.approx(
            r["order"] * ratio[r["shaft"]] * r["speed_rad_s"] / (2 * np.pi), rel=1e-12)
    for c in doc["critical_speeds"]:
        assert c["frequency_hz"] == pytest.approx(
            ratio[c["shaft"]] * c["speed_rad_s"] / (2 * np.pi), rel=1e-12)
    by_shaft = {s: sum(r["shaft"] == s for r in doc["resonances"]) for s in ratio}
    assert by_shaft == {"lp": 14, "hp": 12}  # README's two-spool section
    assert {c["shaft"] for c in doc["critical_speeds"]} == {"lp", "hp"}


@SLOW_JOB
def test_two_spool_band_solve_against_a_dense_state_space_solve(job):
    """The main job's band frequencies at 0, 210 and 420 rad/s are eigenvalues of the
    coupled matrices (a dense state-space solve written here): 1e-9 relative."""
    _, doc = job
    coupled = load_model(MODEL).rotor
    speeds = np.array(doc["speed_rad_s"])
    worst = 0.0
    for speed in (0.0, 210.0, 420.0):
        k = int(np.argmin(np.abs(speeds - speed)))
        mats = assemble_coupled(coupled, float(speeds[k]))
        m, c, kk = (np.asarray(a.toarray() if hasattr(a, "toarray") else a, float)
                    for a in (mats.mass, mats.damping, mats.stiffness))
        n = m.shape[0]
        minv = np.linalg.inv(m)
        a = np.block([[np.zeros((n, n)), np.eye(n)], [-minv @ kk, -minv @ c]])
        lam = scipy.linalg.eigvals(a)
        dense = np.sort(lam.imag[lam.imag > 0] / (2 * np.pi))
        band = np.array([f for f in doc["frequency_hz"][k] if f is not None])
        assert band.size >= 16
        for f in band:
            worst = max(worst, float(np.min(np.abs(dense - f)) / f))
        # the band is every mode below its top: none of the dense ones is missing
        top = doc["band"]["max_frequency_hz"]
        assert np.sum(dense < 0.99 * top) <= band.size
    assert worst < 1e-9


@SLOW_JOB
def test_two_spool_unbalance_response(job):
    out, doc = job
    summary = {r["shaft"]: r for r in doc["spool_unbalance_response"]}
    assert set(summary) == {"lp", "hp"} and all(r["verified"] for r in summary.values())
    ratio = {"lp": 1.0, "hp": 3.3}
    for shaft, r in summary.items():
        f = np.array(r["frequency_hz"])
        np.testing.assert_allclose(f, ratio[shaft] * np.array(r["speed_rad_s"]) / (2 * np.pi),
                                   rtol=1e-14)
        for st in r["stations"]:  # isotropic, co-rotating: forward circles
            major, minor = np.array(st["major_m"]), np.array(st["minor_m"])
            moving = major > 0
            np.testing.assert_allclose(minor[moving], major[moving], rtol=1e-7)
            assert all(np.array(st["forward"])[moving])
    # the peaks of each shaft's unbalance: at its own forward critical speeds
    criticals = {s: [c["speed_rad_s"] for c in doc["critical_speeds"]
                     if c["shaft"] == s and c["whirl"] == "forward"] for s in ratio}
    for shaft, station in (("lp", ("lp", 24)), ("hp", ("hp", 0))):
        r = summary[shaft]
        speeds = np.array(r["speed_rad_s"])
        (entry,) = [st for st in r["stations"] if (st["shaft"], st["station"]) == station]
        a = np.array(entry["major_m"])
        peaks = [speeds[k] for k in range(1, a.size - 1) if a[k] > a[k - 1] and a[k] > a[k + 1]]
        assert len(peaks) >= 2
        step = speeds[1] - speeds[0]
        for p in peaks:
            assert min(abs(p - c) for c in criticals[shaft]) <= step, (shaft, p)
    rows = (out / "spool_response.csv").read_text().splitlines()
    assert len(rows) == 1 + 2 * 85 * 36  # two unbalanced shafts, 85 speeds, 25 + 11 stations
    assert (out / "spool_response.png").stat().st_size > 10_000


def test_two_spool_unbalance_response_against_a_dense_direct_solve():
    """The HP unbalance's response at 300 rad/s: ``(K + i w C - w^2 M) X = F`` solved densely
    here, the force ``m e w^2 (1, -i)`` on the HPT's ``u, v`` written here (w = 3.3 x 300)."""
    from bladeshaft.analysis import spool_response_step
    from bladeshaft.coupled import coupled_coefficients
    from bladeshaft.inputs.model_file import SpoolResponseSpec

    spec = load_model(MODEL)
    given = dict(spec.spool_response.unbalances)
    (u,) = given["hp"]
    speed = 300.0
    spec_one = type(spec)(**{**spec.__dict__, "spool_response": SpoolResponseSpec(
        (("hp", (u,)),), np.array([speed]), (("hp", 0),))})
    (response,) = spool_response_step(spec_one)
    poly = coupled_coefficients(spec.rotor, condense=False)
    m, c, k = (a.toarray() for a in poly.sparse_at(speed, 3.3 * speed))
    w = 3.3 * speed
    names = list(poly.coordinates)
    force = np.zeros(len(names), complex)
    force[names.index("hp.u_0")] = u.magnitude_kg_m * w**2
    force[names.index("hp.v_0")] = -1j * u.magnitude_kg_m * w**2
    x = np.linalg.solve(k + 1j * w * c - w * w * m, force)
    got = response.station("hp", 0)[0, :2]
    expected = x[[names.index("hp.u_0"), names.index("hp.v_0")]]
    np.testing.assert_allclose(got, expected, rtol=1e-10)
    fan = response.station("lp", 24)[0, :2]
    np.testing.assert_allclose(fan, x[[names.index("lp.u_24"), names.index("lp.v_24")]],
                               rtol=1e-9)
