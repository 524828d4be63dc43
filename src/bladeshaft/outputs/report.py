"""``report.html``: one self-contained page of an analysis, readable offline.

No external resource of any kind (no CDN, font, script or image link): the Campbell
diagram is inline SVG drawn here (no matplotlib), each of its points an invisible circle
carrying its values in ``data-*`` attributes and a ``<title>`` tooltip, and a short
inline script shows the hovered point's speed, frequency, mode, label, whirl and growth
rate in the read-out above the diagram; the other figures are the main job's PNG files
embedded as base64 ``data:`` images. Sections: model summary and provenance, stability
status, Campbell diagram with its legend beside it (outside the data), the resonance
table, the interference margins, the warnings raised during the run, the figures, the
mode-shape files and the folder's files. The page comes from the template
``templates/report.html`` (:class:`string.Template`).
"""

from __future__ import annotations

import base64
import html
import math
import re
from collections.abc import Sequence
from importlib import resources
from pathlib import Path
from string import Template
from typing import TYPE_CHECKING

import numpy as np

from ..response import orbit_axes
from ..styles import (
    ENGINE_ORDER_COLOUR,
    OPERATING_RANGE_COLOUR,
    UNSTABLE_COLOUR,
    campbell_top_hz,
    curve_style,
    engine_order_lines,
    legend_style,
    resonance_groups,
    svg_dasharray,
    uncoupled_style,
    whirl_masks,
)
from ..units import is_forward, rad_s, rpm

if TYPE_CHECKING:
    from ..analysis import AnalysisResult
    from ..resonance import Resonance
    from ..sweep import Sweep

__all__ = ["write_report", "report_html", "campbell_svg"]

_WIDTH, _HEIGHT = 860, 560
_LEFT, _RIGHT, _TOP, _BOTTOM = 64, 16, 48, 52


def _e(value) -> str:
    return html.escape(str(value), quote=True)


def _g(value: float, digits: int = 4) -> str:
    return f"{value:.{digits}g}"


def _ticks(lo: float, hi: float, count: int = 7) -> np.ndarray:
    """Round tick values (1, 2, 2.5, 5 x 10^k steps) covering ``[lo, hi]``."""
    span = hi - lo
    if not span > 0:
        return np.array([lo])
    raw = span / count
    magnitude = 10.0 ** math.floor(math.log10(raw))
    step = next(m * magnitude for m in (1, 2, 2.5, 5, 10) if m * magnitude >= raw)
    start = math.ceil(lo / step - 1e-9) * step
    return np.arange(start, hi + 1e-9 * span, step)


class _Frame:
    """Data to SVG coordinates of the plot area."""

    def __init__(self, x0: float, x1: float, top: float):
        self.x0, self.x1, self.top = x0, x1 if x1 > x0 else x0 + 1.0, top
        self.w = _WIDTH - _LEFT - _RIGHT
        self.h = _HEIGHT - _TOP - _BOTTOM

    def x(self, v):
        return _LEFT + (np.asarray(v, float) - self.x0) / (self.x1 - self.x0) * self.w

    def y(self, v):
        return _TOP + self.h - np.asarray(v, float) / self.top * self.h


def _path(xs: np.ndarray, ys: np.ndarray) -> str:
    """SVG path data of a polyline, broken where a value is NaN."""
    parts, pen = [], False
    for x, y in zip(xs, ys, strict=True):
        if not (math.isfinite(x) and math.isfinite(y)):
            pen = False
            continue
        parts.append(f"{'L' if pen else 'M'}{x:.1f} {y:.1f}")
        pen = True
    return " ".join(parts)


def _swatch(colour: str, dash: str, width: float = 2.0, opacity: float = 1.0,
            marker: bool = False, radius: float = 3.5) -> str:
    mark = (f'<circle cx="18" cy="6" r="{radius:g}" fill="none" stroke="{colour or "#000"}"/>'
            if marker else
            f'<line x1="1" y1="6" x2="35" y2="6" stroke="{colour}" stroke-width="{width}" '
            f'stroke-dasharray="{dash}" stroke-opacity="{opacity}"/>')
    return f'<svg width="36" height="12" aria-hidden="true">{mark}</svg>'


