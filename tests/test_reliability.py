"""Issue 19: never a wrong answer reported complete.

One test per class of the issue, each with several members:

* every solve verifies itself: rotors whose eigenpairs are not eigenpairs (a cantilever of
  EI = 1e-300, a bearing of 1e300 N/m, a rigid disk of Ip = 1e15 kg m^2, built through the
  Python API, which the model file's bounds would refuse) are checked against an
  independent backward error (computed here from the assembled matrices):
  the points the sweep flags are those whose pairs really fail, ``results.json`` names
  them with status ``"unverified"`` and writes no number for them, and the command line
  ends with status 3 and one line; forced responses that overflow (a load of 1e308 N,
  an order of 1e300) are flagged the same way in
  ``response.json``;
* classes 3 and 4 (ill-conditioned and extreme inputs): each probe of the issue, as a model
  file, ends in one line naming its key within seconds. The 999.5 m element beside one of
  0.2 m is refused too: its result passed the backward-error check, but its lowest
  frequencies differed by 4 % from the symmetric solve of the same matrices (an
  ill-conditioned problem, which no residual detects);
* the shipped examples verify: every backward error below 1e-14, every response residual
  below 1e-15.
"""

from __future__ import annotations

import dataclasses
import json
import os
import re
import shutil
import time
import warnings
from pathlib import Path

import numpy as np
import pytest

from bladeshaft import (
    BeamShaft,
    Bearing,
    HarmonicLoad,
    MountedDisk,
    RigidDisk,
    Rotor,
    Shaft,
    Unbalance,
    campbell,
    frequency_response,
    harmonic_response,
    load_disk_npz,
    stiffness_sweep,
    unbalance_response,
)
from bladeshaft.analysis import run
from bladeshaft.assembly import assemble
from bladeshaft.cli import main
from bladeshaft.inputs import load_model
from bladeshaft.outputs.response_file import response_document
from bladeshaft.outputs.results import results_document
from bladeshaft.response.system import RESIDUAL_BOUND
from bladeshaft.solve.band import BACKWARD_ERROR_BOUND

ROOT = Path(__file__).resolve().parents[1]
FAN = ROOT / "examples" / "lumped_fan" / "disk.npz"
SPEEDS = np.array([0.0, 200.0, 400.0])


@pytest.fixture(scope="module")
def fan():
    return load_disk_npz(FAN).truncated(2)


def beam_rotor(fan, kxx=1e8, polar_inertia=0.4):
    shaft = BeamShaft([0.0, 0.2, 0.45, 0.7], 0.08, 0.0, 211e9, 81.2e9, 7810.0)
    return Rotor(shaft=shaft, bearings=[Bearing(0, kxx=kxx, kyy=kxx), Bearing(3, kxx=1e8,
                                                                            kyy=1e8)],
                 disks=[MountedDisk(2, fan), RigidDisk(1, 30.0, polar_inertia, 0.2)])


BASE_BEAM = """
[shaft]
kind = "beam"
positions_m = [0.0, 0.2, 0.45, 0.7]
outer_diameter_m = 0.08
youngs_modulus_pa = 211e9
shear_modulus_pa = 81.2e9
density_kg_m3 = 7810.0

[[bearing]]
station = 0
kxx = 1e8
kyy = 1e8

[[bearing]]
station = 3
kxx = 1e8
kyy = 1e8

[[disk]]
station = 2
modes = "disk.npz"
n_modes = 2

[analysis]
speeds_rad_s = [0.0, 200.0, 400.0]
"""

BASE_CANTILEVER = """
[disk]
modes = "disk.npz"
n_modes = 2

[shaft]
kind = "cantilever"
EI = 5.6e6
length = 0.889

[analysis]
speeds_rad_s = [0.0, 200.0, 400.0]
"""


def write_model(folder: Path, text: str) -> Path:
    shutil.copy(FAN, folder / "disk.npz")
    path = folder / "model.toml"
    path.write_text(text)
    return path


def independent_backward_error(rotor, sweep) -> np.ndarray:
    """(K, n) backward error of every reported pair, from the assembled matrices here.

    ``||Q(lambda) x|| / ((|lambda|^2 ||M|| + |lambda| ||C|| + ||K||) ||x||)``, every matrix
    first divided by the largest of their norms (a 1e300 bearing must not overflow here).
    """
    out = np.full(sweep.frequency_hz.shape, np.nan)
    for k, speed in enumerate(sweep.speed_rad_s):
        m = assemble(rotor, float(speed))
        norms = np.array([np.linalg.norm(a, ord=1) for a in (m.mass, m.damping, m.stiffness)])
        s = norms.max()
        mm, cc, kk = m.mass / s, m.damping / s, m.stiffness / s
        lam = sweep.growth_rate_1_s[k] + 2j * np.pi * sweep.frequency_hz[k]
        for j in np.flatnonzero(np.isfinite(lam)):
            x = sweep.vectors[k, :, j] / np.max(np.abs(sweep.vectors[k, :, j]))
            with np.errstate(all="ignore"):
                r = (lam[j] ** 2 * (mm @ x) + lam[j] * (cc @ x) + kk @ x)
                scale = (abs(lam[j]) ** 2 * norms[0] + abs(lam[j]) * norms[1]
                         + norms[2]) / s * np.linalg.norm(x)
                out[k, j] = np.linalg.norm(r) / scale if scale > 0 else np.inf
    return out


# -- every solve verifies itself: eigenpairs ------------------------------------------------
UNVERIFIED_ROTORS = {
    "cantilever EI 1e-300": lambda fan: Rotor(fan, Shaft.cantilever(ei_n_m2=1e-300,
                                                                    length_m=0.889)),
    "bearing kxx 1e300": lambda fan: beam_rotor(fan, kxx=1e300),
    "rigid disk Ip 1e15": lambda fan: beam_rotor(fan, polar_inertia=1e15),
}


@pytest.fixture
def lifted_bounds(monkeypatch):
    """The scale bounds lifted, so that the second line of defence, the residual check,
    meets the rotors the first (:mod:`bladeshaft.model.scales`) would refuse."""
    import bladeshaft.model.scales

    monkeypatch.setattr(bladeshaft.model.scales, "MAX_SCALE_RATIO", np.inf)


# the two whose tracking refines garbage for 15-30 s run in CI's slow pass
_SLOW_UNVERIFIED = {"cantilever EI 1e-300", "bearing kxx 1e300"}


@pytest.mark.filterwarnings("ignore::bladeshaft.errors.BladeshaftWarning")  # tracking garbage
@pytest.mark.parametrize("member", [
    pytest.param(m, marks=pytest.mark.slow) if m in _SLOW_UNVERIFIED else m
    for m in sorted(UNVERIFIED_ROTORS)])
