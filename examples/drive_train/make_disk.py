"""Write ``examples/drive_train/disk.npz``: the E3-like lumped fan with its ND = 0 set.

The 24-blade lumped two-layer truss of ``bladeshaft.truss.fan_truss`` (a surrogate loosely
sized after the E3 first-stage fan, not manufacturer data; the same fan as
``examples/lumped_fan``): its 4 lowest hub-clamped ND = 1 pairs (the lateral family) with
their geometric stiffness, and its 6 lowest hub-clamped ND = 0 modes (single modes: the
umbrella / in-plane families that couple to the shaft's axial motion and twist) with
theirs, as the ``nd0_*`` arrays of the ``disk.npz`` schema
(``bladeshaft.inputs.disk_npz.nd0_arrays``). Deterministic: the same file every run.

Regenerate with ``python examples/drive_train/make_disk.py`` (about 2 s).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from bladeshaft import truss as lumped
from bladeshaft.inputs import save_disk_npz
from bladeshaft.inputs.disk_npz import nd0_arrays

DEFAULT_OUTPUT = Path(__file__).resolve().parent / "disk.npz"
ND1_PAIRS = 4
"""ND = 1 pairs kept: the lateral family up to about 450 Hz."""
ND0_MODES = 6
"""ND = 0 modes kept: up to about 975 Hz, far above the 100 Hz line and the 2x line."""


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", type=Path, default=DEFAULT_OUTPUT)
    args = parser.parse_args(argv)
    fan = lumped.fan_truss()
    data = lumped.hub_fixed_modes(fan, ND1_PAIRS, geometric_stiffness=True)
    nd0 = lumped.hub_fixed_nd0_modes(fan, ND0_MODES, geometric_stiffness=True)
    # regenerating the shipped example is this script's purpose: replace it
    save_disk_npz(args.output, {**data, **nd0_arrays(nd0)}, overwrite=True)
    print("ND = 1 pairs [Hz]: " + ", ".join(f"{f:.2f}" for f in data["frequency_hz"]))
    print("ND = 0 modes [Hz]: " + ", ".join(f"{f:.2f}" for f in nd0.frequencies_hz))
    print(f"wrote {args.output} ({args.output.stat().st_size / 1e6:.2f} MB)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
