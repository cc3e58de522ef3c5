#!/usr/bin/env python3
"""Three dimensions, chosen by the case (system/controlDict: dimension 3):
1. the applications in platform/bin run the 3D build for a 3D case (the
   banner says Dimension : 3; the field files record dimension 3), and a
   field file of the other dimension is a clear error naming file and line;
   a cylinder may be cut by a tank face through its axis only: one beside
   the tank or wider than it is refused naming its key;
2. the 3D hydrostatic tank (tutorials/verification/hydrostaticTank3D) at rest
   after 1 s: the pressure at depth d is rho0 g d within 3 % (hydrostatics),
   the largest speed below 1 % of sqrt(g H), no particle leaves, the mass is
   kept; channel3D's widthAveraged finds its surface across the width
   0.3 m high (within 1 %) and reaching the far wall; the same tank halved
   against a symmetry plane at mid-width (0.1 m, four spacings, so the
   mirrored floor continues the floor's rows) is the whole tank's half to
   round-off (each particle's position and pressure), and widthAveraged
   reads its surface as the whole tank's;
3. the axisymmetric quarter column (two symmetry planes) is deterministic
   over thread counts and restarts bit for bit, and a run through the plane
   leaves no particle on the mirrored side; the axisymmetric laws that
   surfaceSample writes for it (its AxisymmetricDepositLaws) are the scripts'
   (bin/gsphDepositLaws.py), which the tutorial's figure draws."""

import math
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gsphcase import (TUTORIALS, case_folder, check, copy_case, hydrostatic_error, material, read_time,  # noqa: E402
                      replace_texts, run, same_time_directory, set_entry, times)
from gsphFields import thickness_front  # noqa: E402
import gsphDepositLaws  # noqa: E402

os.environ.setdefault("OMP_WAIT_POLICY", "passive")
CONTROL = "system/controlDict"


def dispatch_and_mismatch():
    """The case's dimension picks the build; a field of the other dimension is refused."""
    with case_folder("verification/hydrostaticTank3D", "dispatch") as case:
        set_entry(case, CONTROL, "endTime", "0.01")
        set_entry(case, CONTROL, "writeInterval", "0.01")
        out = run("particleGen", case)
        check(re.search(r"Dimension\s*:\s*3", out) is not None, "particleGen ran its 3D build (banner)")
        with open(os.path.join(case, "0", "position"), "rb") as f:
            check(b"dimension   3;" in f.read(), "0/position records dimension 3")
        out = run("granularSPHFoam", case)
        check(re.search(r"Dimension\s*:\s*3", out) is not None, "granularSPHFoam ran its 3D build (banner)")
        check(len(read_time(case, times(case)[-1])["position"][0]) == 3, "positions have three components")

        # The same case declared 2-D (with a 2-D g): the 2-D build reads the 3-D fields and refuses them.
        set_entry(case, CONTROL, "dimension", "2")
        set_entry(case, CONTROL, "startFrom", "startTime")
        out = run("granularSPHFoam", case, expect=1)
        check("expected a vector of 2 components" in out and "physicalProperties" in out,
              "the 2-D build refuses the 3-D g, naming the file")
        set_entry(case, "constant/physicalProperties", "g", "(0 -9.81)")
        out = run("granularSPHFoam", case, expect=1)
        check("written by a 3-D case" in out and "2-D build" in out and "/0/" in out
              and "line 7" in out, "a 3-D field read by the 2-D build is refused, naming file and line")
        set_entry(case, CONTROL, "dimension", "4")
        out = run("granularSPHFoam", case, expect=1)
        check("dimension" in out and "controlDict" in out, "dimension 4 is refused, naming the key and file")


def cylinders_in_the_tank():
    """A cylinder may be cut by a tank face through its axis (the axisymmetric
    tutorial's quarter column), by no other: one beside the tank, or wider than
    it, is refused naming its key, and particleGen writes nothing."""
    with case_folder("granularDamBreak/axisymmetricColumn", "cylinders") as case:
        dict_file = os.path.join(case, "system", "particleGenDict")
        set_entry(case, "system/particleGenDict", "spacing", "0.008")
        run("particleGen", case)
        check(os.path.isdir(os.path.join(case, "0")), "the quarter column about the tank's corner is made")
        shutil.rmtree(os.path.join(case, "0"))
        with open(dict_file) as f:
            text = f.read()
        for label, old, new in (("beside the tank", "centre  (0 0 0);", "centre  (1 1 0);"),
                                ("wider than the tank", "radius  0.03;", "radius  5;")):
            with open(dict_file, "w") as f:
                f.write(text.replace(old, new))
            out = run("particleGen", case, expect=1)
            check("not inside the tank" in out and "'blocks/column/centre'" in out
                  and not os.path.exists(os.path.join(case, "0")),
                  "a cylinder %s is refused naming its key, and nothing is written" % label)


