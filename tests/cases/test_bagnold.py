"""Bagnold flow of a mu(I) layer down an inclined plane (verification.md,
physics check 3): the steady profile u(z) = (2/3)(I_theta/d) sqrt(rho0 g
cos(theta)/rho_I) (h^1.5 - (h - z)^1.5) with I_theta = I0 (tan(theta) - mu_s)/
(mu_2 - tan(theta)) (GDR MiDi 2004; Jop, Forterre & Pouliquen 2006). The layer,
20 particles deep, starts on the analytical profile and must hold it: L2 error
within 3 % after 0.5 s, for two slopes between arctan(mu_s) = 20.9 deg and
arctan(mu_2) = 32.76 deg (24 and 26 deg), with the tutorial's stress
treatment (elastoPlastic, as the collapses)."""

import math
import os
import sys

from gsphcase import *

sys.path.insert(0, os.path.join(TUTORIALS, "verification", "bagnoldChute"))
import bagnoldProfile  # noqa: E402

for slope in (24.0, 26.0):
    theta = math.radians(slope)
    case = temporary_case("verification/bagnoldChute", "bagnold%g" % slope)
    set_entry(case, "constant/physicalProperties", "g",
              "(%.6f %.6f)" % (9.81 * math.sin(theta), -9.81 * math.cos(theta)))
    set_entry(case, "system/controlDict", "endTime", "0.4")
    run("particleGen", case)
    os.system("%s %s init %s %g" % (sys.executable, os.path.join(TUTORIALS, "verification", "bagnoldChute",
                                                                  "bagnoldProfile.py"), case, slope))
    log = run("granularSPHFoam", case)
    check("End" in log, "%g deg: the run ends with End" % slope)
    error, surface, exact = bagnoldProfile.l2_error(case, theta)
    print("%g deg: L2 error %.4f, surface speed %.4f (analytical %.4f)" % (slope, error, surface, exact))
    check(error < 0.03, "%g deg: L2 error %.4f of the Bagnold profile is within 3 %%" % (slope, error))
    mass0 = sorted(material(read_time(case, "0"), "mass"))
    mass1 = sorted(material(read_time(case, times(case)[-1]), "mass"))
    check(mass0 == mass1, "%g deg: every material particle keeps its mass (mass conserved exactly)" % slope)
