"""The main job with ``[analysis] motion = "torsional_axial"`` / ``"all"`` (issue 18).

References: the closed form of two rigid inertias on a shaft with a torsional coupling in
parallel (free-free: ``omega^2 = k (1/J1 + 1/J2)`` in twist, ``EA/L (1/m1 + 1/m2)`` axially;
with the coupling's damping ``c`` the relative coordinate's ``zeta = c / (2 sqrt(k J))``,
``J = J1 J2 / (J1 + J2)``): its frequencies do not depend on the speed, so every crossing
with ``k Omega`` is exactly ``k Omega = omega_d`` and the written resonances, critical
speeds, damping ratios and log decrements are checked to round-off. A fixed-frequency
crossing of a speed-dependent curve (a flexible disk's ND = 0 mode, centrifugally
stiffened) against a direct solve at the crossing speed. The lateral family of
``motion = "all"`` is the ``motion = "lateral"`` job's, number for number. Hostile
``fixed_frequencies_hz`` and lateral-only tables with ``motion = "torsional_axial"`` are
refused by name.
"""

import copy
import csv
import json

import numpy as np
import pytest

from bladeshaft.analysis import analyze, model_summary_lines, run
from bladeshaft.errors import ModelError
from bladeshaft.inputs import model_from_mapping
from bladeshaft.torsional_axial import (
    assemble_torsional_axial,
    torsional_axial_modes,
    torsional_axial_resonances,
)
from tests.test_nd0_model_file import RHO, A, E, G, J, L, _flexible, beam

KC, CC = 4.0e5, 60.0                 # coupling [N m/rad], [N m s/rad]
(M1, J1), (M2, J2) = (30.0, 0.6), (55.0, 1.7)
SPEEDS = list(np.linspace(0.0, 2000.0, 41))


def two_inertias(motion="torsional_axial", **analysis):
    # the coupling only where the motion solves it (the lateral motion refuses it)
    coupling = [] if motion == "lateral" else [
        {"station_a": 0, "station_b": 1, "stiffness_n_m_rad": KC, "damping_n_m_s_rad": CC,
         "name": "gearbox"}]
    doc = {"shaft": beam(),
            "analysis": {"speeds_rad_s": SPEEDS, "motion": motion, "engine_orders": 3,
                         **analysis},
            "disk": [{"station": 0, "mass": M1, "polar_inertia": J1, "diametral_inertia": 0.4},
                     {"station": 1, "mass": M2, "polar_inertia": J2, "diametral_inertia": 0.9}]}
    if coupling:
        doc["torsional_coupling"] = coupling
    return doc


def closed_form():
    """(twist omega_d [rad/s], its zeta, axial omega [rad/s]) of the two inertias."""
    k = G * J / L + KC
    j = J1 * J2 / (J1 + J2)
    omega_n = np.sqrt(k / j)
    zeta = CC / (2.0 * np.sqrt(k * j))
    axial = np.sqrt(E * A / L * (1 / M1 + 1 / M2))
    return omega_n * np.sqrt(1 - zeta**2), zeta, axial


def load(doc, tmp_path):
    return model_from_mapping(doc, path=tmp_path / "model.toml")


