"""Write ``axial_torsion.json``: ROSS 3.2's axial and torsional model of the shaft line.

Run in the ROSS venv (not collected by pytest: the name does not start with ``test_``)::

    PYTHONHASHSEED=0 ~/rossvenv/bin/python tests/data/ross/make_axial_torsion.py

The rotor is that of ``make_shaft_line.py`` (``tests/data/shaft_line/model.toml``: six
steel elements of 0.15 m, a cone on element 4, a titanium sleeve as two more elements on
nodes 2 and 3, a ``DiskElement`` of 8 kg, Ip 0.02 kg m^2 at node 6), with a thrust
stiffness and damping at the rear bearing (``kzz = 5e8`` N/m, ``czz = 2e3`` N s/m); ROSS's
bearings have no torsional restraint, so the shaft line is free in twist. Stored: ROSS's
global ``M``, ``K``, ``C`` (frequency 0) restricted to the axial and torsional coordinates
``z, theta`` of each node (``w, theta_z`` in bladeshaft), and ``run_modal``'s eigenvalues
(``Rotor._eigen(speed, sparse=False)``, ``Im > 0``) of the modes whose ``z, theta``
coordinates hold > 99.9 % of the squared displacement, at 0 and 500 rad/s, split into
axial (``z`` share > 99.9 %) and torsional (``theta`` share > 99.9 %), and every eigenvalue
of the six-DOF model with ``Im > 0`` (lateral, axial and torsional together, unfiltered:
the test that the families decouple). Also ``axial_torsion_rotor.toml``, the rotor as
``Rotor.save`` writes it (read by ``bladeshaft.io.read_ross``). The data are ROSS's
output; ROSS 3.2.0's licence is ``LICENSE`` beside this file.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import ross

SPEEDS = [0.0, 500.0]


def build():
    steel = ross.Material(name="steel", rho=7810.0, E=211e9, G_s=81.2e9)
    titanium = ross.Material(name="titanium", rho=4430.0, E=114e9, Poisson=0.34)
    geometry = [(0.04, 0.10, 0.04, 0.10)] * 4 + [(0.04, 0.10, 0.03, 0.07),
                                                 (0.03, 0.07, 0.03, 0.07)]
    shaft = [ross.ShaftElement(L=0.15, idl=idl, odl=odl, idr=idr, odr=odr, material=steel,
                               n=n) for n, (idl, odl, idr, odr) in enumerate(geometry)]
    shaft += [ross.ShaftElement(L=0.15, idl=0.10, odl=0.14, material=titanium, n=n)
              for n in (2, 3)]
    disks = [ross.DiskElement(n=6, m=8.0, Ip=0.02, Id=0.012)]
    bearings = [ross.BearingElement(n=0, kxx=1e8, kyy=1.2e8, cxx=1e3, cyy=1e3, kzz=5e8,
                                    czz=2e3),
                ross.BearingElement(n=4, kxx=1e8, kyy=1e8, cxx=1e3, cyy=1e3)]
    return ross.Rotor(shaft, disks, bearings)


def main() -> None:
    rotor = build()
    n_nodes = len(rotor.nodes_pos)
    axial = np.array([6 * k + 2 for k in range(n_nodes)])
    twist = np.array([6 * k + 5 for k in range(n_nodes)])
    both = np.array([6 * k + j for k in range(n_nodes) for j in (2, 5)])
    sel = np.ix_(both, both)
    modes = {"axial": [], "torsional": []}
    every = []
    for speed in SPEEDS:
        evalues, evectors = rotor._eigen(speed, sparse=False)
        lam = np.sort_complex(evalues[evalues.imag > 1e-6])
        every.append({"real": lam.real.tolist(), "imag": lam.imag.tolist()})
        disp = np.abs(evectors[:rotor.ndof]) ** 2
        total = disp.sum(axis=0)
        for kind, dofs in (("axial", axial), ("torsional", twist)):
            keep = (disp[dofs].sum(axis=0) / total > 0.999) & (evalues.imag > 1e-6)
            lam = np.sort_complex(evalues[keep])
            modes[kind].append({"real": lam.real.tolist(), "imag": lam.imag.tolist()})
    out = {"source": f"ross-rotordynamics {ross.__version__}, ross.Rotor",
           "positions_m": [float(z) for z in rotor.nodes_pos],
           "coordinates": "w_0, theta_z_0, w_1, ... (ROSS z, theta per node)",
           "mass": rotor.M(0)[sel].tolist(), "stiffness": rotor.K(0)[sel].tolist(),
           "damping": rotor.C(0)[sel].tolist(),
           "speeds_rad_s": SPEEDS, "axial_eigenvalues": modes["axial"],
           "torsional_eigenvalues": modes["torsional"], "all_eigenvalues": every}
    path = Path(__file__).with_name("axial_torsion.json")
    path.write_text(json.dumps(out, indent=1) + "\n")
    # the rotor itself, as ROSS saves it: read by bladeshaft's ROSS reader (kzz, czz kept)
    rotor.save(Path(__file__).with_name("axial_torsion_rotor.toml"))
    print(f"wrote {path}: {[len(e['real']) for e in modes['axial']]} axial, "
          f"{[len(e['real']) for e in modes['torsional']]} torsional modes per speed")


if __name__ == "__main__":
    main()
