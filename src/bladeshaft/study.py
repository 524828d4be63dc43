"""Parameter studies: many variants of one model file, each case a task on Dask.

A study file names a base model file and the variants, by the dotted names of model-file
keys::

    base = "model.toml"                  # a model file, relative to the study file
    [grid]                               # full factorial over dotted model-file keys
    "shaft.EI" = [2.8e6, 5.6e6, 1.12e7]
    "disk.n_modes" = [2, 4]

or, for an explicit list, ``[[case]]`` tables, each a set of dotted keys::

    [[case]]
    "shaft.EI" = 2.8e6
    [[case]]
    "shaft.EI" = 5.6e6
    "analysis.speeds_rad_s" = {start = 0.0, stop = 400.0, num = 41}

A case changes the loaded TOML document of the base file and parses it like
:func:`bladeshaft.inputs.load_model` (:func:`bladeshaft.inputs.model_from_mapping`), so a case is
exactly the model file it stands for: its Campbell sweep is the one ``bladeshaft analyze``
computes for that file, number for number. Every dotted key is checked before any case
runs (unknown keys and values of the wrong type are named errors).

:func:`run_study` submits each case as a task to a ``dask.distributed`` cluster (a
``LocalCluster`` by default, or an existing scheduler), stores each result in the output
folder as soon as it arrives (one verified file per case, keyed by the contents of
everything it reads: the base file, the case's keys, every file its model refers to),
and finally gathers them into one labelled dataset, ``DIR/study.nc``, and one table,
``DIR/cases.csv`` (:mod:`bladeshaft.outputs.study_output`).
A failing case is recorded with its keys and error and loses no other case; a rerun of
the same study skips the cases already stored (and retries failed ones); a worker killed
in the middle of a study loses at most the tasks it was running, which the scheduler
runs again elsewhere (or, past its retry limit, are recorded as failed and run on the
next rerun).
"""

from __future__ import annotations

import dataclasses
import hashlib
import itertools
import json
import math
import time
import tomllib
from collections.abc import Callable
from pathlib import Path

import numpy as np

from .case_result import CaseResult
from .errors import BladeshaftError, ModelError
from .limits import MAX_STUDY_CASES

__all__ = ["Case", "CaseResult", "Study", "StudyError", "load_study", "run_case", "run_study",
           "nearest_margin", "nearest_spool_margin"]

Log = Callable[[str], None]


class StudyError(ModelError):
    """A study file that cannot be run as written (the message names the key)."""


@dataclasses.dataclass(frozen=True)
class Case:
    """One variant of the base model: its dotted keys and the values they take.

    Attributes
    ----------
    index : int
        Position in the study (0-based).
    overrides : tuple of (str, value)
        Dotted model-file key and value, in the study file's order.
    key : str
        Identity of the case: a hash of everything it reads (the base file's bytes, the
        overrides, the SHA-256 of every file its model refers to, the package version);
        its stored result is found by it on a rerun, so a changed ``disk.npz`` reruns it.
    """

    index: int
    overrides: tuple[tuple[str, object], ...]
    key: str

    def label(self) -> str:
        """``key=value`` pairs for messages."""
        return " ".join(f"{k}={_short(v)}" for k, v in self.overrides) or "(base model)"


@dataclasses.dataclass(frozen=True)
class Study:
    """A loaded study file.

    Attributes
    ----------
    path : Path
        The study file.
    base_path : Path
        The base model file.
    base : dict
        Its TOML document (never modified; each case changes a copy).
    keys : tuple of str
        The dotted keys varied by any case, in order of first appearance.
    cases : tuple of Case
    """

    path: Path
    base_path: Path
    base: dict
    keys: tuple[str, ...]
    cases: tuple[Case, ...]

    def model_document(self, case: Case) -> dict:
        """The base document with ``case``'s values set (a deep copy)."""
        doc = json.loads(json.dumps(self.base))
        for dotted, value in case.overrides:
            *parents, leaf = dotted.split(".")
            table = doc
            for p in parents:
                table = table[p]
            table[leaf] = value
        return doc


def _short(value) -> str:
    return f"{value:g}" if isinstance(value, float) else json.dumps(value)


# -- the study file -----------------------------------------------------------------------
_STUDY_KEYS = {"base", "grid", "case"}


