"""The hard cases of verification.md: each must finish without NaN, without a
particle leaving the domain, with the mass conserved exactly, and with a
usable step under the study's alpha_r = 1e-6 1/s (elastoPlastic keeps the
step acoustic: no viscous limit binds).
  1. a tall column, a = 10 (l0 = 0.02 m, h0 = 0.2 m) at the tutorial's 4 mm,
     run until the solver finds it at rest (within 3 s, 21 tau_c);
  2. the finest resolution of the a3.2 tutorial (its -finest run: 0.5 mm,
     40752 particles) for a short time (0.004 s, 800 steps);
  3. a deposit left at rest: the a = 3.2 collapse at the tutorial's 4 mm run
     to rest and then for 10 tau_c more must not creep nor explode: after the
     10 tau_c the largest speed in the deposit's body is below 1e-3
     sqrt(g h0) (verification.md) and has not grown, the median particle
     moves less than 0.05 spacing, and the body settles rather than creeps:
     its mean forward drift over the second 5 tau_c is less than over the
     first (a creep keeps its rate: the Maxwell stress of stressRelaxation,
     whose relaxation the particle noise drives, sheared the whole deposit
     forward at a constant rate). The body is the deposit where it is two spacings thick or
     more, and deeper below its surface than the kernel reaches (2h). The tail beyond,
     one particle thick, is thinner than the resolution can hold (its
     particles carry the pressure of half a spacing and so half the friction
     of a grain on the floor) and spreads: its advance is printed, not
     bounded. The top rows are left out because the channel model lets them
     flow: the side walls hold a deposit surface steeper than arctan mu_s
     (about 23 deg here against 20.9), but their friction 2 mu_w p/(rho W)
     vanishes with the pressure at the surface, so the rows above the depth
     W (tan(slope) - mu_s)/mu_w (about 5 mm, 1.2 spacings) flow down it,
     slowly (up to 5e-3 sqrt(g h0) in our runs), as in the width-averaged model of Jop,
     Forterre and Pouliquen (2005), and drag the particles their kernels
     reach; their speed is printed.
Zero and negative pressures at the free surface occur in all three: each
test asserts that some material particle is at p <= 0 at some write, and
that the inertial number, the viscosity and the friction coefficient are
finite at every material particle at every write (the clipped granular
pressure is checked directly by the unit tests)."""

import math
import re

from gsphcase import *


def common_checks(name, case, log):
    check("End" in log, name + ": ends with End")
    check("FATAL" not in log, name + ": no fatal error")
    first, last = read_time(case, "0"), read_time(case, times(case)[-1])
    check(all(math.isfinite(c) for v in last["velocity"] for c in v), name + ": every velocity finite")
    tension, finite = 0, True
    for t in times(case)[1:]:
        fields = read_time(case, t)
        tension += sum(1 for p in material(fields, "pressure") if p <= 0)
        finite = finite and all(math.isfinite(x) for key in ("inertialNumber", "viscosity", "friction")
                                for x in material(fields, key))
    check(tension > 0, name + ": zero or negative pressures occur (%d particle-writes at p <= 0)" % tension)
    check(finite, name + ": the inertial number, viscosity and friction finite at every write, p <= 0 included")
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
set_entry(case, "system/controlDict", "endTime", "3")
set_entry(case, "system/controlDict", "writeInterval", "0.25")
set_entry(case, "system/controlDict", "writeVtk", "no")
set_entry(case, "system/controlDict", "referenceLength", "0.2")
set_entry(case, "constant/physicalProperties", "c0", "25")
run("particleGen", case)
log = run("granularSPHFoam", case, threads=2)
common_checks("a = 10", case, log)
rest = re.search(r"the material came to rest at time (\S+)", log)
check(rest is not None, "a = 10: comes to rest within 3 s (%s)" % (rest.group(1) + " s" if rest else "not at rest"))

