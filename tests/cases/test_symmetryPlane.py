"""A symmetry plane: the right half of a symmetric column (the
symmetricColumn tutorial, a = 3.2 at 4 mm, no wall behind it) run against the
plane x = 0 equals the whole column run in the full domain, mirrored, from
release to rest.

The two runs see the same neighbourhoods (a particle near the plane meets the
mirror images where the full run has the real particles of the left half), so
they differ only in the order of the sums: round-off, which the flow
amplifies (measured here: 2e-16 m at 1/4 tau_c, 2e-13 m at 1 tau_c, 5e-10 m
at 2 tau_c, 4e-6 m, a thousandth of a spacing, at rest). The bounds: every
particle within 1e-10 m of its full-run partner at 1 tau_c and within 0.01
spacing at rest, in both halves of the full run; the deposit surfaces within
0.01 spacing; the instant of rest (a threshold crossing of the largest
speed, which the round-off moves by a few steps) within 1 ms. A wrong reflection
of any field the pair loops read (a velocity, the stress, the kernel
correction) fails by far more: the material next to the plane feels it at
once."""

import math
import os
import re

from gsphcase import *

spacing = 0.004
case = temporary_case("granularDamBreak/symmetricColumn", "half")
full = os.path.join(case, "full")
for c in (case, full):
    set_entry(c, "system/controlDict", "writeVtk", "no")
    run("particleGen", c)
logs = {c: run("granularSPHFoam", c, threads=2) for c in (case, full)}
check("symmetry plane x = 0" in logs[case], "the half domain's log names its symmetry plane")
check("symmetry plane" not in logs[full], "the full domain has none")

at_rest = {}
for c, log in logs.items():
    found = re.search(r"came to rest at time ([0-9.e+-]+)", log)
    check(found is not None, "%s: the column came to rest" % os.path.basename(c))
    at_rest[c] = float(found.group(1))
print("at rest: half %.6f s, full %.6f s" % (at_rest[case], at_rest[full]))
check(abs(at_rest[case] - at_rest[full]) < 1e-3, "both come to rest at the same time (within 1 ms)")

# Partners: the same initial position, and in the full run's left half the mirror of it.
start_half, start_full = read_time(case, "0"), read_time(full, "0")


def key(x, y):
    """A lattice site as a hashable pair."""
    return (round(x, 7), round(y, 7))


right = {key(*p): i for p, i, k in zip(start_full["position"], start_full["id"], start_full["type"]) if k == 0}
left = {key(-p[0], p[1]): i for p, i, k in zip(start_full["position"], start_full["id"], start_full["type"])
        if k == 0 and p[0] < 0}
material_half = [(i, p) for i, p, k in zip(start_half["id"], start_half["position"], start_half["type"]) if k == 0]
check(len(material_half) == len(left) and len(right) == 2 * len(left),
      "the half run holds half the full run's material (%d of %d)" % (len(material_half), len(right)))
partner_right = {i: right[key(*p)] for i, p in material_half}
partner_left = {i: left[key(*p)] for i, p in material_half}


def largest_offsets(t, t_full=None):
    """The largest distance of a half-run particle at time t from its right and its mirrored
    left partner at time t_full (default t)."""
    h, f = read_time(case, t), read_time(full, t_full or t)
    where = {i: p for i, p in zip(f["id"], f["position"])}
    worst_right = worst_left = 0.0
    for i, p, k in zip(h["id"], h["position"], h["type"]):
        if k != 0:
            continue
        r, l = where[partner_right[i]], where[partner_left[i]]
        worst_right = max(worst_right, math.dist(p, r))
        worst_left = max(worst_left, math.dist(p, (-l[0], l[1])))
    return worst_right, worst_left


common = sorted(set(times(case)) & set(times(full)), key=float)
tau_c = math.sqrt(0.1664 / 9.81)
one_tau = min(common, key=lambda t: abs(float(t) - tau_c))
last, last_full = times(case)[-1], times(full)[-1]
check(abs(float(last) - at_rest[case]) < 1e-4 and abs(float(last_full) - at_rest[full]) < 1e-4,
      "both wrote their time of rest (%s, %s)" % (last, last_full))
r1, l1 = largest_offsets(one_tau)
print("at %s s (1 tau_c): largest offset from the right partner %.2e m, from the mirrored left one %.2e m"
      % (one_tau, r1, l1))
check(max(r1, l1) < 1e-10, "at 1 tau_c every particle is within 1e-10 m of its full-run partners")
for t in common:
    r, l = largest_offsets(t)
    print("  t = %s s: %.2e / %.2e m" % (t, r, l))
rr, lr = largest_offsets(last, last_full)
check(max(rr, lr) < 0.01 * spacing, "at rest every particle is within 0.01 spacing of its full-run partners "
      "(%.2e, %.2e m)" % (rr, lr))


h, f = read_time(case, last), read_time(full, last_full)
half_tops, right_tops, left_tops = (column_tops(h, spacing), column_tops(f, spacing),
                                    column_tops(f, spacing, mirror=True))
check(set(half_tops) == set(right_tops) == set(left_tops), "the deposits cover the same bins (%d)" % len(half_tops))
worst = max(max(abs(half_tops[b] - right_tops[b]), abs(half_tops[b] - left_tops[b])) for b in half_tops)
check(worst < 0.01 * spacing, "the deposit surfaces agree within 0.01 spacing (%.2e m)" % worst)
print("deposit: front %.4f m, axis height %.4f m" % ((max(half_tops) + 1) * spacing, half_tops[0]))
shutil.rmtree(os.path.dirname(case), ignore_errors=True)
