"""The hard cases of verification.md: each must finish without NaN, without a
particle leaving the domain, with the mass conserved exactly, and with a
usable step under the study's alpha_r = 1e-6 1/s (elastoPlastic keeps the
step acoustic: no viscous limit binds).
  1. a tall column, a = 10 (l0 = 0.02 m, h0 = 0.2 m) at the tutorial's 4 mm;
  2. the finest a = 3.2 resolution of the study (1 mm, about 20k particles)
     for a short time;
  3. a deposit left at rest: the a = 3.2 collapse at the tutorial's 4 mm run
     to rest and then for 10 tau_c more must not creep nor explode: after the
     10 tau_c the largest speed is below 1e-3 sqrt(g h0) (verification.md) and
     has not grown, the median speed is below 5e-5 sqrt(g h0) (the bulk is
     still: the Maxwell stress of stressRelaxation, whose relaxation the
     particle noise drives, leaves it at 0.6-0.9e-4 and creeping), and the median
     particle moves less than 0.05 spacing.
Zero and negative pressures at the free surface occur in all three (the
clipped granular pressure is checked directly by the unit tests)."""

import math
import re

from gsphcase import *


def common_checks(name, case, log):
    check("End" in log, name + ": ends with End")
    check("FATAL" not in log, name + ": no fatal error")
    first, last = read_time(case, "0"), read_time(case, times(case)[-1])
    check(all(math.isfinite(c) for v in last["velocity"] for c in v), name + ": every velocity finite")
    check(sorted(material(first, "mass")) == sorted(material(last, "mass")), name + ": mass conserved exactly")
    limits = re.findall(r"limited by (\w+)", log)
    check(limits and "viscous" not in limits, name + ": the step is never viscous-limited (%s)" % set(limits))
    return last


# 1. tall column a = 10
case = temporary_case("granularDamBreak/a3.2", "a10")
set_entry(case, "system/particleGenDict", "max", "(0.4 0.26)")
text = open(case + "/system/particleGenDict").read()
text = text.replace("max     (0.053 0.1696);", "max     (0.02 0.2);").replace("x       0.053;", "x       0.02;")
text = text.replace("top     0.2;", "top     0.26;")
open(case + "/system/particleGenDict", "w").write(text)
set_entry(case, "system/controlDict", "endTime", "0.15")
set_entry(case, "system/controlDict", "writeInterval", "0.05")
set_entry(case, "constant/physicalProperties", "c0", "25")
run("particleGen", case)
common_checks("a = 10", case, run("granularSPHFoam", case, threads=2))

# 2. the finest a = 3.2 resolution, a short time
case = temporary_case("granularDamBreak/a3.2", "a3.2fine")
set_entry(case, "system/particleGenDict", "spacing", "0.001")
set_entry(case, "system/controlDict", "endTime", "0.004")
set_entry(case, "system/controlDict", "writeInterval", "0.002")
set_entry(case, "system/controlDict", "writeVtk", "no")
run("particleGen", case)
last = common_checks("1 mm", case, run("granularSPHFoam", case, threads=2))
check(len(last["mass"]) > 10000, "1 mm: %d particles (a 53 x 169 material lattice)" % len(last["mass"]))

# 3. a deposit left at rest for 10 tau_c
h0 = 0.1696
tau_c = math.sqrt(h0 / 9.81)
spacing = 0.004
case = temporary_case("granularDamBreak/a3.2", "deposit")
set_entry(case, "system/particleGenDict", "spacing", str(spacing))
set_entry(case, "system/controlDict", "writeVtk", "no")
run("particleGen", case)
log = run("granularSPHFoam", case, threads=2)
check("came to rest" in log, "deposit: the collapse came to rest")
rest = float(re.search(r"came to rest at time ([0-9.e+-]+)", log).group(1))
set_entry(case, "system/controlDict", "endTime", "%.6f" % (rest + 10 * tau_c))
set_entry(case, "system/controlDict", "writeInterval", "%.6f" % (2 * tau_c))
text = open(case + "/system/controlDict").read()
open(case + "/system/controlDict", "w").write(re.sub(r"runUntilRest\s*\{[^}]*\}", "", text))
log = run("granularSPHFoam", case, threads=2)
last = common_checks("deposit", case, log)
after = [t for t in times(case) if float(t) > rest - 1e-4]
speeds = [max(material(read_time(case, t), "speed")) for t in after]
scale = math.sqrt(9.81 * h0)
print("largest speeds from rest on (units of 1e-3 sqrt(g h0)):", ["%.2f" % (s / scale / 1e-3) for s in speeds])
check(speeds[-1] < 1e-3 * scale, "deposit: largest speed %.2e below 1e-3 sqrt(g h0) after 10 tau_c" % speeds[-1])
check(speeds[-1] <= speeds[0], "deposit: the largest speed has not grown since rest (no creep, no explosion)")
bulk = sorted(material(last, "speed"))[len(material(last, "speed")) // 2]
check(bulk < 5e-5 * scale, "deposit: median speed %.2e below 5e-5 sqrt(g h0) after 10 tau_c" % bulk)
# Creep is what the deposit does over the 10 tau_c: the median particle must
# move less than 0.05 spacing between rest and the end.
at_rest = after[0]
check(abs(float(at_rest) - rest) < 1e-4, "deposit: the time of rest was written (%s)" % at_rest)
start, end = read_time(case, at_rest), last
where = {i: x for i, x, k in zip(start["id"], start["position"], start["type"]) if k == 0}
moved = sorted(math.dist(where[i], x) for i, x, k in zip(end["id"], end["position"], end["type"]) if k == 0)
print("displacement over 10 tau_c: median %.2e m, largest %.2e m" % (moved[len(moved) // 2], moved[-1]))
check(moved[len(moved) // 2] < 0.05 * spacing, "deposit: median displacement over 10 tau_c below 0.05 spacing")
