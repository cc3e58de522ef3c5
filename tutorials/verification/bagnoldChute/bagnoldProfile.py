#!/usr/bin/python3
"""The analytical Bagnold profile of a mu(I) layer on a slope (verification.md,
physics check 3; GDR MiDi 2004, Jop et al. 2006) and the measures of a chute
run against it.
  bagnoldProfile.py error   CASE THETA_DEG  print the L2 error of the latest time
  bagnoldProfile.py history CASE THETA_DEG  write CASE/postProcessing/chuteHistory.dat
  bagnoldProfile.py summary CASE THETA_DEG  print the steady state of the history
  bagnoldProfile.py restState CASE THETA_DEG  write the stress of the layer at rest
                                            (tau_xy = rho0 g sin(theta) (h - z)) into 0/

A chute run is measured by material rows: the particles sorted by height, in
groups of one row's count. Its surface speed is the top row's mean velocity,
its base slip the velocity at the wall surface z = 0 extrapolated linearly
from the two lowest rows (the lowest row itself, at half a spacing, moves at
u(dx/2) even on a no-slip wall), its gap the lowest row's height above
half a spacing."""

import math
import os
import sys

# The field and dictionary readers: through the environment (etc/bashrc)
# wherever the tutorial was copied, or from the source tree it sits in.
sys.path.insert(0, os.path.join(os.environ.get("GSPH_PROJECT_DIR", os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "..")), "bin"))
from gsphDictionary import number, vector  # noqa: E402
from gsphFields import read_time, times, material  # noqa: E402

MU_S, MU_2 = math.tan(math.radians(20.9)), math.tan(math.radians(32.76))
I0, D, RHO0, RHO_I, G = 0.279, 1.15e-3, 1550.0, 2500.0, 9.81

# A layer is steady once its depth-averaged speed stays within this fraction
# of its mean over the rest of the run.
STEADY_TOLERANCE = 0.01


def profile(theta, depth):
    """u(z) = 2/3 (I/d) sqrt(rho0 g cos(theta)/rho_I) (h^1.5 - (h - z)^1.5)."""
    i_theta = I0 * (math.tan(theta) - MU_S) / (MU_2 - math.tan(theta))
    scale = 2.0 / 3.0 * i_theta / D * math.sqrt(RHO0 * G * math.cos(theta) / RHO_I)
    return lambda z: scale * (depth ** 1.5 - (depth - min(max(z, 0.0), depth)) ** 1.5)


def depth_of(case):
    """Layer depth: the material block's height in system/particleGenDict."""
    return vector(os.path.join(case, "system", "particleGenDict"), "max", within="blocks")[1]


def spacing_of(case):
    """The particle spacing in constant/particleProperties."""
    return number(os.path.join(case, "constant", "particleProperties"), "spacing")


def l2_error(case, theta, name=None):
    """L2 error of the material velocity of time name (default latest) against the profile."""
    u = profile(theta, depth_of(case))
    fields = read_time(case, name or times(case)[-1])
    pos, vel = material(fields, "position"), material(fields, "velocity")
    num = sum((v[0] - u(p[1])) ** 2 for p, v in zip(pos, vel))
    return math.sqrt(num / sum(u(p[1]) ** 2 for p in pos)), max(v[0] for v in vel), u(depth_of(case))


def state(case, theta, name):
    """The measures of time name: surface and mean speed, L2 error, slip, gap, |v_y|."""
    depth, dx = depth_of(case), spacing_of(case)
    u = profile(theta, depth)
    fields = read_time(case, name)
    pos, vel = material(fields, "position"), material(fields, "velocity")
    per = int(round(len(pos) * dx / depth))
    ranked = sorted(zip(pos, vel), key=lambda pv: pv[0][1])
    rows = [ranked[k:k + per] for k in range(0, len(ranked) - per + 1, per)]
    y = [sum(p[1] for p, _ in r) / len(r) for r in rows]
    ux = [sum(v[0] for _, v in r) / len(r) for r in rows]
    surface = ux[-1]
    slip = ux[0] - y[0] * (ux[1] - ux[0]) / (y[1] - y[0])
    error = math.sqrt(sum((v[0] - u(p[1])) ** 2 for p, v in zip(pos, vel)) / sum(u(p[1]) ** 2 for p in pos))
    return {
        "time": float(name),
        "surface": surface,
        "mean": sum(v[0] for v in vel) / len(vel),
        "error": error,
        "slip": slip / surface if surface else 0.0,
        "gap": (y[0] - 0.5 * dx) / dx,
        "vy": max(abs(v[1]) for v in vel) / max(abs(surface), 1e-12),
    }


COLUMNS = ("time", "surface", "mean", "error", "slip", "gap", "vy")


def history(case, theta):
    """The measures of every written time after the first."""
    return [state(case, theta, n) for n in times(case)[1:]]


