"""report.html in a real browser (headless Chromium): it loads with the network blocked
and asks for nothing outside the page, its figures decode and render, and a hover shows
the values of results.json. Chromium is required (``.ci/run`` installs it): missing, the
test fails rather than skips."""

import json
import re
import shutil
import subprocess

import numpy as np
import pytest
from matplotlib.image import imread

from tests.deliverables.conftest import contract_by_curve

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
OFFLINE = ["--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
           "--no-first-run", "--disable-extensions", "--disable-background-networking",
           "--disable-component-update", "--disable-sync",
           # no network: every proxied request fails, every host name is unresolvable
           "--proxy-server=127.0.0.1:9", "--proxy-bypass-list=<-loopback>",
           "--host-resolver-rules=MAP * ~NOTFOUND"]


def _chromium(*args, timeout=90):
    assert CHROMIUM, ("headless Chromium is needed for the report test (Debian package "
                      "'chromium'; .ci/run installs it)")
    return subprocess.run([CHROMIUM, *OFFLINE, *args], capture_output=True, text=True,
                          timeout=timeout, check=False)


def test_report_asks_for_nothing_outside_itself(small_job):
    out, _, _ = small_job
    html = (out / "report.html").read_text()
    # every src/href is a data: URI or an in-page anchor; no CSS import or url() fetch
    links = re.findall(r"""(?:src|href)\s*=\s*["']([^"']*)["']""", html)
    assert all(link.startswith(("data:", "#")) for link in links), links
    assert "@import" not in html and not re.search(r"url\(\s*['\"]?(?!#)", html)
    assert not re.search(r"<(?:link|iframe|object|embed)\b", html)
    assert not re.search(r"https?://|//[a-z0-9.-]+\.[a-z]{2,}/", html, re.I)
    assert "<img" in html and html.count("data:image/png;base64,") >= 1


@pytest.fixture(scope="module")
def hovered(small_job, tmp_path_factory):
    """The DOM after the page loaded offline and a point was hovered (a mouseover event
    dispatched on one point of the diagram, as the pointer does), with a record of which
    images decoded."""
    out, result, doc = small_job
    tmp = tmp_path_factory.mktemp("report")
    page = (out / "report.html").read_text()
    probe = """<script>
    (function () {
      var pts = document.querySelectorAll('#campbell-svg .pt');
      var target = pts[Math.floor(pts.length / 2)];
      document.body.dataset.target = target.dataset.mode + '@' + target.dataset.speed;
      target.dispatchEvent(new MouseEvent('mouseover', {bubbles: true}));
      var ok = 0, imgs = document.images;
      for (var i = 0; i < imgs.length; i++) {
        if (imgs[i].complete && imgs[i].naturalWidth > 0) { ok++; }
      }
      document.body.dataset.images = ok + '/' + imgs.length;
    })();
    </script></body>"""
    (tmp / "probe.html").write_text(page.replace("</body>", probe))
    run = _chromium("--virtual-time-budget=3000", "--dump-dom", (tmp / "probe.html").as_uri())
    assert run.returncode == 0, run.stderr[-2000:]
    return run.stdout, doc


def test_figures_decode_in_the_browser(hovered):
    dom, _ = hovered
    ok, total = re.search(r'data-images="(\d+)/(\d+)"', dom).groups()
    assert int(total) >= 1 and ok == total


def test_a_hover_shows_the_values_of_results_json(hovered):
    dom, doc = hovered
    readout = re.search(r'<div id="readout"([^>]*)>([^<]*)</div>', dom)
    attrs = dict(re.findall(r'data-([a-z]+)="([^"]*)"', readout.group(1)))
    text = readout.group(2)
    mode, speed = int(attrs["mode"]), float(attrs["speed"])
    assert f"{mode}@" in re.search(r'data-target="([^"]*)"', dom).group(1)
    k = doc["speed_rad_s"].index(speed)
    j = mode - 1
    assert float(attrs["frequency"]) == contract_by_curve(doc, "frequency_hz")[k, j]
    assert float(attrs["growth"]) == contract_by_curve(doc, "growth_rate_1_s")[k, j]
    assert attrs["whirl"] == contract_by_curve(doc, "whirl")[k, j]
    assert attrs["label"] == contract_by_curve(doc, "label")[k, j]
    assert float(attrs["rpm"]) == pytest.approx(speed * 30 / np.pi, rel=1e-15)
    # and the person reading it sees them
    assert text.startswith(f"mode {mode} (")
    assert f"{float(attrs['frequency']):.4g} Hz" in text and "whirl" in text


def test_report_renders_a_page_that_is_not_blank(small_job, tmp_path):
    out, _, _ = small_job
    shot = tmp_path / "report.png"
    run = _chromium("--window-size=1280,1800", f"--screenshot={shot}",
                    (out / "report.html").as_uri())
    assert run.returncode == 0 and shot.exists(), run.stderr[-2000:]
    image = imread(shot)[..., :3]
    assert image.shape[:2] == (1800, 1280)
    grey = image.mean(axis=2)
    assert grey.std() > 0.05  # text, tables and figures, not a blank page
    # the Campbell diagram's coloured curves are on screen: saturated pixels exist
    saturation = image.max(axis=2) - image.min(axis=2)
    assert (saturation > 0.4).sum() > 500
    assert json.loads((out / "results.json").read_text())["status"] == "complete"


def test_warnings_of_the_run_are_in_the_report(tmp_path, monkeypatch):
    import warnings

    from bladeshaft import analysis
    from tests.deliverables.conftest import write_model

    original = analysis.campbell_step

    def warning_step(spec):
        warnings.warn("the solver had a bad day", UserWarning, stacklevel=1)
        return original(spec)

    monkeypatch.setattr(analysis, "campbell_step", warning_step)
    with pytest.warns(UserWarning, match="bad day"):
        analysis.analyze(write_model(tmp_path), tmp_path / "out", plots=False)
    html = (tmp_path / "out" / "report.html").read_text()
    section = html[html.index("<h2>Warnings</h2>"):html.index("<h2>Figures</h2>")]
    assert "UserWarning: the solver had a bad day" in section
    assert "--no-plots" in html  # no figures: the page says why
