"""The three granular dam breaks of the study (a = 3.2, 2.4, 0.46) run end to
end at a coarse setting (twice the tutorial spacing, 1.5 tau_c): particleGen,
granularSPHFoam, surfaceSample (and rsmCompare for a = 3.2). Checks that every
output exists and is sane: material mass conserved exactly, the front advanced
beyond l0, the height at the back wall fell (for a = 3.2 and 2.4; for
a = 0.46 it stays, the top left standing), surfaces sampled at every time,
plots and VTK written, a static wedge against the back wall at 1/4 and
1 tau_c and at 1/4 tau_c the failure line meeting the bed within its bin of
the gate (the failure starts next to it), the laws surfaceSample holds the
deposit against those of the scripts' bin/gsphDepositLaws.py (each of their
pieces: a = 0.46 the small-a runout and height, 2.4 the runout between the
two pieces, 3.2 the large-a runout); for a = 0.46 the back of the column
stays static (the largest static wedge of the study) and the surface,
sampled in bins of two spacings, falls towards the front; rsmCompare's
name puts a comparison's results in a folder of their own, and a name that
is not a folder's is refused; surfaceSample and rsmCompare without gnuplot,
surfaceSample with an origin beyond the material and rsmCompare on a surface
cut short are refused, and write nothing. Then RunFunctions' runResolutions (the
tutorials' Allrun -fine) on a coarse a = 2.4 case: the run at a finer
spacing set up and run beside it, both compared with the finer (in
postProcessing/rsmCompareFinest, not the case's own rsmCompare), and their
speed-against-error table (the finest its own reference, RSM zero); called
again, it keeps the finished run and writes the same table."""

import os
import re
import subprocess

from gsphcase import *
import gsphDepositLaws

def failure_line(case, time):
    """The segments of surfaceSample's failure line at a written time (lists of (x, h)) and its bin width."""
    segments, points, width = [], [], None
    for text in open(os.path.join(case, "postProcessing", "surfaceSample", time, "failureLine.dat")):
        if text.startswith("#"):
            found = re.search(r"bins of (\S+) m", text)
            width = float(found.group(1)) if found else width
            continue
        if not text.strip():
            if points:
                segments.append(points)
            points = []
            continue
        points.append(tuple(float(v) for v in text.split()[:2]))
    return segments + ([points] if points else []), width


CASES = {"a3.2": (0.008, 0.053, 0.1696), "a2.4": (0.008, 0.056, 0.1344), "a0.46": (0.006, 0.108, 0.0497)}

