"""The commands of the command line (:mod:`bladeshaft.cli`): analyze, study, check, init.

``bladeshaft analyze MODEL --out DIR``, ``bladeshaft study STUDY --out DIR``,
``bladeshaft check MODEL`` and ``bladeshaft init [single|rotor|study]``.

One error boundary: every failure bladeshaft expects ends in a one-line message naming the
input and a non-zero exit status, never a traceback: bad input and numerical failures
(:class:`~bladeshaft.errors.BladeshaftError`), an output folder that cannot be written,
other operating-system errors (a full disk, a file that vanished), running out of memory,
a package bladeshaft needs that is not installed (named, with the command that installs
it); Ctrl-C stops cleanly with status 130 and SIGTERM with status 143, each leaving the
previous results untouched and no lock or partial folder behind. Warnings are shown as
one-line ``warning:`` messages (also with ``--quiet``).

Progress: a bar (tqdm, on standard error when it is a terminal) for every stage that
lasts more than a second (FE build, sweeps, interference solves, figures, mode shapes),
and a closing line with what was written and the total time; ``--quiet`` silences all of
it. The bars live here: the library only calls a ``progress(stage, done, total)``.
"""

from __future__ import annotations

import signal
import sys
import threading
import time
import warnings
from pathlib import Path

import click

from ..errors import BladeshaftError


@click.group()
@click.version_option(package_name="bladeshaft")
def cli() -> None:
    """Coupled natural modes of a flexible bladed disk on a flexible shaft."""


def _stderr(message: str) -> None:
    if _BARS is not None and _BARS.active:
        _BARS.write(message)
    else:
        click.echo(message, err=True)


class ProgressBars:
    """``progress(stage, done, total)`` drawn as one tqdm bar per stage.

    Parameters
    ----------
    file : file object
        Where the bars go (standard error).
    delay : float
        A stage's bar appears only once it has run this long [s].
    disable : bool or None
        ``None`` (default): bars only on a terminal (tqdm's rule).
    """

    def __init__(self, file=None, *, delay: float = 1.0, disable: bool | None = None) -> None:
        self.file = sys.stderr if file is None else file
        self.delay = delay
        self.disable = disable
        self._bar = None
        self._stage = None

    @property
    def active(self) -> bool:
        """Whether a bar is open."""
        return self._bar is not None

    def __call__(self, stage: str, done: int, total: int) -> None:
        """Show ``done`` of ``total`` for ``stage`` (a new stage opens a new bar)."""
        from tqdm import tqdm

        if self._bar is None or stage != self._stage or total != self._bar.total:
            self.close()
            self._stage = stage
            self._bar = tqdm(total=total, desc=stage, file=self.file, delay=self.delay,
                             disable=self.disable, leave=True, dynamic_ncols=True,
                             bar_format="{desc}: {percentage:3.0f}%|{bar}| {n_fmt}/{total_fmt} "
                                        "[{elapsed}]")
        self._bar.update(done - self._bar.n)
        if done >= total:
            self.close()

    def write(self, message: str) -> None:
        """A message above the bars."""
        from tqdm import tqdm

        tqdm.write(message, file=self.file)

    def close(self) -> None:
        """Close the open bar, if any."""
        if self._bar is not None:
            self._bar.close()
            self._bar = None


_BARS: ProgressBars | None = None


def _size(path: Path) -> int:
    return sum(p.stat().st_size for p in path.rglob("*") if p.is_file())


def written_summary(out_dir: str | Path) -> str:
    """What an output folder holds, in one line: data files, figures, mode-shape files."""
    out = Path(out_dir)
    names = sorted(p.name for p in out.iterdir() if p.is_file())
    figures = [n for n in names if n.endswith(".png")]
    parts = [n for n in names if not n.endswith(".png")]
    if figures:
        parts.append(f"{len(figures)} figure{'s' if len(figures) != 1 else ''} (PNG)")
    modes = out / "mode_shapes"
    if modes.is_dir():
        parts.append(f"mode_shapes/ ({sum(1 for _ in modes.iterdir())} files)")
    return f"{out} ({', '.join(parts)}; {_size(out) / 1e6:.1f} MB)"