def campbell_svg(sweep: Sweep, *, engine_orders: Sequence[int] = (),
                 resonances: Sequence[Resonance] = (), uncoupled: dict | None = None,
                 operating_range_rad_s: tuple[float, float] | None = None,
                 max_frequency_hz: float | None = None,
                 engine_order_lines: Sequence[tuple[float, str]] | None = None,
                 ) -> tuple[str, str]:
    """The interactive Campbell diagram as inline SVG, and its legend as HTML.

    Parameters
    ----------
    sweep : Sweep
        The coupled Campbell sweep.
    engine_orders, resonances, uncoupled, operating_range_rad_s, max_frequency_hz
        As :func:`bladeshaft.plot.campbell_diagram`.
    engine_order_lines : sequence of (float, str), optional
        Several shafts: ``(slope, label)`` of each spool's lines, drawn instead of
        ``engine_orders`` (:func:`bladeshaft.styles.engine_order_lines`).

    Returns
    -------
    svg, legend : str
        The ``<svg id="campbell-svg">`` element and a ``<ul class="legend">``.
    """
    speed = np.asarray(sweep.speed_rad_s, float)
    lines = ([(float(k), f"{k}EO") for k in engine_orders] if engine_order_lines is None
             else [(float(k), label) for k, label in engine_order_lines])
    top = campbell_top_hz(sweep.frequency_hz, speed, [k for k, _ in lines], max_frequency_hz)
    fr = _Frame(float(speed[0]), float(speed[-1]), top)
    out = [f'<svg id="campbell-svg" width="{_WIDTH}" '
           f'height="{_HEIGHT}" viewBox="0 0 {_WIDTH} {_HEIGHT}" role="img" '
           f'aria-label="Campbell diagram">',
           f'<defs><clipPath id="plot-area"><rect x="{_LEFT}" y="{_TOP}" width="{fr.w}" '
           f'height="{fr.h}"/></clipPath></defs>']
    legend = []
    # grid, ticks and labels
    for v in _ticks(fr.x0, fr.x1):
        x = fr.x(v)
        out.append(f'<line x1="{x:.1f}" y1="{_TOP}" x2="{x:.1f}" y2="{_TOP + fr.h}" '
                   'stroke="#e6e6e6"/>')
        out.append(f'<text x="{x:.1f}" y="{_TOP + fr.h + 16}" text-anchor="middle">'
                   f'{v:g}</text>')
    for v in _ticks(rpm(fr.x0), rpm(fr.x1)):
        x = fr.x(rad_s(v))
        out.append(f'<line x1="{x:.1f}" y1="{_TOP - 4}" x2="{x:.1f}" y2="{_TOP}" '
                   'stroke="#222"/>')
        out.append(f'<text x="{x:.1f}" y="{_TOP - 8}" text-anchor="middle">{v:g}</text>')
    for v in _ticks(0.0, top):
        y = fr.y(v)
        out.append(f'<line x1="{_LEFT}" y1="{y:.1f}" x2="{_LEFT + fr.w}" y2="{y:.1f}" '
                   'stroke="#e6e6e6"/>')
        out.append(f'<text x="{_LEFT - 6}" y="{y + 4:.1f}" text-anchor="end">{v:g}</text>')
    out.append(f'<text x="{_LEFT + fr.w / 2:.0f}" y="{_HEIGHT - 12}" text-anchor="middle">'
               'spin speed Ω [rad/s]</text>')
    out.append(f'<text x="{_LEFT + fr.w / 2:.0f}" y="{_TOP - 26}" text-anchor="middle">'
               'spin speed [rpm]</text>')
    out.append(f'<text transform="translate(16 {_TOP + fr.h / 2:.0f}) rotate(-90)" '
               f'text-anchor="middle">natural frequency [Hz] ({_e(sweep.frame)} frame)'
               '</text>')
    out.append('<g clip-path="url(#plot-area)">')
    if operating_range_rad_s is not None:
        lo, hi = (float(v) for v in fr.x(operating_range_rad_s))
        out.append(f'<rect x="{lo:.1f}" y="{_TOP}" width="{hi - lo:.1f}" height="{fr.h}" '
                   f'fill="{OPERATING_RANGE_COLOUR}" fill-opacity="0.1"/>')
        legend.append(f'<li><svg width="36" height="12"><rect width="34" height="10" '
                      f'fill="{OPERATING_RANGE_COLOUR}" fill-opacity="0.25"/></svg>operating range '
                      f'{operating_range_rad_s[0]:g}-{operating_range_rad_s[1]:g} rad/s</li>')
    flexible = 0
    for name, other in (uncoupled or {}).items():
        colour, style = uncoupled_style(name, flexible)
        flexible += name.startswith("flexible disk")
        dash = svg_dasharray(style)
        d = " ".join(_path(fr.x(other.speed_rad_s), fr.y(other.frequency_hz[:, j]))
                     for j in range(other.n_modes))
        out.append(f'<path d="{d}" fill="none" stroke="{colour}" stroke-width="1" '
                   f'stroke-dasharray="{dash}"/>')
        legend.append(f'<li>{_swatch(colour, dash, 1.0)}uncoupled: {_e(name)}</li>')
    if lines:
        for k, label in lines:
            s_end = min(fr.x1, top * 2 * math.pi / k)
            x0, x1 = fr.x([fr.x0, s_end])
            y0, y1 = fr.y([k * fr.x0 / (2 * math.pi), k * s_end / (2 * math.pi)])
            out.append(f'<line x1="{x0:.1f}" y1="{y0:.1f}" x2="{x1:.1f}" y2="{y1:.1f}" '
                       f'stroke="{ENGINE_ORDER_COLOUR}" stroke-width="0.7" '
                       'stroke-opacity="0.6"/>')
            out.append(f'<text x="{x1 - 2:.1f}" y="{y1 + 12:.1f}" text-anchor="end" '
                       f'font-size="10">{_e(label)}</text>')
        legend.append(f'<li>{_swatch(ENGINE_ORDER_COLOUR, "", 0.8, 0.6)}engine orders '
                      + ('kΩ (kEO)' if engine_order_lines is None else
                         'k r Ω of each shaft (shaft kEO)') + '</li>')
    legend.append(f'<li>{_swatch("#444", "")}forward whirl (solid)</li>')
    legend.append(f'<li>{_swatch("#444", svg_dasharray("--"))}backward whirl (dashed)</li>')
    names = sweep.curve_labels() if sweep.mass is not None else [""] * sweep.n_modes
    labels = sweep.label if sweep.mass is not None else np.full(sweep.frequency_hz.shape, "")
    points, unstable = [], []
    curve_items = []
    for j in range(sweep.n_modes):
        f = sweep.frequency_hz[:, j]
        if np.nanmin(f) > top:
            continue
        colour, fw_style, bw_style = curve_style(j)
        ff = sweep.forward_fraction[:, j]
        forward = is_forward(ff)
        for mask, style in zip(whirl_masks(ff), (fw_style, bw_style), strict=True):
            if np.count_nonzero(mask) >= 2:
                d = _path(fr.x(speed), fr.y(np.where(mask, f, np.nan)))
                out.append(f'<path class="curve" data-curve="{j + 1}" d="{d}" fill="none" '
                           f'stroke="{colour}" stroke-width="1.8" '
                           f'stroke-dasharray="{svg_dasharray(style)}"/>')
        if np.any(sweep.unstable[:, j]):
            unstable.append(_path(fr.x(speed), fr.y(np.where(sweep.unstable[:, j], f, np.nan))))
        main = legend_style(ff, fw_style, bw_style)
        curve_items.append(f'<li data-curve="{j + 1}">{_swatch(colour, svg_dasharray(main))}'
                           f'{j + 1}: {_e(names[j])}</li>')
        for k in range(speed.size):
            if f[k] > top:
                continue
            growth = float(sweep.growth_rate_1_s[k, j])
            whirl = "forward" if forward[k] else "backward"
            title = (f"mode {j + 1} ({labels[k, j]}): {_g(speed[k])} rad/s "
                     f"({_g(rpm(speed[k]))} rpm), {_g(f[k])} Hz, {whirl} whirl, "
                     f"growth rate {_g(growth, 3)} 1/s")
            points.append(
                f'<circle class="pt" cx="{float(fr.x(speed[k])):.1f}" '
                f'cy="{float(fr.y(f[k])):.1f}" r="4.5" data-mode="{j + 1}" '
                f'data-label="{_e(labels[k, j])}" data-speed="{float(speed[k])!r}" '
                f'data-rpm="{float(rpm(speed[k]))!r}" '
                f'data-frequency="{float(f[k])!r}" data-whirl="{whirl}" '
                f'data-growth="{growth!r}" data-unstable="{int(sweep.unstable[k, j])}" '
                f'data-colour="{colour}" data-speed-text="{_g(speed[k])}" '
                f'data-rpm-text="{_g(rpm(speed[k]))}" '
                f'data-frequency-text="{_g(f[k])}" data-growth-text="{_g(growth, 3)}">'
                f'<title>{_e(title)}</title></circle>')
    if unstable:
        out.append(f'<path d="{" ".join(unstable)}" fill="none" stroke="{UNSTABLE_COLOUR}" '
                   'stroke-width="5" stroke-opacity="0.45" stroke-linecap="round"/>')
        legend.append(f'<li>{_swatch(UNSTABLE_COLOUR, "", 5, 0.45)}unstable</li>')
    # as the figure: black inside the operating range, small and grey outside it
    for group, inside, name in resonance_groups(resonances, top, operating_range_rad_s):
        radius, colour = (3.5, "#000") if inside else (2.2, "#8c8c8c")
        for r in group:
            out.append(f'<circle class="resonance" cx="{float(fr.x(r.speed_rad_s)):.1f}" '
                       f'cy="{float(fr.y(r.frequency_hz)):.1f}" r="{radius:g}" fill="none" '
                       f'stroke="{colour}"/>')
        if group:
            legend.append(f'<li>{_swatch(colour, "", marker=True, radius=radius)}{name}</li>')
    out.append("</g>")
    out.append(f'<rect x="{_LEFT}" y="{_TOP}" width="{fr.w}" height="{fr.h}" fill="none" '
               'stroke="#222"/>')
    out.append('<circle id="hover-marker" r="6" fill="none" stroke-width="2" '
               'visibility="hidden" pointer-events="none"/>')
    out.append('<g id="points">' + "".join(points) + "</g>")
    out.append("</svg>")
    return "\n".join(out), '<ul class="legend">' + "".join(legend + curve_items) + "</ul>"


