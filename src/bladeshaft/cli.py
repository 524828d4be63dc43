"""Command line: ``bladeshaft analyze MODEL.toml --out DIR``.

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
        sweep = result.reported
        unstable = bool(result.campbell.unstable.any())  # beyond the reported modes too
        click.echo(f"{sweep.n_modes} modes at {sweep.speed_rad_s.size} speeds, "
                   f"{len(result.resonances)} engine-order resonances"
                   f"{', UNSTABLE modes found' if unstable else ''}; wrote {out_dir}/results.json")


def _show_warning(message, category, filename, lineno, file=None, line=None):
    _stderr(f"warning: {message}")


_ARGV: str | None = None


def main(argv: list[str] | None = None) -> int:
    """Entry point; returns the exit status.

    0 success, 1 bad input or a failure (one line on stderr), 2 a usage error, 130
    interrupted (Ctrl-C).
    """
    global _ARGV
    previous = warnings.showwarning
    warnings.showwarning = _show_warning
    _ARGV = None if argv is None else " ".join(["bladeshaft", *argv])
    try:
        cli.main(args=argv, prog_name="bladeshaft", standalone_mode=False)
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