@cli.command()
@click.argument("model", type=click.Path(dir_okay=False, path_type=str))
@click.option("--out", "out_dir", required=True, type=click.Path(file_okay=False),
              help="Output folder for results.json and the figures.")
@click.option("--overwrite", is_flag=True, help="Replace the results in an existing folder.")
@click.option("--no-plots", is_flag=True,
              help="No PNG figures (the data files and report.html are still written).")
@click.option("--quiet", is_flag=True,
              help="No progress bars, messages or closing line (warnings still show).")
@click.option("--cache-dir", type=click.Path(file_okay=False), default=None,
              help="Folder of the FE disk cache (default: $BLADESHAFT_CACHE_DIR, else the "
                   "user cache folder).")
def analyze(model: str, out_dir: str, overwrite: bool, no_plots: bool, quiet: bool,
            cache_dir: str | None) -> None:
    """Campbell diagram, whirl, stability and resonances of the MODEL file (TOML).

    Every table and key of the model file, with its unit and default, is in
    docs/model_file.md; `bladeshaft init` writes a commented template and `bladeshaft
    check MODEL` validates one without solving.
    """
    global _BARS
    from ..analysis import analyze as run

    start = time.perf_counter()
    command = _ARGV if _ARGV is not None else " ".join(["bladeshaft", *sys.argv[1:]])
    _BARS = None if quiet else ProgressBars()
    try:
        result = run(model, out_dir, overwrite=overwrite, plots=not no_plots,
                     log=None if quiet else _stderr, cache_dir=cache_dir, command=command,
                     progress=_BARS)
    finally:
        if _BARS is not None:
            _BARS.close()
        _BARS = None
    failed = result.unverified
    if failed:  # written, so the user can see what failed, but never reported as a result
        _stderr(f"error: unverified result (solves beyond their error bound, no numbers "
                f"written there): {'; '.join(failed)}; {out_dir}/results.json has status "
                "'unverified'")
        raise click.exceptions.Exit(3)
    if not quiet and result.campbell is None:  # motion = "torsional_axial"
        click.echo(f"{torsional_axial_summary(result)}; wrote {written_summary(out_dir)} in "
                   f"{time.perf_counter() - start:.1f} s")
    elif not quiet:
        sweep = result.reported
        unstable = bool(result.campbell.unstable.any())  # beyond the reported modes too
        kept = result.spec.analysis.n_modes
        modes = (f"{sweep.n_modes} modes" if kept is None or kept >= result.campbell.n_modes
                 else f"the lowest {kept} of {result.campbell.n_modes} modes "
                      f"({sweep.n_modes} tracked curves)")
        family = ("" if result.torsional_axial is None
                  else f"; {torsional_axial_summary(result)}")  # motion = "all"
        click.echo(f"{modes} at {sweep.speed_rad_s.size} speeds, "
                   f"{len(result.resonances)} engine-order resonances"
                   f"{', UNSTABLE modes found' if unstable else ''}{family}; wrote "
                   f"{written_summary(out_dir)} in {time.perf_counter() - start:.1f} s")


def torsional_axial_summary(result) -> str:
    """The closing line's part of the torsional/axial family (``motion`` not lateral)."""
    family = result.torsional_axial
    return (f"torsional/axial family: {family.reported.n_modes} curves at "
            f"{family.sweep.speed_rad_s.size} speeds, {len(family.resonances)} resonances, "
            f"{len(family.critical_speeds)} critical speeds"
            + (", UNSTABLE modes found" if family.any_unstable else ""))


@cli.command()
@click.argument("model", type=click.Path(dir_okay=False, path_type=str))
@click.option("--cache-dir", type=click.Path(file_okay=False), default=None,
              help="Folder of the FE disk cache (as for analyze).")
def check(model: str, cache_dir: str | None) -> None:
    """Parse and validate the MODEL file and print what it describes, without solving.

    Stations, masses, coordinates, disks, bearings, the sweeps asked for and a rough run
    time of the Campbell sweep; a bad key is the same one-line error analyze gives
    (docs/model_file.md).
    """
    from ..analysis import model_summary_lines
    from ..inputs import load_model

    spec = load_model(model, cache_dir=cache_dir)
    for line in model_summary_lines(spec):
        click.echo(line)
    click.echo("ok: the model file is valid")


