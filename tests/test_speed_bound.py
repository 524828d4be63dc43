"""The spin-speed bound (``bladeshaft.limits.MAX_SPEED_RAD_S``) of the model file.

Speeds like 4e10 rad/s or a spool's ``speed_ratio`` of 1e9 passed ``check`` and then ground
through the sweep for hours. Each is refused by ``check`` and ``analyze`` in one line
naming the field, the value and the limit, within seconds (before the rotor is built);
the fastest real machines (a MEMS turbine at 1.3e5 rad/s) and every shipped example pass.
"""

from __future__ import annotations

import re
import shutil
import time
from pathlib import Path

import pytest

from bladeshaft.cli import main
from bladeshaft.errors import ModelError
from bladeshaft.inputs import load_model
from bladeshaft.limits import MAX_SPEED_RAD_S, check_speeds
from bladeshaft.units import RAD_S_PER_RPM

ROOT = Path(__file__).resolve().parents[1]
LUMPED = ROOT / "examples" / "lumped_fan"
SPOOLS = ROOT / "examples" / "two_spool" / "model.toml"
LIMIT = r"at most 1e\+06 rad/s \(9.55e\+06 rpm, bladeshaft.limits.MAX_SPEED_RAD_S\)"

# name: (the example, (old, new) edit, the expected one-line error)
CASES = {
    "analysis speeds 4e10 rad/s": (
        LUMPED, ("stop = 600.0, num = 61", "stop = 4e10, num = 61"),
        r"^error: analysis.speeds_rad_s\[60\] = 4e\+10 rad/s; " + LIMIT),
    "analysis speeds_rpm to 1e9 rpm": (
        LUMPED, ("speeds_rad_s = {start = 0.0, stop = 600.0, num = 61}",
                 "speeds_rpm = [0.0, 1e9]"),
        r"^error: analysis.speeds_rpm\[1\] = 1e\+09 rpm \(1.05e\+08 rad/s\); " + LIMIT),
    "operating range to 1e7 rad/s": (
        LUMPED, ("operating_range_rad_s = [300.0, 500.0]",
                 "operating_range_rad_s = [300.0, 1e7]"),
        r"^error: analysis.operating_range_rad_s\[1\] = 1e\+07 rad/s; " + LIMIT),
    "convergence speed 1e12 rad/s": (
        LUMPED, ("speed_rad_s = 400.0", "speed_rad_s = 1e12"),
        r"^error: convergence.speed_rad_s = 1e\+12 rad/s; " + LIMIT),
    "speed_ratio 1e9": (
        SPOOLS, ("speed_ratio = 3.3 ", "speed_ratio = 1e9 "),
        r"^error: \[\[shaft\]\] #2 \('hp'\).speed_ratio = 1e\+09 times "
        r"analysis.speeds_rad_s\[42\] = 420 rad/s turns the shaft at 4.2e\+11 rad/s; " + LIMIT),
    "speed_ratio -3e3, counter-rotating": (
        SPOOLS, ("speed_ratio = 3.3 ", "speed_ratio = -3e3 "),
        r"^error: \[\[shaft\]\] #2 \('hp'\).speed_ratio = -3000 times "
        r"analysis.speeds_rad_s\[42\] = 420 rad/s turns the shaft at 1.26e\+06 rad/s"),
}


def edited(tmp_path: Path, example: Path, old: str, new: str) -> Path:
    folder = example if example.is_dir() else example.parent
    for item in folder.iterdir():
        if item.is_file():
            shutil.copy(item, tmp_path / item.name)
    model = tmp_path / "model.toml"
    text = model.read_text()
    assert text.count(old) == 1, old
    model.write_text(text.replace(old, new))
    return model


@pytest.mark.parametrize("command", ["check", "analyze"])
@pytest.mark.parametrize("case", sorted(CASES))
def test_check_and_analyze_refuse_a_speed_past_the_bound_at_once(case, command, tmp_path,
                                                                 capsys):
    example, (old, new), message = CASES[case]
    model = edited(tmp_path, example, old, new)
    args = [command, str(model)]
    if command == "analyze":
        args += ["--out", str(tmp_path / "out"), "--no-plots", "--quiet"]
    start = time.perf_counter()
    status = main(args)
    elapsed = time.perf_counter() - start
    err = capsys.readouterr().err.strip().splitlines()
    assert status == 1 and len(err) == 1, err
    assert re.search(message, err[0]), err[0]
    assert elapsed < 20.0  # refused while parsing (the sweep ground for hours)
    assert not (tmp_path / "out").exists()


def test_the_limit_is_inclusive_and_counts_rpm_and_ratios():
    check_speeds([0.0, MAX_SPEED_RAD_S], name="analysis.speeds_rad_s")  # at the bound: fine
    check_speeds(1.3e5, name="x")  # a MEMS micro gas turbine (1.2 million rpm)
    check_speeds(MAX_SPEED_RAD_S / RAD_S_PER_RPM, name="x", unit="rpm")
    check_speeds(1e3, name="x", ratio=-1e3, why="ratio")
    with pytest.raises(ModelError, match=r"^x = 1e\+06 rad/s; at most"):
        check_speeds(MAX_SPEED_RAD_S * (1 + 1e-15) + 1e-9, name="x")
    with pytest.raises(ModelError, match=r"^r = 3 times x = 1e\+07 rpm turns the shaft at "
                                         r"3.14e\+06 rad/s"):
        check_speeds(1e7, name="x", unit="rpm", ratio=3.0, why="r = 3 times")


@pytest.mark.parametrize("example", ["lumped_fan", "two_spool", "ross_fan", "two_stage"])
def test_the_shipped_examples_pass_the_bound(example):
    # (the e3 fan's FE build is left out: its speeds are covered by test_examples)
    load_model(ROOT / "examples" / example / "model.toml")
