"""The exact answers of a mu(I) layer on a slope that need no profile
(verification.md, the chute from rest), each from rest on the Bagnold chute
tutorial's scheme (Verlet, no-slip walls that present the material's
pressure and stress), 10 particles across the 0.02 m layer:

(a) below arctan(mu_s) = 20.9 deg (18 deg) the layer stays at rest: started
    in the stress of the layer at rest (the hydrostatic pressure that
    particleGen gives and the shear stress rho0 g sin(theta) (h - z) that
    bagnoldProfile.py restState adds), for 10 s the largest speed stays below
    1e-3 sqrt(g h) at every write and the layer creeps by less than 1e-3
    spacing (released with no shear stress instead, the elastic layer rings
    at up to 8e-4 m/s: its elastic waves are undamped);
(b) above arctan(mu_2) = 32.76 deg (35 deg) no steady state exists: the
    depth-averaged speed grows at the rate of the depth-resolved 1D mu(I)
    layer (layerFlow.py, the same equations without the particles) within
    5 % over 0.2-0.8 s, and between the bounds g (sin - mu_2 cos) and
    g (sin - mu_s cos) (mu(I) tends to mu_2 only as I grows without bound:
    the limit g (sin - mu_2 cos) = 0.456 m/s^2 is reached only at I of
    order 10, so the 1D layer is the reference for the rate itself);
(c) on the horizontal, a layer set moving at U0 = 0.5 m/s over a coulomb
    wall of mu_w below mu_s slides as a block and stops after
    U0^2/(2 mu_w g) in U0/(mu_w g), decelerating at mu_w g: within 1 % for
    mu_w = 0.2 and 0.3, under both time schemes, and never moves back."""

import math
import os
import sys

from gsphcase import TUTORIALS, check, fail, fitted_slope, material, read_time, run, set_entry, times

CHUTE = os.path.join(TUTORIALS, "verification", "bagnoldChute")
sys.path.insert(0, CHUTE)
import bagnoldProfile  # noqa: E402
import layerFlow  # noqa: E402

G, DEPTH = 9.81, 0.02


def chute(top, name, slope, across, end, *settings):
    """A chute case of the tutorial (chuteRun) in top/name, with particles generated."""
    case = os.path.join(top, name)
    code = os.system("%s %s %s %g %d endTime %s %s" % (sys.executable, os.path.join(CHUTE, "chuteRun"),
                                                        case, slope, across, end, " ".join(settings)))
    if code != 0:
        fail("chuteRun %s failed" % name)
    return case


def log_speeds(log):
    """(time, largest material speed) of every write in a solver log."""
    out, t = [], None
    for line in log.splitlines():
        if line.startswith("Time = "):
            t = float(line.split()[2])
        elif "max speed = " in line and t is not None:
            out.append((t, float(line.split("max speed = ")[1].split()[0])))
    return out


def mean_x_displacement(case, box=DEPTH):
    """Mean along-slope displacement of the material at each write, unwrapped across the
    periodic box of length box (the tutorial's tank is as long as the layer is deep; a
    write moves a particle far less than half the box)."""
    names = times(case)
    first = read_time(case, names[0])
    x0 = {i: p[0] for i, p, k in zip(first["id"], first["position"], first["type"]) if k == 0}
    last = dict(x0)
    shift = {i: 0.0 for i in x0}
    out = []
    for n in names:
        f = read_time(case, n)
        total = 0.0
        for i, p, k in zip(f["id"], f["position"], f["type"]):
            if k != 0:
                continue
            step = p[0] - last[i]
            shift[i] -= box * round(step / box)
            last[i] = p[0]
            total += p[0] + shift[i] - x0[i]
        out.append((float(n), total / len(x0)))
    return out


def mean_speed(case, name):
    """Depth-averaged along-slope speed of the material at time name."""
    v = material(read_time(case, name), "velocity")
    return sum(u[0] for u in v) / len(v)


def at_rest_below_mu_s(top):
    slope, settle, held = 18.0, 0.0, 10.0
    case = chute(top, "static18", slope, 10, settle + held)
    set_entry(case, "system/controlDict", "writeInterval", "0.05")
    run("particleGen", case)
    bagnoldProfile.write_rest_state(case, math.radians(slope))
    log = run("granularSPHFoam", case)
    bound = 1e-3 * math.sqrt(G * DEPTH)
    speeds = [(t, s) for t, s in log_speeds(log) if t >= settle - 1e-9]
    worst = max(s for _, s in speeds)
    print("(a) 18 deg: largest speed over %g-%g s %.3g m/s (bound %.3g)" % (settle, settle + held, worst, bound))
    check(len(speeds) >= 200, "(a) %d writes over the 10 s held" % len(speeds))
    check(worst < bound, "(a) 18 deg: the largest speed stays below 1e-3 sqrt(g h) = %.3g m/s for 10 s (%.3g)"
          % (bound, worst))
    moved = mean_x_displacement(case)
    start = min(moved, key=lambda tm: abs(tm[0] - settle))[1]
    creep = abs(moved[-1][1] - start)
    dx = DEPTH / 10
    check(creep < 1e-3 * dx, "(a) 18 deg: the layer crept %.3g spacings in 10 s (below 1e-3)" % (creep / dx))