TEMPLATES = {"single": "model_single.toml", "rotor": "model_rotor.toml",
             "study": "study.toml"}
"""``bladeshaft init`` kinds and their templates (``bladeshaft/templates``)."""


@cli.command()
@click.argument("kind", type=click.Choice(sorted(TEMPLATES)), default="single")
@click.option("--out", "out_file", type=click.Path(dir_okay=False), default=None,
              help="File to write (default model.toml, or study.toml for a study).")
def init(kind: str, out_file: str | None) -> None:
    """Write a commented template of KIND (single, rotor or study).

    single: one bladed disk on a cantilever; rotor: a beam shaft on bearings with disks;
    study: a grid over a model file. An existing file is never replaced.
    """
    from importlib import resources

    target = Path(out_file or ("study.toml" if kind == "study" else "model.toml"))
    text = resources.files("bladeshaft").joinpath("templates", TEMPLATES[kind]).read_text(
        encoding="utf-8")
    try:
        with open(target, "x", encoding="utf-8") as f:  # "x": never over a user's file
            f.write(text)
    except FileExistsError:
        raise click.ClickException(f"{target} exists; choose another --out (nothing was "
                                   "written)") from None
    click.echo(f"wrote {target} ({kind} template); next: bladeshaft "
               + (f"study {target} --out out/study" if kind == "study"
                  else f"check {target}, then bladeshaft analyze {target} --out out"))


@cli.command()
@click.argument("study_file", metavar="STUDY", type=click.Path(dir_okay=False, path_type=str))
@click.option("--out", "out_dir", required=True, type=click.Path(file_okay=False),
              help="Output folder for study.nc, cases.csv and the per-case results (a "
                   "rerun into it skips the finished cases).")
@click.option("--scheduler", default=None, metavar="ADDRESS",
              help="Address of a running Dask scheduler (default: a LocalCluster here).")
@click.option("--workers", "n_workers", type=click.IntRange(min=1), default=None,
              help="Workers of the LocalCluster (default: one per core).")
@click.option("--quiet", is_flag=True, help="No progress messages.")
@click.option("--cache-dir", type=click.Path(file_okay=False), default=None,
              help="Folder of the FE disk cache (as for analyze).")
def study(study_file: str, out_dir: str, scheduler: str | None, n_workers: int | None,
          quiet: bool, cache_dir: str | None) -> None:
    """Run every case of the STUDY file (TOML) on Dask; gather them into study.nc."""
    global _LEFT_BEHIND
    from ..study import run_study

    # a study stores each finished case as it arrives: an interrupt keeps those
    _LEFT_BEHIND = (f"the finished cases are kept in {out_dir}/cases (a rerun of the same "
                    "study resumes from them); study.nc and cases.csv are as before")
    rows = run_study(study_file, out_dir, scheduler=scheduler, n_workers=n_workers,
                     cache_dir=cache_dir, log=None if quiet else _stderr)
    failed = [r for r in rows if r["status"] != "ok"]
    if not quiet:
        click.echo("case  status  nearest margin [%]  mode  order  speed [rad/s]  "
                   "critical speeds [rad/s]  keys")
        for r in rows:
            keys = " ".join(f"{k}={r[k]}" for k in r if "." in k)
            # a failed case's cells are blank (cases.csv writes them empty)
            criticals = " ".join(f"{float(v):.1f}" for v in r["critical_speeds_rad_s"].split())
            click.echo(f"{r['case']:4d}  {r['status']:6s}  {r['nearest_margin_percent']:>18s}"
                       f"  {str(r['nearest_margin_mode']):>4s}"
                       f"  {str(r['nearest_margin_order']):>5s}"
                       f"  {r['nearest_margin_speed_rad_s']:>13s}  {criticals:23s}  {keys}")
        click.echo(f"{len(rows) - len(failed)} of {len(rows)} cases ok; wrote "
                   f"{out_dir}/study.nc and {out_dir}/cases.csv")
    if failed:
        raise click.exceptions.Exit(1)


