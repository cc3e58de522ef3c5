"""particleGen's material boxes (the a = 3.2 tutorial's column, l0 = 0.053 m
by h0 = 0.1696 m, neither a whole number of 4 mm spacings): on the lattice of
the given spacing from the box's lower corner it holds the whole spacings
only, 13 by 42 particles (0.052 by 0.168 m, 2.8 % of the area short); with
fitBoxes yes it holds round(l0/dx) by round(h0/dx) particles, 13 by 42, on a
lattice stretched to fill it: their cells tile the box edge to edge and
their volumes m/rho add up to l0 h0 to round-off, and each carries the
hydrostatic density of its depth. particleGen's summary says how much of
the box the particles fill (97.2 % and 100 %)."""

import re

from gsphcase import check, material, read_time, run, set_entry, temporary_case

L0, H0, DX, RHO0, C0, GAMMA, G = 0.053, 0.1696, 0.004, 1550.0, 20.0, 7.0, 9.81


def column(fit):
    """The tutorial's 4 mm column, its lattice fitted to the box or not."""
    case = temporary_case("granularDamBreak/a3.2", "fit_" + fit)
    set_entry(case, "system/particleGenDict", "spacing", "%g" % DX)
    set_entry(case, "system/particleGenDict", "fitBoxes", fit)
    log = run("particleGen", case)
    fields = read_time(case, "0")
    return log, material(fields, "position"), material(fields, "mass"), material(fields, "density")


def main():
    for fit, (nx, ny), (lx, ly) in (("no", (13, 42), (13 * DX, 42 * DX)), ("yes", (13, 42), (L0, H0))):
        log, pos, mass, rho = column(fit)
        xs = sorted(set(round(p[0], 12) for p in pos))
        ys = sorted(set(round(p[1], 12) for p in pos))
        check(len(pos) == nx * ny and len(xs) == nx and len(ys) == ny,
              "fitBoxes %s: %d by %d particles (%d columns, %d rows)" % (fit, nx, ny, len(xs), len(ys)))
        cx, cy = (xs[-1] - xs[0]) / (nx - 1), (ys[-1] - ys[0]) / (ny - 1)
        left, right = xs[0] - cx / 2, xs[-1] + cx / 2
        bottom, top = ys[0] - cy / 2, ys[-1] + cy / 2
        check(abs(left) < 1e-12 and abs(bottom) < 1e-12 and abs(right - lx) < 1e-12 and abs(top - ly) < 1e-12,
              "fitBoxes %s: the cells tile [0, %.4f] x [0, %.4f] (got [%.3g, %.6f] x [%.3g, %.6f])"
              % (fit, lx, ly, left, right, bottom, top))
        volume = sum(m / r for m, r in zip(mass, rho))
        check(abs(volume - lx * ly) < 1e-12 * lx * ly,
              "fitBoxes %s: the volumes m/rho add up to %.6g m^2 (%.6g)" % (fit, lx * ly, volume))
        said = re.search(r"particles' volume: ([0-9.]+) % of the box's", log)
        check(said and abs(float(said.group(1)) - 100 * lx * ly / (L0 * H0)) < 1e-3,
              "fitBoxes %s: the summary gives the share of the box the particles fill (%.4f %%): %s"
              % (fit, 100 * lx * ly / (L0 * H0), said.group(0) if said else "no line"))
        # Tait: p = rho0 c0^2/gamma ((rho/rho0)^gamma - 1) = rho0 g depth, the depth below the box's top.
        worst = max(abs(RHO0 * C0 ** 2 / GAMMA * ((r / RHO0) ** GAMMA - 1) - RHO0 * G * (H0 - p[1]))
                    for p, r in zip(pos, rho))
        check(worst < 1e-6 * RHO0 * G * H0,
              "fitBoxes %s: each particle has the hydrostatic density of its depth (worst %.2g Pa)" % (fit, worst))
    print("on the plain lattice the column holds %.1f %% less material" % (100 * (1 - 13 * 42 * DX * DX / (L0 * H0))))


if __name__ == "__main__":
    main()
