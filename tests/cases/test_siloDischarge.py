#!/usr/bin/env python3
"""The silo: the siloDischarge tutorial (a flat-bottomed 2D silo W = 0.2 m
wide, filled 1.5 W deep, an orifice D in its floor opened at 0.05 s, the grains
taken out by an outlet 0.04 m below the floor) at 4 mm, started from rest.

The orifice: particleGen's opening leaves a plug of D/dx sites across and
the floor's three layers deep, and no floor particle in the hole. The silo
as its half x > W/2 against a symmetry plane through the orifice's middle
(its floor ends D/2 from the plane: an opening, which the start check of a
symmetry plane's walls accepts) runs.

Conservation: at every written time (all kept) the material left in the
silo and the mass through the outlet (uniform/time's outletMass) add up to
the mass particleGen made, to round-off, and the outlets' history records
the last removal (it ends at the last time's outletMass).

A resumed run: stopped at 0.3 s and resumed, it writes the same final time
directory bit for bit as the run made in one go (the outlets' mass and count
are carried in uniform/time), and its own history file (postProcessing/
outlets/0.3) takes over from 0.3 s.

Beverloo's law in 2D (dischargeRate.py, Q = C rho_b sqrt(g) D^(3/2)), for
D = 0.032, 0.04 and 0.048 m (8, 10 and 12 spacings):
- the rate does not depend on the fill: over 10-30 % and 30-50 % of the fill
  gone (fill heights 1.35-1.05 W and 1.05-0.75 W) the rates agree within 5 %
  (Staron, Lagree & Popinet 2012, continuum mu(I): within 4 % from 1.5 to
  4.5 W; a liquid, Q ~ sqrt(H), loses 13.5 % between them: Torricelli);
- Q grows as D^(3/2): the least-squares exponent over the three is within
  0.15 of 1.5 (the continuum studies' free fits: 1.47, Dunatunga & Kamrin
  2015);
- C lies within the published 2D values: from 1.22 (discrete, contact
  dynamics, Staron et al. 2014) to 1.55 (continuum mu(I), the same study;
  1.40 in Staron et al. 2012 and 1.42 in Dunatunga & Kamrin 2015, all with
  the bulk density).

The clepsydra: the same silo filled with water (siloRun's water: inviscid
but for the artificial viscosity, c0 = 30 m/s) drains at Torricelli's
Q = k sqrt(H): the ratio of the two halves' rates is within 5 % of
(sqrt(H_30) + sqrt(H_50))/(sqrt(H_10) + sqrt(H_30)) = 0.865, so the same
measurement tells a head-driven flow from the silo's."""

import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gsphcase import (case_folder, check, copy_case, fail, fitted_slope, gsphDictionary, material,  # noqa: E402
                      read_time, replace_texts, run, same_time_directory, script, set_entry, times)

SPACING = 0.004


def tutorial_script(tutorial, name, *args):
    """Run one of the (copied) tutorial's scripts; return its output (a failure fails the test)."""
    code, out = script(os.path.join(tutorial, name), *args)
    if code != 0:
        fail("%s %s: %s" % (name, " ".join(str(a) for a in args), out))
    return out


def silo(tutorial, top, orifice, end=None):
    """A silo run at 4 mm with the given orifice set up by siloRun (its end time, or end)."""
    case = os.path.join(top, "D%g" % orifice)
    tutorial_script(tutorial, "siloRun", case, orifice, SPACING)
    # Every written time kept, for the conservation check.
    set_entry(case, "system/controlDict", "purgeWrite", "0")
    if end is not None:
        set_entry(case, "system/controlDict", "endTime", "%g" % end)
    run("particleGen", case)
    return case


def half_silo(tutorial, top):
    """The silo (D = 0.04 m) as its half x > W/2 against a symmetry plane at x = W/2, run to 0.01 s."""
    case = os.path.join(top, "half")
    tutorial_script(tutorial, "siloRun", case, 0.04, SPACING)
    replace_texts(case, "system/particleGenDict",
                  (("tank        { min (0 0);", "tank        { min (0.1 0);"),
                   ("walls       (left right bottom);", "walls       (right bottom);"),
                   ("min         (0.08 -0.1);", "min         (0.1 -0.1);"),
                   ("fill { min (0 0);", "fill { min (0.1 0);")))
    with open(os.path.join(case, "constant", "boundaryProperties"), "a") as f:
        f.write("\nsymmetryPlane { x 0.1; }\n")
    set_entry(case, "system/controlDict", "endTime", "0.01")
    run("particleGen", case)
    out = run("granularSPHFoam", case)
    check("End" in out and "0.01" in times(case),
          "the half silo, its orifice open at the symmetry plane, is accepted and runs")


def outlet_mass(case, name):
    """The outletMass of a written time (0 where it has none)."""
    value = gsphDictionary.entry(os.path.join(case, name, "uniform", "time"), "outletMass", required=False)
    return float(value) if value is not None else 0.0