def accelerating_above_mu_2(top):
    slope, end = 35.0, 0.8
    theta = math.radians(slope)
    case = chute(top, "steep35", slope, 10, end)
    set_entry(case, "constant/physicalProperties", "c0", "20")  # 10 x the 1.6 m/s surface speed at 0.8 s
    set_entry(case, "system/controlDict", "writeInterval", "0.1")
    run("particleGen", case)
    run("granularSPHFoam", case)
    sph = {round(float(n), 6): mean_speed(case, n) for n in times(case)}
    ref = {round(t, 6): um for t, _, um in layerFlow.history(theta, DEPTH, end, dt=1e-3, every=0.1)}
    rate = lambda s: (s[0.8] - s[0.2]) / 0.6  # noqa: E731
    a_sph, a_1d = rate(sph), rate(ref)
    low = G * (math.sin(theta) - bagnoldProfile.MU_2 * math.cos(theta))
    high = G * (math.sin(theta) - bagnoldProfile.MU_S * math.cos(theta))
    print("(b) 35 deg: mean speed rises at %.4f m/s^2 over 0.2-0.8 s, the 1D layer at %.4f; bounds %.4f-%.4f"
          % (a_sph, a_1d, low, high))
    for t in sorted(sph):
        if t > 0:
            print("    t = %.1f s: mean speed %.4f m/s, 1D layer %.4f" % (t, sph[t], ref[t]))
    check(abs(a_sph - a_1d) < 0.05 * a_1d, "(b) 35 deg: the acceleration %.4f is the 1D layer's %.4f within 5 %%"
          % (a_sph, a_1d))
    check(low < a_sph < high, "(b) 35 deg: g (sin - mu_2 cos) = %.3f < %.3f < g (sin - mu_s cos) = %.3f"
          % (low, a_sph, high))


def sliding_on_a_coulomb_wall(top):
    u0 = 0.5
    for scheme in ("verlet", "predictorCorrector"):
        for mu in (0.2, 0.3):
            stop_time = u0 / (mu * G)
            distance = u0 * u0 / (2 * mu * G)
            case = chute(top, "slide_%s_%g" % (scheme, mu), 0.0, 10, "%.4f" % (1.5 * stop_time),
                         "timeScheme", scheme)
            set_entry(case, "system/controlDict", "writeInterval", "%.6g" % (stop_time / 50))
            with open(os.path.join(case, "constant", "boundaryProperties"), "a") as f:
                f.write("boundaries { floor { group 1; motion fixed; wall coulomb; muW %g; } }\n" % mu)
            gen = os.path.join(case, "system", "particleGenDict")
            text = open(gen).read()
            moving = text.replace("max (0.02 0.02); }", "max (0.02 0.02); velocity (%g 0); }" % u0)
            check(moving != text, "%s: the layer is set moving" % scheme)
            open(gen, "w").write(moving)
            run("particleGen", case)
            run("granularSPHFoam", case)
            what = "(c) %s, mu_w %g" % (scheme, mu)
            names = times(case)
            speeds = [(float(n), mean_speed(case, n)) for n in names]
            sliding = [(t, u) for t, u in speeds if 0.1 * stop_time <= t <= 0.9 * stop_time]
            slope = fitted_slope(sliding)
            stopped = next(t for t, u in speeds if u <= 1e-3 * u0)
            moved = mean_x_displacement(case)[-1][1]
            print("%s: deceleration %.4f m/s^2 (mu_w g %.4f), stopped by %.4f s (%.4f), slid %.5f m (%.5f)"
                  % (what, -slope, mu * G, stopped, stop_time, moved, distance))
            check(abs(-slope - mu * G) < 0.01 * mu * G, "%s: decelerates at mu_w g within 1 %%" % what)
            check(abs(moved - distance) < 0.01 * distance, "%s: stops after U0^2/(2 mu_w g) within 1 %%" % what)
            check(stop_time - 0.03 * stop_time <= stopped <= stop_time + 2.5 * (stop_time / 50),
                  "%s: comes to rest at U0/(mu_w g) = %.4f s (first write below 1e-3 U0: %.4f s)"
                  % (what, stop_time, stopped))
            after = [u for t, u in speeds if t > stopped]
            check(all(abs(u) < 0.01 * u0 for u in after),
                  "%s: stays stopped, never moving back (|mean speed| below 1 %% of U0 after: %.2g)"
                  % (what, max(abs(u) for u in after)))


def main():
    import tempfile
    top = tempfile.mkdtemp(prefix="gsph_chuteExact_")
    sliding_on_a_coulomb_wall(top)
    at_rest_below_mu_s(top)
    accelerating_above_mu_2(top)
    import shutil
    shutil.rmtree(top, ignore_errors=True)


if __name__ == "__main__":
    main()