def _table(header: Sequence[str], rows: Sequence[Sequence], *, text_columns=(),
           row_class=None) -> str:
    head = "".join(f'<th class="{"text" if i in text_columns else ""}">{_e(h)}</th>'
                   for i, h in enumerate(header))
    body = []
    for n, row in enumerate(rows):
        cls = row_class(n) if row_class else ""
        cells = "".join(f'<td class="{"text" if i in text_columns else ""}">{_e(c)}</td>'
                        for i, c in enumerate(row))
        body.append(f'<tr class="{cls}">{cells}</tr>')
    return f"<table><thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table>"


def _rotor_rows(result: AnalysisResult, document: dict) -> list[tuple]:
    """Summary rows of the rotor: its shaft, bearings and disks.

    A rotor with one bladed disk lists that disk's own numbers instead of a disk row.
    """
    model = document["model"]
    if model["rotor"] == "coupled":  # several shafts: one row per spool
        rows = []
        for s in model["spools"]:
            text = (f"{s['shaft_kind']}, speed ratio {_g(s['speed_ratio'])}, "
                    f"{s['n_stations']} stations from {_g(s['positions_m'][0])} to "
                    f"{_g(s['positions_m'][-1])} m; bearings at stations "
                    + (", ".join(str(b["station"]) for b in s["bearings"]) or "none")
                    + "; disks " + (", ".join(f"{d.get('name') or d['index']} "
                                              f"({d['kind']}, station {d['station']})"
                                              for d in s["disks"]) or "none"))
            rows.append((f"shaft {s['name']}", text))
        for b in model["intershaft_bearings"]:
            rows.append(("intershaft bearing", f"{b['name']}: {b['shafts'][0]} station "
                         f"{b['stations'][0]} to {b['shafts'][1]} station {b['stations'][1]}"))
        return rows
    shaft = model["shaft_kind"]
    if model.get("shaft_EI_N_m2") is not None:
        shaft += f", EI = {_g(model['shaft_EI_N_m2'])} N m², length {_g(model['shaft_length_m'])} m"
    if model["n_stations"] > 1:
        shaft += (f", {model['n_stations']} stations from {_g(model['positions_m'][0])} to "
                  f"{_g(model['positions_m'][-1])} m")
    if model.get("shaft_mass_kg") is not None:
        shaft += f", {_g(model['shaft_mass_kg'])} kg"
    rows = [("shaft", shaft)]
    if model["n_stations"] > 1 or model["bearings"]:
        rows.append(("bearings", ", ".join(f"station {b['station']}"
                                           + (" (clamped)" if b["clamped"] else "")
                                           for b in model["bearings"]) or "none (free-free)"))
    disk = result.spec.rotor.disk
    if disk is not None and len(model["disks"]) == 1:
        return rows + [
            ("blades", disk.n_blades),
            ("ND = 1 mode pairs", disk.n_modes),
            ("hub-clamped ND = 1 frequencies at rest [Hz]",
             ", ".join(_g(f) for f in disk.frequency_hz)),
            ("disk mass [kg]", _g(disk.total_mass_kg)),
            ("polar / diametral inertia [kg m²]",
             f"{_g(disk.polar_inertia_kg_m2)} / {_g(disk.diametral_inertia_kg_m2)}"),
        ]
    for d in model["disks"]:
        text = f"station {d['station']}, {d['kind']}, {_g(d['disk_mass_kg'])} kg"
        if d["kind"] == "flexible":
            text += (f", {d['n_blades']} blades, {d['n_mode_pairs']} ND = 1 pairs at "
                     + ", ".join(_g(f) for f in d["disk_frequency_hz"]) + " Hz")
        rows.append((f"disk {d['index']}", text))
    return rows


