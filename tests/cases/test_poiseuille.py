"""Poiseuille flow in a periodic channel (verification.md, physics check 2),
started from rest under the body force F between no-slip walls at y = 0 and
y = L, for the Morris laminar term and for the stress-tensor term of eq 6:
1. the start-up follows the transient series of Morris, Fox & Zhu (1997,
   J. Comput. Phys. 136, eq. 22),
       u(y, t) = F y (L - y)/(2 nu)
                 - sum_n 4 F L^2/(nu pi^3 (2n+1)^3) sin((2n+1) pi y/L)
                         exp(-(2n+1)^2 pi^2 nu t/L^2),
   L2 error within 2 % at every write from 0.025 s (a quarter of the
   viscous time L^2/(pi^2 nu)) to 1 s (ten of them), at 20 particles
   across;
2. the steady profile u(y) = F y (L - y)/(2 nu) (the analytical solution of
   plane Poiseuille flow; the series differs from it by e^-10 from 1 s on)
   within 2 % at every write from 1 s to 1.5 s, at 20 particles across;
3. the error falls with the spacing: at 10 particles across the start-up
   (0.05 s) and the steady profile are further from the series than at 20."""

import math

from gsphcase import *

F, L, NU = 0.8, 0.1, 0.01


def series(y, t, terms=100):
    """u(y, t) of Morris, Fox & Zhu (1997): plane Poiseuille flow started from rest."""
    u = F * y * (L - y) / (2 * NU)
    for n in range(terms):
        k = 2 * n + 1
        u -= (4 * F * L * L / (NU * math.pi ** 3 * k ** 3) * math.sin(k * math.pi * y / L)
              * math.exp(-k * k * math.pi ** 2 * NU * t / (L * L)))
    return u


def l2_error(case, t):
    """The L2 error of the material's velocity at time t against the series, relative to its norm."""
    fields = read_time(case, t)
    ys = [p[1] for p in material(fields, "position")]
    us = [v[0] for v in material(fields, "velocity")]
    exact = [series(y, float(t)) for y in ys]
    return math.sqrt(sum((u - e) ** 2 for u, e in zip(us, exact)) / sum(e ** 2 for e in exact))


def errors(term, spacing):
    """{time: L2 error} of a run with the viscous term and the spacing, written every 0.025 s."""
    case = temporary_case("verification/poiseuille", "poiseuille_%s_%g" % (term, spacing))
    set_entry(case, "system/sphSchemes", "viscousTerm", term)
    set_entry(case, "system/particleGenDict", "spacing", "%g" % spacing)
    set_entry(case, "system/controlDict", "writeInterval", "0.025")
    set_entry(case, "system/controlDict", "writeVtk", "no")
    run("particleGen", case)
    log = run("granularSPHFoam", case)
    check("End" in log, "%s, %g m: the run ends with End" % (term, spacing))
    return {t: l2_error(case, t) for t in times(case)[1:]}


def worst(found, start, end):
    """The write between start and end (s) whose error is largest, and that error."""
    within = [t for t in found if start - 1e-9 <= float(t) <= end + 1e-9]
    time = max(within, key=found.get)
    return time, found[time]


for term in ("laminar", "stressTensor"):
    found = errors(term, 0.005)
    last = max(found, key=float)
    start_time, start_error = worst(found, 0.025, 1.0)
    steady_time, steady_error = worst(found, 1.0, 1.5)
    print("%s: L2 against the series %.4f at 0.025 s, %.4f at 0.05 s, %.4f at %s s"
          % (term, found["0.025"], found["0.05"], found[last], last))
    check(start_error < 0.02, "%s: the start-up within 2 %% of the series at every write to 1 s (worst %.4f at %s s)"
          % (term, start_error, start_time))
    check(abs(float(last) - 1.5) < 1e-9 and steady_error < 0.02,
          "%s: the steady profile within 2 %% at every write from 1 s to 1.5 s (worst %.4f at %s s)"
          % (term, steady_error, steady_time))
    if term == "laminar":
        coarse = errors(term, 0.01)
        check(coarse["0.05"] > found["0.05"] and coarse[last] > found[last],
              "laminar: the error falls from 10 to 20 particles across (0.05 s: %.4f to %.4f; %s s: %.4f to %.4f)"
              % (coarse["0.05"], found["0.05"], last, coarse[last], found[last]))
