"""Hostile inputs and situations: every class gets its mechanism, tried with several members.

Classes (issue "Hostile inputs"): crashes in native code, silent failures, tracebacks
instead of errors, accepted-and-meaningless input, resource limits, a cache trusted
blindly, outputs mixed or half-written, advice that undoes a safeguard. Each test runs the
real command line (``main``) or the public loader and asserts a one-line error naming the
input, a clean exit status, and that nothing the user had was lost.
"""

import json
import os
import shutil
import signal
import subprocess
import sys
import time
import warnings
import zipfile
from pathlib import Path

import numpy as np
import pytest
import scipy.sparse as sp

from bladeshaft import BladeshaftWarning, ModelError
from bladeshaft.cli import main
from bladeshaft.inputs import load_disk_npz, load_model

FAN = Path(__file__).parents[1] / "examples" / "lumped_fan" / "disk.npz"

MODEL = """[disk]
modes = "disk.npz"
[shaft]
kind = "cantilever"
EI = 5.6e6
length = 0.889
[analysis]
speeds_rad_s = [0.0, 100.0, 200.0]
engine_orders = 3
"""


@pytest.fixture()
def fan_arrays():
    with np.load(FAN) as data:
        return {k: data[k] for k in data.files}


def _model(tmp_path, arrays=None, text=MODEL):
    if arrays is not None:
        np.savez(tmp_path / "disk.npz", **arrays)
    else:
        shutil.copy(FAN, tmp_path / "disk.npz")
    path = tmp_path / "model.toml"
    path.write_text(text) if isinstance(text, str) else path.write_bytes(text)
    return path


def _run(args, capsys):
    code = main(args)
    err = capsys.readouterr().err
    assert "Traceback" not in err
    return code, err


# -- crashes in native code: sparse structure checked before any arithmetic --------------
@pytest.mark.parametrize("corrupt, message", [
    (lambda m: {"indices": m.indices + 10**6}, r"mass_matrix_indices must be point indexes"),
    (lambda m: {"indices": -m.indices - 1}, r"mass_matrix_indices must be point indexes"),
    (lambda m: {"indptr": m.indptr[::-1].copy()}, r"mass_matrix_indptr must start at 0"),
    (lambda m: {"indptr": m.indptr[:-1]}, r"mass_matrix_indptr must have shape"),
    (lambda m: {"data": m.data[:-1]}, r"mass_matrix_data must have shape"),
])
def test_broken_sparse_structure_is_a_named_error_not_a_segfault(tmp_path, fan_arrays, corrupt,
                                                                  message):
    m = sp.diags_array(fan_arrays["mass"], format="csr")
    parts = {"data": m.data, "indices": m.indices, "indptr": m.indptr}
    parts.update(corrupt(m))
    arrays = {**fan_arrays, **{f"mass_matrix_{k}": v for k, v in parts.items()}}
    np.savez(tmp_path / "disk.npz", **arrays)
    with pytest.raises(ModelError, match=message):
        load_disk_npz(tmp_path / "disk.npz")