# 2. the a3.2 tutorial's finest resolution (Allrun -finest), a short time
case = temporary_case("granularDamBreak/a3.2", "a3.2finest")
set_entry(case, "system/particleGenDict", "spacing", "0.0005")
set_entry(case, "system/controlDict", "endTime", "0.004")
set_entry(case, "system/controlDict", "writeInterval", "0.002")
set_entry(case, "system/controlDict", "writeVtk", "no")
run("particleGen", case)
last = common_checks("0.5 mm", case, run("granularSPHFoam", case, threads=2))
check(len(last["mass"]) > 40000, "0.5 mm: %d particles" % len(last["mass"]))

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
set_entry(case, "system/controlDict", "writeInterval", "%.6f" % (tau_c))
text = open(case + "/system/controlDict").read()
open(case + "/system/controlDict", "w").write(re.sub(r"runUntilRest\s*\{[^}]*\}", "", text))
log = run("granularSPHFoam", case, threads=2)
last = common_checks("deposit", case, log)
after = [t for t in times(case) if float(t) > rest - 1e-4]
at_rest = read_time(case, after[0])


def tail_start(fields):
    """The first x from the back wall where the deposit is less than two spacings thick."""
    top = column_tops(fields, spacing)
    b = 0
    while top.get(b, -1.0) + 0.5 * spacing >= 2 * spacing:
        b += 1
    return b * spacing


x_tail = tail_start(at_rest)
support = 2 * 1.3 * spacing  # the kernel's reach, 2h (wendlandC2, hFactor 1.3 of the tutorial)
top = column_tops(at_rest, spacing)
body_ids = {i for i, (x, y), k in zip(at_rest["id"], at_rest["position"], at_rest["type"])
            if k == 0 and x < x_tail and top[int(x // spacing)] - y > support}


def body_speed(fields):
    """The largest speed of the deposit's body."""
    return max(s for i, s in zip(fields["id"], fields["speed"]) if i in body_ids)


def front(fields):
    """The farthest material particle."""
    return max(x for (x, _), k in zip(fields["position"], fields["type"]) if k == 0)


speeds = [body_speed(read_time(case, t)) for t in after]
scale = math.sqrt(9.81 * h0)
print("the body ends at x = %.3f m (%d particles); the tail beyond it advanced from %.4f to %.4f m in 10 tau_c, "
      "its largest speed at the end %.2e sqrt(g h0)" % (x_tail, len(body_ids), front(at_rest), front(last),
                                                         max(material(last, "speed")) / scale))
top_ids = {i for i, (x, _), k in zip(at_rest["id"], at_rest["position"], at_rest["type"])
           if k == 0 and x < x_tail and i not in body_ids}
print("largest speed of the top rows at the end: %.2e sqrt(g h0)"
      % (max(s for i, s in zip(last["id"], last["speed"]) if i in top_ids) / scale))
print("largest body speeds from rest on (units of 1e-3 sqrt(g h0)):", ["%.2f" % (s / scale / 1e-3) for s in speeds])
check(speeds[-1] < 1e-3 * scale, "deposit: largest speed of the body %.2e sqrt(g h0) below 1e-3 after 10 tau_c"
      % (speeds[-1] / scale))
check(speeds[-1] <= speeds[0], "deposit: the largest speed has not grown since rest (no creep, no explosion)")
# Creep is what the deposit does over the 10 tau_c: the median particle must
# move less than 0.05 spacing between rest and the end.
check(abs(float(after[0]) - rest) < 1e-4, "deposit: the time of rest was written (%s)" % after[0])
start, end = at_rest, last
where = {i: x for i, x, k in zip(start["id"], start["position"], start["type"]) if k == 0}
moved = sorted(math.dist(where[i], x) for i, x, k in zip(end["id"], end["position"], end["type"]) if k == 0)
print("displacement over 10 tau_c: median %.2e m, largest %.2e m" % (moved[len(moved) // 2], moved[-1]))
check(moved[len(moved) // 2] < 0.05 * spacing, "deposit: median displacement over 10 tau_c below 0.05 spacing")
middle = read_time(case, min(after, key=lambda t: abs(float(t) - rest - 5 * tau_c)))


def body_drift(a, b):
    """The mean forward displacement of the body's particles between two times."""
    pa = {i: x for i, x, k in zip(a["id"], a["position"], a["type"]) if k == 0 and i in body_ids}
    d = [x[0] - pa[i][0] for i, x in zip(b["id"], b["position"]) if i in pa]
    return sum(d) / len(d)


first_half, second_half = body_drift(start, middle), body_drift(middle, end)
print("the body drifted forward %.2e m over the first 5 tau_c, %.2e m over the second" % (first_half, second_half))
check(second_half < first_half, "deposit: the body settles, not creeps (the second 5 tau_c drift %.2f of the first)"
      % (second_half / first_half))