def test_unverified_eigenpairs_are_named_and_never_reported(member, fan, tmp_path,
                                                           lifted_bounds):
    rotor = UNVERIFIED_ROTORS[member](fan)
    sweep = campbell(rotor, SPEEDS)
    flagged = ~sweep.verified
    assert flagged.any()
    # the flagged pairs really are no eigenpairs, the others are, by an independent measure
    eta = independent_backward_error(rotor, sweep)
    assert np.all(~(eta[flagged] < 1e-9)), eta[flagged]  # inf / nan count as failing
    # (the unflagged are not asserted here: the check is of the solver's own pairs, and
    # with Ip = 1e15 the tracked vectors the sweep keeps are not those: see issue 19's note)

    base = BASE_CANTILEVER if member.startswith("cantilever") else BASE_BEAM
    spec = dataclasses.replace(load_model(write_model(tmp_path, base)), rotor=rotor)
    result = run(spec)
    doc = json.loads(json.dumps(results_document(result), allow_nan=False))
    assert doc["status"] == "unverified"
    assert any(line.startswith("campbell: modes ") for line in doc["unverified"])
    check = doc["verification"]
    assert check["verified"] is False and check["backward_error_bound"] == BACKWARD_ERROR_BOUND
    assert check["max_backward_error"] > BACKWARD_ERROR_BOUND
    failed = {(f["speed_rad_s"], f["mode"]) for f in check["failed"]}
    assert failed == {(float(SPEEDS[k]), int(j) + 1) for k, j in np.argwhere(flagged)}
    # no number for a failed point: it is missing from its speed's ascending list
    for k in range(SPEEDS.size):
        listed = [f for f in doc["frequency_hz"][k] if f is not None]
        assert len(listed) == int(np.sum(~flagged[k] & np.isfinite(sweep.frequency_hz[k])))
        for j in np.flatnonzero(flagged[k]):
            assert j + 1 not in doc["curve"][k][:len(listed)]
    assert np.all(np.isnan(result.campbell.frequency_hz[flagged]))


@pytest.mark.slow  # the 1e300 bearing's sweep: about 15 s
@pytest.mark.filterwarnings("ignore::bladeshaft.errors.BladeshaftWarning")
def test_cli_ends_unverified_run_with_status_3_and_one_line(fan, tmp_path, capsys,
                                                           monkeypatch, lifted_bounds):
    import bladeshaft.inputs

    path = write_model(tmp_path, BASE_BEAM)
    spec = dataclasses.replace(load_model(path), rotor=beam_rotor(fan, kxx=1e300))
    monkeypatch.setattr(bladeshaft.inputs, "load_model", lambda *a, **k: spec)
    out = tmp_path / "out"
    assert main(["analyze", str(path), "--out", str(out), "--no-plots", "--quiet"]) == 3
    err = [line for line in capsys.readouterr().err.strip().splitlines()
           if not line.startswith("warning: ")]  # numpy's overflow in the 1e300 bearing
    assert len(err) == 1 and err[0].startswith("error: unverified result")
    assert re.search(r"campbell: modes [\d, ]+ at [\d., ]+ rad/s", err[0])
    assert json.loads((out / "results.json").read_text())["status"] == "unverified"
    assert "UNVERIFIED: solves beyond their error bound" in (out / "report.html").read_text()


OUT_OF_SCALE = {  # rotors built in Python; the model file refuses each with this message
    "cantilever EI 1e300": (lambda fan: Rotor(fan, Shaft.cantilever(ei_n_m2=1e300,
                                                                    length_m=0.889)),
                            r"shaft.EI / shaft.length\^3: the cantilever's tip stiffness"),
    "bearing kxx 1e300": (lambda fan: beam_rotor(fan, kxx=1e300),
                          r"\[\[bearing\]\] #1.kxx = 1e\+300 is 1.68e\+292 times"),
    "rigid disk Ip 1e300": (lambda fan: beam_rotor(fan, polar_inertia=1e300),
                            r"\[\[disk\]\] #2.polar_inertia = 1e\+300 is"),
    "density 1e-300": (lambda fan: Rotor(
        shaft=BeamShaft([0.0, 0.2, 0.45, 0.7], 0.08, 0.0, 211e9, 81.2e9, 1e-300),
        bearings=[Bearing(0, kxx=1e8, kyy=1e8), Bearing(3, kxx=1e8, kyy=1e8)],
        disks=[MountedDisk(2, fan)]), r"shaft.density_kg_m3: the shaft's mass"),
}
OUT_OF_SCALE["hub stiffness 1e308 (a matrix support)"] = (
    lambda fan: Rotor(fan, Shaft.matrix(np.diag([1e308, 1e308, 1.0, 1.0]))),  # was LinAlgError
    r"shaft.stiffness \(largest of u, v\) = 1e\+308 is .* times the disk's own stiffness")
API_SOLVES = {
    "campbell": lambda r: campbell(r, SPEEDS),
    "stiffness_sweep": lambda r: stiffness_sweep(r, [0.5, 1.0], 200.0),
    "unbalance_response": lambda r: unbalance_response(r, [Unbalance(1e-3, 0.0, 0)], SPEEDS),
    "harmonic_response": lambda r: harmonic_response(
        r, [HarmonicLoad("x", force_n=1.0, station=0)], SPEEDS, order=2.0),
    "frequency_response": lambda r: frequency_response(r, [200.0], [10.0, 20.0],
                                                       input_station=0),
}


@pytest.mark.parametrize("solve", sorted(API_SOLVES))
@pytest.mark.parametrize("member", sorted(OUT_OF_SCALE))
def test_the_python_api_refuses_rotors_out_of_scale_before_solving(member, solve, fan):
    """Through the Python API these ended in ``LinAlgError`` (EI 1e300: 'Eigenvalues did not
    converge'; density 1e-300: 'Array must not contain infs or NaNs') or in frequencies of
    1e255 Hz whose pairs passed the backward-error check (Ip 1e300): every solve now checks
    the rotor's scales first, with the model file's message."""
    from bladeshaft.errors import ModelError

    build, message = OUT_OF_SCALE[member]
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # refused before any overflow
        rotor = build(fan)
        with pytest.raises(ModelError, match=message):
            API_SOLVES[solve](rotor)