# import name -> (the package, what to pip install) where the two differ from the name:
# packages named otherwise, and those that come with one of bladeshaft's extras
_INSTALL = {"skfem": ("scikit-fem", "scikit-fem"),
            "ansys": ("ansys-mapdl-reader", "'bladeshaft[ansys]'"),
            "dask": ("dask[distributed]", "'bladeshaft[study]'"),
            "distributed": ("dask[distributed]", "'bladeshaft[study]'")}


def missing_package(exc: ModuleNotFoundError) -> str | None:
    """The one-line message for a package that is not installed, or None for our own module.

    A module of bladeshaft itself that cannot be imported is a broken install or a bug, not
    a missing dependency: it is not explained away here.
    """
    name = (exc.name or "").split(".")[0]
    if not name or name == "bladeshaft":
        return None
    package, install = _INSTALL.get(name, (name, name))
    return (f"error: bladeshaft needs the package {package} (module {name!r}), which is not "
            f"installed: pip install {install}")


class Terminated(BaseException):
    """SIGTERM, raised in the main thread so that every ``with`` block cleans up."""


def _terminate(signum, frame):
    raise Terminated


def _on_sigterm():
    """Make SIGTERM unwind like Ctrl-C; the previous handler, or None if left alone.

    Only in the main thread and only if nobody else handles SIGTERM (an application that
    embeds :func:`main` keeps its own handler).
    """
    if threading.current_thread() is not threading.main_thread():
        return None
    if signal.getsignal(signal.SIGTERM) is not signal.SIG_DFL:
        return None
    return signal.signal(signal.SIGTERM, _terminate)


def _show_warning(message, category, filename, lineno, file=None, line=None):
    _stderr(f"warning: {message}")


_ARGV: str | None = None

_NOTHING_WRITTEN = "nothing was written (previous results are unchanged)"
_LEFT_BEHIND = _NOTHING_WRITTEN  # what an interrupt or SIGTERM leaves, said when it stops


def main(argv: list[str] | None = None) -> int:
    """Entry point; returns the exit status.

    0 success, 1 bad input or a failure (one line on stderr; for a study, any failed
    case; a package that is not installed), 2 a usage error, 3 an unverified result (a
    solve beyond its error bound: written with status ``"unverified"``, the failing
    speeds and modes named), 130 interrupted (Ctrl-C), 143 terminated (SIGTERM).
    """
    global _ARGV, _LEFT_BEHIND
    previous = warnings.showwarning
    warnings.showwarning = _show_warning
    sigterm = _on_sigterm()
    _ARGV = None if argv is None else " ".join(["bladeshaft", *argv])
    try:
        status = cli.main(args=argv, prog_name="bladeshaft", standalone_mode=False)
        if isinstance(status, int) and status:  # a command's Exit (a study with failures)
            return status
    except click.exceptions.ClickException as exc:
        exc.show()
        return exc.exit_code
    except (KeyboardInterrupt, click.exceptions.Abort):
        _stderr(f"interrupted: {_LEFT_BEHIND}")
        return 130
    except Terminated:
        _stderr(f"terminated: {_LEFT_BEHIND}")
        return 143
    except ModuleNotFoundError as exc:
        message = missing_package(exc)
        if message is None:
            raise
        _stderr(message)
        return 1
    except BladeshaftError as exc:
        _stderr(f"error: {exc}")
        return 1
    except OSError as exc:  # the file system refused something the checks could not foresee
        where = f" ({exc.filename})" if exc.filename else ""
        _stderr(f"error: {exc.strerror or exc}{where}")
        return 1
    except MemoryError:
        _stderr("error: out of memory (a smaller model, fewer speeds or fewer disk pairs)")
        return 1
    finally:
        warnings.showwarning = previous
        if sigterm is not None:
            signal.signal(signal.SIGTERM, sigterm)
        _ARGV = None
        _LEFT_BEHIND = _NOTHING_WRITTEN
    return 0