def test_a_segfaulting_file_fails_cleanly_in_a_real_process(tmp_path, fan_arrays):
    """The original symptom: exit 139 inside scipy. Now exit 1 and one line."""
    m = sp.diags_array(fan_arrays["mass"], format="csr")
    path = _model(tmp_path, {**fan_arrays, "mass_matrix_data": m.data,
                             "mass_matrix_indices": m.indices + 10**6,
                             "mass_matrix_indptr": m.indptr})
    run = subprocess.run([sys.executable, "-m", "bladeshaft.cli", "analyze", str(path),
                          "--out", str(tmp_path / "out"), "--quiet"],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 1, run.stderr
    assert run.stderr.strip().startswith("error: ") and len(run.stderr.strip().splitlines()) == 1


# -- silent failures: empty, truncated, not-an-archive files get a message -----------------
@pytest.mark.parametrize("content, message", [
    (b"", r"is empty \(0 bytes\)"),
    (b"PK\x03\x04garbage", r"not an .npz archive|damaged or truncated"),
    (b"just text", r"not an .npz archive"),
])
def test_broken_disk_files_say_what_is_wrong(tmp_path, capsys, content, message):
    path = _model(tmp_path)
    (tmp_path / "disk.npz").write_bytes(content)
    code, err = _run(["analyze", str(path), "--out", str(tmp_path / "o"), "--quiet"], capsys)
    assert code == 1 and err.startswith("error: ")
    with pytest.raises(ModelError, match=message):
        load_disk_npz(tmp_path / "disk.npz")


def test_truncated_npz_is_damaged_not_silent(tmp_path):
    whole = FAN.read_bytes()
    (tmp_path / "cut.npz").write_bytes(whole[: len(whole) // 2])
    with pytest.raises(ModelError, match=r"damaged or truncated|not an .npz archive"):
        load_disk_npz(tmp_path / "cut.npz")


# -- tracebacks instead of errors ---------------------------------------------------------
@pytest.mark.parametrize("text, message", [
    (b"\xff\xfe[disk]\n", r"not UTF-8 text"),
    (MODEL.replace('kind = "cantilever"\nEI = 5.6e6\nlength = 0.889',
                   'kind = "matrix"\nstiffness = ' + "[" * 400 + "]" * 400),
     r"nested too deeply|shaft.stiffness"),
    (MODEL.replace("EI = 5.6e6", "EI = 1e308").replace("length = 0.889", "length = 1e-100"),
     r"shaft.length = 1e-100 m; it must lie in \[1e-06, 10000\] m"),  # issue 19's bounds
    # the spin-speed bound refuses it now, before the rotor is built (the matrices'
    # overflow, which named it before, is tested through the Python API below)
    (MODEL.replace("[0.0, 100.0, 200.0]", "[0.0, 1e200]"),
     r"analysis.speeds_rad_s\[1\] = 1e\+200 rad/s; at most 1e\+06 rad/s"),
])
def test_extreme_or_malformed_files_end_in_one_line(tmp_path, capsys, text, message):
    path = _model(tmp_path, text=text)
    code, err = _run(["analyze", str(path), "--out", str(tmp_path / "o"), "--quiet"], capsys)
    assert code == 1 and err.startswith("error: ")
    assert len(err.strip().splitlines()) == 1
    import re

    assert re.search(message, err), err


def test_a_speed_that_overflows_the_matrices_is_named_in_the_python_api():
    """1e200 rad/s: Omega^2 overflows. The model file refuses the speed first (the
    spin-speed bound); the Python API names the overflow."""
    from bladeshaft import Rotor, Shaft, assemble

    rotor = Rotor(load_disk_npz(FAN).truncated(2), Shaft.cantilever(5.6e6, 0.889))
    with pytest.raises(ModelError, match=r"speed 1e\+200 rad/s makes the matrices overflow"):
        assemble(rotor, 1e200)


@pytest.mark.parametrize("out", ["{file}/sub", "{file}"])
def test_unwritable_output_is_refused_before_the_expensive_work(tmp_path, capsys, monkeypatch,
                                                               out):
    """The output check comes before the model is even loaded (an FE build can take
    minutes): the loader must not be reached."""
    from bladeshaft.inputs import model_file

    path = _model(tmp_path)
    (tmp_path / "a_file").write_text("the user's file")

    def never(*args, **kwargs):
        raise AssertionError("the model was loaded before the output folder was checked")

    monkeypatch.setattr(model_file, "_disk", never)
    code, err = _run(["analyze", str(path), "--out", out.format(file=tmp_path / "a_file"),
                      "--quiet"], capsys)
    # a folder under a file: our error; a file as the folder: click's usage error (exit 2)
    assert (code, err.startswith("error: ")) in ((1, True), (2, False))
    assert "a_file" in err
    assert (tmp_path / "a_file").read_text() == "the user's file"


def test_ctrl_c_is_a_clean_exit_that_keeps_the_previous_results(tmp_path, capsys,
                                                                monkeypatch):
    from bladeshaft import analysis

    path = _model(tmp_path)
    out = tmp_path / "out"
    assert main(["analyze", str(path), "--out", str(out), "--quiet", "--no-plots"]) == 0
    before = (out / "results.json").read_text()

    def interrupted(spec):
        raise KeyboardInterrupt

    monkeypatch.setattr(analysis, "campbell_step", interrupted)
    code, err = _run(["analyze", str(path), "--out", str(out), "--quiet", "--overwrite"], capsys)
    assert code == 130 and "interrupted" in err
    assert (out / "results.json").read_text() == before
    assert not list(tmp_path.glob(".out.partial-*"))  # the partial folder is cleaned up


# -- accepted and meaningless: refused by dtype and by range ------------------------------
@pytest.mark.parametrize("change, message", [
    (lambda a: {"nodes": a["nodes"] + 1e-3j}, r"disk.nodes must be real"),
    (lambda a: {"modes": a["modes"].astype(complex)}, r"disk.modes must be real"),
    (lambda a: {"mass": a["mass"] > 0}, r"disk.mass must be an array of float64; got bool"),
    (lambda a: {"frequency_hz": a["frequency_hz"].astype(str)}, r"disk.frequency_hz must be"),
    (lambda a: {"n_blades": np.array(24.5)}, r"n_blades must be an integer"),
    (lambda a: {"n_blades": np.array(True)}, r"n_blades must be an integer"),
])
def test_meaningless_arrays_are_refused_by_type(tmp_path, fan_arrays, change, message):
    np.savez(tmp_path / "d.npz", **{**fan_arrays, **change(fan_arrays)})
    with pytest.raises(ModelError, match=message):
        load_disk_npz(tmp_path / "d.npz")


def test_indefinite_consistent_mass_is_refused(tmp_path, fan_arrays):
    m = sp.diags_array(fan_arrays["mass"], format="lil")
    m[0, 0] = -m[0, 0]
    m = m.tocsr()
    np.savez(tmp_path / "d.npz", **fan_arrays, mass_matrix_data=m.data,
             mass_matrix_indices=m.indices, mass_matrix_indptr=m.indptr)
    with pytest.raises(ModelError, match=r"disk.mass_matrix is indefinite"):
        load_disk_npz(tmp_path / "d.npz")


@pytest.mark.parametrize("line, message", [
    ("cyclic_tolerance = 1e9", r"disk.cyclic_tolerance must be <= 0.01"),
    ("cyclic_tolerance = true", r"disk.cyclic_tolerance must be a number"),
    ("n_modes = true", r"disk.n_modes must be an integer"),
    ("damping_ratio = [true, false]", r"disk.damping_ratio must be an array of float64"),
])
def test_meaningless_disk_settings_are_refused(tmp_path, line, message):
    path = _model(tmp_path, text=MODEL.replace('modes = "disk.npz"',
                                               f'modes = "disk.npz"\n{line}'))
    with pytest.raises(ModelError, match=message):
        load_model(path)


@pytest.mark.parametrize("old, new, message", [
    ("engine_orders = 3", "engine_orders = 100000000", r"engine_orders must be an integer in"),
    ("engine_orders = 3", "engine_orders = [1000000000]", r"engine_orders\[0\] must be"),
    ("EI = 5.6e6", "EI = true", r"shaft.EI must be a number"),
    ('kind = "cantilever"\nEI = 5.6e6\nlength = 0.889',
     'kind = "matrix"\nstiffness = [[true, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]',
     r"shaft.stiffness must be an array of float64|shaft.stiffness"),
])
def test_absurd_analysis_values_are_refused(tmp_path, old, new, message):
    path = _model(tmp_path, text=MODEL.replace(old, new))
    with pytest.raises(ModelError, match=message):
        load_model(path)


# -- resource limits: headers before inflating, sizes before solving ----------------------
def test_an_npz_bomb_is_refused_from_its_header_alone(tmp_path, fan_arrays):
    """8 MB on disk, 8 GB once inflated: refused before a byte is inflated (the memory
    used stays far below the array's size)."""
    import resource

    bomb = tmp_path / "bomb.npz"
    with zipfile.ZipFile(bomb, "w", zipfile.ZIP_DEFLATED) as z:
        for key, value in fan_arrays.items():
            with z.open(f"{key}.npy", "w") as f:
                np.lib.format.write_array(f, value)
        header = {"descr": "<f8", "fortran_order": False, "shape": (10**9,)}
        with z.open("bomb.npy", "w", force_zip64=True) as f:
            np.lib.format.write_array_header_1_0(f, header)
            chunk = bytes(2**24)
            for _ in range(8):  # a first few MB of the 8 GB: the header alone decides
                f.write(chunk)
    rss_before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    with pytest.raises(ModelError, match=r"more than 2.0 GiB .* 'bomb'"):
        load_disk_npz(bomb)
    grown_kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - rss_before
    assert grown_kb < 200_000


@pytest.mark.parametrize("speeds, message", [
    ("{start = 0.0, stop = 600.0, num = 1000000}", r"num must be an integer in 1 \.\.\. 100000"),
])
def test_huge_sweeps_are_refused_up_front(tmp_path, speeds, message):
    path = _model(tmp_path, text=MODEL.replace("[0.0, 100.0, 200.0]", speeds))
    with pytest.raises(ModelError, match=message):
        load_model(path)


def test_sweeps_past_their_limits_are_refused_before_solving(monkeypatch):
    from bladeshaft import Rotor, Shaft, campbell, limits, sweep

    def never(*args, **kwargs):
        raise AssertionError("the sweep was solved")

    monkeypatch.setattr(sweep, "solve_batch", never)
    rotor = Rotor(load_disk_npz(FAN), Shaft.cantilever(5.6e6, 0.889))
    with pytest.raises(ModelError, match=r"has 100001 points; at most 100000"):
        campbell(rotor, np.linspace(0.0, 600.0, 100_001))
    with pytest.raises(ModelError, match=r"would take about .* h"):
        limits.check_sweep(100_000, 200, name="speeds_rad_s")  # order 200: hours


def test_an_fe_mesh_past_the_limit_is_refused_before_meshing_work(tmp_path, monkeypatch):
    from bladeshaft import fe

    def never(*args, **kwargs):
        raise AssertionError("the FE model was built")

    monkeypatch.setattr(fe.generated, "build_disk", never)
    text = """[disk]
generator = "fe"
n_blades = 24
n_modes = 2
[disk.geometry]
hub_radius_m = 0.2
rim_radius_m = 0.36
thickness_m = 0.15
[disk.blade]
span_m = 0.69
chord_m = 0.11
thickness_m = 0.03
[disk.mesh]
n_radial = 6
n_span = 30
n_chord = 30
n_blade_thickness = 4
[shaft]
kind = "rigid"
[analysis]
speeds_rad_s = [0.0]
"""
    (tmp_path / "m.toml").write_text(text)
    with pytest.raises(ModelError, match=r"degrees of freedom; at most 100000"):
        load_model(tmp_path / "m.toml")


# -- a cache trusted blindly: verified, rebuilt with a warning, atomic, no symlinks ------
FE_MODEL = """[disk]
generator = "fe"
n_blades = 3
n_modes = 1
[disk.geometry]
hub_radius_m = 0.05
rim_radius_m = 0.2
thickness_m = 0.08
[disk.mesh]
n_radial = 1
[shaft]
kind = "rigid"
[analysis]
speeds_rad_s = [0.0]
"""


@pytest.fixture()
def fe_cache(tmp_path):
    (tmp_path / "m.toml").write_text(FE_MODEL)
    cache = tmp_path / "cache"
    reference = load_model(tmp_path / "m.toml", cache_dir=cache).rotor.disk
    (entry,) = cache.glob("fe-disk-*.npz")
    return tmp_path / "m.toml", cache, entry, reference


def _reload_warns(model, cache, why):
    with pytest.warns(BladeshaftWarning, match=why):
        return load_model(model, cache_dir=cache).rotor.disk


@pytest.mark.parametrize("damage, why", [
    (lambda p: p.write_bytes(b""), r"is empty"),
    (lambda p: p.write_bytes(p.read_bytes()[:1000]), r"damaged|truncated|not an .npz"),
    (lambda p: p.write_bytes(b"not a zip at all"), r"not an .npz archive"),
])
def test_a_damaged_cache_entry_is_rebuilt_with_a_warning(fe_cache, damage, why):
    model, cache, entry, reference = fe_cache
    damage(entry)
    disk = _reload_warns(model, cache, why)
    np.testing.assert_allclose(disk.frequency_hz, reference.frequency_hz, rtol=1e-12)
    # and the rebuilt entry is good again: no warning the next time
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        load_model(model, cache_dir=cache)


def test_a_cache_entry_replaced_by_another_disk_is_not_used(fe_cache, tmp_path):
    model, cache, entry, reference = fe_cache
    other = tmp_path / "other"
    other.mkdir()
    (other / "m.toml").write_text(FE_MODEL.replace("rim_radius_m = 0.2", "rim_radius_m = 0.25"))
    load_model(other / "m.toml", cache_dir=other / "cache")
    (other_entry,) = (other / "cache").glob("fe-disk-*.npz")
    shutil.copy(other_entry, entry)  # another model's data under this model's name
    disk = _reload_warns(model, cache, r"built from other parameters")
    np.testing.assert_allclose(disk.frequency_hz, reference.frequency_hz, rtol=1e-12)


def test_a_cache_entry_with_altered_numbers_fails_its_checksum(fe_cache):
    model, cache, entry, reference = fe_cache
    with np.load(entry) as data:
        arrays = {k: data[k] for k in data.files}
    arrays["frequency_hz"] = arrays["frequency_hz"] * 1.01
    np.savez(entry, **arrays)
    disk = _reload_warns(model, cache, r"do not match their checksum")
    np.testing.assert_allclose(disk.frequency_hz, reference.frequency_hz, rtol=1e-12)


def test_the_cache_never_follows_a_symlink(fe_cache, tmp_path):
    model, cache, entry, reference = fe_cache
    outside = tmp_path / "outside.npz"
    shutil.move(entry, outside)
    entry.symlink_to(outside)
    _reload_warns(model, cache, r"symbolic link")
    assert not entry.is_symlink()  # replaced by a real entry, the target untouched
    assert outside.exists()


def test_cache_entries_are_written_atomically(fe_cache, monkeypatch):
    """A writer that dies mid-write leaves the old entry (or none), never half a file."""
    from bladeshaft import _npz as arrays_module

    model, cache, entry, reference = fe_cache
    entry.unlink()

    def dies(*args, **kwargs):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(arrays_module.np, "savez", dies)
    with pytest.warns(BladeshaftWarning, match=r"could not write the cache entry"):
        load_model(model, cache_dir=cache)
    assert not list(cache.glob("*.npz")) and not list(cache.glob(".*tmp"))


# -- outputs whole or absent ----------------------------------------------------------------
LONG_MODEL = MODEL.replace("speeds_rad_s = [0.0, 100.0, 200.0]",
                           "speeds_rad_s = {start = 0.0, stop = 600.0, num = 61}") + """
[stiffness_sweep]
speeds_rad_s = [0.0, 200.0, 400.0]
scale = {start = 1e-3, stop = 1e3, num = 61}
n_modes = [1, 2, 4]
coriolis = [true, false]
"""
ONE_CASE = MODEL + """
[stiffness_sweep]
speeds_rad_s = [400.0]
scale = {start = 1e-3, stop = 1e3, num = 21}
"""


def _spawn(model, out, *extra):
    return subprocess.Popen([sys.executable, "-m", "bladeshaft.cli", "analyze", str(model),
                             "--out", str(out), "--quiet", *extra],
                            stderr=subprocess.PIPE, text=True,
                            env={**os.environ, "MPLBACKEND": "Agg"})


def _wait_for(predicate, timeout=120.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.01)
    return False


@pytest.mark.slow  # two CLI runs and a killed process: about 9 s
def test_a_run_killed_while_writing_leaves_the_previous_results_whole(tmp_path):
    model = _model(tmp_path, text=LONG_MODEL)
    out = tmp_path / "out"
    assert main(["analyze", str(model), "--out", str(out), "--quiet", "--no-plots"]) == 0
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    proc = _spawn(model, out, "--overwrite")
    # kill it once the new results.json is written and the figures are being drawn
    assert _wait_for(lambda: any((p / "results.json").exists()
                                 for p in tmp_path.glob(".out.partial-*")))
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=60)
    assert proc.returncode == -signal.SIGKILL
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before  # untouched, whole
    # the leftover is hidden and named partial; the next run goes through
    assert main(["analyze", str(model), "--out", str(out), "--quiet", "--overwrite"]) == 0
    doc = json.loads((out / "results.json").read_text())
    assert doc["status"] == "complete" and doc["provenance"]["package"] == "bladeshaft"
    assert (out / "campbell.png").exists()


@pytest.mark.slow  # two concurrent CLI processes: about 9 s
def test_a_second_run_into_the_same_folder_is_refused_while_the_first_writes(tmp_path):
    model = _model(tmp_path, text=LONG_MODEL)
    out = tmp_path / "out"
    first = _spawn(model, out)
    assert _wait_for(lambda: bool(list(tmp_path.glob(".out.partial-*"))))
    second = subprocess.run([sys.executable, "-m", "bladeshaft.cli", "analyze", str(model),
                             "--out", str(out), "--quiet"], capture_output=True, text=True,
                            timeout=120)
    assert second.returncode == 1
    assert "another bladeshaft run is writing" in second.stderr
    assert first.wait(timeout=300) == 0, first.stderr.read()
    doc = json.loads((out / "results.json").read_text())
    assert doc["status"] == "complete"
    assert sorted(p.name for p in out.iterdir() if p.suffix == ".png")  # the first run's


def test_overwrite_replaces_the_whole_folder_no_stale_figures(tmp_path):
    model = _model(tmp_path, text=ONE_CASE)
    out = tmp_path / "out"
    assert main(["analyze", str(model), "--out", str(out), "--quiet"]) == 0
    assert (out / "stiffness_400rad_s_b6.png").exists()
    model.write_text(MODEL)  # a model without the stiffness study
    assert main(["analyze", str(model), "--out", str(out), "--quiet", "--overwrite"]) == 0
    assert not list(out.glob("stiffness_*.png"))  # nothing left from the earlier model


def test_overwrite_never_deletes_what_bladeshaft_did_not_write(tmp_path, capsys):
    model = _model(tmp_path)
    out = tmp_path / "out"
    assert main(["analyze", str(model), "--out", str(out), "--quiet", "--no-plots"]) == 0
    (out / "my_notes.txt").write_text("the user's notes")
    code, err = _run(["analyze", str(model), "--out", str(out), "--quiet", "--overwrite"],
                     capsys)
    assert code == 1 and "holds files bladeshaft did not write (my_notes.txt)" in err
    assert (out / "my_notes.txt").read_text() == "the user's notes"


@pytest.mark.parametrize("target", ["dangling", "empty_name"])
def test_writes_never_follow_a_dangling_symlink(tmp_path, capsys, target):
    model = _model(tmp_path)
    if target == "dangling":
        out = tmp_path / "out"
        out.symlink_to(tmp_path / "nowhere" / "elsewhere")
        code, err = _run(["analyze", str(model), "--out", str(out), "--quiet"], capsys)
        assert code == 1 and "dangling symbolic link" in err
        assert not (tmp_path / "nowhere").exists()
    else:
        code, err = _run(["analyze", str(model), "--out", "", "--quiet"], capsys)
        assert code == 1 and "must be named" in err


# -- advice that undoes a safeguard --------------------------------------------------------
@pytest.mark.parametrize("payload", [
    lambda p: np.save(p, np.array([{"evil": 1}], dtype=object), allow_pickle=True),
    lambda p: np.savez(p, nodes=np.array([{"evil": 1}], dtype=object)),
])
def test_pickled_content_is_refused_without_suggesting_allow_pickle(tmp_path, payload):
    path = tmp_path / "evil.npz"
    with open(path, "wb") as f:
        payload(f)
    with pytest.raises(ModelError) as info:
        load_disk_npz(path)
    assert "allow_pickle" not in str(info.value) and "pickle=True" not in str(info.value)