def test_a_lapack_failure_within_the_bounds_is_a_named_solver_error(fan, monkeypatch):
    import bladeshaft.sweep
    from bladeshaft.errors import SolverError

    def fails(*args, **kwargs):
        raise np.linalg.LinAlgError("Eigenvalues did not converge")

    monkeypatch.setattr(bladeshaft.sweep, "_tracked_sweep", fails)
    with pytest.raises(SolverError, match=r"campbell failed \(LAPACK: Eigenvalues did not "
                                          r"converge\): the rotor's matrices are within the "
                                          r"scale bounds"):
        campbell(beam_rotor(fan), SPEEDS)


# -- every solve verifies itself: forced responses -----------------------------------------
OVERFLOWING = {
    "load 1e308 N": lambda r: harmonic_response(  # the state overflows (1e300 N: linear)
        r, [HarmonicLoad("x", force_n=1e308, station=2)], SPEEDS, order=2.0),
    "order 1e300": lambda r: harmonic_response(
        r, [HarmonicLoad("x", force_n=100.0, station=2)], SPEEDS, order=1e300),
}


@pytest.mark.parametrize("member", sorted(OVERFLOWING))
def test_overflowing_responses_are_unverified(member, fan):
    from bladeshaft.analysis import ResponseResult

    with np.errstate(all="ignore"):  # the overflow is the point
        response = OVERFLOWING[member](beam_rotor(fan))
    ok = response.verified
    bad_amplitude = ~np.all(np.isfinite(response.amplitude), axis=(1, 2))
    assert np.array_equal(~ok[1:], np.ones(SPEEDS.size - 1, bool))  # every spinning speed
    assert np.all(~ok[bad_amplitude])
    doc = response_document(ResponseResult(responses=(response,), orbits=(),
                                           crossings=(), crossing_range_rad_s=(0.0, 400.0)))
    json.dumps(doc, allow_nan=False)
    assert doc["status"] == "unverified" and doc["unverified"]
    check = doc["excitations"][0]["verification"]
    assert check["residual_bound"] == RESIDUAL_BOUND and check["verified"] is False
    assert check["failed_speeds_rad_s"] == [float(s) for s in SPEEDS[~ok]]
    for k in np.flatnonzero(~ok):  # never numbers there
        assert doc["u_amplitude_m"][k] == [None] * len(doc["stations"])
        assert doc["blades"][0]["tip_amplitude_m"][k] is None


@pytest.mark.parametrize("member", ["unbalance_response", "harmonic_response",
                                    "Excitation.unbalance"])
def test_a_zero_excitation_is_refused_by_name_in_the_python_api(member, fan):
    """An unbalance of exactly 0 ended in ``ZeroDivisionError`` in ``_crossing_row`` (the
    per-unit scale); the model file refuses it, and now so does the excitation itself."""
    from bladeshaft.errors import ModelError
    from bladeshaft.response import Excitation

    rotor = beam_rotor(fan)
    build = {
        "unbalance_response": lambda: unbalance_response(rotor, [Unbalance(0.0, 0.0, 2)],
                                                         SPEEDS),
        "harmonic_response": lambda: harmonic_response(
            rotor, [HarmonicLoad("x", force_n=0.0, station=2)], SPEEDS, order=2.0),
        "Excitation.unbalance": lambda: Excitation.unbalance([Unbalance(0.0, 0.0, 2),
                                                              Unbalance(-0.0, 1.0, 1)]),
    }[member]
    with pytest.raises(ModelError, match=r"every magnitude is 0 .* it excites nothing and "
                                         r"has no per-unit response; give one > 0"):
        build()


def test_healthy_response_residuals_against_the_dynamic_stiffness(fan):
    """The stored residual equals ||F - D X|| / (||D|| ||X|| + ||F||) formed here."""
    rotor = beam_rotor(fan)
    r = unbalance_response(rotor, [Unbalance(1e-3, 0.0, 2)], SPEEDS)
    assert r.verified.all() and np.max(r.relative_residual) < 1e-15
    for k, speed in enumerate(SPEEDS[1:], start=1):
        m = assemble(rotor, float(speed))
        d = m.stiffness + 1j * speed * m.damping - speed**2 * m.mass
        x = np.array([r.vector[k, r.coordinates.index(c)] for c in rotor.coordinates])
        f = d @ x  # the load is the unbalance: F_u = m e W^2, F_v = -i F_u at station 2
        u2 = rotor.coordinates.index("u_2")
        assert abs(f[u2] - 1e-3 * speed**2) < 1e-9 * 1e-3 * speed**2
        assert abs(f[u2 + 1] + 1j * 1e-3 * speed**2) < 1e-9 * 1e-3 * speed**2


def test_an_unbalance_force_beyond_range_is_refused_by_name(fan):
    """1e308 kg m at 200 rad/s: the force m e Omega^2 overflows (numpy warnings, then an
    unverified result); it is refused before the solve, naming the speed and the size."""
    from bladeshaft.errors import ModelError

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(ModelError, match=r"unbalance: at 200 rad/s the unbalance force "
                                             r"m e Omega\^2 of 1e\+308 kg m is beyond "
                                             r"floating-point range"):
            unbalance_response(beam_rotor(fan), [Unbalance(1e308, 0.0, 2)], SPEEDS)


LINEAR = {  # (build, moderate size, extreme size): the response is linear in the load
    "unbalance 1e-300 kg m": (lambda r, m: unbalance_response(r, [Unbalance(m, 0.0, 2)],
                                                              SPEEDS), 1e-3, 1e-300),
    "load 1e300 N": (lambda r, f: harmonic_response(
        r, [HarmonicLoad("x", force_n=f, station=2)], SPEEDS, order=2.0), 100.0, 1e300),
}


@pytest.mark.filterwarnings("error")  # no overflow or underflow on the way
@pytest.mark.parametrize("member", sorted(LINEAR))
def test_extreme_but_representable_loads_are_answered_correctly(member, fan):
    """An unbalance of 1e-300 kg m gives amplitudes near 1e-303 m, whose squares underflow:
    the residual read 0.0 (a vacuous check) and the blade tip amplitudes 0.0, reported
    complete. A load of 1e300 N gives 1e292 m, whose squares overflow (it passed only as
    'unverified'). Both are now formed on scaled values; the reference is linearity (the
    moderate load's response, scaled). The model file refuses 1e300 N by its bounds."""
    from bladeshaft.analysis import ResponseResult

    build, moderate, extreme = LINEAR[member]
    rotor = beam_rotor(fan)
    ref, got = build(rotor, moderate), build(rotor, extreme)
    factor = extreme / moderate
    assert got.verified.all()
    assert np.all(got.relative_residual[1:] > 0) and np.all(got.relative_residual < 1e-15)
    for key in ("major_semi_axis_m", "minor_semi_axis_m"):
        np.testing.assert_allclose(getattr(got, key)[1:], getattr(ref, key)[1:] * factor,
                                   rtol=1e-12)
    np.testing.assert_allclose(np.abs(got.amplitude[1:]), np.abs(ref.amplitude[1:]) * factor,
                               rtol=1e-12)
    docs = [json.loads(json.dumps(response_document(ResponseResult(
        responses=(r,), orbits=(), crossings=(), crossing_range_rad_s=(0.0, 400.0))),
        allow_nan=False)) for r in (ref, got)]
    assert docs[1]["status"] == "complete"
    for key in ("tip_amplitude_m", "forward_tip_amplitude_m", "max_amplitude_m"):
        np.testing.assert_allclose(np.array(docs[1]["blades"][0][key][1:]),
                                   np.array(docs[0]["blades"][0][key][1:]) * factor,
                                   rtol=1e-12)


