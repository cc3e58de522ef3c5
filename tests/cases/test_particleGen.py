"""particleGen's material boxes (the a = 3.2 tutorial's column, l0 = 0.053 m
by h0 = 0.1696 m, neither a whole number of 4 mm spacings): on the lattice of
the given spacing from the box's lower corner it holds the whole spacings
only, 13 by 42 particles (0.052 by 0.168 m, 2.8 % of the area short); with
fitBoxes yes it holds round(l0/dx) by round(h0/dx) particles, 13 by 42, on a
lattice stretched to fill it: their cells tile the box edge to edge and
their volumes m/rho add up to l0 h0 to round-off, and each carries the
hydrostatic density of its depth. particleGen's summary says how much of
the box the particles fill (97.2 % and 100 %).

The walls' lattice, on the channel3D tutorial's tank (0.4 by 0.045 by
0.2 m, W = 45 mm is 11.25 spacings of 4 mm): on the plain lattice the rows
across the channel run from the corner, so the front side wall's first row
is 1 mm beyond the face (its surface 1 mm inside the channel); with fitBoxes
each side wall's first row lies half a spacing of W/11 beyond its face, the
rows between them W/11 apart, the material's rows on them, and the vertical
(under the open top) keeps the plain spacing. Halved against a symmetry
plane at y = W/2 (the channel's mid-plane), the floor's rows nearest the
plane lie half a spacing from it with fitBoxes, so their mirror images
continue the floor's rows, and the solver runs it; on the plain lattice they lie 4.5 mm from it,
and granularSPHFoam refuses the case, naming the symmetryPlane entry, before
it writes anything."""

import os
import re

from gsphcase import check, execute, material, read_time, replace_texts, run, set_entry, snapshot, temporary_case

L0, H0, DX, RHO0, C0, GAMMA, G = 0.053, 0.1696, 0.004, 1550.0, 20.0, 7.0, 9.81


def column(fit):
    """The tutorial's 4 mm column, its lattice fitted to the box or not."""
    case = temporary_case("granularDamBreak/a3.2", "fit_" + fit)
    set_entry(case, "system/particleGenDict", "spacing", "%g" % DX)
    set_entry(case, "system/particleGenDict", "fitBoxes", fit)
    log = run("particleGen", case)
    fields = read_time(case, "0")
    return log, material(fields, "position"), material(fields, "mass"), material(fields, "density")


W, CHANNEL_DX = 0.045, 0.004


def channel(fit, half=False):
    """The channel3D tutorial's case generated with fitBoxes fit (half: its width halved
    against a symmetry plane at y = W/2): the case, the rows' y of its boundary particles
    under the column (the floor's), the side walls' rows, the material's rows and the floor's z."""
    case = temporary_case("granularDamBreak/channel3D", "channel_%s%s" % (fit, "_half" if half else ""))
    set_entry(case, "system/particleGenDict", "fitBoxes", fit)
    if half:
        replace_texts(case, "system/particleGenDict",
                      (("max     (0.4 0.045 0.2);", "max     (0.4 0.0225 0.2);"),
                       ("max     (0.053 0.045 0.1696);", "max     (0.053 0.0225 0.1696);"),
                       ("walls       (left right back front bottom);", "walls       (left right back bottom);"),
                       ("wallGroups  { back 3; front 3; }", "wallGroups  { back 3; }")))
        with open(os.path.join(case, "constant", "boundaryProperties"), "a") as f:
            f.write("\nsymmetryPlane\n{\n    y       0.0225;\n}\n")
    run("particleGen", case)
    fields = read_time(case, "0")
    kinds = fields["type"]
    groups = fields["group"]
    pos = fields["position"]
    floor = sorted(set(round(p[1], 9) for p, k in zip(pos, kinds) if k == 1 and p[2] < 0 and p[0] < 0.05))
    sides = sorted(set(round(p[1], 9) for p, g in zip(pos, groups) if g == 3))
    rows = sorted(set(round(p[1], 9) for p in material(fields, "position")))
    heights = sorted(set(round(p[2], 9) for p, k in zip(pos, kinds) if k == 1 and p[0] < 0))
    return case, floor, sides, rows, heights