def read_history(case):
    """The rows that `history` wrote to CASE/postProcessing/chuteHistory.dat."""
    rows = []
    for line in open(os.path.join(case, "postProcessing", "chuteHistory.dat")):
        if line.startswith("#"):
            continue
        rows.append(dict(zip(COLUMNS, (float(x) for x in line.split()))))
    return rows


def steady_since(rows):
    """The first time from which the mean speed stays within STEADY_TOLERANCE of its mean
    from there to the end (None if the last write is not), and that mean."""
    for k, row in enumerate(rows):
        rest = [r["mean"] for r in rows[k:]]
        mean = sum(rest) / len(rest)
        if mean > 0 and all(abs(m - mean) <= STEADY_TOLERANCE * mean for m in rest):
            return row["time"], mean
    return None, None


def averaged_profile(case, since, until=None):
    """The time-averaged velocity profile over the written times from since (to until):
    (height, mean speed, count) in bins one spacing high."""
    dx = spacing_of(case)
    sums, counts = {}, {}
    for name in times(case):
        if float(name) < since - 1e-9 or (until is not None and float(name) > until + 1e-9):
            continue
        fields = read_time(case, name)
        for p, v in zip(material(fields, "position"), material(fields, "velocity")):
            k = int(math.floor(p[1] / dx))
            sums[k] = sums.get(k, 0.0) + v[0]
            counts[k] = counts.get(k, 0) + 1
    return [((k + 0.5) * dx, sums[k] / counts[k], counts[k]) for k in sorted(sums)]


def profile_error(case, theta, since, until=None):
    """L2 error of the time-averaged profile from since (to until) against the analytical
    one, each bin weighted by its particle count."""
    u = profile(theta, depth_of(case))
    bins = averaged_profile(case, since, until)
    num = sum(c * (m - u(z)) ** 2 for z, m, c in bins)
    return math.sqrt(num / sum(c * u(z) ** 2 for z, m, c in bins))


def summary(rows, theta, depth):
    """The steady state of a history: since when, and the means and worsts over it."""
    since, _ = steady_since(rows)
    exact = profile(theta, depth)(depth)
    if since is None:
        return {"steadySince": None, "steadyFor": 0.0, "exact": exact}
    steady = [r for r in rows if r["time"] >= since]
    mean = lambda key: sum(r[key] for r in steady) / len(steady)  # noqa: E731
    return {
        "steadySince": since,
        "steadyFor": rows[-1]["time"] - since,
        "exact": exact,
        "surface": mean("surface"),
        "error": mean("error"),
        "worstError": max(r["error"] for r in steady),
        "slip": mean("slip"),
        "worstSlip": max(abs(r["slip"]) for r in steady),
        "worstGap": max(abs(r["gap"]) for r in steady),
        "fastest": max(r["surface"] for r in steady),
    }


def write_scalar_field(path, name, values):
    """Write an ASCII scalarField file."""
    with open(path, "w") as f:
        f.write("FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
                "    class       scalarField;\n    object      %s;\n}\n%d\n(\n" % (name, len(values)))
        for v in values:
            f.write("%.17g\n" % v)
        f.write(")\n")


def write_rest_state(case, theta):
    """The stress of the layer at rest on the slope, tau_xy = rho0 g sin(theta) (h - z)
    (its weight along the slope; the initial density is already hydrostatic), as the
    carried stress of the material particles at time 0; the walls present theirs."""
    depth = depth_of(case)
    fields = read_time(case, "0")
    shear = [RHO0 * G * math.sin(theta) * (depth - p[1]) if k == 0 else 0.0
             for p, k in zip(fields["position"], fields["type"])]
    zero = [0.0] * len(shear)
    for name, values in (("stressXX", zero), ("stressXY", shear), ("stressYY", zero)):
        write_scalar_field(os.path.join(case, "0", name), name, values)


if __name__ == "__main__":
    mode, case, theta = sys.argv[1], sys.argv[2], math.radians(float(sys.argv[3]))
    if mode == "error":
        err, umax, exact = l2_error(case, theta)
        print("L2 error %.4f  surface speed %.4f (analytical %.4f)" % (err, umax, exact))
    elif mode == "restState":
        write_rest_state(case, theta)
    elif mode == "history":
        out = os.path.join(case, "postProcessing", "chuteHistory.dat")
        os.makedirs(os.path.dirname(out), exist_ok=True)
        with open(out, "w") as f:
            f.write("# " + " ".join(COLUMNS) + "   (speeds m/s; error, slip and vy relative to the"
                    " surface speed; gap in spacings)\n")
            for row in history(case, theta):
                f.write(" ".join("%.6g" % row[c] for c in COLUMNS) + "\n")
    else:
        s = summary(history(case, theta), theta, depth_of(case))
        print(" ".join("%s %s" % (k, "%.6g" % v if isinstance(v, float) else v) for k, v in s.items()))