# -- classes 3 and 4: each probe of the issue, as a model file ------------------------------
UNB = ("\n[[unbalance]]\nstation = 2\nmagnitude_kg_m = {}\n"
       "[response]\nspeeds_rad_s = [0.0, 200.0, 400.0]\n")
LOAD = ('\n[[harmonic_load]]\nstation = 2\ndirection = "x"\n{}\n'
        "[response]\nspeeds_rad_s = [0.0, 200.0, 400.0]\n")
PROBES = {
    # class 3: ill-conditioned geometry that ran for minutes and reported zeros
    "stations 0.2 and 0.20000000001": (
        BASE_BEAM.replace("[0.0, 0.2, 0.45, 0.7]", "[0.0, 0.2, 0.20000000001, 0.7]"),
        r"shaft.positions_m: element 1 .* is 1e-11 m long, 1.4e-11 of the shaft's 0.7 m"),
    "wall of 1e-14 m": (
        BASE_BEAM.replace("outer_diameter_m = 0.08",
                          "outer_diameter_m = 0.08\ninner_diameter_m = 0.07999999999999"),
        r"shaft.inner_diameter_m = 0.07999999999999 m leaves a wall of 5e-15 m"),
    "cantilever EI 1e300": (BASE_CANTILEVER.replace("EI = 5.6e6", "EI = 1e300"),
                            r"shaft.EI / shaft.length\^3: .* times the disk's own stiffness"),
    "disk damping_ratio 1e10": (
        BASE_BEAM.replace("n_modes = 2", "n_modes = 2\ndamping_ratio = 1e10"),
        r"\[\[disk\]\] #1: disk.damping_ratio = 1e\+10 is above 10"),
    "an element of 999.5 m beside one of 0.2 m": (
        BASE_BEAM.replace("[0.0, 0.2, 0.45, 0.7]", "[0.0, 0.2, 0.5, 1000.0]"),
        r"shaft.positions_m: element 0 .* 0.0002 of the longest element \(999.5 m\)"),
    # class 4: extreme values that reached LAPACK or the JSON writer
    "outer diameter 1e100": (BASE_BEAM.replace("outer_diameter_m = 0.08",
                                               "outer_diameter_m = 1e100"),
                             r"shaft.outer_diameter_m = 1e\+100 m .* within \[1e-06, 1000\]"),
    "stations at 1e-200": (BASE_BEAM.replace("[0.0, 0.2, 0.45, 0.7]",
                                             "[0.0, 1e-200, 2e-200, 3e-200]"),
                           r"shaft.positions_m span 3e-200 m; .* \[1e-06, 10000\] m"),
    "rigid polar_inertia 1e300": (
        BASE_BEAM.replace('modes = "disk.npz"\nn_modes = 2',
                          "mass = 30.0\npolar_inertia = 1e300\ndiametral_inertia = 0.2"),
        r"\[\[disk\]\] #1.polar_inertia = 1e\+300 is .* times the shaft's m L\^2"),
    "cantilever EI 1e-300": (BASE_CANTILEVER.replace("EI = 5.6e6", "EI = 1e-300"),
                             r"shaft.EI / shaft.length\^3: .* times the disk's own stiffness"),
    "cantilever length 1e-200": (BASE_CANTILEVER.replace("length = 0.889", "length = 1e-200"),
                                 r"shaft.length = 1e-200 m; it must lie in \[1e-06, 10000\]"),
    "cantilever length 1e200": (BASE_CANTILEVER.replace("length = 0.889", "length = 1e200"),
                                r"shaft.length = 1e\+200 m; it must lie in \[1e-06, 10000\]"),
    "unbalance 1e308 kg m": (BASE_BEAM + UNB.format("1e308"),
                             r"\[\[unbalance\]\] #1.magnitude_kg_m = 1e\+308 kg m exceeds the "
                             r"rotor's mass times its size"),
    "unbalance of exactly 0": (BASE_BEAM + UNB.format("0.0"),
                               r"\[\[unbalance\]\] #1.magnitude_kg_m is 0: an unbalance of "
                               r"zero excites nothing"),
    "bearing kxx 1e300": (BASE_BEAM.replace("kxx = 1e8", "kxx = 1e300", 1),
                          r"\[\[bearing\]\] #1.kxx = 1e\+300 is .* times the shaft's "
                          r"stiffness scale 48 E I / L\^3"),
    "harmonic order 1e300": (BASE_BEAM + LOAD.format("force_n = 100.0\norder = 1e300"),
                             r"\[\[harmonic_load\]\] #1.order = 1e\+300; at most 1000"),
    "harmonic force 1e300 N": (BASE_BEAM + LOAD.format("force_n = 1e300\norder = 2"),
                               r"\[\[harmonic_load\]\] #1.force_n = 1e\+300 N exceeds"),
    # more members of class 4: the shaft's material out of scale (numpy warnings, then an
    # error naming a bearing, 'Batch eigenvalues ... must be finite', a LinAlgError traceback)
    "beam E 1e-300 (Poisson's ratio -1)": (
        BASE_BEAM.replace("youngs_modulus_pa = 211e9", "youngs_modulus_pa = 1e-300"),
        r"youngs_modulus_pa must be more than 2e-16 shear_modulus_pa .* nu = -1"),
    "beam E and G 1e-300": (
        BASE_BEAM.replace("youngs_modulus_pa = 211e9", "youngs_modulus_pa = 1e-300").replace(
            "shear_modulus_pa = 81.2e9", "shear_modulus_pa = 4e-301"),
        r"shaft.youngs_modulus_pa: the shaft's stiffness scale 48 E I / L\^3 = 2.81369e-304 "
        r"is .* times the disk's own stiffness scale"),
    "beam E and G 1e300": (
        BASE_BEAM.replace("youngs_modulus_pa = 211e9", "youngs_modulus_pa = 1e300").replace(
            "shear_modulus_pa = 81.2e9", "shear_modulus_pa = 4e299"),
        r"shaft.youngs_modulus_pa: the shaft's stiffness scale .* 7.11e\+288 times"),
    "density 1e300": (BASE_BEAM.replace("density_kg_m3 = 7810.0", "density_kg_m3 = 1e300"),
                      r"shaft.density_kg_m3: the shaft's mass \[kg\] = 3.51858e\+297 is "
                      r".* times the flexible disks' mass 156 kg"),
    "density 1e-300": (BASE_BEAM.replace("density_kg_m3 = 7810.0", "density_kg_m3 = 1e-300"),
                       r"shaft.density_kg_m3: the shaft's mass \[kg\] = 3.51858e-303"),
    "rigid disk mass 1e300 (the disk named, not the shaft's density)": (
        BASE_BEAM.replace('modes = "disk.npz"\nn_modes = 2',
                          "mass = 1e300\npolar_inertia = 0.4\ndiametral_inertia = 0.2"),
        r"^error: \[\[disk\]\] #1.mass = 1e\+300 is 3.64e\+298 times the shaft's mass"),
    "stiffness sweep to 1e-300 and 1e300": (  # a named LAPACK failure, 'please report it'
        BASE_CANTILEVER + "\n[stiffness_sweep]\nspeeds_rad_s = [0.0, 400.0]\n"
                          "scale = [1e-300, 1.0, 1e300]\nn_modes = [2]\n",
        r"stiffness scale 1e-300 puts the shaft out of scale: shaft.EI / shaft.length\^3: "
        r"the cantilever's tip stiffness 12 EI / L\^3 = 9.56454e-293"),
    "stiffness sweep to 1e300": (
        BASE_CANTILEVER + "\n[stiffness_sweep]\nspeeds_rad_s = [0.0, 400.0]\n"
                          "scale = [1.0, 1e300]\nn_modes = [2]\n",
        r"stiffness scale 1e\+300 puts the shaft out of scale: .* = 9.56454e\+307 is"),
    "response speed 1e300": (BASE_BEAM + UNB.format("1e-3").replace(
        "[0.0, 200.0, 400.0]", "[0.0, 1e300]"),  # numpy warnings came first
        # refused by the spin-speed bound now, before the rotor is built (the unbalance
        # force's overflow, which named it before, is tested through the Python API below)
        r"^error: response.speeds_rad_s\[1\] = 1e\+300 rad/s; at most 1e\+06 rad/s"),
    # class 6: [analysis] refuses negative speeds as [response] does
    "negative analysis speed": (BASE_BEAM.replace("[0.0, 200.0, 400.0]", "[-100.0, 0.0]"),
                                r"analysis.speeds_rad_s must be >= 0 .* entry 0 is -100"),
}


