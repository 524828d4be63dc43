"""Command line: ``bladeshaft analyze MODEL --out DIR`` and ``bladeshaft study STUDY --out DIR``.

One error boundary: every failure bladeshaft expects ends in a one-line message naming the
input and a non-zero exit status, never a traceback: bad input and numerical failures
(:class:`~bladeshaft.errors.BladeshaftError`), an output folder that cannot be written,
other operating-system errors (a full disk, a file that vanished), running out of memory;
Ctrl-C stops cleanly with status 130 and leaves the previous results untouched. Warnings
are shown as one-line ``warning:`` messages.
"""

from __future__ import annotations

import sys
import warnings

import click

from .errors import BladeshaftError


@click.group()
@click.version_option(package_name="bladeshaft")
def cli() -> None:
    """Coupled natural modes of a flexible bladed disk on a flexible shaft."""


def _stderr(message: str) -> None:
    click.echo(message, err=True)


@cli.command()
@click.argument("model", type=click.Path(dir_okay=False, path_type=str))
@click.option("--out", "out_dir", required=True, type=click.Path(file_okay=False),
              help="Output folder for results.json and the figures.")
@click.option("--overwrite", is_flag=True, help="Replace the results in an existing folder.")
@click.option("--no-plots", is_flag=True, help="Write results.json and resonances.csv only.")
@click.option("--quiet", is_flag=True, help="No progress messages.")
@click.option("--cache-dir", type=click.Path(file_okay=False), default=None,
              help="Folder of the FE disk cache (default: $BLADESHAFT_CACHE_DIR, else the "
                   "user cache folder).")
def analyze(model: str, out_dir: str, overwrite: bool, no_plots: bool, quiet: bool,
            cache_dir: str | None) -> None:
    """Campbell diagram, whirl, stability and resonances of the MODEL file (TOML)."""
    from .analysis import analyze as run

    command = _ARGV if _ARGV is not None else " ".join(["bladeshaft", *sys.argv[1:]])
    result = run(model, out_dir, overwrite=overwrite, plots=not no_plots,
                 log=None if quiet else _stderr, cache_dir=cache_dir, command=command)
    if not quiet:
        sweep = result.campbell
        unstable = bool(sweep.unstable.any())
        click.echo(f"{sweep.n_modes} modes at {sweep.speed_rad_s.size} speeds, "
                   f"{len(result.resonances)} engine-order resonances"
                   f"{', UNSTABLE modes found' if unstable else ''}; wrote {out_dir}/results.json")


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
    from .study import run_study

    rows = run_study(study_file, out_dir, scheduler=scheduler, n_workers=n_workers,
                     cache_dir=cache_dir, log=None if quiet else _stderr)
    failed = [r for r in rows if r["status"] != "ok"]
    if not quiet:
        click.echo("case  status  nearest margin [%]  mode  order  speed [rad/s]  keys")
        for r in rows:
            keys = " ".join(f"{k}={r[k]}" for k in r if "." in k)
            click.echo(f"{r['case']:4d}  {r['status']:6s}  {r['nearest_margin_percent']:>18s}"
                       f"  {r['nearest_margin_mode']:4d}  {r['nearest_margin_order']:5d}"
                       f"  {r['nearest_margin_speed_rad_s']:>13s}  {keys}")
        click.echo(f"{len(rows) - len(failed)} of {len(rows)} cases ok; wrote "
                   f"{out_dir}/study.nc and {out_dir}/cases.csv")
    if failed:
        raise click.exceptions.Exit(1)


def _show_warning(message, category, filename, lineno, file=None, line=None):
    _stderr(f"warning: {message}")


_ARGV: str | None = None


def main(argv: list[str] | None = None) -> int:
    """Entry point; returns the exit status.

    0 success, 1 bad input or a failure (one line on stderr; for a study, any failed
    case), 2 a usage error, 130
    interrupted (Ctrl-C).
    """
    global _ARGV
    previous = warnings.showwarning
    warnings.showwarning = _show_warning
    _ARGV = None if argv is None else " ".join(["bladeshaft", *argv])
    try:
        status = cli.main(args=argv, prog_name="bladeshaft", standalone_mode=False)
        if isinstance(status, int) and status:  # a command's Exit (a study with failures)
            return status
    except click.exceptions.ClickException as exc:
        exc.show()
        return exc.exit_code
    except (KeyboardInterrupt, click.exceptions.Abort):
        _stderr("interrupted: nothing was written (previous results are unchanged)")
        return 130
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
        _ARGV = None
    return 0


if __name__ == "__main__":
    sys.exit(main())