def halve_tank(case):
    """The hydrostatic tank's case as its half y < 0.1 m against a symmetry plane at y = 0.1 m."""
    replace_texts(case, "system/particleGenDict",
                  (("max (0.4 0.2 0.4);", "max (0.4 0.1 0.4);"), ("max (0.4 0.2 0.3);", "max (0.4 0.1 0.3);"),
                   ("walls   (left right back front bottom);", "walls   (left right back bottom);")))
    with open(os.path.join(case, "constant", "boundaryProperties"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; object boundaryProperties; }\n"
                "symmetryPlane { y 0.1; }\n")


def hydrostatic():
    """The 3D tank at rest: hydrostatic pressure, no motion, no leak, mass kept; the same for its
    half, whose every particle is where its partner in the whole tank is (the particle of the same
    lattice site), with its pressure, to round-off."""
    spacing = 0.025
    whole, half = hydrostatic_tank(False), hydrostatic_tank(True)
    site = lambda x: tuple(int(round(c / spacing - 0.5)) for c in x)  # noqa: E731
    partner = {site(x): (x, p) for x, p in whole}
    offset, worst = 0.0, 0.0
    for x, p in half:
        y, q = partner[site(x)]
        offset = max(offset, max(abs(a - b) for a, b in zip(x, y)))
        worst = max(worst, abs(p - q))
    # The same to round-off (measured 6e-15 m and 2e-10 Pa): 1e-10 m, and 1e-6 Pa, 3e-10 of rho0 g H.
    check(offset < 1e-10, "every particle of the half tank lies where its whole-tank partner does (within %.2g m)"
          % offset)
    check(worst < 1e-6, "every particle of the half tank has its whole-tank partner's pressure (within %.2g Pa)"
          % worst)


def hydrostatic_tank(half):
    """The 3D tank (half: its half against a symmetry plane at mid-width) at rest; returns the
    material's (position, pressure) at the end."""
    rho0, g, depth = 1000.0, 9.81, 0.3
    width = 0.1 if half else 0.2
    with case_folder("verification/hydrostaticTank3D", "half" if half else None) as case:
        set_entry(case, CONTROL, "writeVtk", "no")
        if half:
            halve_tank(case)
        run("particleGen", case)
        out = run("granularSPHFoam", case)
        check("End" in out, "the 3D tank runs to its end time")
        fields = read_time(case, times(case)[-1])
        pos, p = material(fields, "position"), material(fields, "pressure")
        speed = max(material(fields, "speed"))
        check(speed < 0.01 * math.sqrt(g * depth), "max speed %.2e below 1 %% of sqrt(g H)" % speed)
        check(all(0 <= x <= 0.4 and 0 <= y <= width and 0 <= z <= depth + 0.03 for x, y, z in pos),
              "every particle stays inside the tank")
        # Depth bands away from the free surface and the walls (but for the plane).
        worst = hydrostatic_error(pos, p, rho0, g, 0.025, (0.05, 0.1, 0.15, 0.2), 0.05,
                                  lambda x: 0.05 < x[0] < 0.35 and 0.05 < x[1] < 0.15)
        check(worst < 0.03, "pressure within 3 %% of rho0 g d (worst %.4f)" % worst)
        check(sorted(material(read_time(case, "0"), "mass")) == sorted(material(fields, "mass")),
              "every particle keeps its mass")
        width_averaged(case, depth, 0.4)
        return list(zip(pos, p))