def _summary(result: AnalysisResult, document: dict) -> str:
    spec = result.spec
    an = spec.analysis
    speeds = an.speeds_rad_s
    rows = [
        ("model file", Path(spec.path).name),
        *_rotor_rows(result, document),
        ("frame", an.frame),
        ("speeds", f"{speeds.size} from {_speed(speeds[0])} to {_speed(speeds[-1])} rad/s "
                   f"({rpm(speeds[0]):.0f} to {rpm(speeds[-1]):.0f} rpm)"),
        ("coupled modes", result.campbell.n_modes),
        ("Coriolis / centrifugal stiffening",
         f"{an.coriolis} / {an.centrifugal_stiffening} ({an.stiffening_source})"),
        ("engine orders", ", ".join(str(k) for k in an.engine_orders) or "none")
        if getattr(an, "spool_engine_orders", None) is None else
        ("engine orders", "; ".join(f"{name}: " + (", ".join(map(str, ks)) or "none")
                                    for name, ks in an.spool_engine_orders)),
    ]
    if an.operating_range_rad_s is not None:
        lo, hi = an.operating_range_rad_s
        rows.append(("operating range", f"{_speed(lo)}-{_speed(hi)} rad/s "
                                        f"({rpm(lo):.0f}-{rpm(hi):.0f} rpm)"))
    if getattr(an, "max_frequency_hz", None) is not None:
        rows.append(("frequency axis cap [Hz]", _g(an.max_frequency_hz)))
    return _table(("quantity", "value"), rows, text_columns=(0, 1))


_UM = 1e6  # m to um: amplitudes in the tables


def _speed(v: float) -> str:
    """A spin speed [rad/s] in every table of the report: one decimal."""
    return f"{v:.1f}"


def _frequency(v: float) -> str:
    """A frequency [Hz] in every table of the report: two decimals."""
    return f"{v:.2f}"


def _fixed(v, digits: int) -> str:
    """A number with ``digits`` decimals; blank for NaN / None (nothing to show)."""
    return "" if v is None or not math.isfinite(v) else f"{v:.{digits}f}"


def _criticals(result: AnalysisResult) -> str:
    """The critical speeds with whirl, damping and (with an unbalance) AF, SM, pass/fail."""
    if not result.critical_speeds:
        return "<p>No critical speed (crossing of the 1x line) in the speeds swept.</p>"
    response = result.response
    assessed = {(a.mode, a.speed_rad_s): a for a in (response.criticals if response else ())}
    rows, classes = [], []
    for c in result.critical_speeds:
        a = assessed.get((c.mode, c.speed_rad_s))
        p = None if a is None else a.peak
        verdict = "" if a is None or a.passes is None else ("pass" if a.passes else "FAIL")
        rows.append((c.mode, c.whirl, _speed(c.speed_rad_s), f"{rpm(c.speed_rad_s):.0f}",
                     _fixed(c.log_decrement, 3), _fixed(c.damping_ratio, 4),
                     "" if a is None else a.status,
                     "" if p is None else _speed(p.speed_rad_s),
                     "" if p is None else f"{p.station}",
                     "" if p is None else _fixed(p.amplitude_m * _UM, 2),
                     "" if a is None else _fixed(a.amplification_factor, 2),
                     "" if a is None else _fixed(a.separation_margin_percent, 1),
                     "" if a is None else _fixed(a.required_separation_margin_percent, 1),
                     verdict))
        classes.append("fail" if verdict == "FAIL" else "")
    note = ("<p>Amplification factor (half-power), separation margin and the margin required "
            "of it per API 617 (8th ed.) / API RP 684 (2nd ed.), from the unbalance response "
            "(theory note, section 10); a critical the unbalance does not excite needs no "
            "margin.</p>" if assessed else
            "<p>No unbalance response: no amplification factor or separation margin.</p>")
    return note + _table(
        ("mode", "whirl", "speed [rad/s]", "speed [rpm]", "log decrement", "damping ratio",
         "unbalance response", "peak speed [rad/s]", "peak station", "peak amplitude [µm]",
         "AF", "SM [%]", "required SM [%]", "API"),
        rows, text_columns=(1, 6, 13), row_class=lambda n: classes[n])


