"""Progress: every stage reports through one callback, the CLI draws bars for the long
ones and ends with what it wrote and the time; ``--quiet`` silences all of it."""

import io

from bladeshaft.analysis import STAGES, analyze
from bladeshaft.cli import ProgressBars, main
from tests.deliverables.conftest import write_model


def test_every_stage_reports_done_of_total(tmp_path):
    calls = []
    analyze(write_model(tmp_path), tmp_path / "out",
            progress=lambda stage, done, total: calls.append((stage, done, total)))
    seen = list(dict.fromkeys(stage for stage, _, _ in calls))
    assert set(seen) <= set(STAGES)
    assert seen == [s for s in STAGES if s in seen]  # in the documented order
    for stage in ("Campbell sweep", "uncoupled sweeps", "stiffness sweeps", "figures",
                  "mode shapes", "report"):
        assert stage in seen
        done = [(d, t) for s, d, t in calls if s == stage]
        assert done[-1][0] == done[-1][1]  # each stage finishes
        assert all(0 <= d <= t for d, t in done)


def test_bars_are_drawn_for_each_stage():
    stream = io.StringIO()
    bars = ProgressBars(stream, delay=0.0, disable=False)
    for stage, total in (("Campbell sweep", 3), ("figures", 2)):
        for done in range(total + 1):
            bars(stage, done, total)
    bars.close()
    text = stream.getvalue()
    assert "Campbell sweep: 100%" in text and "3/3" in text
    assert "figures: 100%" in text and "2/2" in text


def test_closing_line_and_quiet(tmp_path, capsys):
    model = write_model(tmp_path)
    assert main(["analyze", str(model), "--out", str(tmp_path / "a")]) == 0
    out = capsys.readouterr().out.strip().splitlines()
    assert len(out) == 1
    line = out[0]
    for name in ("results.json", "campbell.nc", "campbell.csv", "report.html",
                 "resonances.csv", "figures (PNG)", "mode_shapes/ ("):
        assert name in line, line
    assert line.rstrip().endswith(" s") and " in " in line
    assert main(["analyze", str(model), "--out", str(tmp_path / "b"), "--quiet"]) == 0
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err == ""