def walls_lattice():
    """The side walls, the floor and the symmetry plane of the channel on each lattice."""
    _, floor, sides, _, _ = channel("no")
    inside = [y for y in floor if 0 < y < W]
    check(abs(inside[0] - CHANNEL_DX / 2) < 1e-9 and abs(min(y for y in sides if y > W) - 0.046) < 1e-9,
          "plain lattice: the rows run from the corner, the front wall's first row at 0.046 m (got %s, %s)"
          % (inside[0], min(y for y in sides if y > W)))
    _, floor, sides, rows, heights = channel("yes")
    fitted = W / 11
    inside = [y for y in floor if 0 < y < W]
    back, front = max(y for y in sides if y < 0), min(y for y in sides if y > W)
    check(len(inside) == 11 and all(abs(y - (k + 0.5) * fitted) < 1e-9 for k, y in enumerate(inside)),
          "fitBoxes: the floor's 11 rows across the channel lie at (k + 1/2) W/11 (got %s)" % inside)
    check(abs(back + fitted / 2) < 1e-9 and abs(front - (W + fitted / 2)) < 1e-9,
          "fitBoxes: each side wall's first row lies half a spacing W/22 beyond its face (got %.6f, %.6f)"
          % (back, front))
    check(len(sides) >= 6 and all(abs(b - a - fitted) < 1e-9 for a, b in zip(sides, sides[1:]) if b < 0 or a > W),
          "fitBoxes: each side wall's rows are W/11 apart")
    check(len(rows) == 11 and all(abs(a - b) < 1e-9 for a, b in zip(rows, inside)),
          "fitBoxes: the material's rows across the channel lie on the walls' rows")
    below = [z for z in heights if z < 0]
    check(all(abs(z + (k + 0.5) * CHANNEL_DX) < 1e-9 for k, z in enumerate(reversed(below)))
          and abs(min(z for z in heights if z > 0) - CHANNEL_DX / 2) < 1e-9,
          "fitBoxes: the vertical, under the open top, keeps the plain spacing (got %s)" % heights[:5])
    case, floor, _, _, _ = channel("yes", half=True)
    plane = W / 2
    check(abs(plane - max(floor) - W / 2 / 6 / 2) < 1e-9,
          "half channel, fitBoxes: the floor's last row lies half a spacing (W/24) from the symmetry plane (got %.6f)"
          % (plane - max(floor)))
    set_entry(case, "system/controlDict", "endTime", "0.002")
    set_entry(case, "system/controlDict", "writeVtk", "no")
    run("granularSPHFoam", case, threads=2)
    check(os.path.isdir(os.path.join(case, "0.002")), "half channel, fitBoxes: the solver takes the case and runs")
    case, floor, _, _, _ = channel("no", half=True)
    check(abs(plane - max(floor) - 0.0045) < 1e-9,
          "half channel, plain lattice: the floor's last row lies 4.5 mm from the plane (got %.6f)" % (plane - max(floor)))
    before = snapshot(case)
    rc, out = execute("granularSPHFoam", case, timeout=120)
    refused = (rc == 1 and "FATAL ERROR" in out and "symmetry plane y = 0.022500" in out
               and "gap of 0.009000 m" in out and "boundaryProperties" in out and "'symmetryPlane/y'" in out)
    check(refused, "half channel, plain lattice: the solver refuses the gap, naming the symmetryPlane entry"
          + ("" if refused else ":\n" + out[-600:]))
    check(snapshot(case) == before, "half channel, plain lattice: the refused run writes nothing")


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
    walls_lattice()
    print("on the plain lattice the column holds %.1f %% less material" % (100 * (1 - 13 * 42 * DX * DX / (L0 * H0))))


if __name__ == "__main__":
    main()
