"""The walls' contact (sphSchemes wallContact): the a = 10 column of the
aspect-ratio sweep (4 mm, in the channel), whose top slides down the back
wall at a pressure near zero, run to 0.3 s (1.3 tau_c) with it (the default:
the case does not name it) and without it (wallContact no).

Without the contact the extrapolated wall pressure, near zero there, holds
nothing: a grain drifts through the wall's surface (x = 0) into the gap
between two of the back wall's particles by 0.25 s, and then slides down
inside the wall for the rest of the run (in the sweep it kept the column from
coming to rest until the end time, 15 tau_c). That run is the check that this
scene provokes the leak. With the contact no material particle is ever
behind a wall (x < 0 or y < 0), and none comes closer to a wall particle than
0.6 spacings (a particle on the wall's surface in a gap between two wall
particles is dx/sqrt(2) = 0.71 dx from them; the contact acts below
0.75 dx), written every 0.01 s."""

import math
import os
import subprocess
import sys

from gsphcase import *

spacing = 0.004
sweep = os.path.join(TUTORIALS, "granularDamBreak", "aspectRatioSweep", "sweepRun")


def behind_and_closest(case):
    """Over every written time: the number of material particles behind a wall (x < 0
    or y < 0), the first time one is, and the closest material-wall distance in spacings."""
    behind, first, closest = 0, None, float("inf")
    for name in times(case):
        fields = read_time(case, name)
        walls = {}
        for p, k in zip(fields["position"], fields["type"]):
            if k != 0:
                walls.setdefault((math.floor(p[0] / spacing), math.floor(p[1] / spacing)), []).append(p)
        for p, k in zip(fields["position"], fields["type"]):
            if k != 0:
                continue
            if p[0] < 0 or p[1] < 0:
                behind += 1
                first = first if first is not None else float(name)
            cx, cy = math.floor(p[0] / spacing), math.floor(p[1] / spacing)
            for a in (-1, 0, 1):
                for b in (-1, 0, 1):
                    for w in walls.get((cx + a, cy + b), []):
                        closest = min(closest, math.hypot(p[0] - w[0], p[1] - w[1]) / spacing)
    return behind, first, closest


top = tempfile.mkdtemp(prefix="gsph_")
results = {}
for contact in ("no", "default"):
    case = os.path.join(top, "contact_" + contact)
    proc = subprocess.run([sys.executable, sweep, case, "10", "channel", "%g" % spacing],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    check(proc.returncode == 0, "sweepRun sets up a = 10 (%s)" % proc.stdout.decode(errors="replace").strip())
    schemes = os.path.join(case, "system", "sphSchemes")
    if contact == "no":
        set_entry(case, "system/sphSchemes", "wallContact", "no")
    else:
        check("wallContact" not in open(schemes).read(), "the default case does not name wallContact")
    # The leak shows by 0.25 s and lasts (in the sweep, to the end time).
    set_entry(case, "system/controlDict", "endTime", "0.3")
    set_entry(case, "system/controlDict", "writeInterval", "0.01")
    run("particleGen", case)
    run("granularSPHFoam", case, threads=2)
    results[contact] = behind_and_closest(case)
    print("wallContact %s: %d material particles behind a wall over the writes (first at %s s), "
          "closest to a wall particle %.3f spacings" % ((contact,) + results[contact]))

behind, first, closest = results["no"]
check(behind > 0 and closest < 0.6,
      "without the contact a grain is behind the back wall (the leak this scene provokes)")
behind, first, closest = results["default"]
check(behind == 0, "with the contact no material particle is ever behind a wall")
check(closest >= 0.6, "with the contact no material particle comes within 0.6 spacings of a wall particle")
report_problems()
shutil.rmtree(top, ignore_errors=True)