def _allowed(parents: tuple[str, ...]) -> set[str] | None:
    """Keys a model-file table accepts (``None``: only those in the base document)."""
    from .inputs.generated_disk import _KEYS as FE_DISK_KEYS
    from .inputs.model_file import _SECTIONS

    if len(parents) == 1 and parents[0] in _SECTIONS:
        extra = FE_DISK_KEYS if parents[0] == "disk" else set()
        return set(_SECTIONS[parents[0]]) | extra
    if len(parents) == 2 and parents[0] == "disk":
        from . import fe

        cls = {"geometry": fe.DiskGeometry, "blade": fe.BladeGeometry,
               "material": fe.Material, "mesh": fe.MeshResolution}.get(parents[1])
        if cls is not None:
            return {f.name for f in dataclasses.fields(cls)}
    return None


def _kind(value) -> str:
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, int | float):
        return "a number"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, dict):
        return "a table"
    return type(value).__name__


def _check_value(study_path: Path, where: str, dotted: str, value, base: dict) -> None:
    """Refuse an unknown dotted key, or a value whose type differs from the base's."""
    parts = dotted.split(".")
    if len(parts) < 2 or any(p == "" for p in parts):
        raise StudyError(f"{study_path}: {where} key {dotted!r} must name a model-file key "
                         "by its dotted name, e.g. 'shaft.EI'")
    *parents, leaf = parts
    table = base
    for i, p in enumerate(parents):
        if not isinstance(table, dict) or p not in table or not isinstance(table[p], dict):
            raise StudyError(f"{study_path}: {where} key {dotted!r}: the base model has no "
                             f"table [{'.'.join(parents[:i + 1])}]")
        table = table[p]
    allowed = _allowed(tuple(parents))
    if leaf not in table and (allowed is None or leaf not in allowed):
        known = sorted(allowed if allowed is not None else table)
        raise StudyError(f"{study_path}: {where} key {dotted!r} is not a model-file key "
                         f"(known in [{'.'.join(parents)}]: {', '.join(known)})")
    if leaf in table:
        old, new = _kind(table[leaf]), _kind(value)
        tables_ok = {old, new} <= {"a list", "a table"}  # {start, stop, num} or a list
        if old != new and not tables_ok:
            raise StudyError(f"{study_path}: {where} key {dotted!r} is {new} "
                             f"({_short(value)}); the base model gives it {old}")