@pytest.mark.parametrize("member", sorted(PROBES))
def test_extreme_inputs_are_refused_by_name_before_solving(member, tmp_path, capsys):
    text, message = PROBES[member]
    path = write_model(tmp_path, text)
    start = time.perf_counter()
    status = main(["analyze", str(path), "--out", str(tmp_path / "out"), "--no-plots",
                   "--quiet"])
    elapsed = time.perf_counter() - start
    err = capsys.readouterr().err.strip().splitlines()
    assert status == 1 and len(err) == 1, err
    assert re.search(message, err[0]), err[0]
    assert elapsed < 30.0  # refused before any solve (the probes ran for minutes)
    assert not (tmp_path / "out").exists()


STEEL = dict(youngs_modulus_pa=211e9, shear_modulus_pa=81.2e9, density_kg_m3=7810.0)
API_PROBES = {  # the same probes built in Python: BeamShaft and Shaft.cantilever check them
    "stations 0.2 and 0.20000000001": lambda: BeamShaft([0.0, 0.2, 0.20000000001, 0.7], 0.08,
                                                        0.0, **STEEL),
    "wall of 1e-14 m": lambda: BeamShaft([0.0, 0.2, 0.45, 0.7], 0.08, 0.07999999999999,
                                         **STEEL),
    "an element of 999.5 m beside one of 0.2 m": lambda: BeamShaft([0.0, 0.2, 0.5, 1000.0],
                                                                   0.08, 0.0, **STEEL),
    "outer diameter 1e100": lambda: BeamShaft([0.0, 0.2, 0.45, 0.7], 1e100, 0.0, **STEEL),
    "stations at 1e-200": lambda: BeamShaft([0.0, 1e-200, 2e-200, 3e-200], 0.08, 0.0,
                                            **STEEL),
    "cantilever length 1e-200": lambda: Shaft.cantilever(ei_n_m2=5.6e6, length_m=1e-200),
    "cantilever length 1e200": lambda: Shaft.cantilever(ei_n_m2=5.6e6, length_m=1e200),
}


@pytest.mark.parametrize("member", sorted(API_PROBES))
def test_the_python_api_refuses_the_geometry_probes_as_the_model_file_does(member):
    """Through the Python API these ended in ``SVD did not converge``, ``ZeroDivisionError``
    and ``OverflowError``, or (stations 1e-11 m apart, the 999.5 m element) in verified
    round-off; the shaft refuses them itself, with the model file's message."""
    from bladeshaft.errors import ModelError

    with pytest.raises(ModelError) as caught:
        API_PROBES[member]()
    assert re.search(PROBES[member][1], str(caught.value)), str(caught.value)


@pytest.mark.parametrize("solve", ["campbell", "unbalance_response"])
def test_the_python_api_refuses_negative_speeds_in_campbell_as_in_the_response(solve, fan):
    """Class 6 in the Python API: campbell took negative speeds, the responses refused them."""
    from bladeshaft.errors import ModelError

    rotor = beam_rotor(fan)
    with pytest.raises(ModelError, match=r"speeds_rad_s must be >= 0; entry \(0,\) is -100"):
        if solve == "campbell":
            campbell(rotor, [-100.0, 0.0])
        else:
            unbalance_response(rotor, [Unbalance(1e-3, 0.0, 2)], [-100.0, 0.0])


def test_an_unbalance_force_past_floating_point_range_is_named_in_the_python_api(fan):
    """1e300 rad/s: m e Omega^2 overflows. The model file refuses the speed first (the
    spin-speed bound); the Python API names the overflow."""
    from bladeshaft.errors import ModelError

    with pytest.raises(ModelError, match=r"at 1e\+300 rad/s the unbalance force m e "
                                         r"Omega\^2 of 0.001 kg m is beyond floating-point"):
        unbalance_response(beam_rotor(fan), [Unbalance(1e-3, 0.0, 2)], [0.0, 1e300])