@pytest.fixture(scope="module")
def two_inertia_job(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("two_inertias")
    doc = two_inertias(fixed_frequencies_hz=[100.0])
    analyze(load(doc, tmp), tmp / "out")
    return tmp / "out", json.loads((tmp / "out" / "results.json").read_text())


def test_two_inertia_resonances_are_the_closed_form(two_inertia_job):
    out, doc = two_inertia_job
    twist, zeta, axial = closed_form()
    family = doc["torsional_axial"]
    assert doc["motion"] == "torsional_axial" and doc["status"] == "complete"
    # no lateral family: its contract keys are absent, its files not written
    assert "frequency_hz" not in doc and "whirl" not in doc
    assert not (out / "campbell.csv").exists() and not (out / "resonances.csv").exists()
    expected = sorted([(twist / k, "1x" if k == 1 else f"{k}x", k) for k in (1, 2, 3)]
                      + [(axial / 3, "3x", 3)])
    found = sorted((r["speed_rad_s"], r["line"], r["order"]) for r in family["resonances"])
    assert [(line, k) for _, line, k in found] == [(line, k) for _, line, k in expected]
    np.testing.assert_allclose([s for s, _, _ in found], [s for s, _, _ in expected],
                               rtol=1e-12)
    for r in family["resonances"]:
        assert r["fixed_frequency_hz"] is None  # constant curves at 165, 922 Hz: no 100 Hz
        np.testing.assert_allclose(r["frequency_hz"], r["order"] * r["speed_rad_s"] / (2 * np.pi),
                                   rtol=1e-12)
        np.testing.assert_allclose(r["speed_rpm"], r["speed_rad_s"] * 30 / np.pi, rtol=1e-12)
    # the torsional critical speed: the 1x crossing, with the coupling's damping
    (c,) = family["critical_speeds"]
    np.testing.assert_allclose(c["speed_rad_s"], twist, rtol=1e-12)
    np.testing.assert_allclose(c["damping_ratio"], zeta, rtol=1e-12)
    np.testing.assert_allclose(c["log_decrement"], 2 * np.pi * zeta / np.sqrt(1 - zeta**2),
                               rtol=1e-12)
    assert c["label"] == "shaft torsion"
    assert family["any_unstable"] is False
    assert not any(any(row) for row in family["unstable"])
    assert family["fixed_frequencies_hz"] == [100.0]


def test_two_inertia_curves_and_files(two_inertia_job):
    out, doc = two_inertia_job
    twist, _, axial = closed_form()
    family = doc["torsional_axial"]
    f = np.array(family["frequency_hz"], dtype=float)
    assert f.shape == (len(SPEEDS), 4)  # free twist and translation (0 Hz), two elastic
    np.testing.assert_allclose(f[:, 2:], np.tile([twist, axial], (len(SPEEDS), 1)) / (2 * np.pi),
                               rtol=1e-9)
    np.testing.assert_allclose(f[:, :2], 0.0, atol=1e-6)
    assert family["damping_ratio"][0][:2] == [None, None]  # the rigid-body roots: no ratio
    with open(out / "torsional_axial_campbell.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 4 * len(SPEEDS)
    by_curve = {}
    for row in rows:
        by_curve.setdefault(int(row["mode"]), []).append(float(row["frequency_hz"]))
    curve = np.array(family["curve"])
    for k in range(len(SPEEDS)):
        for i, j in enumerate(curve[k]):
            assert by_curve[int(j)][k] == pytest.approx(f[k, i], rel=1e-12, abs=1e-9)
    table = (out / "torsional_axial_resonances.csv").read_text().splitlines()
    assert table[0] == ("mode,line,order,fixed_frequency_hz,speed_rad_s,speed_rpm,"
                        "frequency_hz,in_operating_range,label")
    assert len(table) == 1 + len(family["resonances"])
    assert (out / "torsional_axial_campbell.png").stat().st_size > 10_000
    page = (out / "report.html").read_text()
    assert "Torsional/axial family" in page and "http" not in page.replace(
        'lang="en"', "")  # self-contained
    assert "shaft torsion" in page


def test_motion_all_keeps_the_lateral_job_number_for_number(tmp_path):
    lateral = run(load(two_inertias("lateral"), tmp_path))
    both = run(load(two_inertias("all"), tmp_path))
    assert lateral.torsional_axial is None
    for key in ("frequency_hz", "growth_rate_1_s", "forward_fraction"):
        assert np.array_equal(getattr(lateral.campbell, key), getattr(both.campbell, key),
                              equal_nan=True)
    assert lateral.resonances == both.resonances
    assert lateral.critical_speeds == both.critical_speeds
    twist, _, _ = closed_form()
    (c,) = both.torsional_axial.critical_speeds
    assert c.speed_rad_s == pytest.approx(twist, rel=1e-9)


def test_motion_all_writes_both_families(tmp_path):
    analyze(load(two_inertias("all", fixed_frequencies_hz=[100.0]), tmp_path), tmp_path / "out")
    doc = json.loads((tmp_path / "out" / "results.json").read_text())
    assert doc["motion"] == "all" and "torsional_axial" in doc and "whirl" in doc
    for name in ("campbell.png", "campbell.csv", "resonances.csv", "campbell_all.png",
                 "torsional_axial_campbell.png", "torsional_axial_campbell.csv"):
        assert (tmp_path / "out" / name).exists(), name
    assert "Torsional/axial family" in (tmp_path / "out" / "report.html").read_text()


def test_lateral_results_json_has_no_new_key(tmp_path):
    analyze(load(two_inertias("lateral"), tmp_path), tmp_path / "out", plots=False)
    doc = json.loads((tmp_path / "out" / "results.json").read_text())
    assert "motion" not in doc and "torsional_axial" not in doc
    assert not (tmp_path / "out" / "torsional_axial_campbell.csv").exists()


def _flexible_doc(tmp_path, motion="torsional_axial", **analysis):
    _flexible(tmp_path)
    return {"shaft": beam(RHO, 3),
            "disk": [{"station": 2, "modes": "disk.npz", "name": "fan"}],
            "bearing": [{"station": 0, "clamped": True},
                        {"station": 2, "kxx": 1e7, "kyy": 1e7, "kzz": 3.0e5,
                         "torsional_stiffness_n_m_rad": 40.0}],
            "analysis": {"speeds_rad_s": list(np.linspace(0.0, 300.0, 61)), "motion": motion,
                         **analysis}}


def test_a_fixed_frequency_crossing_is_where_a_direct_solve_puts_it(tmp_path):
    model = load(_flexible_doc(tmp_path, fixed_frequencies_hz=[12.0], engine_orders=2),
                 tmp_path)
    family = run(model).torsional_axial
    fixed = [r for r in family.resonances if r.order is None]
    assert fixed and all(r.line == "12 Hz" and r.frequency_hz == 12.0 for r in fixed)
    for r in fixed:  # the stiffened curve, solved afresh at the interpolated speed
        modes = torsional_axial_modes(assemble_torsional_axial(model.rotor, r.speed_rad_s))
        # linear interpolation over 5 rad/s steps: second order in the step
        assert np.min(np.abs(modes.frequencies_hz - 12.0)) < 1e-4 * 12.0
        assert "fan ND0" in r.label
    lines = model_summary_lines(model, estimate=False)
    assert any("fixed frequencies 12 Hz" in line for line in lines)
    assert not any("refuse" in line for line in lines)


@pytest.mark.parametrize("value, match", [
    ([-100.0], r"analysis.fixed_frequencies_hz\[0\] must be > 0"),
    ([0.0], r"analysis.fixed_frequencies_hz\[0\] must be > 0"),
    ([100.0, float("nan")], r"analysis.fixed_frequencies_hz\[1\] must be a finite number"),
    ([float("inf")], r"must be a finite number"),
    ([True], r"analysis.fixed_frequencies_hz\[0\] must be a number"),
    (["100"], r"analysis.fixed_frequencies_hz\[0\] must be a number"),
    (100.0, r"analysis.fixed_frequencies_hz must be a list"),
    ([100.0] * 1001, r"lists 1001 frequencies; at most 1000"),
    ([100.0, 100.0], r"lists a frequency twice"),
])
def test_bad_fixed_frequencies_are_refused_by_name(value, match, tmp_path):
    with pytest.raises(ModelError, match=match):
        load(two_inertias(fixed_frequencies_hz=value), tmp_path)


def test_fixed_frequencies_mean_nothing_to_the_lateral_family(tmp_path):
    for motion in (None, "lateral"):
        doc = two_inertias("lateral", fixed_frequencies_hz=[100.0])
        if motion is None:
            del doc["analysis"]["motion"]
        with pytest.raises(ModelError, match=r"fixed_frequencies_hz is for the "
                                             r"torsional/axial family"):
            load(doc, tmp_path)


def test_the_core_caps_the_fixed_lines_too(tmp_path):
    family = run(load(two_inertias(), tmp_path)).torsional_axial
    with pytest.raises(ModelError, match=r"at most 1000"):
        torsional_axial_resonances(family.sweep, (1,), [50.0] * 1001)


@pytest.mark.parametrize("extra, match", [
    ({"response": {"speeds_rad_s": [10.0]},
      "unbalance": [{"station": 0, "magnitude_kg_m": 1e-4}]},
     r"\[response\], \[\[unbalance\]\]: analysis.motion = 'torsional_axial'"),
    ({"stiffness_sweep": {"speeds_rad_s": [0.0], "scale": [1.0]}}, r"\[stiffness_sweep\]"),
    ({"mode_shapes": {"speeds_rad_s": [0.0], "modes": [1]}}, r"\[mode_shapes\]"),
    ({"frf": {"speeds_rad_s": [0.0], "frequencies_hz": [1.0], "input_station": 0}},
     r"\[frf\]"),
])
def test_lateral_only_tables_are_refused_with_torsional_axial(extra, match, tmp_path):
    doc = copy.deepcopy(two_inertias())
    doc.update(extra)
    with pytest.raises(ModelError, match=match):
        load(doc, tmp_path)
    doc["analysis"]["motion"] = "all"  # both families: the lateral tables act as before
    try:
        load(doc, tmp_path)
    except ModelError as exc:  # only a complaint of the table itself, never of the motion
        assert "motion" not in str(exc)


@pytest.mark.parametrize("body", ['[grid]\n"analysis.motion" = ["lateral", "all"]\n',
                                  '[[case]]\n"analysis.motion" = "torsional_axial"\n'])
def test_a_study_refuses_the_torsional_family_by_name(body, tmp_path):
    from bladeshaft.study import StudyError, load_study
    from tests.test_study import _base, _study

    _base(tmp_path)
    with pytest.raises(StudyError, match=r"a study sweeps the lateral family only"):
        load_study(_study(tmp_path, body))


def test_check_says_what_the_main_job_computes(tmp_path):
    lines = model_summary_lines(load(two_inertias(fixed_frequencies_hz=[100.0]), tmp_path))
    assert any(line.startswith("torsional/axial Campbell sweep") and "100 Hz" in line
               for line in lines)
    assert any(line.startswith("lateral family: not solved") for line in lines)
    assert not any(line.startswith("estimated Campbell sweep") for line in lines)
    both = model_summary_lines(load(two_inertias("all"), tmp_path))
    assert any(line.startswith("estimated Campbell sweep") for line in both)
    assert not any("refuse" in line for line in lines + both)


def test_the_family_files_use_the_vocabulary(two_inertia_job):
    from tests.deliverables.test_vocabulary import _check_columns

    out, doc = two_inertia_job
    problems = []
    for name in ("torsional_axial_campbell.csv", "torsional_axial_resonances.csv"):
        problems += _check_columns(out / name, name)
    assert not problems, problems
    names = set(doc["torsional_axial"]) - {"frame", "curve_labels", "groups", "coordinates",
                                            "n_modes_reported", "engine_orders",
                                            "fixed_frequencies_hz", "coriolis",
                                            "centrifugal_stiffening", "any_unstable",
                                            "solver", "count_method",
                                            "resonances", "critical_speeds", "verification"}
    from bladeshaft.units import quantity

    for name in names:  # the per-point lists: names of the vocabulary, listed for the file
        assert "results.json" in quantity(name).files, name


def test_an_unverified_point_is_no_result(tmp_path):
    from dataclasses import replace

    from bladeshaft.analysis import TorsionalAxialResult, _verified_family
    from bladeshaft.outputs.results import torsional_axial_dict, unverified_sweeps

    result = run(load(two_inertias(), tmp_path))
    sweep = result.torsional_axial.sweep
    residual = np.array(sweep.residual)
    residual[3, 2] = 1.0  # as if that eigenpair had failed its check
    bad = _verified_family(replace(sweep, residual=residual))
    assert np.isnan(bad.frequency_hz[3, 2]) and np.isfinite(bad.frequency_hz[3, 3])
    family = TorsionalAxialResult(bad, None, (1,), (), (), ())
    broken = replace(result, torsional_axial=family)
    (line,) = unverified_sweeps(broken)
    assert line.startswith("torsional/axial campbell: modes 3 at 150 rad/s")
    doc = torsional_axial_dict(broken)
    assert doc["verification"]["failed"] == [{"speed_rad_s": 150.0, "mode": 3}]
    assert None in doc["frequency_hz"][3] and doc["verification"]["verified"] is False


def test_torsional_axial_main_job_writes_the_torque_response_in_closed_form(tmp_path):
    """motion = "torsional_axial" with a ``direction = "torsion"`` load: the family alone
    and its forced response, the fan-end twist against the two-inertia receptance."""
    speeds = np.linspace(10.0, 2000.0, 23)
    doc = two_inertias()
    doc["harmonic_load"] = [{"station": 1, "direction": "torsion", "moment_n_m": 100.0,
                             "order": 1}]
    doc["response"] = {"speeds_rad_s": list(speeds), "refine": False}
    out = tmp_path / "out"
    analyze(load(doc, tmp_path), out)
    document = json.loads((out / "results.json").read_text())
    assert "whirl" not in document and document["status"] == "complete"
    for name in ("torsional_axial_response.csv", "torsional_axial_response_1x.png"):
        assert (out / name).is_file()
    (entry,) = document["torsional_axial_response"]
    assert entry["line"] == "1x" and np.allclose(entry["speed_rad_s"], speeds)
    # two inertias joined by the span and the coupling in parallel, torque on inertia 2
    k, w = G * J / L + KC, speeds
    dyn = np.array([[[k + 1j * x * CC - x * x * J1, -(k + 1j * x * CC)],
                     [-(k + 1j * x * CC), k + 1j * x * CC - x * x * J2]] for x in w])
    twist = np.linalg.solve(dyn, np.broadcast_to([0.0, 100.0], (w.size, 2))[..., None])[..., 0]
    got = np.array(entry["theta_z_amplitude_rad"])
    assert np.allclose(got, np.abs(twist), rtol=1e-9, atol=0)


def test_solver_band_in_the_main_job_is_the_dense_family(tmp_path):
    """``solver = "band"`` with the torsional/axial motion: the band of modes below the
    highest line (2x at the top speed, or the 100 Hz line), equal to the dense sweep's
    lowest curves, and the same resonances."""
    def doc(**analysis):
        d = two_inertias(fixed_frequencies_hz=[100.0], engine_orders=2, **analysis)
        d["shaft"] = beam(density=7800.0, n=61)          # order 122 with its inertias
        d["torsional_coupling"][0]["station_b"] = 60
        d["disk"][1]["station"] = 60
        return d

    dense = run(load(doc(), tmp_path)).torsional_axial
    band = run(load(doc(solver="band"), tmp_path)).torsional_axial
    b, k = band.sweep, band.sweep.n_modes
    assert 0 < k < dense.sweep.n_modes and b.count_method is not None
    inside = np.isfinite(b.frequency_hz)
    top = 1.15 * max(2 * SPEEDS[-1] / (2 * np.pi), 100.0)
    np.testing.assert_array_equal(inside, dense.sweep.frequency_hz[:, :k] < top)
    np.testing.assert_allclose(b.frequency_hz[inside], dense.sweep.frequency_hz[:, :k][inside],
                               rtol=1e-10, atol=1e-9)
    assert [(r.mode, r.line) for r in band.resonances] == [
        (r.mode, r.line) for r in dense.resonances]
    np.testing.assert_allclose([r.speed_rad_s for r in band.resonances],
                               [r.speed_rad_s for r in dense.resonances], rtol=1e-9)


def test_check_names_the_family_solver_and_its_band(tmp_path):
    # the default band of solver = "band": 1.15 times the highest line, here 2x at the top
    # speed, 2 x 2000 rad/s = 636.6 Hz
    for analysis, expected in (({}, "dense (every mode)"),
                               ({"solver": "band"}, "band of the modes below 732.1 Hz"),
                               ({"solver": "band", "n_modes": 3},
                                "band of the lowest 3 modes")):
        lines = model_summary_lines(load(two_inertias(engine_orders=2, **analysis),
                                         tmp_path), estimate=False)
        assert any(expected in line for line in lines), (expected, lines)