def _response_tables(result: AnalysisResult) -> str:
    """Per excitation: each station's largest orbit and each bearing's largest force."""
    response = result.response
    if response is None or not response.responses:
        return ""
    peaks, loads = [], []
    for r in response.responses:
        for j, station in enumerate(r.stations):
            k = int(np.argmax(r.major_semi_axis_m[:, j]))
            peaks.append((r.excitation.name, int(station), _speed(r.speed_rad_s[k]),
                          _fixed(r.major_semi_axis_m[k, j] * _UM, 2),
                          _fixed(r.minor_semi_axis_m[k, j] * _UM, 2), r.whirl[k, j]))
        for j, station in enumerate(r.bearing_stations):
            f = r.bearing_force_n[:, j]
            major = orbit_axes(f[:, 0], f[:, 1])[0]  # the largest force over a period
            k = int(np.argmax(major))
            loads.append((r.excitation.name, int(station), _speed(r.speed_rad_s[k]),
                          _fixed(major[k], 1), _fixed(abs(f[k, 0]), 1),
                          _fixed(abs(f[k, 1]), 1)))
    out = ("<h2>Response peaks</h2><p>The largest orbit (major semi-axis) of each reported "
           "station under each excitation, and where it is.</p>" + _table(
               ("excitation", "station", "speed [rad/s]", "major semi-axis [µm]",
                "minor semi-axis [µm]", "whirl"), peaks, text_columns=(0, 5)))
    if loads:
        out += ("<h2>Bearing loads</h2><p>The dynamic force amplitudes on the shaft at the "
                "speed where the largest force over a period (the major semi-axis of the "
                "force's ellipse) is largest.</p>" + _table(
                    ("excitation", "bearing station", "speed [rad/s]", "largest force [N]",
                     "|Fx| [N]", "|Fy| [N]"),
                    loads, text_columns=(0,)))
    if response.crossings:
        rows = []
        for c in response.crossings:
            for d in c.disks:
                rows.append((c.mode, c.order, _speed(c.speed_rad_s), _frequency(c.frequency_hz),
                             c.whirl, c.excitation, f"disk {d.index}",
                             f"{d.max_amplitude:.3e}", f"m per {c.unit}",
                             "yes" if d.resonant else "no"))
        out += ("<h2>Campbell crossings</h2><p>Each crossing of the reported modes with an "
                "engine-order line in the operating range: the peak blade amplitude (largest "
                "point) near it per unit of its excitation.</p>" + _table(
                    ("mode", "order", "speed [rad/s]", "frequency [Hz]", "whirl",
                     "excitation", "disk", "peak blade amplitude", "unit", "resonant"),
                    rows, text_columns=(4, 5, 6, 8, 9)))
    return out


def _figures(paths: Sequence[Path]) -> str:
    items = []
    for path in paths:
        if Path(path).name == "campbell.png":
            continue  # drawn interactively above
        data = base64.b64encode(Path(path).read_bytes()).decode("ascii")
        items.append(f'<figure><img alt="{_e(Path(path).name)}" '
                     f'src="data:image/png;base64,{data}"><figcaption>{_e(Path(path).name)}'
                     "</figcaption></figure>")
    return "\n".join(items) or "<p>No figures were drawn (<code>--no-plots</code>).</p>"