@pytest.mark.parametrize("base", ["whole rotor", "cantilever"])
def test_a_disk_whose_frequencies_overflow_is_named(base, tmp_path, capsys):
    """disk.npz frequencies x 1e300: the scale check itself ended in an OverflowError
    traceback (m omega^2 in Python floats)."""
    path = write_model(tmp_path, BASE_BEAM if base == "whole rotor" else BASE_CANTILEVER)
    with np.load(FAN) as data:
        arrays = {k: data[k] for k in data.files}
    arrays["frequency_hz"] = arrays["frequency_hz"] * 1e300
    np.savez(tmp_path / "disk.npz", **arrays)
    assert _run(path, tmp_path / "out") == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and re.match(r"error: disk 0: its first ND = 1 frequency [\d.e+]+ Hz "
                                      r"gives a modal stiffness m omega\^2 beyond "
                                      r"floating-point range", err[0]), err


@pytest.mark.parametrize("example", ["lumped_fan", "two_stage"])
def test_shipped_examples_verify(example):
    spec = load_model(ROOT / "examples" / example / "model.toml")
    result = run(spec)
    assert not result.unverified
    doc = results_document(result)
    assert doc["status"] == "complete" and doc["verification"]["max_backward_error"] < 1e-14
    for sweep in doc.get("uncoupled", {}).values():
        assert sweep["verification"]["verified"]
    if result.response is not None:
        rdoc = response_document(result.response)
        assert rdoc["status"] == "complete"
        assert all(e["verification"]["max_relative_residual"] < 1e-15
                   for e in rdoc["excitations"])


# -- the run's cost estimated before it starts: bladeshaft check ----------------------------
def _long_shaft(n_stations: int, n_speeds: int, solver: str = "dense") -> str:
    """A shaft of ``n_stations``; every mode solved densely unless ``solver`` says else
    (the main job solves only a band from order 120 on, with its own cost model)."""
    positions = ", ".join(f"{z:.6f}" for z in np.linspace(0.0, 0.7, n_stations))
    return (BASE_BEAM.replace("[0.0, 0.2, 0.45, 0.7]", f"[{positions}]")
            .replace("station = 3\nkxx", f"station = {n_stations - 1}\nkxx")
            .replace("speeds_rad_s = [0.0, 200.0, 400.0]",
                     f"speeds_rad_s = {{start = 0.0, stop = 600.0, num = {n_speeds}}}\n"
                     f"solver = {solver!r}"))


def test_check_estimates_a_large_rotor_without_solving_it(tmp_path, capsys):
    """``bladeshaft check`` timed two dense eigen solves for its estimate: a 3001-station
    shaft (order 12 008) ran for minutes in 12 GB, and a 301-station one (order 1 208) for
    minutes, while analyze refused the first in a second. It now refuses what analyze
    refuses, with analyze's message, and takes the cost model's figure where one solve
    would be long."""
    path = write_model(tmp_path, _long_shaft(3001, 2000))
    start = time.perf_counter()
    assert main(["check", str(path)]) == 1
    err = capsys.readouterr().err.strip()
    assert main(["analyze", str(path), "--out", str(tmp_path / "out"), "--quiet"]) == 1
    assert capsys.readouterr().err.strip() == err
    assert re.fullmatch(r"error: speeds_rad_s: 2000 points of order 12008 would take about "
                        r"[\d.]+ h; the limit is 1 h \(one point alone would take about 48.\d h: "
                        r"fewer coordinates, shaft stations or disk pairs\)", err)
    # the advice, followed: fewer points where one point fits, fewer stations where not
    path.write_text(_long_shaft(101, 20000))
    assert main(["check", str(path)]) == 1
    assert "(fewer points, or fewer coordinates: shaft stations or disk pairs)" in (
        capsys.readouterr().err)
    path.write_text(_long_shaft(101, 20))
    assert main(["check", str(path)]) == 0
    capsys.readouterr()
    path.write_text(_long_shaft(301, 3))
    assert main(["check", str(path)]) == 0
    out = capsys.readouterr().out.splitlines()
    assert any(re.match(r"estimated Campbell sweep: about [\d.e+]+ s from the cost model "
                        r"\(bladeshaft.limits.sweep_seconds: .* at order 1208", line)
               for line in out), out
    assert time.perf_counter() - start < 20.0


def test_check_estimates_a_band_solve_from_its_own_cost_model(tmp_path, capsys):
    """With the main job's band (solver "auto" from order 120), ``check`` gives the band
    solver's estimate, linear in the order, and refuses what its cost model puts past the
    limit, as the sweep itself does (the same message)."""
    from bladeshaft.limits import band_sweep_seconds

    path = write_model(tmp_path, _long_shaft(3001, 2000, solver="auto"))
    start = time.perf_counter()
    assert main(["check", str(path)]) == 0
    out = capsys.readouterr().out
    want = band_sweep_seconds(2000, 12008, 30)
    assert f"about {want:.3g} s from the band solver's cost model" in out
    assert "for about 30 modes at order 12008" in out
    assert time.perf_counter() - start < 20.0
    path.write_text(_long_shaft(3001, 20000, solver="auto"))
    assert main(["check", str(path)]) == 1
    assert re.fullmatch(r"error: speeds_rad_s: 20000 points of order 12008 would take about "
                        r"[\d.]+ h; the limit is 1 h \(fewer points, or fewer coordinates: "
                        r"shaft stations or disk pairs\)", capsys.readouterr().err.strip())


# -- class 2: the free-free whole rotor, as a model file ------------------------------------
def test_a_free_free_model_file_is_analyzed_correctly(tmp_path, capsys):
    """A beam shaft with no [[bearing]] (documented as a free-free rotor) ended in
    ``LinAlgError: Singular matrix``; the command line now writes a complete result whose
    frequencies are the dense companion solve's of the same matrices (formed here)."""
    import scipy.linalg as sla

    free = BASE_BEAM.split("[[bearing]]")[0] + "[[disk]]" + BASE_BEAM.split("[[disk]]")[1]
    path = write_model(tmp_path, free)
    with warnings.catch_warnings():  # the tracker says where the zero modes stay ambiguous
        warnings.simplefilter("ignore")
        assert _run(path, tmp_path / "out") == 0
    doc = json.loads((tmp_path / "out" / "results.json").read_text())
    assert doc["status"] == "complete" and doc["verification"]["verified"]
    rotor = load_model(path).rotor
    assert not rotor.bearings
    for k, speed in enumerate(doc["speed_rad_s"]):
        m = assemble(rotor, float(speed))
        n = m.mass.shape[0]
        a = np.block([[np.zeros((n, n)), np.eye(n)], [-m.stiffness, -m.damping]])
        b = np.block([[np.eye(n), np.zeros((n, n))], [np.zeros((n, n)), m.mass]])
        lam = sla.eig(a, b, right=False)
        ref = np.sort(lam.imag[lam.imag > -1e-6] / (2 * np.pi))
        got = np.sort([f for f in doc["frequency_hz"][k] if f is not None])
        assert np.sum(got == 0.0) == (4 if speed == 0 else 3)  # the rigid-body modes
        for f in got[got > 0]:
            assert np.min(np.abs(ref - f)) < 1e-9 * ref.max(), (speed, f)