def _file_sha256(path: Path) -> str:
    """SHA-256 of a file's bytes, read in blocks; ``"missing"`` if it cannot be read."""
    digest = hashlib.sha256()
    try:
        with open(path, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                digest.update(block)
    except OSError:
        return "missing"  # the case then fails by name when it runs; never reused as ok
    return digest.hexdigest()


def case_inputs(base_path: Path, document: dict) -> list[str]:
    """The files a case's model reads, relative to the base file's folder.

    As given in its document: ``disk.modes``, ``shaft.file``, each ``[[disk]]`` table's
    ``modes``.
    """
    names = []
    disk = document.get("disk")
    for table in (disk if isinstance(disk, list) else [disk]):
        if isinstance(table, dict) and isinstance(table.get("modes"), str):
            names.append(table["modes"])
    shaft = document.get("shaft")
    if isinstance(shaft, dict) and isinstance(shaft.get("file"), str):
        names.append(shaft["file"])
    return names


def _case_key(base_bytes: bytes, overrides, files: dict[str, str]) -> str:
    """Content address of a case: everything it reads, byte for byte.

    The base file's bytes, the case's keys (so its TOML document and the FE generator's
    parameters, which live in it), the SHA-256 of every file its model refers to, and the
    package version: a stored result is reused only if all of them are identical.
    """
    from ._version import __version__

    text = json.dumps({"base_sha256": hashlib.sha256(base_bytes).hexdigest(),
                       "overrides": [[k, v] for k, v in overrides],
                       "files_sha256": files,
                       "package_version": __version__}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:20]


def _refuse_other_motions(path: Path, base: dict, rows) -> None:
    """A study's cases are lateral Campbell sweeps: ``analysis.motion`` not lateral refused.

    Sweeping only the lateral family of a model that asks for the torsional/axial one would
    silently drop what it asks for (``bladeshaft analyze`` computes it).
    """
    analysis = base.get("analysis")
    motions = {analysis.get("motion", "lateral") if isinstance(analysis, dict) else "lateral"}
    motions |= {v for row in rows for k, v in row if k == "analysis.motion"}
    other = sorted(str(m) for m in motions if m != "lateral")
    if other:
        raise StudyError(f"{path}: analysis.motion = {other[0]!r}: a study sweeps the lateral "
                         "family only (its margins and critical speeds); run bladeshaft "
                         "analyze for the torsional/axial family")


def load_study(path: str | Path) -> Study:
    """Read and check a study file (module docstring).

    Raises
    ------
    StudyError
        For a missing base file, an unknown section or dotted key, a value of the wrong
        type, an empty grid, or both ``[grid]`` and ``[[case]]``.
    """
    path = Path(path)
    if not path.is_file():
        raise StudyError(f"study file not found: {path}")
    try:
        doc = tomllib.loads(path.read_bytes().decode("utf-8"))
    except (UnicodeDecodeError, tomllib.TOMLDecodeError) as exc:
        raise StudyError(f"{path}: not a TOML study file ({exc})") from None
    unknown = sorted(set(doc) - _STUDY_KEYS)
    if unknown:
        raise StudyError(f"{path}: unknown key(s) {unknown}; a study file has base, [grid] "
                         "or [[case]]")
    if not isinstance(doc.get("base"), str):
        raise StudyError(f"{path}: base must name the base model file (relative to the "
                         "study file)")
    base_path = path.parent / doc["base"]
    if not base_path.is_file():
        raise StudyError(f"{path}: base model file not found: {base_path}")
    base_bytes = base_path.read_bytes()
    try:
        base = tomllib.loads(base_bytes.decode("utf-8"))
    except (UnicodeDecodeError, tomllib.TOMLDecodeError) as exc:
        raise StudyError(f"{path}: the base model {base_path} is not TOML ({exc})") from None
    if ("grid" in doc) == ("case" in doc):
        raise StudyError(f"{path}: give either [grid] (a full factorial) or [[case]] tables "
                         "(an explicit list), not both or neither")
    rows: list[tuple[tuple[str, object], ...]] = []
    if "grid" in doc:
        grid = doc["grid"]
        if not isinstance(grid, dict) or not grid:
            raise StudyError(f"{path}: [grid] must map dotted keys to lists of values")
        for dotted, values in grid.items():
            if not isinstance(values, list) or not values:
                raise StudyError(f"{path}: [grid] key {dotted!r} must be a non-empty list of "
                                 "values")
        sizes = [len(v) for v in grid.values()]
        count = math.prod(sizes)  # counted before a single case is built
        if count > MAX_STUDY_CASES:
            raise StudyError(f"{path}: [grid] is a full factorial of "
                             f"{' x '.join(map(str, sizes))} = {count:.3g} cases "
                             f"({', '.join(grid)}); at most {MAX_STUDY_CASES} "
                             "(bladeshaft.limits.MAX_STUDY_CASES)")
        for dotted, values in grid.items():
            for v in values:
                _check_value(path, "[grid]", dotted, v, base)
        keys = list(grid)
        for combo in itertools.product(*(grid[k] for k in keys)):
            rows.append(tuple(zip(keys, combo, strict=True)))
    else:
        cases = doc["case"]
        if not isinstance(cases, list) or not cases or not all(isinstance(c, dict)
                                                               for c in cases):
            raise StudyError(f"{path}: [[case]] must be tables of dotted keys")
        if len(cases) > MAX_STUDY_CASES:
            raise StudyError(f"{path}: {len(cases)} [[case]] tables; at most "
                             f"{MAX_STUDY_CASES} (bladeshaft.limits.MAX_STUDY_CASES)")
        for i, table in enumerate(cases):
            for dotted, v in table.items():
                _check_value(path, f"[[case]] {i + 1}", dotted, v, base)
            rows.append(tuple(table.items()))
    if len(rows) > MAX_STUDY_CASES:
        raise StudyError(f"{path}: {len(rows)} cases; at most {MAX_STUDY_CASES} "
                         "(bladeshaft.limits.MAX_STUDY_CASES)")
    _refuse_other_motions(path, base, rows)
    keys = tuple(dict.fromkeys(k for row in rows for k, _ in row))
    study = Study(path=path, base_path=base_path, base=base, keys=keys, cases=())
    digests: dict[str, str] = {}  # each file hashed once, however many cases read it

    def key_of(row) -> str:
        doc = study.model_document(Case(index=0, overrides=row, key=""))
        files = {}
        for name in case_inputs(base_path, doc):
            if name not in digests:
                digests[name] = _file_sha256(base_path.parent / name)
            files[name] = digests[name]
        return _case_key(base_bytes, row, files)

    return dataclasses.replace(study, cases=tuple(
        Case(index=i, overrides=row, key=key_of(row)) for i, row in enumerate(rows)))


# -- one case -----------------------------------------------------------------------------
def nearest_margin(sweep, engine_orders, operating_range_rad_s) -> dict:
    """The nearest engine-order resonance margin of a Campbell sweep in the operating range.

    A crossing of a tracked mode with ``k Omega`` inside the range is a margin of 0 (at the
    crossing); otherwise the margin is the smallest ``|100 (f - k Omega / 2 pi) / (k Omega /
    2 pi)|`` over the modes, engine orders and sweep speeds in the range (``Omega > 0``).

    Returns
    -------
    dict
        ``margin_percent`` (signed: negative means the mode lies below the excitation),
        ``mode`` (1-based), ``order``, ``speed_rad_s``; NaN / 0 without an operating range
        or engine orders.
    """
    from .resonance import resonances

    none = {"margin_percent": np.nan, "mode": 0, "order": 0, "speed_rad_s": np.nan}
    if operating_range_rad_s is None or not len(engine_orders):
        return none
    lo, hi = operating_range_rad_s
    inside = [r for r in resonances(sweep, engine_orders) if lo <= r.speed_rad_s <= hi]
    if inside:
        r = inside[0]
        return {"margin_percent": 0.0, "mode": r.mode, "order": r.order,
                "speed_rad_s": r.speed_rad_s}
    speed = sweep.speed_rad_s
    pick = (speed >= lo) & (speed <= hi) & (speed > 0)
    if not np.any(pick):
        return none
    orders = np.asarray(engine_orders, dtype=float)
    excitation = orders[None, :, None] * speed[pick][:, None, None] / (2 * np.pi)
    margin = 100 * (sweep.frequency_hz[pick][:, None, :] - excitation) / excitation
    i, k, j = np.unravel_index(np.nanargmin(np.abs(margin)), margin.shape)
    return {"margin_percent": float(margin[i, k, j]), "mode": int(j + 1),
            "order": int(orders[k]), "speed_rad_s": float(speed[pick][i])}


def nearest_spool_margin(sweep, coupled, spool_engine_orders, operating_range_rad_s) -> dict:
    """Several shafts: the nearest resonance margin against every shaft's orders.

    As :func:`nearest_margin`, over every shaft's lines ``k |r| Omega`` (``Omega`` the
    reference speed): a crossing inside the operating range is a margin of 0, else the
    smallest ``|100 (f - k |r| Omega / 2 pi) / (k |r| Omega / 2 pi)|``.

    Returns
    -------
    dict
        The keys of :func:`nearest_margin` (``order`` the shaft's own ``k``, ``speed_rad_s``
        the reference speed) and ``shaft``, the shaft whose line it is (``""``: none).
    """
    from .resonance import spool_resonances

    orders = dict(spool_engine_orders)
    none = {"margin_percent": np.nan, "mode": 0, "order": 0, "speed_rad_s": np.nan,
            "shaft": ""}
    lines = [(name, k, abs(coupled.spool(name).speed_ratio)) for name, ks in orders.items()
             for k in ks]
    if operating_range_rad_s is None or not lines:
        return none
    lo, hi = operating_range_rad_s
    inside = [r for r in spool_resonances(sweep, coupled, orders)
              if lo <= r.speed_rad_s <= hi]
    if inside:
        r = inside[0]
        return {"margin_percent": 0.0, "mode": r.mode, "order": r.order,
                "speed_rad_s": r.speed_rad_s, "shaft": r.shaft}
    speed = sweep.speed_rad_s
    pick = (speed >= lo) & (speed <= hi) & (speed > 0)
    if not np.any(pick):
        return none
    factor = np.array([k * r for _, k, r in lines], dtype=float)
    excitation = factor[None, :, None] * speed[pick][:, None, None] / (2 * np.pi)
    margin = 100 * (sweep.frequency_hz[pick][:, None, :] - excitation) / excitation
    i, k, j = np.unravel_index(np.nanargmin(np.abs(margin)), margin.shape)
    return {"margin_percent": float(margin[i, k, j]), "mode": int(j + 1),
            "order": int(lines[k][1]), "speed_rad_s": float(speed[pick][i]),
            "shaft": lines[k][0]}


NOT_COMPUTED = ("stiffness_sweep", "convergence", "interference", "mode_shapes")
"""Tables of the base model a study case leaves out: it computes none of them (only the
Campbell sweep, its margin and critical speeds, and with a ``[response]`` and an unbalance
each critical's API criteria), and their checks would refuse cases they do not concern
(``[stiffness_sweep] n_modes = [1, 4]`` against ``"disk.n_modes" = 2``)."""


def run_case(base_path: str, document: dict, cache_dir: str | None = None) -> CaseResult:
    """Run one case on a worker: parse the changed model, sweep it, find its margin.

    The Campbell sweep is :func:`bladeshaft.analysis.campbell_step`, the same function
    ``bladeshaft analyze`` runs, on the model without the tables of :data:`NOT_COMPUTED`
    (which do not change it); the critical speeds are those of ``analyze`` (the reported
    modes' crossings of 1x, fixed frame). An error bladeshaft raises (bad input, a failed
    solve) or any other exception is returned as a failed result, never raised; so is a
    sweep with unverified points (:attr:`bladeshaft.sweep.Sweep.verified`), named in the
    error.
    """
    start = time.perf_counter()
    try:
        from .analysis import campbell_step, criteria_step
        from .inputs.model_file import model_from_mapping
        from .resonance import critical_speeds

        document = {k: v for k, v in document.items() if k not in NOT_COMPUTED}
        spec = model_from_mapping(document, path=base_path, cache_dir=cache_dir)
        coupled = getattr(spec.analysis, "spool_engine_orders", None) is not None
        sweep = campbell_step(spec)
        bad = np.argwhere(~sweep.verified)
        if bad.size:  # as the main job: an unverified point is no result, never numbers
            modes = sorted({int(j) + 1 for j in bad[:, 1]})
            speeds = sorted({float(sweep.speed_rad_s[i]) for i in bad[:, 0]})
            return CaseResult(
                "failed", f"unverified: eigenpairs beyond their backward-error bound, modes "
                f"{', '.join(map(str, modes[:10]))} at {', '.join(f'{v:g}' for v in speeds[:5])}"
                f"{' ...' if len(speeds) > 5 else ''} rad/s", time.perf_counter() - start, {})
        reported = sweep.lowest(spec.analysis.n_modes)
        if coupled:  # several shafts: every shaft's orders and 1x line, as analyze
            from .analysis import coupled_criticals

            margin = nearest_spool_margin(sweep, spec.rotor, spec.analysis.spool_engine_orders,
                                          spec.analysis.operating_range_rad_s)
            criticals = list(coupled_criticals(reported, spec.rotor))
            assessed = ()  # no API 617 assessment of several shafts yet
        else:
            margin = nearest_margin(sweep, spec.analysis.engine_orders,
                                    spec.analysis.operating_range_rad_s)
            criticals = critical_speeds(reported) if reported.frame == "fixed" else []
            # with a [response] and an unbalance: each critical's AF and margins, as analyze
            assessed = criteria_step(spec, tuple(criticals))
    except BladeshaftError as exc:
        return CaseResult("failed", f"{type(exc).__name__}: {exc}",
                          time.perf_counter() - start, {})
    except Exception as exc:  # noqa: BLE001 - recorded with the case, never lost
        return CaseResult("failed", f"{type(exc).__name__}: {exc}",
                          time.perf_counter() - start, {})
    arrays = {"speed_rad_s": np.array(sweep.speed_rad_s),
              "frequency_hz": np.array(sweep.frequency_hz),
              "growth_rate_1_s": np.array(sweep.growth_rate_1_s),
              "forward_fraction": np.array(sweep.forward_fraction),
              "growth_rate_tolerance_1_s": np.array(sweep.growth_rate_tolerance_1_s),
              **{f"margin_{k}": np.array(v) for k, v in margin.items()},
              "critical_speed_rad_s": np.array([c.speed_rad_s for c in criticals], float),
              "critical_mode": np.array([c.mode for c in criticals], dtype=np.int64),
              "critical_forward": np.array([c.whirl == "forward" for c in criticals], bool),
              "critical_log_decrement": np.array([c.log_decrement for c in criticals],
                                                 float),
              **_criteria_arrays(assessed, len(criticals))}
    if coupled:  # the shaft of the margin's line and of each critical's 1x line
        arrays["margin_shaft"] = np.array(arrays.pop("margin_shaft"), dtype=str)
        arrays["critical_shaft"] = np.array([c.shaft for c in criticals], dtype=str)
    return CaseResult("ok", "", time.perf_counter() - start, arrays)


def _criteria_arrays(assessed, n: int) -> dict:
    """Each critical's AF, separation margins and API verdict (NaN without)."""
    def column(key, empty=np.nan):
        return np.array([getattr(a, key) for a in assessed] if assessed else [empty] * n)

    # 1 pass, 0 fail, NaN not assessed: numbers, as the case cache stores only those
    verdict = ([np.nan if a.passes is None else float(a.passes) for a in assessed]
               if assessed else [np.nan] * n)
    return {"critical_amplification_factor": column("amplification_factor").astype(float),
            "critical_separation_margin_percent":
                column("separation_margin_percent").astype(float),
            "critical_required_separation_margin_percent":
                column("required_separation_margin_percent").astype(float),
            "critical_passes": np.array(verdict, dtype=float)}


# -- the study ----------------------------------------------------------------------------
def _client(scheduler: str | None, n_workers: int | None):
    """A ``dask.distributed`` client: of ``scheduler``, else of a new ``LocalCluster``."""
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError:  # pragma: no cover - the study extra is missing
        raise StudyError("a study needs dask.distributed: pip install 'bladeshaft[study]'"
                         ) from None
    if scheduler is not None:
        try:
            return Client(scheduler, timeout="10s"), None
        except OSError as exc:
            raise StudyError(f"cannot reach the Dask scheduler at {scheduler} ({exc})"
                             ) from None
    cluster = LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                           dashboard_address=None)
    return Client(cluster), cluster


