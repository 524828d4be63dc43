"""campbell.nc and campbell.csv read back equal the in-memory sweep and results.json."""

import numpy as np
import pandas as pd
import xarray as xr

from tests.deliverables.conftest import contract_by_curve


def test_netcdf_reads_back_as_the_sweep_and_the_contract(small_job):
    out, result, doc = small_job
    sweep = result.campbell
    with xr.open_dataset(out / "campbell.nc", engine="h5netcdf") as ds:
        ds.load()
    assert ds.frequency.dims == ("speed", "mode")
    assert ds.sizes == {"speed": 16, "mode": sweep.n_modes}
    np.testing.assert_array_equal(ds.frequency.values, sweep.frequency_hz)
    np.testing.assert_array_equal(ds.speed.values, doc["speed_rad_s"])
    np.testing.assert_allclose(ds.speed_rpm.values, ds.speed.values * 30 / np.pi, rtol=1e-15)
    np.testing.assert_array_equal(ds.mode.values, np.arange(1, sweep.n_modes + 1))
    # against the contract keys of results.json (ascending per speed, 'curve' maps back)
    np.testing.assert_array_equal(ds.frequency.values, contract_by_curve(doc, "frequency_hz"))
    np.testing.assert_array_equal(ds.growth_rate.values,
                                  contract_by_curve(doc, "growth_rate_1_s"))
    np.testing.assert_array_equal(ds.whirl.values, contract_by_curve(doc, "whirl"))
    np.testing.assert_array_equal(ds.label.values, contract_by_curve(doc, "label"))
    np.testing.assert_array_equal(ds.unstable.values, contract_by_curve(doc, "unstable"))
    assert ds.unstable.dtype == bool
    units = {name: ds[name].attrs.get("units") for name in ds.variables}
    assert units["frequency"] == "Hz" and units["speed"] == "rad/s"
    assert units["speed_rpm"] == "rpm" and units["growth_rate"] == "1/s"
    assert ds.attrs["frame"] == "fixed"
    assert ds.attrs["provenance_model_sha256"] == doc["provenance"]["model_sha256"]


def test_tidy_csv_has_one_row_per_speed_and_curve(small_job):
    out, result, doc = small_job
    sweep = result.campbell
    table = pd.read_csv(out / "campbell.csv")
    k, n = sweep.frequency_hz.shape
    assert len(table) == k * n
    assert list(table.columns[:3]) == ["speed_rad_s", "speed_rpm", "mode"]
    grid = table.pivot(index="speed_rad_s", columns="mode", values="frequency_hz")
    np.testing.assert_array_equal(grid.index.values, doc["speed_rad_s"])
    np.testing.assert_array_equal(grid.values, contract_by_curve(doc, "frequency_hz"))
    labels = table.pivot(index="speed_rad_s", columns="mode", values="label").values
    np.testing.assert_array_equal(labels, contract_by_curve(doc, "label"))
    whirl = table.pivot(index="speed_rad_s", columns="mode", values="whirl").values
    np.testing.assert_array_equal(whirl, contract_by_curve(doc, "whirl"))
    # the in-memory DataFrame is the file
    frame = sweep.to_dataframe()
    pd.testing.assert_frame_equal(frame, table, check_dtype=False)


def test_stiffness_sweep_labels_its_dimension(small_job):
    _, result, _ = small_job
    case = result.stiffness_cases[0]
    ds = case.coupled.to_xarray()
    assert ds.frequency.dims == ("stiffness", "mode")
    assert float(ds.speed) == 200.0 and ds.stiffness.attrs["units"] == "1"
    np.testing.assert_array_equal(ds.stiffness.values, case.coupled.parameter)
    frame = case.coupled.to_dataframe()
    assert len(frame) == case.coupled.frequency_hz.size
    assert frame.columns[0] == "stiffness_scale"


def test_results_json_is_compact_with_labels(small_job):
    out, result, doc = small_job
    text = (out / "results.json").read_text()
    assert "\n" not in text.rstrip("\n") and ", " not in text[:2000]
    assert np.shape(doc["label"]) == np.shape(doc["frequency_hz"])
    assert all(r["label"] for r in doc["resonances"])
    rows = (out / "resonances.csv").read_text().splitlines()
    assert rows[0].endswith(",label") and len(rows) == 1 + len(doc["resonances"])
