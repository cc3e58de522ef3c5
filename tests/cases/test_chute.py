"""The Bagnold chute started from rest (verification.md, the chute from rest):
the tutorial's layer, 20 particles across the 0.02 m depth, on the slope of
the reported failure (26.5 deg, between arctan(mu_s) = 20.9 and arctan(mu_2)
= 32.76 deg), held at rest at t = 0 and run 10 s on the tutorial's scheme.
On the way it must follow the depth-resolved 1D mu(I) layer (layerFlow.py:
the same equations without the particles) within 3 % at 1 and 2 s; it must
never lift off its base (the lowest row within 0.1 spacing of half a spacing
above the wall), never slip on it (the speed at the wall surface, extrapolated
from the two lowest rows, below 2 % of the surface speed) and never run past
the analytical surface speed by 10 % (with the study's dynamic walls the
layer left its base at 4.5 s and reached 2.9 times it by 6 s); its profile,
averaged over 4-10 s, must be the Bagnold profile within 3 % (GDR MiDi 2004;
Jop, Forterre & Pouliquen 2006), its depth-averaged speed 3/5 of its surface
speed within 3 % (Bagnold's u ~ h^(3/2) - (h - z)^(3/2) averaged over the
depth), with mass conserved exactly.
The same layer under the viscosity cap (etaMax 5 Pa s, predictor-corrector),
run 6 s and averaged over 4-6 s, must pass the same checks against the 1D
layer with the same cap (which leads the uncapped one by 6 % at 1 s): with
all of the capped viscosity in the compact operator it broke its rows at
3.5 s and ran past the analytical surface speed by 16 % at 4 s."""

import math
import os
import sys
import tempfile
import shutil

from gsphcase import TUTORIALS, check, fail, material, read_time, run, set_entry, times

CHUTE = os.path.join(TUTORIALS, "verification", "bagnoldChute")
sys.path.insert(0, CHUTE)
import bagnoldProfile  # noqa: E402
import layerFlow  # noqa: E402

SLOPE, ACROSS = 26.5, 20


def chute(top, name, end, average_from, settings="", eta_max=math.inf):
    """Run the layer from rest to end (chuteRun settings added) and check it, on the way
    against the 1D layer with the viscosity capped at eta_max."""
    print("== %s" % name)
    theta = math.radians(SLOPE)
    case = os.path.join(top, name)
    if os.system("%s %s %s %g %d endTime %g %s" % (sys.executable, os.path.join(CHUTE, "chuteRun"),
                                                    case, SLOPE, ACROSS, end, settings)) != 0:
        fail("chuteRun failed")
    set_entry(case, "system/controlDict", "writeInterval", "0.25")
    run("particleGen", case)
    log = run("granularSPHFoam", case)
    check(log.rstrip().endswith("End"), "the run ends with End")
    rows = bagnoldProfile.history(case, theta)
    exact = bagnoldProfile.profile(theta, 0.02)(0.02)
    reference = {round(t, 6): us for t, us, _ in layerFlow.history(theta, 0.02, 2.0, dt=1e-3, every=1.0,
                                                                      eta_max=eta_max)}
    for row in rows:
        print("t = %5.2f s: surface %.4f m/s (%.3f of the analytical %.4f), L2 %.4f, slip %+.4f, gap %+.3f"
              % (row["time"], row["surface"], row["surface"] / exact, exact, row["error"], row["slip"],
                 row["gap"]))
    for t in (1.0, 2.0):
        row = min(rows, key=lambda r: abs(r["time"] - t))
        check(abs(row["surface"] - reference[t]) < 0.03 * reference[t],
              "at %g s the surface speed %.4f is the 1D layer's %.4f within 3 %%" % (t, row["surface"], reference[t]))
    worst_gap = max(abs(r["gap"]) for r in rows)
    check(worst_gap < 0.1, "the layer never leaves its base (lowest row off by at most %.3f spacing)" % worst_gap)
    flowing = [r for r in rows if r["time"] >= 1.0]
    worst_slip = max(abs(r["slip"]) for r in flowing)
    check(worst_slip < 0.02, "no slip at the base: at most %.4f of the surface speed" % worst_slip)
    fastest = max(r["surface"] for r in rows)
    check(fastest < 1.1 * exact, "the layer never runs past the analytical surface speed by 10 %% (%.3f of it)"
          % (fastest / exact))
    error = bagnoldProfile.profile_error(case, theta, average_from)
    check(error < 0.03, "the profile averaged over %g-%g s is the Bagnold profile within 3 %% (L2 %.4f)"
          % (average_from, end, error))
    steady = [r for r in rows if r["time"] >= average_from - 1e-9]
    depth_averaged = sum(r["mean"] for r in steady) / len(steady)
    surface = sum(r["surface"] for r in steady) / len(steady)
    check(abs(depth_averaged / surface - 0.6) < 0.03 * 0.6,
          "over %g-%g s the depth-averaged speed is 3/5 of the surface speed within 3 %% (%.4f of it; "
          "the flux %.4f of Bagnold's 3/5 u_s h)" % (average_from, end, depth_averaged / surface,
                                                    depth_averaged / (0.6 * exact)))
    mass0 = sorted(material(read_time(case, "0"), "mass"))
    mass1 = sorted(material(read_time(case, times(case)[-1]), "mass"))
    check(mass0 == mass1, "every material particle keeps its mass (mass conserved exactly)")


def main():
    top = tempfile.mkdtemp(prefix="gsph_chute_")
    chute(top, "tutorial", 10.0, 4.0)
    # chuteRun sets etaMax 5 Pa s for viscosityCap.
    chute(top, "viscosityCap", 6.0, 4.0, "stressTreatment viscosityCap timeScheme predictorCorrector", eta_max=5.0)
    shutil.rmtree(top, ignore_errors=True)


if __name__ == "__main__":
    main()