def run_study(study: str | Path | Study, out_dir: str | Path, *, scheduler: str | None = None,
              n_workers: int | None = None, cache_dir: str | Path | None = None,
              log: Log | None = None) -> list[dict]:
    """Run every case of a study on Dask and write ``study.nc`` and ``cases.csv``.

    Parameters
    ----------
    study : str, Path or Study
        The study file, or one already loaded.
    out_dir : str or Path
        Output folder: ``study.nc``, ``cases.csv`` and ``cases/`` (one verified result
        file per finished case, kept so that a rerun skips those cases).
    scheduler : str, optional
        Address of a running Dask scheduler (``tcp://host:8786``); default a new
        ``LocalCluster`` on this machine.
    n_workers : int, optional
        Workers of the ``LocalCluster`` (default: one per core).
    cache_dir : str or Path, optional
        FE disk cache folder for the workers (see :func:`bladeshaft.inputs.load_model`).
    log : callable, optional
        Receives one progress line per finished case; ``None`` is silent.

    Returns
    -------
    list of dict
        One row per case, as in ``cases.csv``.

    Raises
    ------
    StudyError
        For a study file that cannot be run (before any case runs).
    bladeshaft.outputs.folder.OutputError
        If ``out_dir`` cannot be written, holds other files, or another study is writing
        it.
    """
    from .outputs.study_output import StudyFolder, write_study

    study = study if isinstance(study, Study) else load_study(study)
    with StudyFolder(out_dir) as folder:
        results: dict[int, CaseResult] = {}
        for case in study.cases:
            stored = folder.load(case)
            if stored is not None:
                results[case.index] = stored
        todo = [c for c in study.cases if c.index not in results]
        total = len(study.cases)
        if log is not None:
            log(f"study {study.path.name}: {total} case(s), {total - len(todo)} already "
                f"done, {len(todo)} to run")
        if todo:
            _run_on_dask(study, todo, results, folder, scheduler, n_workers,
                         None if cache_dir is None else str(cache_dir), log)
        return write_study(folder.path, study, [results[c.index] for c in study.cases])


def _run_on_dask(study, todo, results, folder, scheduler, n_workers, cache_dir, log) -> None:
    from dask.distributed import as_completed

    client, cluster = _client(scheduler, n_workers)
    try:
        futures = {client.submit(run_case, str(study.base_path), study.model_document(case),
                                 cache_dir, pure=False, key=f"case-{case.key}"): case
                   for case in todo}
        done = len(study.cases) - len(todo)
        for future in as_completed(futures):
            case = futures[future]
            try:
                result = future.result()
            except Exception as exc:  # noqa: BLE001 - a lost worker, a cancelled task
                result = CaseResult("failed", f"{type(exc).__name__}: {exc}", float("nan"),
                                    {})
            results[case.index] = result
            if result.status == "ok":
                folder.store(case, result)  # kept at once: a later crash loses nothing
            done += 1
            if log is not None:
                what = ("ok" if result.status == "ok" else f"FAILED ({result.error})")
                log(f"[{done}/{len(study.cases)}] {case.label()}: {what}, "
                    f"{result.wall_time_s:.1f} s")
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