def report_html(result: AnalysisResult, document: dict, *, figures: Sequence[Path] = (),
                mode_shape_files: Sequence[Path] = (), warnings: Sequence[str] = (),
                files: Sequence[str] = ()) -> str:
    """The report page as a string (module docstring).

    Parameters
    ----------
    result : AnalysisResult
    document : dict
        Its ``results.json`` document (provenance, resonances).
    figures : sequence of Path
        PNG files to embed.
    mode_shape_files : sequence of Path
        Mode-shape files written (listed).
    warnings : sequence of str
        Warnings raised during the run.
    files : sequence of str
        Names of the files in the output folder.
    """
    spec, sweep, an = result.spec, result.campbell, result.spec.analysis
    if sweep is None:  # motion = "torsional_axial": no lateral family to show
        return _torsional_axial_page(result, document, figures=figures, warnings=warnings,
                                     files=files)
    prov = document.get("provenance", {})
    provenance = (f"bladeshaft {_e(prov.get('version', ''))}, {_e(prov.get('created_utc', ''))}"
                  f"; model file <code>{_e(prov.get('model_file', spec.path))}</code> "
                  f"(SHA-256 {_e(str(prov.get('model_sha256') or '')[:16])}...)"
                  + (f"; command <code>{_e(prov['command'])}</code>" if prov.get("command")
                     else ""))
    unstable = sweep.unstable
    if unstable.any():
        curves = sorted({int(j) + 1 for j in np.nonzero(unstable)[1]})
        speeds = sweep.speed_rad_s[np.nonzero(unstable.any(axis=1))[0]]
        status = (f'<div class="status bad">UNSTABLE: mode(s) {", ".join(map(str, curves))} '
                  f"grow between {_g(speeds.min())} and {_g(speeds.max())} rad/s.</div>")
    else:
        status = ('<div class="status ok">Stable at every speed: no growth rate exceeds the '
                  "solve's error bound.</div>")
    if document.get("status") == "unverified":  # no verdict stands on unverified points
        failed = "; ".join(_e(line) for line in document.get("unverified", []))
        status = (f'<div class="status bad">UNVERIFIED: solves beyond their error bound, no '
                  f"numbers shown there: {failed}.</div>") + status
    svg, legend = campbell_svg(
        sweep, engine_orders=an.engine_orders, resonances=result.resonances,
        uncoupled=dict(result.uncoupled.items()),
        operating_range_rad_s=an.operating_range_rad_s,
        max_frequency_hz=getattr(an, "max_frequency_hz", None),
        engine_order_lines=engine_order_lines(an))
    operating = an.operating_range_rad_s
    res_rows = [(r.mode, r.label,
                 f"{r.shaft} {r.order}" if getattr(r, "shaft", "") else r.order,
                 _speed(r.speed_rad_s),
                 f"{rpm(r.speed_rad_s):.0f}", _frequency(r.frequency_hz), r.whirl,
                 "" if operating is None else
                 ("yes" if operating[0] <= r.speed_rad_s <= operating[1] else "no"))
                for r in result.resonances]
    in_range = [row[-1] == "yes" for row in res_rows]
    resonances = (_table(("mode", "label", "engine order", "speed [rad/s]", "speed [rpm]",
                          "frequency [Hz]", "whirl", "in operating range"), res_rows,
                         text_columns=(1, 6), row_class=lambda n: "in-range" if in_range[n]
                         else "") if res_rows else "<p>No engine-order crossing.</p>")
    margins = ""
    if result.margins:
        margins = "<h2>Interference margins</h2>" + _table(
            ("speed [rad/s]", "engine order", "nodal diameter", "family", "frequency [Hz]",
             "excitation [Hz]", "margin [%]"),
            [(_g(m.speed_rad_s), m.order, m.nodal_diameter, m.family, _g(m.frequency_hz, 5),
              _g(m.excitation_hz, 5), f"{m.margin_percent:+.2f}") for m in result.margins])
    warn = ("<ul class=\"warnings\">" + "".join(f"<li>{_e(w)}</li>" for w in warnings)
            + "</ul>") if warnings else "<p>None.</p>"
    modes = ""
    if mode_shape_files:
        names = sorted(Path(p).name for p in mode_shape_files
                       if not re.search(r"_\d{3}\.vtu$", Path(p).name))  # not the frames
        modes = ("<h2>Mode shapes (ParaView)</h2><p>In <code>mode_shapes/</code>: open a "
                 "<code>.pvd</code> file and play it (one whirl period), or a "
                 "<code>.vtu</code> file for the complex mode; apply <em>Warp By "
                 "Vector</em> with <code>displacement</code>.</p><ul>"
                 + "".join(f"<li><code>{_e(n)}</code></li>" for n in names) + "</ul>")
    template = Template(resources.files("bladeshaft").joinpath("templates", "report.html")
                        .read_text(encoding="utf-8"))
    from .._version import __version__

    return template.substitute(
        version=_e(__version__),
        title=_e(f"bladeshaft report: {Path(spec.path).name}"),
        provenance=provenance, status=status, summary=_summary(result, document),
        frame=_e(sweep.frame), campbell_svg=svg, legend=legend, resonances=resonances,
        margins=margins, warnings=warn, figures=_figures(figures), mode_shapes=modes,
        criticals=_criticals(result),
        # motion = "all": the torsional/axial family's section after the lateral tables
        response_tables=_response_tables(result) + _torsional_axial_section(result),
        # links to the files beside the page (navigation, never fetched by the page)
        files="<ul class=\"files\">" + "".join(
            f'<li><a href="{_e(f)}"><code>{_e(f)}</code></a></li>' for f in files) + "</ul>")


def _provenance_line(document: dict, spec) -> str:
    prov = document.get("provenance", {})
    return (f"bladeshaft {_e(prov.get('version', ''))}, {_e(prov.get('created_utc', ''))}"
            f"; model file <code>{_e(prov.get('model_file', spec.path))}</code> "
            f"(SHA-256 {_e(str(prov.get('model_sha256') or '')[:16])}...)"
            + (f"; command <code>{_e(prov['command'])}</code>" if prov.get("command")
               else ""))


def _torsional_axial_status(result: AnalysisResult) -> str:
    """The family's stability verdict (its growth rates against the solve's bound)."""
    family = result.torsional_axial
    unstable = family.sweep.unstable
    if unstable.any():
        curves = sorted({int(j) + 1 for j in np.nonzero(unstable)[1]})
        speeds = family.sweep.speed_rad_s[np.nonzero(unstable.any(axis=1))[0]]
        return (f'<div class="status bad">UNSTABLE torsional/axial mode(s) '
                f'{", ".join(f"T{c}" for c in curves)} grow between {_g(speeds.min())} and '
                f"{_g(speeds.max())} rad/s.</div>")
    return ('<div class="status ok">Torsional/axial family stable at every speed: no growth '
            "rate exceeds the solve's error bound.</div>")