for name, (spacing, l0, h0) in CASES.items():
    case = temporary_case("granularDamBreak/" + name)
    tau_c = (h0 / 9.81) ** 0.5
    set_entry(case, "system/particleGenDict", "spacing", str(spacing))
    set_entry(case, "system/controlDict", "endTime", "%.6f" % (1.5 * tau_c))
    # Snapshots within the run (the tutorials' go to 1.7 tau_c).
    set_entry(case, "system/surfaceSampleDict", "snapshotTimes", "(%.6f %.6f)" % (0.25 * tau_c, tau_c))
    run("particleGen", case)
    log = run("granularSPHFoam", case)
    check("End" in log, name + ": solver ends with End")
    if name == "a0.46":
        # The monotonicity check below needs every bin to hold a top particle:
        # bins of one spacing can miss it (h is known to within a spacing), so
        # this case samples in bins of two.
        with open(os.path.join(case, "system", "surfaceSampleDict"), "a") as sample:
            sample.write("binWidth %g;\n" % (2 * spacing))
    run("surfaceSample", case)
    deposit = open(os.path.join(case, "postProcessing", "surfaceSample", "deposit.dat")).read()
    a = float(re.search(r"a = h0/l0 = (\S+)", deposit).group(1))
    for quantity, law in (("runout", gsphDepositLaws.lube_runout), ("height", gsphDepositLaws.lube_height)):
        written_law = float(re.search(r"^%s \S+ (\S+)" % quantity, deposit, re.MULTILINE).group(1))
        check(abs(written_law - law(a)) <= 1e-5 * law(a),
              "%s: the %s law surfaceSample wrote (%g) is gsphDepositLaws' (%g) at a = %g"
              % (name, quantity, written_law, law(a), a))
    written = times(case)
    check(len(written) >= 5, name + ": %d time directories written" % len(written))
    for t in written:
        check(os.path.isfile(os.path.join(case, "postProcessing", "surfaceSample", t, "surface.dat")),
              name + ": surface sampled at " + t)
    for f in ("surfaces.png", "frontHeight.png"):
        check(os.path.getsize(os.path.join(case, "postProcessing", "plots", f)) > 1000, name + ": plot " + f)
    check(os.path.isfile(os.path.join(case, "VTK", os.path.basename(case) + ".pvd")), name + ": VTK collection")
    # The failure (verification.md, check 4; Lajeunesse, Monnier & Homsy 2005): at 1/4 tau_c the
    # static base ends on the bed next to the gate (within the line's resolution, one bin: the
    # line ends at a bin's edge), and a static wedge stands against the back wall at 1/4 and 1 tau_c.
    for snapshot_time, label in ((0.25 * tau_c, "1/4"), (tau_c, "1")):
        nearest = min(written, key=lambda t: abs(float(t) - snapshot_time))
        line, bin_width = failure_line(case, nearest)
        check(line and line[0][0][0] == 0.0 and line[0][0][1] >= 2 * spacing,
              "%s: at %s tau_c a static wedge %.3f m high stands against the back wall"
              % (name, label, line[0][0][1] if line else 0.0))
        if label == "1/4":
            foot = line[0][-1][0] if line else -1.0
            check(line and line[0][-1][1] == 0.0 and abs(foot - l0) <= bin_width * (1 + 1e-9),
                  "%s: at 1/4 tau_c the failure line meets the bed at x = %.3f m, within its bin of %g m of "
                  "the gate (l0 = %.3f m)" % (name, foot, bin_width, l0))
    first, last = read_time(case, "0"), read_time(case, written[-1])
    check(sorted(material(first, "mass")) == sorted(material(last, "mass")), name + ": mass conserved exactly")
    front = [l.split() for l in open(os.path.join(case, "postProcessing", "surfaceSample", "front.dat"))
             if l.strip() and not l.startswith("#")]
    L_end, H_end = float(front[-1][2]), float(front[-1][3])
    check(L_end > l0 + 2 * spacing, name + ": front advanced to %.3f m (l0 = %.3f m)" % (L_end, l0))
    H_start = float(front[0][3])
    if h0 / l0 < 0.7:
        # Below a = 0.7 the top of the column is left standing (Lajeunesse,
        # Monnier & Homsy 2005: H_inf = h0 for small a).
        check(abs(H_end - H_start) <= spacing, name + ": back-wall height stays at %.3f m (was %.3f m)"
              % (H_end, H_start))
    else:
        check(H_end < H_start, name + ": back-wall height fell to %.3f m" % H_end)
    if name == "a0.46":
        pos, static = material(last, "position"), material(last, "static")
        back = [s for (x, y), s in zip(pos, static) if x < 0.3 * l0 and y < 0.5 * h0]
        check(sum(back) > 0.8 * len(back), "a0.46: the back of the column is static (%d of %d)" % (sum(back), len(back)))
        surface = [tuple(map(float, l.split()[:2])) for l in
                   open(os.path.join(case, "postProcessing", "surfaceSample", written[-1], "surface.dat"))
                   if l.strip() and not l.startswith("#")]
        check(all(b[1] <= a[1] + spacing for a, b in zip(surface, surface[1:])),
              "a0.46: the surface falls towards the front (within one spacing)")
    if name == "a3.2":
        # The run stops at 1.5 tau_c: the tutorial's times 2 and 3 tau_c are beyond it.
        out = run("rsmCompare", case, expect=1)
        check("beyond the last time" in out and "'times'" in out
              and not os.path.exists(os.path.join(case, "postProcessing", "rsmCompare")),
              "a3.2: rsmCompare refuses times the run did not reach, and writes nothing")
        set_entry(case, "system/rsmCompareDict", "times", "(1 final)")
        out = run("rsmCompare", case)
        check(os.path.isfile(os.path.join(case, "postProcessing", "rsmCompare", "rsmTable.dat"))
              and os.path.isfile(os.path.join(case, "postProcessing", "plots", "rsmCompare_1.png")),
              "a3.2: rsmCompare wrote its table and its overlay at 1 tau_c (plots/rsmCompare_1.png)")
        # A measured reference that is zero everywhere: the RSM is undefined, and the error names its file.
        zero = os.path.join(case, "zero.dat")
        with open(zero, "w") as f:
            f.write("0 0\n0.1 0\n")
        rsm_dict = os.path.join(case, "system", "rsmCompareDict")
        with open(rsm_dict) as f:
            rsm_settings = f.read()
        with open(rsm_dict, "w") as f:
            f.write(rsm_settings.replace('reference   "reference/surfaceSample";', 'references { 1 "zero.dat"; }')
                    .replace("times       (1 final);", "times       (1);"))
        out = run("rsmCompare", case, "-noPlots", expect=1)
        check("zero at every station" in out and zero in out, "a3.2: rsmCompare names the all-zero reference's file")
        # A comparison's name puts its results in a folder of their own; a name that is not a folder's is refused.
        for bad in ("../elsewhere", "..", "", "surfaceSample", "plots"):
            with open(rsm_dict, "w") as f:
                f.write(rsm_settings + 'name "%s";\n' % bad)
            before = snapshot(os.path.join(case, "postProcessing"))
            out = run("rsmCompare", case, "-noPlots", expect=1)
            check("'name'" in out and "line" in out and rsm_dict in out
                  and snapshot(os.path.join(case, "postProcessing")) == before,
                  "a3.2: rsmCompare refuses the name '%s' naming the file, line and key, and writes nothing" % bad)
        with open(rsm_dict, "w") as f:
            f.write(rsm_settings.replace("times       (1 final);", "times       (final);") + "name atRest;\n")
        default = snapshot(os.path.join(case, "postProcessing", "rsmCompare"))
        run("rsmCompare", case, "-noPlots")
        named = open(os.path.join(case, "postProcessing", "atRest", "rsmTable.dat")).read()
        check("t = final" in named and "t = 1 " not in named
              and snapshot(os.path.join(case, "postProcessing", "rsmCompare")) == default,
              "a3.2: rsmCompare named atRest writes its table (final time only) there, rsmCompare's left untouched")
        with open(rsm_dict, "w") as f:
            f.write(rsm_settings)
        # surfaceSample refuses, before it writes anything: a bin width of no use, a snapshot
        # the run did not reach or of the initial conditions (which hold no derived fields),
        # and resampling one time with settings the others lack.
        sample_dict = os.path.join(case, "system", "surfaceSampleDict")
        with open(sample_dict) as f:
            settings = f.read()
        for label, extra, args, words in (
                ("binWidth 1e-12", "binWidth 1e-12;\n", (), ("'binWidth'", "1e-12")),
                ("a snapshot after the run", "snapshotTimes (0.04 5);\n", (), ("'snapshotTimes'", "beyond")),
                ("a snapshot of the initial conditions", "snapshotTimes (0 0.04);\n", (),
                 ("initial conditions", "'static'", os.path.join(case, "0"))),
                ("one time resampled in other bins", "binWidth %g;\n" % (2 * spacing), ("-time", written[-1]),
                 ("other settings", "without -time")),
                ("an origin beyond the material", "origin (5 0);\n", (), ("'origin'", "no material particle"))):
            with open(sample_dict, "w") as f:
                f.write(settings.replace("snapshotTimes", "// snapshotTimes") if "snapshot" in label else settings)
                f.write(extra)
            before = snapshot(os.path.join(case, "postProcessing"))
            out = run("surfaceSample", case, "-noPlots", *args, expect=1)
            added, removed, changed = snapshot_changes(before, snapshot(os.path.join(case, "postProcessing")))
            check(all(w in out for w in words) and not (added or removed or changed),
                  "a3.2: surfaceSample with %s is refused (%s), and nothing is written (added %s, changed %s)"
                  % (label, " ".join(words), added[:3], changed[:3]))
        with open(sample_dict, "w") as f:
            f.write(settings)
        # Without gnuplot on PATH the plots cannot be made: refused before any data is written.
        for app, args in (("surfaceSample", ()), ("rsmCompare", ())):
            before = snapshot(os.path.join(case, "postProcessing"))
            out = run(app, case, *args, expect=1, env={"PATH": BIN})
            check("gnuplot is needed" in out and "-noPlots" in out
                  and snapshot(os.path.join(case, "postProcessing")) == before,
                  "a3.2: %s without gnuplot is refused before it writes anything (%s)" % (app, out.strip()[-160:]))
        # A sampled surface cut short (a copy interrupted, a full disk) is refused naming it.
        surface = os.path.join(case, "postProcessing", "surfaceSample", written[-1], "surface.dat")
        with open(surface) as f:
            whole = f.read()
        with open(surface, "w") as f:
            f.write(whole[:whole.rindex("\n", 0, len(whole) * 3 // 4) + 1])
        out = run("rsmCompare", case, "-noPlots", expect=1)
        check("cut short" in out and surface in out, "a3.2: rsmCompare refuses a surface.dat cut short, naming it (%s)"
              % out.strip()[-200:])
        with open(surface, "w") as f:
            f.write(whole)

# RunFunctions' runResolutions, as `Allrun -fine` calls it after its own run: the a = 2.4 case at 8 mm
# (runApplication, as Allrun runs it) and again at 6 mm,
# each to 3.2 tau_c, both against the finer by rsmCompare at 1, 2, 3 tau_c and final, and the table:
# the finest run's RSM is zero at every time (it is its own reference), the coarser one's is not.
case = temporary_case("granularDamBreak/a2.4", "a2.4resolutions")
tau_c = (0.1344 / 9.81) ** 0.5
set_entry(case, "system/particleGenDict", "spacing", "0.008")
set_entry(case, "system/controlDict", "endTime", "%.6f" % (3.2 * tau_c))
set_entry(case, "system/controlDict", "writeVtk", "no")
set_entry(case, "system/surfaceSampleDict", "snapshotTimes", "(%.6f)" % tau_c)
proc = subprocess.run(["bash", "-c", '. "%s/bin/RunFunctions" && runApplication particleGen '
                       '&& runApplication granularSPHFoam && runApplication surfaceSample -noPlots '
                       '&& runResolutions 0.006' % ROOT], cwd=case, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
out = proc.stdout.decode(errors="replace")
table = os.path.join(case, "postProcessing", "speedErrorTable.dat")
rows = {l.split()[0]: l.split() for l in open(table) if not l.startswith("#")} if os.path.isfile(table) else {}
check(proc.returncode == 0 and set(rows) == {".", "spacing0.006"},
      "runResolutions 0.006: the case and spacing0.006 in the table (%s)" % out.strip()[-200:])
if rows:
    check(rows["spacing0.006"][7:11] == ["0.0000"] * 4 and all(float(v) > 0 for v in rows["."][7:11]),
          "runResolutions: the finest run is its own reference (RSM %s), the 8 mm run is not (%s)"
          % (" ".join(rows["spacing0.006"][7:11]), " ".join(rows["."][7:11])))
    check(float(rows["spacing0.006"][1]) > float(rows["."][1]),
          "runResolutions: the 6 mm run has more particles (%s) than the 8 mm one (%s)"
          % (rows["spacing0.006"][1], rows["."][1]))
    check(os.path.isfile(os.path.join(case, "spacing0.006", "postProcessing", "rsmCompareFinest", "rsmTable.dat"))
          and not os.path.exists(os.path.join(case, "postProcessing", "rsmCompare")),
          "runResolutions: the comparisons with the finest run in postProcessing/rsmCompareFinest, the case's "
          "own rsmCompare folder left alone")
    # Called again (a study that resumes): the finished 6 mm run is kept, the table made again is the same.
    solver_log = os.path.join(case, "spacing0.006", "log.granularSPHFoam")
    stamp, first = os.stat(solver_log).st_mtime_ns, open(table).read()
    proc = subprocess.run(["bash", "-c", '. "%s/bin/RunFunctions" && runResolutions 0.006' % ROOT], cwd=case,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    out = proc.stdout.decode(errors="replace")
    check(proc.returncode == 0 and os.stat(solver_log).st_mtime_ns == stamp and open(table).read() == first,
          "runResolutions again: the finished run kept (not rerun), the same table (%s)" % out.strip()[-200:])
