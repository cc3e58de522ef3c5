#!/usr/bin/env python3
"""Flows in 3D against their analytical solutions, each started from rest:
1. Poiseuille flow between plates (the verification/poiseuille tutorial made
   3D: periodic along x and y, walls at z = 0 and 0.1 m, 20 particles
   across): the steady profile u(z) = F z (L - z) / (2 nu) within 2 % (L2),
   with the stress-tensor viscous term of the granular runs;
2. the Bagnold chute periodic in both horizontal directions (the
   verification/bagnoldChute tutorial made 3D: 23 deg, 10 particles across
   the 0.02 m layer, in a periodic cell 0.012 m long and wide: six spacings,
   just over twice the neighbour search width that a periodic direction
   needs): from rest to the steady mu(I) layer; the profile averaged over
   2.5-4 s is the Bagnold profile (GDR MiDi 2004; Jop et al. 2006) within
   3 % (L2), the flow stays along x (no mean speed across the slope above
   1 % of the surface speed), the layer never leaves its base."""

import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gsphcase import TUTORIALS, case_folder, check, fail, material, read_time, run, set_entry, times  # noqa: E402

CHUTE = os.path.join(TUTORIALS, "verification", "bagnoldChute")
sys.path.insert(0, CHUTE)
import bagnoldProfile  # noqa: E402

CONTROL = "system/controlDict"
GEN = "system/particleGenDict"
PHYSICAL = "constant/physicalProperties"


def write(case, relative, text):
    """Replace a case file's entries after its FoamFile header with text."""
    path = os.path.join(case, relative)
    head = open(path).read()
    cut = head.index("}", head.index("FoamFile")) + 1
    with open(path, "w") as f:
        f.write(head[:cut] + "\n\n" + text)


def poiseuille():
    force, gap, nu = 0.8, 0.1, 0.01
    with case_folder("verification/poiseuille", "poiseuille3D") as case:
        set_entry(case, CONTROL, "dimension", "3")
        set_entry(case, CONTROL, "writeVtk", "no")
        set_entry(case, "system/sphSchemes", "viscousTerm", "stressTensor")
        set_entry(case, PHYSICAL, "g", "(0.8 0 0)")
        write(case, GEN, "spacing 0.005;\nlattice square;\nwallLayers 3;\n"
              "tank { min (0 0 0); max (0.05 0.04 0.1); }\nwalls (bottom top);\n"
              "blocks { fluid { min (0 0 0); max (0.05 0.04 0.1); } }\n")
        write(case, "constant/boundaryProperties", "periodic { x (0 0.05); y (0 0.04); }\n")
        run("particleGen", case)
        out = run("granularSPHFoam", case)
        check("End" in out, "Poiseuille 3D: the run ends with End")
        fields = read_time(case, times(case)[-1])
        zs = [p[2] for p in material(fields, "position")]
        us = [v[0] for v in material(fields, "velocity")]
        exact = [force * z * (gap - z) / (2 * nu) for z in zs]
        error = math.sqrt(sum((u - e) ** 2 for u, e in zip(us, exact)) / sum(e ** 2 for e in exact))
        across = max(abs(v[1]) + abs(v[2]) for v in material(fields, "velocity"))
        print("Poiseuille 3D: L2 error %.4f, u_max %.5f (exact %.5f), largest |v| + |w| %.2e"
              % (error, max(us), force * gap * gap / (8 * nu), across))
        check(error < 0.02, "Poiseuille 3D: the steady profile within 2 %% (L2 %.4f)" % error)
        check(across < 0.01 * max(us), "Poiseuille 3D: the flow stays along x")


def chute():
    slope, across, depth, width = 23.0, 10, 0.02, 0.012
    theta = math.radians(slope)
    with case_folder("verification/bagnoldChute", "chute3D") as base:
        case = os.path.join(os.path.dirname(base), "run")
        if os.system("%s %s %s %g %d endTime 4" % (sys.executable, os.path.join(CHUTE, "chuteRun"),
                                                    case, slope, across)) != 0:
            fail("chuteRun failed")
        dx = depth / across
        set_entry(case, CONTROL, "dimension", "3")
        set_entry(case, CONTROL, "writeInterval", "0.25")
        g = bagnoldProfile.G
        set_entry(case, PHYSICAL, "g", "(%.6f 0 %.6f)" % (g * math.sin(theta), -g * math.cos(theta)))
        write(case, GEN, "spacing %g;\nlattice square;\nwallLayers 3;\n"
              "tank { min (0 0 0); max (%g %g 0.03); }\nwalls (bottom);\n"
              "blocks { layer { min (0 0 0); max (%g %g %g); } }\n" % (dx, width, width, width, width, depth))
        write(case, "constant/boundaryProperties", "periodic { x (0 %g); y (0 %g); }\n" % (width, width))
        run("particleGen", case)
        out = run("granularSPHFoam", case)
        check("End" in out, "Bagnold 3D: the run ends with End")
        exact = bagnoldProfile.profile(theta, depth)
        surface = exact(depth)
        # Rows of the lattice (one spacing each), averaged over the written times of 2.5-4 s.
        sums, counts, gaps, drift = [0.0] * across, [0] * across, [], 0.0
        averaged = [t for t in times(case) if 2.5 - 1e-9 <= float(t) <= 4 + 1e-9]
        for t in averaged:
            fields = read_time(case, t)
            pos, vel = material(fields, "position"), material(fields, "velocity")
            gaps.append(min(p[2] for p in pos) / dx - 0.5)
            drift = max(drift, abs(sum(v[1] for v in vel) / len(vel)))
            for p, v in zip(pos, vel):
                row = min(across - 1, max(0, int(p[2] / dx)))
                sums[row] += v[0]
                counts[row] += 1
        num = den = 0.0
        for row in range(across):
            z = (row + 0.5) * dx
            u = sums[row] / counts[row]
            num += (u - exact(z)) ** 2
            den += exact(z) ** 2
            print("z = %.4f m: u = %.4f m/s, Bagnold %.4f" % (z, u, exact(z)))
        error = math.sqrt(num / den)
        print("Bagnold 3D over %s s: L2 %.4f, surface %.4f (exact %.4f), mean cross-slope speed at most %.2e"
              % (" ".join(averaged), error, sums[-1] / counts[-1], surface, drift))
        check(len(averaged) >= 6, "Bagnold 3D: at least six written times in 2.5-4 s")
        check(error < 0.03, "Bagnold 3D: the averaged profile within 3 %% of the Bagnold profile (L2 %.4f)" % error)
        check(drift < 0.01 * surface, "Bagnold 3D: the layer flows along x (cross-slope mean %.2e m/s)" % drift)
        check(max(abs(x) for x in gaps) < 0.1, "Bagnold 3D: the layer never leaves its base (%.3f spacing)"
              % max(abs(x) for x in gaps))


poiseuille()
chute()