# -- class 7: leftovers --------------------------------------------------------------------
def _run(path: Path, out: Path, *flags: str) -> int:
    return main(["analyze", str(path), "--out", str(out), "--no-plots", "--quiet", *flags])


def _tree(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir()) if p.is_file()}


def test_a_partial_folder_left_by_a_kill_is_removed_by_the_next_run(tmp_path, capsys):
    path = write_model(tmp_path, BASE_BEAM)
    out = tmp_path / "out"
    assert _run(path, out) == 0
    before = _tree(out)
    for suffix in ("partial-0badc0de", "partial-deadbeef"):  # two SIGKILLed runs
        stale = tmp_path / f".out.{suffix}"
        stale.mkdir()
        (stale / "results.json").write_text("{}")
    assert _run(path, out) == 1  # refused (no --overwrite), and yet it tidies up
    assert "pass --overwrite" in capsys.readouterr().err
    assert not list(tmp_path.glob(".out.*")) and _tree(out) == before


def test_a_kill_between_the_two_renames_is_recovered_by_the_next_run(tmp_path, capsys,
                                                                      monkeypatch):
    """Without the exchange rename, a kill between commit's renames leaves the previous
    folder aside; the next run puts it back before anything else."""
    import bladeshaft.outputs.folder as folder

    path = write_model(tmp_path, BASE_BEAM)
    out = tmp_path / "out"
    assert _run(path, out) == 0
    before = _tree(out)
    monkeypatch.setattr(folder, "exchange", lambda a, b: False)  # a platform without it
    real_rename, calls = os.rename, []

    def killed_after_first(src, dst):
        calls.append(dst)
        if len(calls) == 2:
            raise KeyboardInterrupt  # the kill, between the two renames
        real_rename(src, dst)

    monkeypatch.setattr(folder.os, "rename", killed_after_first)
    assert _run(path, out, "--overwrite") == 130
    monkeypatch.setattr(folder.os, "rename", real_rename)
    assert not out.exists() and len(list(tmp_path.glob(".out.old-*/previous"))) == 1
    capsys.readouterr()
    assert _run(path, out) == 1  # the previous folder is back, so no --overwrite: refused
    assert "pass --overwrite" in capsys.readouterr().err
    assert _tree(out) == before and not list(tmp_path.glob(".out.*"))


def test_commit_exchanges_the_folders_in_one_step(tmp_path, monkeypatch):
    """With renameat2 the previous folder is never moved aside: no rename touches it."""
    import bladeshaft.outputs.folder as folder

    a, b = tmp_path / "a", tmp_path / "b"
    a.mkdir()
    b.mkdir()
    (a / "x").write_text("a")
    (b / "x").write_text("b")
    if not folder.exchange(a, b):
        pytest.skip("no renameat2 RENAME_EXCHANGE on this platform / file system")
    assert (a / "x").read_text() == "b" and (b / "x").read_text() == "a"
    path = write_model(tmp_path, BASE_BEAM)
    out = tmp_path / "out"
    assert _run(path, out) == 0

    def no_rename(src, dst):
        raise AssertionError(f"rename {src} -> {dst} during an exchange commit")

    monkeypatch.setattr(folder.os, "rename", no_rename)
    (path.parent / "model.toml").write_text(BASE_BEAM.replace("[0.0, 200.0, 400.0]",
                                                              "[0.0, 300.0]"))
    assert _run(path, out, "--overwrite") == 0
    assert json.loads((out / "results.json").read_text())["speed_rad_s"] == [0.0, 300.0]
    assert not list(tmp_path.glob(".out.*"))


# -- class 6: every message that suggests an action is true when followed -------------------
def test_out_root_and_dot_suggest_no_overwrite_and_their_advice_works(tmp_path, capsys,
                                                                      monkeypatch):
    path = write_model(tmp_path, BASE_BEAM)
    monkeypatch.chdir(tmp_path)
    for out in ("/", ".", "..", "sub/.."):
        for flags in ((), ("--overwrite",)):
            assert main(["analyze", str(path), "--out", out, "--quiet", *flags]) == 1
            err = capsys.readouterr().err
            assert "cannot be replaced as a whole; name a new folder, e.g. --out out" in err
            assert "pass --overwrite" not in err
    assert _run(path, Path("out")) == 0  # the advice, followed


