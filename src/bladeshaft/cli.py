"""Command line: ``bladeshaft analyze MODEL.toml --out DIR``.

One error boundary: every failure bladeshaft expects (:class:`~bladeshaft.errors.
BladeshaftError`, an existing output) ends in a one-line message and exit status 1, never a
traceback; warnings are shown as one-line ``warning:`` messages.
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
              help="Folder of the FE disk cache (default: .bladeshaft_cache beside MODEL).")
def analyze(model: str, out_dir: str, overwrite: bool, no_plots: bool, quiet: bool,
            cache_dir: str | None) -> None:
    """Campbell diagram, whirl, stability and resonances of the MODEL file (TOML)."""
    from .analysis import analyze as run

    result = run(model, out_dir, overwrite=overwrite, plots=not no_plots,
                 log=None if quiet else _stderr, cache_dir=cache_dir)
    if not quiet:
        sweep = result.campbell
        unstable = bool(sweep.unstable.any())
        click.echo(f"{sweep.n_modes} modes at {sweep.speed_rad_s.size} speeds, "
                   f"{len(result.resonances)} engine-order resonances"
                   f"{', UNSTABLE modes found' if unstable else ''}; wrote {out_dir}/results.json")


def _show_warning(message, category, filename, lineno, file=None, line=None):
    _stderr(f"warning: {message}")


def main(argv: list[str] | None = None) -> int:
    """Entry point; returns the exit status (0 success, 1 bad input or failure, 2 usage)."""
    previous = warnings.showwarning
    warnings.showwarning = _show_warning
    try:
        cli.main(args=argv, prog_name="bladeshaft", standalone_mode=False)
    except click.exceptions.ClickException as exc:
        exc.show()
        return exc.exit_code
    except click.exceptions.Abort:
        return 1
    except (BladeshaftError, FileExistsError) as exc:
        _stderr(f"error: {exc}")
        return 1
    finally:
        warnings.showwarning = previous
    return 0


if __name__ == "__main__":
    sys.exit(main())
