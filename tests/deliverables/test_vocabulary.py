"""One vocabulary across every output file: the names of results.json, units in attrs.

Every variable and coordinate of campbell.nc, response.nc (each group) and study.nc, every
column of the CSV files and every VTU field is a name of :data:`bladeshaft.units.QUANTITIES`
(the README's table), listed there for that file, with that unit in its ``attrs``; the
speed is the dimension and index of each netCDF file, so ``.sel(speed_rad_s=...)`` works;
and the values under one name are the same numbers in every file.
"""

from __future__ import annotations

import csv
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from bladeshaft import units
from bladeshaft.units import QUANTITIES, quantity, units_of
from tests.deliverables.conftest import contract_by_curve

ROOT = Path(__file__).resolve().parents[2]
FAN = ROOT / "examples" / "lumped_fan"


def _open(path: Path, group: str | None = None) -> xr.Dataset:
    with xr.open_dataset(path, engine="h5netcdf", group=group) as ds:
        return ds.load()


def _check_names(ds: xr.Dataset, file: str, skip=lambda name: False) -> list[str]:
    """Every variable and coordinate: in the vocabulary, for this file, with its units."""
    problems = []
    for name in ds.variables:
        if skip(name):
            continue
        try:
            q = quantity(name)
        except KeyError:
            problems.append(f"{file}: {name} is not in the vocabulary")
            continue
        if file not in q.files:
            problems.append(f"{file}: {name} is in the vocabulary but not listed for {file}")
        if ds[name].attrs.get("units") != units_of(name):
            problems.append(f"{file}: {name} has units {ds[name].attrs.get('units')!r}, "
                            f"the vocabulary {units_of(name)!r}")
        if not ds[name].attrs.get("long_name"):
            problems.append(f"{file}: {name} has no long_name")
    return problems


def _columns(path: Path) -> list[str]:
    with open(path, newline="", encoding="utf-8") as f:
        return next(csv.reader(f))


def _check_columns(path: Path, file: str, skip=lambda name: False) -> list[str]:
    problems = []
    for name in _columns(path):
        if skip(name):
            continue
        try:
            if file not in quantity(name).files:
                problems.append(f"{file}: column {name} not listed for {file}")
        except KeyError:
            problems.append(f"{file}: column {name} is not in the vocabulary")
    return problems


@pytest.fixture(scope="module")
def study_out(tmp_path_factory):
    """study.nc and cases.csv of a two-case study (each case run in this process)."""
    from bladeshaft.outputs.study_output import write_study
    from bladeshaft.study import load_study, run_case

    tmp = tmp_path_factory.mktemp("study_vocabulary")
    shutil.copy(FAN / "disk.npz", tmp / "disk.npz")
    (tmp / "model.toml").write_text((FAN / "model.toml").read_text().replace(
        "num = 61}", "num = 31}", 1))
    (tmp / "study.toml").write_text('base = "model.toml"\n[grid]\n"shaft.EI" = [2.8e6, 5.6e6]\n')
    study = load_study(tmp / "study.toml")
    results = [run_case(str(study.base_path), study.model_document(c)) for c in study.cases]
    (tmp / "out").mkdir()
    write_study(tmp / "out", study, results)
    return tmp / "out", study


def test_campbell_files_use_the_vocabulary(small_job):
    out, _, _ = small_job
    ds = _open(out / "campbell.nc")
    problems = _check_names(ds, "campbell.nc")
    problems += _check_columns(out / "campbell.csv", "campbell.csv")
    problems += _check_columns(out / "resonances.csv", "resonances.csv")
    assert not problems, "\n".join(problems)
    assert set(ds.dims) == {"speed_rad_s", "mode"} and "speed_rad_s" in ds.indexes


def test_response_files_use_the_vocabulary(response_job):
    out, _ = response_job
    problems = []
    for group in (None, "excitation_1", "excitation_2", "crossings", "frf"):
        ds = _open(out / "response.nc", group)
        problems += _check_names(ds, "response.nc")
        if group != "crossings":
            assert "speed_rad_s" in ds.indexes, group
    problems += _check_columns(out / "crossings.csv", "crossings.csv")
    assert not problems, "\n".join(problems)


def test_study_files_use_the_vocabulary(study_out):
    out, study = study_out
    model_key = set(study.keys).__contains__  # a varied model-file key keeps its own name
    ds = _open(out / "study.nc")
    problems = _check_names(ds, "study.nc", skip=model_key)
    problems += _check_columns(out / "cases.csv", "cases.csv", skip=model_key)
    assert not problems, "\n".join(problems)
    assert set(ds.dims) == {"case", "speed_rad_s", "mode", "critical"}
    assert "speed_rad_s" in ds.indexes


def test_mode_shape_fields_use_the_vocabulary(small_job):
    import meshio

    out, _, _ = small_job
    folder = out / "mode_shapes"
    problems = _check_columns(folder / "index.csv", "mode_shapes/")
    vtu = sorted(folder.glob("*mode01*.vtu"))[0]
    mesh = meshio.read(vtu)
    for name in [*mesh.field_data, *mesh.point_data, *mesh.cell_data]:
        try:
            if "mode_shapes/" not in quantity(name).files:
                problems.append(f"{vtu.name}: {name} not listed for mode_shapes/")
        except KeyError:
            problems.append(f"{vtu.name}: {name} is not in the vocabulary")
    assert not problems, "\n".join(problems)