def _torsional_axial_section(result: AnalysisResult) -> str:
    """The torsional/axial family's tables: curves, critical speeds, resonances.

    Empty for the lateral motion. Curves are named ``T<n>`` as in the figures.
    """
    family = getattr(result, "torsional_axial", None)
    if family is None:
        return ""
    an = result.spec.analysis
    operating = an.operating_range_rad_s
    sweep = family.reported
    curves = []
    for j, name in enumerate(sweep.curve_labels):
        zeta = sweep.damping_ratio[:, j]
        smallest = float(np.nanmin(zeta)) if np.isfinite(zeta).any() else None
        unstable = bool(sweep.unstable[:, j].any())
        if smallest is not None and not unstable:
            # a negative ratio within the growth rate's error bound is round-off
            smallest = max(smallest, 0.0)
        curves.append((f"T{j + 1}", name, _frequency(sweep.frequency_hz[0, j]),
                       _frequency(sweep.frequency_hz[-1, j]), _fixed(smallest, 4),
                       "yes" if unstable else "no"))
    criticals = []
    for c in family.critical_speeds:
        zeta, logdec = family.at_crossing(c)
        criticals.append((f"T{c.mode}", c.label, _speed(c.speed_rad_s),
                          f"{rpm(c.speed_rad_s):.0f}", _frequency(c.frequency_hz),
                          _fixed(logdec, 3), _fixed(zeta, 4)))
    rows = [(f"T{r.mode}", r.label, r.line, _speed(r.speed_rad_s),
             f"{rpm(r.speed_rad_s):.0f}", _frequency(r.frequency_hz),
             "" if operating is None else
             ("yes" if operating[0] <= r.speed_rad_s <= operating[1] else "no"))
            for r in family.resonances]
    fixed = ", ".join(f"{f:g} Hz" for f in family.fixed_frequencies_hz) or "none"
    out = ["<h2>Torsional/axial family</h2>",
           f"<p>Axial and torsional modes (shaft <code>w</code>, <code>theta_z</code> and the "
           f"flexible disks' ND = 0 modes; they do not whirl) at {sweep.speed_rad_s.size} "
           f"speeds; engine orders {', '.join(map(str, family.engine_orders)) or 'none'}, "
           f"fixed frequencies {fixed}. Figure <code>torsional_axial_campbell.png</code>; "
           "data <code>torsional_axial_campbell.csv</code>, "
           "<code>torsional_axial_resonances.csv</code>.</p>",
           _torsional_axial_status(result),
           _table(("curve", "label", "frequency at the first speed [Hz]",
                   "frequency at the last speed [Hz]", "smallest damping ratio", "unstable"),
                  curves, text_columns=(0, 1, 5)),
           "<h3>Torsional/axial critical speeds (1x)</h3>",
           _table(("curve", "label", "speed [rad/s]", "speed [rpm]", "frequency [Hz]",
                   "log decrement", "damping ratio"), criticals, text_columns=(0, 1))
           if criticals else "<p>No crossing of the 1x line in the speeds swept.</p>",
           "<h3>Torsional/axial resonances</h3>",
           _table(("curve", "label", "line", "speed [rad/s]", "speed [rpm]", "frequency [Hz]",
                   "in operating range"), rows, text_columns=(0, 1, 2))
           if rows else "<p>No crossing of an engine-order or fixed-frequency line.</p>",
           _torsional_axial_response_table(result)]
    return "\n".join(out)


