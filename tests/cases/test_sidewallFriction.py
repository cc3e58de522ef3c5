"""The side walls' friction of a narrow channel (constant/sidewallProperties,
Jop, Forterre & Pouliquen 2005): a layer H = 0.02 m deep (20 particles) set sliding at U0 =
0.5 m/s along a level, frictionless floor (a coulomb wall of mu_w = 0)
between side walls W = 0.045 m apart of friction mu_w = tan(24.8 deg) is held
back by 2 mu_w p/(rho W) per unit mass, p = rho g (H - z); its mean,
mu_w g H/W, decelerates the whole layer (the shear it needs inside, at most
mu_w H/(2W) p, is far below mu_s p: the layer slides as a block), so it stops
after U0^2/(2 a) in U0/a: within 1 % under both time schemes, and never moves
back. Without the side walls (sidewallFriction none) the same layer keeps
its speed. The block holds while the friction acts on a layer of
hydrostatic pressure: over the first quarter of the slide the mean speed
falls at mu_w g H/W within 1 %. Later the layer, sliding over the floor's
lattice of particles, starts to bounce (its mean pressure swings by 10 %) and
to shear (the top row, at the pressure of half a spacing, is held by neither
the walls nor its own yield stress), so the stop is checked to 5 % in
distance and 10 % in time.

Walls rougher than the material, bounded by its friction
(limitByMaterialFriction yes): with mu_w = tan(24.8 deg) above mu_s =
tan(20.9 deg) the block, which does not shear (I = 0), is held by mu_s p,
so its mean speed falls at mu_s g H/W within 1 % over the first quarter of
the slide, it stops after U0^2/(2 a) within 5 %, and it never moves back.

The same friction from real side walls: in 3D the walls are boundary
particles, coulomb walls of mu_w = tan(24.8 deg) W = 0.044 m apart (11
particles across at 4 mm), and a layer H = 0.04 m deep (10 rows) slides at U0
over a frictionless floor (a coulomb wall of mu_w = 0), periodic along x. The
walls push by the layer's pressure, whose mean is rho g H/2, so they hold it
back by mu_w g H/W as the 2D model does: the mean speed falls at that rate
within 2 % over the first quarter of the slide, the layer stops after
U0^2/(2 a) within 5 % and never moves back. The floor, frictionless, must not
tilt the normal that the side walls' push is taken along at the corners (it
took 6.6 % off the friction when it did).

Two rough coulomb walls meeting at a corner: the same layer slides at 2 U0
over a coulomb floor of mu_f = mu_w/2 (below mu_s, so the floor's shear
mu_f p at the bottom does not yield the layer, and it slides as a block)
between the same side walls. Each wall group holds by mu_w times its own push
along its own normal, so the layer decelerates at g (mu_f + mu_w H/W) within
2 % over the first quarter of the slide (with one normal for both it fell 7 %
short: at the corner rows the bound was mu |F_1 + F_2|, not mu_1 |F_1| + mu_2
|F_2|), and never moves back. Its last 0.3 m/s are slower (the floor stops
the bottom rows first and the rows above shear over them), so it slides 5 %
beyond v0^2/(2 a): the stop distance is checked on the frictionless floor only."""

import math
import os
import sys
import tempfile
import shutil

from gsphcase import check, fail, fitted_slope, run, set_entry, times

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from test_chuteExact import DEPTH, chute, mean_speed, mean_x_displacement  # noqa: E402

G, H, W, U0 = 9.81, 0.02, 0.045, 0.5
MU = math.tan(math.radians(24.8))
MU_S = math.tan(math.radians(20.9))  # the chute's (the collapse tutorials') mu_s


def channel(top, name, scheme, model, mu=MU, extra=""):
    """The level layer sliding over a frictionless floor, between side walls (model) or none,
    held back by mu g H/W (extra: more entries of the coulomb model's block)."""
    deceleration = mu * G * H / W
    stop = U0 / deceleration
    case = chute(top, name, 0.0, 20, "%.4f" % (1.5 * stop), "timeScheme", scheme)
    set_entry(case, "system/controlDict", "writeInterval", "%.6g" % (stop / 50))
    with open(os.path.join(case, "constant", "boundaryProperties"), "a") as f:
        f.write("boundaries { floor { group 1; motion fixed; wall coulomb; muW 0; } }\n")
    with open(os.path.join(case, "constant", "sidewallProperties"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; object sidewallProperties; }\n"
                "sidewallFriction %s;\ncoulombCoeffs { width %g; thetaW 24.8; %s}\n" % (model, W, extra))
    gen = os.path.join(case, "system", "particleGenDict")
    text = open(gen).read()
    moving = text.replace("max (0.02 0.02); }", "max (0.02 0.02); velocity (%g 0); }" % U0)
    if moving == text:
        fail("the layer could not be set moving")
    open(gen, "w").write(moving)
    run("particleGen", case)
    log = run("granularSPHFoam", case)
    return case, log, deceleration, stop


def slide(case, what, deceleration, stop, box, speed=U0):
    """The slide of a run set moving at speed, measured and printed: the fitted deceleration over
    its first quarter, the first write at rest, the mean distance slid (periodic box length box),
    the distance speed^2/(2 a) it should slide, and the mean speeds written after it stopped."""
    speeds = [(float(n), mean_speed(case, n)) for n in times(case)]
    slope = fitted_slope([(t, u) for t, u in speeds if t <= 0.25 * stop])
    stopped = next((t for t, u in speeds if u <= 1e-3 * speed), None)
    check(stopped is not None, "%s: at rest (mean speed below 0.1 %% of v0) by the end, %.4f s" % (what, speeds[-1][0]))
    moved = mean_x_displacement(case, box)[-1][1]
    distance = speed * speed / (2 * deceleration)
    print("%s: deceleration %.4f m/s^2 (expected %.4f), stopped by %.4f s (%.4f), slid %.5f m (%.5f)"
          % (what, -slope, deceleration, stopped, stop, moved, distance))
    return slope, stopped, moved, distance, [u for t, u in speeds if t > stopped]