def check_conservation(case):
    """The material left plus the outlet's mass is the initial mass at every written time."""
    initial = gsphDictionary.number(os.path.join(case, "constant", "particleProperties"), "materialMass")
    worst = 0.0
    for name in times(case):
        fields = read_time(case, name)
        left = sum(material(fields, "mass"))
        worst = max(worst, abs(left + outlet_mass(case, name) - initial) / initial)
    check(worst < 1e-9, "the material left and the mass through the outlet add up to the initial mass "
          "at every written time (worst %.2e)" % worst)
    last = times(case)[-1]
    with open(os.path.join(case, "postProcessing", "outlets", "0", "outlets.dat")) as f:
        history = [line.split() for line in f if not line.startswith("#")]
    check(abs(float(history[-1][1]) - outlet_mass(case, last)) <= 1e-9 * initial,
          "the outlets' history records the last removal: it ends at the last time's outletMass "
          "(%s against %.6g)" % (history[-1][1], outlet_mass(case, last)))


def main():
    with case_folder("verification/siloDischarge", "silo") as tutorial:
        top = os.path.dirname(tutorial)

        # Restart: 0.3 s and resumed to 0.6 s against 0.6 s in one go.
        whole = silo(tutorial, os.path.join(top, "whole"), 0.04, end=0.6)

        # The orifice particleGen cut: a plug of 10 sites across and the floor's
        # three layers deep, below the floor, and no floor particle left in it.
        initial = read_time(whole, "0")
        plug = [x for x, g, kind in zip(initial["position"], initial["group"], initial["type"])
                if kind == 1 and g == 2]
        floor_in_hole = [x for x, g, kind in zip(initial["position"], initial["group"], initial["type"])
                         if kind == 1 and g == 1 and abs(x[0] - 0.1) < 0.02 and x[1] < 0]
        check(len(plug) == 30 and all(x[1] < 0 and abs(x[0] - 0.1) < 0.02 for x in plug),
              "the plug fills the orifice: 30 sites (10 across, 3 layers) below the floor (%d)" % len(plug))
        check(not floor_in_hole, "no floor particle is left in the orifice (%d)" % len(floor_in_hole))
        half_silo(tutorial, top)
        resumed = copy_case(whole, top, "resumed")
        run("granularSPHFoam", whole)
        set_entry(resumed, "system/controlDict", "endTime", "0.3")
        run("granularSPHFoam", resumed)
        set_entry(resumed, "system/controlDict", "endTime", "0.6")
        out = run("granularSPHFoam", resumed)
        check("Starting from time 0.3" in out, "the resumed run started from 0.3")
        check(outlet_mass(whole, "0.6") > 0, "material has left through the outlet by 0.6 s")
        same_time_directory(os.path.join(whole, "0.6"), os.path.join(resumed, "0.6"),
                            "the silo resumed at 0.3 s against the run in one go")
        check(os.path.isfile(os.path.join(resumed, "postProcessing", "outlets", "0.3", "outlets.dat")),
              "the resumed run wrote its own outlets' history (postProcessing/outlets/0.3)")
        check(tutorial_script(tutorial, "dischargeRate.py", "history", whole)
              == tutorial_script(tutorial, "dischargeRate.py", "history", resumed),
              "the resumed run's merged outlets' history is the one-go run's")

        # Beverloo's law over three orifices.
        rows = []
        for orifice in (0.032, 0.04, 0.048):
            case = silo(tutorial, top, orifice)
            run("granularSPHFoam", case)
            check_conservation(case)
            row = tutorial_script(tutorial, "dischargeRate.py", "rate", case, orifice).split()
            first, second, q, c = (float(row[k]) for k in (1, 2, 4, 5))
            print("D = %g m: Q = %.4g kg/m/s (10-30 %%: %.4g, 30-50 %%: %.4g), C = %.4f"
                  % (orifice, q, first, second, c))
            check(abs(second / first - 1) < 0.05,
                  "D = %g: the rate keeps within 5 %% as the fill falls (ratio %.4f)" % (orifice, second / first))
            check(1.22 <= c <= 1.55, "D = %g: C = %.4f within the published 2D values 1.22-1.55" % (orifice, c))
            rows.append((orifice, q))
        exponent = fitted_slope([(math.log(d), math.log(q)) for d, q in rows])
        check(abs(exponent - 1.5) < 0.15, "Q grows as D^%.3f, within 0.15 of Beverloo's 3/2" % exponent)

        # The clepsydra: the same silo of water loses its rate as Torricelli says.
        water = os.path.join(top, "water")
        tutorial_script(tutorial, "siloRun", water, 0.04, SPACING, "water")
        run("particleGen", water)
        run("granularSPHFoam", water)
        check_conservation(water)
        row = tutorial_script(tutorial, "dischargeRate.py", "rate", water, 0.04).split()
        ratio, torricelli = float(row[3]), float(row[6])
        print("water: the second half's rate %.4f of the first's (Torricelli %.4f)" % (ratio, torricelli))
        check(abs(ratio / torricelli - 1) < 0.05,
              "water: the rate falls with the head as Torricelli's (ratio %.4f against %.4f, within 5 %%)"
              % (ratio, torricelli))
    print("siloDischarge: all checks passed")


if __name__ == "__main__":
    main()