def width_averaged(case, depth, length):
    """channel3D's widthAveraged on the tank at rest: the surface across the width (the median of
    the layers' tops) is depth high, and it and every layer reach the far wall (length); and the
    front it takes from gsphFields.thickness_front is interpolated between bin centres (a profile 0.05, 0.03, 0.01 m thick in bins of 0.01 m
    falls through 0.02 m half-way between the centres at 0.025 and 0.035 m)."""
    script = os.path.join(TUTORIALS, "granularDamBreak", "channel3D", "widthAveraged")
    front = thickness_front([0.05, 0.05, 0.03, 0.01], 0.01, 0.02)
    check(abs(front - 0.03) < 1e-12, "the front is interpolated between bin centres (%.6g m)" % front)
    with open(os.path.join(case, "system", "surfaceSampleDict"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; object surfaceSampleDict; }\n"
                "frontThickness 0.1;\n")
    out = subprocess.run([sys.executable, script], cwd=case, capture_output=True, text=True, timeout=300)
    check(out.returncode == 0, "widthAveraged runs on the 3D tank: " + out.stderr.strip())
    text = open(os.path.join(case, "postProcessing", "widthAveraged.dat")).read()
    height = float(re.search(r"^widthAveragedHeight (\S+)", text, re.MULTILINE).group(1))
    fronts = [float(v) for v in re.findall(r"^(?:widthAveragedFront|layerFront \d+) (\S+)", text, re.MULTILINE)]
    # The water is compressed by rho0 g depth / (rho0 c0^2) at the floor, under 1 %.
    check(abs(height - depth) < 0.01 * depth, "the surface across the width at %.5g m against %g m" % (height, depth))
    check(len(fronts) == 5 and all(abs(f - length) < 1e-9 for f in fronts),
          "the layer reaches the far wall in the average and in every layer: %s" % fronts)


def determinism_and_restart():
    """The quarter column: 1 and 2 threads, and a restart at half time, bit for bit."""
    end, half = "0.02", "0.01"
    with case_folder("granularDamBreak/axisymmetricColumn", "base") as base:
        top = os.path.dirname(base)
        set_entry(base, "system/particleGenDict", "spacing", "0.005")
        set_entry(base, CONTROL, "writeInterval", half)
        set_entry(base, CONTROL, "writeVtk", "no")
        set_entry(base, CONTROL, "endTime", end)
        run("particleGen", base)
        one = copy_case(base, top, "t1")
        run("granularSPHFoam", one, threads=1)
        two = copy_case(base, top, "t2")
        run("granularSPHFoam", two, threads=2)
        check(times(one) == ["0", half, end], "the run wrote 0 %s %s (%s)" % (half, end, " ".join(times(one))))
        same_time_directory(os.path.join(one, end), os.path.join(two, end), "1 and 2 threads at %s" % end)
        resumed = copy_case(base, top, "resumed")
        set_entry(resumed, CONTROL, "endTime", half)
        run("granularSPHFoam", resumed)
        set_entry(resumed, CONTROL, "endTime", end)
        out = run("granularSPHFoam", resumed)
        check(re.search(r"Starting from time %s:" % re.escape(half), out) is not None,
              "the resumed run started from %s" % half)
        same_time_directory(os.path.join(one, end), os.path.join(resumed, end), "restart at %s" % half)
        pos = material(read_time(one, end), "position")
        check(all(x >= 0 and y >= 0 for x, y, _ in pos), "no material particle beyond the symmetry planes")
        start = max(math.hypot(x, y) for x, y, _ in material(read_time(one, "0"), "position"))
        now = max(math.hypot(x, y) for x, y, _ in pos)
        check(now > start, "the column has started to spread (outermost radius %.4f m, %.4f m at 0)" % (now, start))
        set_entry(one, "system/surfaceSampleDict", "snapshotTimes", "()")  # beyond this short run
        run("surfaceSample", one, "-noPlots")
        deposit = open(os.path.join(one, "postProcessing", "surfaceSample", "deposit.dat")).read()
        a = float(re.search(r"a = h0/R0 = (\S+)", deposit).group(1))
        for quantity, law in (("runout", gsphDepositLaws.lube_axisymmetric_runout),
                              ("height", gsphDepositLaws.lajeunesse_axisymmetric_height)):
            written = float(re.search(r"^%s \S+ (\S+)" % quantity, deposit, re.MULTILINE).group(1))
            check(abs(written - law(a)) <= 1e-5 * law(a),
                  "the axisymmetric %s law surfaceSample wrote (%g) is gsphDepositLaws' (%g) at a = %g"
                  % (quantity, written, law(a), a))


dispatch_and_mismatch()
cylinders_in_the_tank()
hydrostatic()
determinism_and_restart()