def real_walls(top, name, floor_mu, speed):
    """The layer in 3D, set sliding at speed between coulomb side walls of boundary particles
    on a coulomb floor of friction floor_mu; its stop distance is checked on a frictionless
    floor only (a rough floor stops the bottom rows first, and the last of the slide is slower)."""
    dx, depth, width = 0.004, 0.04, 0.044
    length = 6 * dx
    deceleration = G * (floor_mu + MU * depth / width)
    stop = speed / deceleration
    case = chute(top, name, 0.0, 5, "%.4f" % (1.5 * stop))
    set_entry(case, "system/controlDict", "dimension", "3")
    set_entry(case, "system/controlDict", "writeInterval", "%.6g" % (stop / 50))
    set_entry(case, "constant/physicalProperties", "g", "(0 0 %g)" % -G)
    with open(os.path.join(case, "system", "particleGenDict"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; object particleGenDict; }\n"
                "spacing %g;\nlattice square;\nwallLayers 3;\n"
                "tank { min (0 0 0); max (%g %g %g); }\nwalls (bottom back front);\n"
                "wallGroups { back 3; front 3; }\n"
                "blocks { layer { min (0 0 0); max (%g %g %g); velocity (%g 0 0); } }\n"
                % (dx, length, width, 1.5 * depth, length, width, depth, speed))
    with open(os.path.join(case, "constant", "boundaryProperties"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; object boundaryProperties; }\n"
                "periodic { x (0 %g); }\n"
                "boundaries { floor { group 1; motion fixed; wall coulomb; muW %g; }\n"
                "             sideWalls { group 3; motion fixed; wall coulomb; thetaW 24.8; } }\n" % (length, floor_mu))
    run("particleGen", case)
    run("granularSPHFoam", case)
    slope, stopped, moved, distance, after = slide(case, name, deceleration, stop, length, speed)
    check(abs(-slope - deceleration) < 0.02 * deceleration,
          "%s: decelerate at g (mu_floor + mu_w H/W) within 2 %% over the first quarter of the slide" % name)
    if floor_mu == 0:
        check(abs(moved - distance) < 0.05 * distance, "%s: the layer stops after v0^2/(2 a) within 5 %%" % name)
    check(all(abs(u) < 0.01 * speed for u in after),
          "%s: the layer stays stopped, never moving back (|mean speed| below 1 %% of v0: %.2g)"
          % (name, max(abs(u) for u in after)))


def main():
    top = tempfile.mkdtemp(prefix="gsph_sidewalls_")
    for scheme in ("verlet", "predictorCorrector"):
        case, log, deceleration, stop = channel(top, "channel_" + scheme, scheme, "coulomb")
        check("side walls coulomb 0.045 m apart" in log, "%s: the log names the side walls" % scheme)
        slope, stopped, moved, distance, after = slide(case, scheme, deceleration, stop, DEPTH)
        check(abs(-slope - deceleration) < 0.01 * deceleration,
              "%s: decelerates at mu_w g H/W within 1 %% over the first quarter of the slide" % scheme)
        check(abs(moved - distance) < 0.05 * distance, "%s: stops after U0^2/(2 a) within 5 %%" % scheme)
        check(abs(stopped - stop) < 0.1 * stop, "%s: at rest at U0/a = %.4f s within 10 %% (%.4f s)"
              % (scheme, stop, stopped))
        check(all(abs(u) < 0.01 * U0 for u in after),
              "%s: stays stopped, never moving back (|mean speed| below 1 %% of U0: %.2g)"
              % (scheme, max(abs(u) for u in after)))
    # Walls rougher than the material (mu_w above mu_s), bounded by its mu(I):
    # the block does not shear, so I = 0 and they hold it by mu_s g H/W.
    case, log, deceleration, stop = channel(top, "limitedByMaterial", "verlet", "coulomb", MU_S,
                                            "limitByMaterialFriction yes; ")
    check("bounded by the material's mu(I)" in log, "limitedByMaterial: the log says the walls are bounded")
    slope, stopped, moved, distance, after = slide(case, "limitedByMaterial", deceleration, stop, DEPTH)
    check(abs(-slope - deceleration) < 0.01 * deceleration,
          "limitedByMaterial: decelerates at mu_s g H/W within 1 % over the first quarter of the slide")
    check(abs(moved - distance) < 0.05 * distance, "limitedByMaterial: stops after U0^2/(2 a) within 5 %")
    check(all(abs(u) < 0.01 * U0 for u in after),
          "limitedByMaterial: stays stopped, never moving back (|mean speed| below 1 %% of U0: %.2g)"
          % max(abs(u) for u in after))
    case, log, _, stop = channel(top, "planeStrain", "verlet", "none")
    check("side walls" not in log, "none: plane strain, no side walls in the log")
    last = mean_speed(case, times(case)[-1])
    check(abs(last - U0) < 1e-3 * U0, "none: the layer keeps its speed %.5f m/s (U0 %.2f)" % (last, U0))
    real_walls(top, "realWalls3D", 0.0, U0)
    real_walls(top, "roughFloor3D", MU / 2, 2 * U0)
    shutil.rmtree(top, ignore_errors=True)


if __name__ == "__main__":
    main()