def test_one_name_one_number_across_the_campbell_files(small_job):
    """campbell.nc, campbell.csv, resonances.csv and results.json agree name by name."""
    out, _, doc = small_job
    ds = _open(out / "campbell.nc")
    table = np.genfromtxt(out / "campbell.csv", delimiter=",", names=True, dtype=None,
                          encoding="utf-8")
    k, n = ds.frequency_hz.shape
    for name in ("speed_rad_s", "speed_rpm"):
        np.testing.assert_array_equal(table[name].reshape(k, n)[:, 0], ds[name].values, name)
    for name in ("frequency_hz", "growth_rate_1_s", "forward_fraction", "log_decrement",
                 "damping_ratio"):
        np.testing.assert_array_equal(table[name].reshape(k, n), ds[name].values, name)
        np.testing.assert_array_equal(
            ds[name].values, contract_by_curve(doc, name).astype(float), name)
    # the resonance table and results.json's resonances: one name per quantity
    with open(out / "resonances.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(doc["resonances"]) > 0
    for row, res in zip(rows, doc["resonances"], strict=True):
        for name in ("mode", "order"):
            assert int(row[name]) == res[name]
        assert row["whirl"] == res["whirl"] and row["label"] == res["label"]
        assert float(row["speed_rad_s"]) == pytest.approx(res["speed_rad_s"], abs=5e-5)
        assert float(row["speed_rpm"]) == pytest.approx(res["speed_rad_s"] * 60 / (2 * np.pi),
                                                        abs=5e-3)
        # a resonance lies on its sweep curve: the netCDF frequency there, interpolated
        curve = ds.frequency_hz.sel(mode=res["mode"])
        assert float(curve.interp(speed_rad_s=res["speed_rad_s"])) == pytest.approx(
            res["frequency_hz"], rel=1e-9)
    # the units results.json lists are the vocabulary's
    for name, unit in doc["units"].items():
        assert unit == units_of(name), name


def test_study_nc_holds_each_case_by_speed(study_out):
    out, study = study_out
    from bladeshaft.inputs import model_from_mapping
    from bladeshaft.sweep import campbell

    ds = _open(out / "study.nc")
    for i, case in enumerate(study.cases):
        spec = model_from_mapping(study.model_document(case), path=study.base_path)
        own = campbell(spec.rotor, spec.analysis.speeds_rad_s)
        at = ds.isel(case=i).sel(speed_rad_s=400.0)
        j = int(np.flatnonzero(spec.analysis.speeds_rad_s == 400.0)[0])
        np.testing.assert_allclose(at.frequency_hz.values, own.frequency_hz[j], rtol=1e-12)
        np.testing.assert_array_equal(at.whirl.values, own.whirl[j])
        np.testing.assert_allclose(at.log_decrement.values, own.log_decrement[j], rtol=1e-9)


# -- the README's table -------------------------------------------------------------------
README_HEADING = "### Names and units of every output quantity"


def render_table() -> str:
    """The README's table, as :data:`QUANTITIES` defines it."""
    lines = ["| name | unit | meaning | files |", "|---|---|---|---|"]
    for q in QUANTITIES:
        names = ", ".join(f"`{n}`" for n in q.names)
        unit = q.units if q.units else "(none)"
        meaning = q.long_name.replace("|", "\\|")  # |x| inside a Markdown table cell
        lines.append(f"| {names} | {unit} | {meaning} | {', '.join(q.files)} |")
    return "\n".join(lines)


def test_readme_lists_every_name_with_its_unit():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    assert README_HEADING in text
    section = text.split(README_HEADING, 1)[1]
    assert render_table() in section, "README table differs from bladeshaft.units.QUANTITIES"
    # and the old netCDF names are named beside the new ones (the rename of this round)
    for old, new in (("speed", "speed_rad_s"), ("frequency", "frequency_hz"),
                     ("growth_rate", "growth_rate_1_s"), ("engine_order", "order")):
        assert re.search(rf"`{old}`\s*->\s*`{new}`", text), old


def test_every_name_is_listed_once():
    names = [n for q in QUANTITIES for n in q.names]
    assert len(names) == len(set(names))
    known = {"results.json", "campbell.nc", "campbell.csv", "resonances.csv",
             "response.json", "response.nc", "crossings.csv", "study.nc", "cases.csv",
             "mode_shapes/", "torsional_axial_campbell.csv",
             "torsional_axial_resonances.csv"}
    assert all(q.files and set(q.files) <= known for q in QUANTITIES)
    with pytest.raises(KeyError, match="not an output quantity"):
        quantity("frequency")


def test_rpm_and_rad_s():
    # 1 rpm = 2 pi / 60 rad/s
    assert units.rad_s(60.0) == pytest.approx(2 * np.pi, rel=1e-15)
    assert units.rpm(2 * np.pi) == pytest.approx(60.0, rel=1e-15)
    np.testing.assert_allclose(units.rpm([0.0, 100.0]), [0.0, 6000.0 / (2 * np.pi)],
                               rtol=1e-15)
    assert isinstance(units.rpm(3), float) and units.rpm(np.arange(3)).shape == (3,)
    assert units.RAD_S_PER_RPM * units.RPM_PER_RAD_S == pytest.approx(1.0, rel=1e-15)


def test_the_whirl_rule():
    ff = [0.0, 0.4999999, 0.5, 0.75, 1.0, np.nan]
    np.testing.assert_array_equal(units.is_forward(ff), [False, False, True, True, True, False])
    np.testing.assert_array_equal(units.whirl_names(ff[:3], "FW", "BW"), ["BW", "BW", "FW"])