def test_the_entry_point_loads_nothing_heavy_before_main_runs():
    """Ctrl-C during the imports gave a traceback: the console script's ``from
    bladeshaft.cli import main`` loaded click, numpy and scipy (0.7 s) before ``main`` could
    catch anything. It now loads the standard library only."""
    import subprocess
    import sys

    code = ("import sys; import bladeshaft.cli; print(sorted(m for m in sys.modules if "
            "m.split('.')[0] in {'numpy', 'scipy', 'click', 'tqdm'} or "
            "m.startswith('bladeshaft.')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, env={**os.environ, "PYTHONPATH": str(ROOT / "src")})
    assert out.stdout.strip() == "['bladeshaft._version', 'bladeshaft.cli']"


def test_ctrl_c_while_the_commands_load_is_a_clean_exit(tmp_path, capsys, monkeypatch):
    import builtins
    import sys

    import bladeshaft.cli

    real_import = builtins.__import__

    def interrupted(name, globals=None, locals=None, fromlist=(), level=0):
        if name == "commands" and level == 1:
            raise KeyboardInterrupt  # the Ctrl-C, while numpy loads
        return real_import(name, globals, locals, fromlist, level)

    monkeypatch.delitem(sys.modules, "bladeshaft.cli.commands", raising=False)
    monkeypatch.setattr(builtins, "__import__", interrupted)
    path = write_model(tmp_path, BASE_BEAM)
    assert bladeshaft.cli.main(["analyze", str(path), "--out", str(tmp_path / "out")]) == 130
    assert capsys.readouterr().err == ("interrupted: nothing was written (previous results "
                                       "are unchanged)\n")
    assert not (tmp_path / "out").exists()


def test_foreign_files_are_named_without_suggesting_overwrite(tmp_path, capsys):
    path = write_model(tmp_path, BASE_BEAM)
    out = tmp_path / "out"
    assert _run(path, out) == 0
    (out / "notes.txt").write_text("mine")
    for flags in ((), ("--overwrite",)):
        assert _run(path, out, *flags) == 1
        err = capsys.readouterr().err
        assert "holds files bladeshaft did not write (notes.txt)" in err
        assert "pass --overwrite" not in err
    (out / "notes.txt").rename(tmp_path / "notes.txt")  # "move them"
    assert _run(path, out) == 1 and "pass --overwrite" in capsys.readouterr().err
    assert _run(path, out, "--overwrite") == 0  # "... or pass --overwrite"


@pytest.mark.parametrize("member", ["merge the two stations", "subdivide the long element",
                                    "remove the table"])
def test_input_advice_followed_gives_a_result(member, tmp_path, capsys):
    bad, good = {
        "merge the two stations": ("[0.0, 0.2, 0.20000000001, 0.7]", "[0.0, 0.2, 0.7]"),
        "subdivide the long element": ("[0.0, 0.2, 0.5, 1000.0]",
                                       "[0.0, 0.2, 0.5, 100.0, 199.7, 299.4, 399.1, 500.0]"),
        "remove the table": (None, None),
    }[member]
    if bad is None:
        text, fixed = BASE_BEAM + UNB.format("0.0"), BASE_BEAM
    else:
        text = BASE_BEAM.replace("[0.0, 0.2, 0.45, 0.7]", bad)
        fixed = BASE_BEAM.replace("[0.0, 0.2, 0.45, 0.7]", good).replace(
            "station = 3\nkxx", "station = 2\nkxx")
    path = write_model(tmp_path, text)
    assert _run(path, tmp_path / "out") == 1
    assert member in capsys.readouterr().err
    path.write_text(fixed)
    assert _run(path, tmp_path / "out") == 0


def test_cyclic_axis_origin_without_an_axis_is_named(tmp_path):
    from bladeshaft.errors import ModelError
    from bladeshaft.inputs.ansys_rst import RstImportOptions

    with pytest.raises(ModelError, match=r"disk.import.cyclic_axis_origin_m applies only "
                                         r"with disk.import.cyclic_axis"):
        RstImportOptions(cyclic_axis_origin_m=(0.0, 0.1, 0.0))
    RstImportOptions(cyclic_axis=(0.0, 1.0, 0.0), cyclic_axis_origin_m=(0.0, 0.1, 0.0))
    RstImportOptions()  # the default origin with the file's own axis


def test_cyclic_axis_origin_without_an_axis_in_a_model_file_and_its_advice(tmp_path, capsys):
    """The probe as a hostile user writes it (a model file), and "give both, or neither"
    followed both ways."""
    pytest.importorskip("ansys.mapdl.reader")
    shutil.copy(ROOT / "tests" / "data" / "ansys" / "file_cyclic.rst", tmp_path)
    body = ('[disk]\nmodes = "file_cyclic.rst"\n[disk.import]\n{}\n[shaft]\n'
            'kind = "cantilever"\nEI = 5.6e6\nlength = 0.889\n[analysis]\n'
            "speeds_rad_s = [0.0, 200.0]\n")
    path = tmp_path / "model.toml"
    path.write_text(body.format("cyclic_axis_origin_m = [0.0, 0.1, 0.0]"))
    assert _run(path, tmp_path / "out") == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["error: disk.import.cyclic_axis_origin_m applies only with "
                   "disk.import.cyclic_axis (the file's cyclic coordinate system has its own "
                   "origin); give both, or neither"]
    assert not (tmp_path / "out").exists()
    for fixed, out in (("", "neither"), ("cyclic_axis = [0.0, 1.0, 0.0]\n"
                                         "cyclic_axis_origin_m = [0.0, 0.0, 0.0]", "both")):
        path.write_text(body.format(fixed))
        assert _run(path, tmp_path / out) == 0, capsys.readouterr().err


def test_an_interrupted_study_keeps_its_finished_cases_as_it_says(tmp_path, capsys,
                                                                  monkeypatch):
    pytest.importorskip("dask.distributed")
    import bladeshaft.study as study_module
    from bladeshaft.study import run_case

    write_model(tmp_path, BASE_CANTILEVER)
    (tmp_path / "study.toml").write_text('base = "model.toml"\n[grid]\n'
                                         '"shaft.EI" = [2.8e6, 5.6e6]\n')

    def one_then_ctrl_c(study, todo, results, folder, *args):
        case = todo[0]
        folder.store(case, run_case(str(study.base_path), study.model_document(case)))
        raise KeyboardInterrupt

    monkeypatch.setattr(study_module, "_run_on_dask", one_then_ctrl_c)
    out = tmp_path / "out"
    assert main(["study", str(tmp_path / "study.toml"), "--out", str(out), "--quiet"]) == 130
    err = capsys.readouterr().err.strip()
    assert err == (f"interrupted: the finished cases are kept in {out}/cases (a rerun of the "
                   "same study resumes from them); study.nc and cases.csv are as before")
    assert len(list((out / "cases").glob("*.npz"))) == 1 and not (out / "study.nc").exists()
    monkeypatch.undo()
    log = []
    rows = study_module.run_study(tmp_path / "study.toml", out, n_workers=1, log=log.append)
    assert "1 already done, 1 to run" in log[0] and [r["status"] for r in rows] == ["ok"] * 2


def test_a_study_case_with_unverified_points_fails_by_name(tmp_path, monkeypatch):
    """A study case is verified as the main job is: its numbers never reach study.nc."""
    import bladeshaft.sweep
    from bladeshaft.study import run_case

    write_model(tmp_path, BASE_CANTILEVER)
    import tomllib

    doc = tomllib.loads((tmp_path / "model.toml").read_text())
    assert run_case(str(tmp_path / "model.toml"), doc).status == "ok"
    monkeypatch.setattr(bladeshaft.sweep, "BACKWARD_ERROR_BOUND", 0.0)  # nothing passes
    result = run_case(str(tmp_path / "model.toml"), doc)
    assert result.status == "failed" and not result.arrays
    assert re.match(r"unverified: eigenpairs beyond their backward-error bound, modes 1, 2, "
                    r".* at 0, 200, 400 rad/s", result.error)