def _torsional_axial_response_table(result: AnalysisResult) -> str:
    """The report's table of the axial forces' and torques' response peaks.

    Per line: its largest twist, shaft or coupling torque and ND = 0 blade tip amplitude,
    each with where and at which speed, and its unstable speeds. As the lateral
    response's peaks table; speeds whose solve failed its bound are left out (as in
    ``results.json``); empty without such loads.
    """
    responses = getattr(result, "torsional_axial_responses", ())
    if not responses:
        return ""
    family = result.torsional_axial
    couplings = [c.label for c in result.spec.rotor.torsional_couplings]
    rows = []
    for r in responses:
        ok = r.verified[:, None]
        loads = "; ".join(
            f"station {ld.station}: " + " and ".join(
                p for p in (f"{ld.axial_force_n:g} N axial" if ld.axial_force_n else "",
                            f"{ld.torque_n_m:g} N m torque" if ld.torque_n_m else "") if p)
            for ld in r.loads)
        twist = np.where(ok, np.abs(r.twist_rad), 0.0)
        k, s = np.unravel_index(int(np.argmax(twist)), twist.shape)
        # amplitudes over orders of magnitude: four significant digits, not fixed decimals
        cells = [r.line, loads, _g(twist[k, s] * 1e3), str(int(r.stations[s])),
                 _speed(r.speed_rad_s[k])]
        # the shaft's spans and the couplings side by side: the largest torque anywhere
        torque = np.where(ok, np.abs(np.concatenate([r.span_torque_n_m,
                                                     r.coupling_torque_n_m], axis=1)), 0.0)
        where = ([f"span {j} (stations {j}-{j + 1})" for j in range(r.span_torque_n_m.shape[1])]
                 + couplings)
        if torque.size and torque.max() > 0:
            k, j = np.unravel_index(int(np.argmax(torque)), torque.shape)
            cells += [_g(torque[k, j]), where[j], _speed(r.speed_rad_s[k])]
        else:
            cells += ["", "", ""]
        tips = [(np.where(r.verified, b.tip_amplitude_m, 0.0), b.name) for b in r.blades]
        if tips:
            amplitude, name = max(tips, key=lambda t: float(t[0].max()))
            k = int(np.argmax(amplitude))
            cells += [_g(amplitude[k] * _UM), name, _speed(r.speed_rad_s[k])]
        else:
            cells += ["", "", ""]
        unstable = r.speed_rad_s[family.unstable_at(r.speed_rad_s)] if family else np.zeros(0)
        cells.append("none" if not unstable.size else
                     f"{unstable.size} ({_speed(unstable.min())} to {_speed(unstable.max())})")
        rows.append(cells)
    return ("<h3>Torsional/axial response peaks</h3><p>Per line of the axial forces and "
            "torques: the largest twist amplitude over the stations, the largest torque in "
            "a shaft span or a torsional coupling, and the largest ND = 0 blade tip "
            "amplitude (relative to the hub, the same on every blade), each with where and "
            "the speed; and the response speeds where the family is unstable (no steady "
            "state there). Figures <code>torsional_axial_response_&lt;line&gt;.png</code>; "
            "data <code>torsional_axial_response.csv</code>.</p>" + _table(
                ("line", "loads", "largest twist [mrad]", "station", "speed [rad/s]",
                 "largest torque [N m]", "where", "speed [rad/s]",
                 "largest ND 0 blade tip [µm]", "disk", "speed [rad/s]",
                 "unstable speeds [rad/s]"),
                rows, text_columns=(0, 1, 6, 9, 11)))


def _torsional_axial_page(result: AnalysisResult, document: dict, *, figures, warnings,
                          files) -> str:
    """``report.html`` of ``motion = "torsional_axial"``: the family alone, self-contained.

    The template's styles; the figures embedded (the Campbell diagram is the PNG, there
    is no lateral sweep for the interactive one).
    """
    from .._version import __version__

    spec, an = result.spec, result.spec.analysis
    template = (resources.files("bladeshaft").joinpath("templates", "report.html")
                .read_text(encoding="utf-8"))
    style = template[template.index("<style>"):template.index("</style>") + len("</style>")]
    speeds = an.speeds_rad_s
    summary = _table(("quantity", "value"), [
        ("model file", Path(spec.path).name), *_rotor_rows(result, document),
        ("motion", f"{an.motion} (the lateral family is not solved)"),
        ("speeds", f"{speeds.size} from {_speed(speeds[0])} to {_speed(speeds[-1])} rad/s "
                   f"({rpm(speeds[0]):.0f} to {rpm(speeds[-1]):.0f} rpm)"),
        ("axial/torsional coordinates", len(result.torsional_axial.sweep.coordinates)),
        ("Coriolis / centrifugal stiffening", f"{an.coriolis} / {an.centrifugal_stiffening}"),
    ], text_columns=(0, 1))
    status = ""
    if document.get("status") == "unverified":
        failed = "; ".join(_e(line) for line in document.get("unverified", []))
        status = (f'<div class="status bad">UNVERIFIED: solves beyond their error bound, no '
                  f"numbers shown there: {failed}.</div>")
    images = []
    for path in figures:
        data = base64.b64encode(Path(path).read_bytes()).decode("ascii")
        images.append(f'<figure><img alt="{_e(Path(path).name)}" '
                      f'src="data:image/png;base64,{data}"><figcaption>'
                      f"{_e(Path(path).name)}</figcaption></figure>")
    warn = ("<ul class=\"warnings\">" + "".join(f"<li>{_e(w)}</li>" for w in warnings)
            + "</ul>") if warnings else "<p>None.</p>"
    title = _e(f"bladeshaft report: {Path(spec.path).name}")
    return "\n".join([
        "<!DOCTYPE html>", '<html lang="en">', "<head>", '<meta charset="utf-8">',
        f'<meta name="generator" content="bladeshaft {_e(__version__)}">',
        f"<title>{title}</title>", style, "</head>", "<body>", f"<h1>{title}</h1>",
        f'<div class="provenance">{_provenance_line(document, spec)}</div>', status,
        "<h2>Model</h2>", summary, _torsional_axial_section(result), "<h2>Warnings</h2>",
        warn, "<h2>Figures</h2>",
        "\n".join(images) or "<p>No figures were drawn (<code>--no-plots</code>).</p>",
        "<h2>Files</h2>", "<ul class=\"files\">" + "".join(
            f'<li><a href="{_e(f)}"><code>{_e(f)}</code></a></li>' for f in files) + "</ul>",
        "</body>", "</html>", ""])


def write_report(path: str | Path, result: AnalysisResult, document: dict, *,
                 figures: Sequence[Path] = (), mode_shape_files: Sequence[Path] = (),
                 warnings: Sequence[str] = ()) -> Path:
    """Write :func:`report_html` to ``path`` (UTF-8); lists the files beside it."""
    path = Path(path)
    files = sorted({p.name for p in path.parent.iterdir() if not p.name.startswith(".")}
                   | {path.name})
    path.write_text(report_html(result, document, figures=figures,
                                mode_shape_files=mode_shape_files, warnings=warnings,
                                files=files), encoding="utf-8")
    return path
