#!/usr/bin/env python3
"""The tutorials' setup scripts and the dictionary module they share
(bin/gsphDictionary.py), without running a solver:
1. gsphDictionary reads an entry, a number, a list inside a named block and
   inside a block within a block (comments ignored; neither a longer key of
   the same ending nor the same word in another entry's value taken for
   it), replaces an entry keeping its indentation and comments (an inline
   one too) or appends it, replaces exactly one match of a pattern; a
   missing key, block or pattern exits non-zero naming the file and the key;
2. the aspect-ratio sweep's sweepRun sets a column up from the a3.2
   tutorial: spacing, fitBoxes, the column l0 x a l0 with l0 = max(0.05,
   0.1/a), the tank 1.4 times Lube et al.'s runout long, c0 = 10 sqrt(2 g
   h0) rounded up (at least 20), 15 tau_c of end time; channelW<width>
   sets the side walls' width, planeStrain turns them off, an unknown model
   is refused naming the valid ones, and no folder is made for it;
3. the axisymmetric tutorial's columnRun sets R0 = max(0.03, 0.06/a), h0 =
   a R0 and 12 tau_c;
4. the chute's chuteRun sets gravity in the frame of the slope, the spacing
   depth/across and the end time, and refuses an unknown setting before it
   makes the folder;
5. the 3D channel's wallFrictionRun gives the 3D walls of particles the
   angle asked and 5 tau_c of end time, and the 2D width-averaged walls the
   angle and the spacing (plane strain at 0), leaves a folder already set
   up as it is (the sweep resumes), and refuses an unknown model or an
   angle outside [0, 90) naming what it takes, before it makes the
   folder; its half channel (3Dhalf<spacing>) has the spacing, the tank and
   the column ending at W/2, no front wall, and a symmetry plane at W/2;
   with a<A> (3Dhalf0.004a1.2) the column is the aspect-ratio sweep's
   (l0 = max(0.05, 0.1/a), h0 = a l0), the tank and gate 3 cm above it to
   the next cm, the gate at l0, writes every tau_c/4 and 10 tau_c of end
   time of that column, and a column taller than the tutorial's or too
   long for its runout to fit the tank is refused, no folder made;
6. every tutorial's Allrun (and the treatment study) refuses an option it does not take, and
   channel3D's a bad angle after a good one, or a bad spacing after a
   good one or a bad or too tall column (-halfWidth), before it runs or writes
   anything, and prints its usage for -help; every Allclean refuses an
   argument and removes nothing;
7. channel3D's widthAveraged, on a time without positions, names the
   missing field instead of ending in a traceback;
8. the sweep's sweepTable and the axisymmetric tutorial's columnTable print
   a run's deposit beside the laws (Lube et al. 2005 and Lajeunesse et al.
   2005 at a = 3.2 from bin/gsphDepositLaws.py; the column's from
   deposit.dat, with its spacing), and a run without deposit.dat, or a deposit.dat without an
   entry, exits naming the file and the entry (bin/gsphResults.py), with no
   traceback; bin/speedErrorTable prints a run's row with the RSMs of the
   comparison -rsm names, wherever it stands, and refuses a bad option;
9. bin/depositLawCurves samples the laws over the range asked, each break
   point from both sides (Lajeunesse et al.'s runout jump at a = 3 and Lube
   et al.'s height jump at 1.15 drawn as jumps), the exponents of Balmforth
   & Kerswell through Lube et al.'s runout at a = 3.2, and refuses an
   unknown kind or a bad range naming what it takes (a range where a law or
   the aspect ratio is not finite too, with no row printed); the sweep's and
   the axisymmetric tutorial's gnuplot figures draw those curves beside a
   table's rows without a gnuplot error."""

import glob
import math
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gsphcase import ROOT, TUTORIALS, check, script, snapshot  # noqa: E402

sys.path.insert(0, os.path.join(ROOT, "bin"))
import gsphDictionary  # noqa: E402

DICTIONARY = """FoamFile { version 2.0; format ascii; class dictionary; object testDict; }
// spacing 9; a commented entry
/* spacing 8;
   a commented block */
maxspacing  7;
walls       (left right back front bottom);
wallGroups  { back 3; front 3; }
spacing     0.004;  // the particle spacing
tank
{
    min     (0 0 0);
    max     (0.3 0.045 0.2);
}
blocks
{
    column { min (0 0 0); max (0.053 0.045 0.1696); }
}
boundaries { floor { group 1; motion fixed; wall coulomb; muW 0.3; } }
"""


def dictionary_module(top):
    path = os.path.join(top, "testDict")
    with open(path, "w") as f:
        f.write(DICTIONARY)
    check(gsphDictionary.number(path, "spacing") == 0.004,
          "entry: the value, not a commented one nor maxspacing's")
    check(gsphDictionary.number(path, "back") == 3, "entry: a key, not the same word in another entry's value")
    check(gsphDictionary.entry(path, "width", required=False) is None
          and gsphDictionary.entry(path, "spacing", required=False) == "0.004",
          "entry: an optional key missing is None, one present its value")
    check(gsphDictionary.vector(path, "max", within="tank") == [0.3, 0.045, 0.2], "vector: a list inside a block")
    check(gsphDictionary.vector(path, "max", within="blocks") == [0.053, 0.045, 0.1696],
          "vector: a list inside a block inside a block")
    gsphDictionary.set_entry(path, "spacing", "0.002")
    gsphDictionary.set_entry(path, "min", "(1 1 1)")
    gsphDictionary.set_entry(path, "muW", "0.5")
    gsphDictionary.set_entry(path, "fitBoxes", "yes")
    text = open(path).read()
    check("spacing     0.002;  // the particle spacing" in text and "    min     (1 1 1);" in text
          and "wall coulomb; muW 0.5; }" in text and text.endswith("fitBoxes yes;\n"),
          "set_entry: replaces keeping the layout, indentation and comments, inline entries too, appends a new key")
    check(gsphDictionary.entry(path, "maxspacing") == "7" and "// spacing 9;" in text and "/* spacing 8;" in text,
          "set_entry: a longer key of the same ending and the commented entries are untouched")
    gsphDictionary.edit(path, r"max\s+\(0\.3 ", "max     (0.5 ")
    check(gsphDictionary.vector(path, "max", within="tank")[0] == 0.5, "edit: the one match replaced")
    for call, name in (("number(%r, 'width')" % path, "width"), ("block(%r, 'walls')" % path, "walls"),
                       ("edit(%r, 'nothing here', '')" % path, "nothing here")):
        code, out = script("-c", "import sys; sys.path.insert(0, %r); import gsphDictionary; gsphDictionary.%s"
                           % (os.path.join(ROOT, "bin"), call))
        check(code != 0 and path in out and name in out,
              "%s: exits %d naming the file and '%s' (%s)" % (call.split("(")[0], code, name, out.strip()))


def sweep_run(top):
    sweep = os.path.join(TUTORIALS, "granularDamBreak", "aspectRatioSweep", "sweepRun")
    a, spacing = 7.0, 0.002
    case = os.path.join(top, "sweep")
    code, out = script(sweep, case, "%g" % a, "channelW0.09", "%g" % spacing)
    check(code == 0, "sweepRun sets up a = 7, channelW0.09, 2 mm (%s)" % out.strip())
    gen = os.path.join(case, "system", "particleGenDict")
    l0 = max(0.05, 0.1 / a)
    h0 = a * l0
    lube = 1.9 * a ** (2.0 / 3.0)
    check(gsphDictionary.number(gen, "spacing") == spacing and gsphDictionary.entry(gen, "fitBoxes") == "yes",
          "sweepRun: the spacing and fitBoxes")
    check(gsphDictionary.entry(os.path.join(case, "system", "sphSchemes"), "wallContact", required=False)
          in (None, "yes"), "sweepRun: the walls' contact on (the default)")
    tank = gsphDictionary.vector(gen, "max", within="tank")
    check(0 <= tank[0] - 1.4 * l0 * (1 + lube) < 0.02 + 1e-9 and tank[1] >= h0 + 0.03,
          "sweepRun: the tank %.3f m long (1.4 (1 + Lube's %.3f) l0 = %.3f m, rounded up to 0.02 m) and %.3f m "
          "high (column %.3f m)"
          % (tank[0], lube, 1.4 * l0 * (1 + lube), tank[1], h0))
    column = gsphDictionary.text(gen)
    check(("max     (%g %g);" % (l0, h0)) in column, "sweepRun: the column l0 = %g by h0 = %g m" % (l0, h0))
    physical = os.path.join(case, "constant", "physicalProperties")
    c0 = gsphDictionary.number(physical, "c0")
    check(c0 == max(20.0, math.ceil(10 * math.sqrt(2 * 9.81 * h0))), "sweepRun: c0 = %g m/s" % c0)
    end = gsphDictionary.number(os.path.join(case, "system", "controlDict"), "endTime")
    check(abs(end - 15 * math.sqrt(h0 / 9.81)) < 1e-5, "sweepRun: endTime 15 tau_c (%g s)" % end)
    walls = os.path.join(case, "constant", "sidewallProperties")
    check(gsphDictionary.entry(walls, "sidewallFriction") == "coulomb"
          and gsphDictionary.number(walls, "width", within="coulombCoeffs") == 0.09,
          "sweepRun: channelW0.09 keeps the coulomb side walls, 0.09 m apart")
    plane = os.path.join(top, "plane")
    code, out = script(sweep, plane, "1.2", "planeStrain", "0.004")
    check(code == 0 and gsphDictionary.entry(os.path.join(plane, "constant", "sidewallProperties"),
                                             "sidewallFriction") == "none",
          "sweepRun: planeStrain turns the side walls off")
    bad = os.path.join(top, "bad")
    code, out = script(sweep, bad, "1.2", "channels", "0.004")
    check(code != 0 and "channel" in out and "planeStrain" in out and not os.path.exists(bad),
          "sweepRun: an unknown model is refused naming the valid ones, no folder made (%s)" % out.strip())
    refuses_numbers(sweep, bad, (("0", "channel", "0.004"), "A", "'0'"), (("-1", "channel", "0.004"), "A", "'-1'"),
                    (("1.2", "channel", "4mm"), "SPACING", "'4mm'"), (("1.2", "channel", "nan"), "SPACING", "'nan'"))


def refuses_numbers(setup, case, *calls):
    """Each (arguments, name, found) of calls makes setup exit non-zero naming the argument and the value
    it found, before it makes case."""
    for args, name, found in calls:
        code, out = script(setup, case, *args)
        check(code != 0 and ("%s is a positive number" % name) in out and found in out and not os.path.exists(case),
              "%s %s: refused naming %s, no folder made (%s)"
              % (os.path.basename(setup), " ".join(args), name, out.strip()[-120:]))


def column_run(top):
    column = os.path.join(TUTORIALS, "granularDamBreak", "axisymmetricColumn", "columnRun")
    a = 4.0
    case = os.path.join(top, "column")
    code, out = script(column, case, "%g" % a)
    check(code == 0, "columnRun sets up a = 4 (%s)" % out.strip())
    r0 = max(0.03, 0.06 / a)
    h0 = a * r0
    gen = os.path.join(case, "system", "particleGenDict")
    check(gsphDictionary.text(gen).count("radius  %g;" % r0) == 1 and ("height  %g;" % h0) in gsphDictionary.text(gen),
          "columnRun: R0 = %g m, h0 = %g m" % (r0, h0))
    end = gsphDictionary.number(os.path.join(case, "system", "controlDict"), "endTime")
    check(abs(end - 12 * math.sqrt(h0 / 9.81)) < 1e-5, "columnRun: endTime 12 tau_c (%g s)" % end)
    lube = 1.6 * a ** 0.5
    extent = gsphDictionary.vector(gen, "max", within="tank")[0]
    check(0 <= extent - 1.4 * r0 * (1 + lube) < 0.01 + 1e-9,
          "columnRun: the quarter tank %.3f m wide (1.4 (1 + Lube's 2004 %.3f) R0, rounded up to 0.01 m)"
          % (extent, lube))
    refuses_numbers(column, os.path.join(top, "badColumn"), (("0",), "A", "'0'"), (("2", "inf"), "SPACING", "'inf'"))


def chute_run(top):
    chute = os.path.join(TUTORIALS, "verification", "bagnoldChute", "chuteRun")
    case = os.path.join(top, "chute")
    code, out = script(chute, case, "23", "10", "endTime", "4")
    check(code == 0, "chuteRun sets up 23 deg, 10 across (%s)" % out.strip())
    g = gsphDictionary.vector(os.path.join(case, "constant", "physicalProperties"), "g")
    theta = math.radians(23)
    check(abs(g[0] - 9.81 * math.sin(theta)) < 1e-5 and abs(g[1] + 9.81 * math.cos(theta)) < 1e-5,
          "chuteRun: gravity in the frame of the slope (%g %g)" % tuple(g))
    spacing = gsphDictionary.number(os.path.join(case, "system", "particleGenDict"), "spacing")
    check(abs(spacing - 0.002) < 1e-9, "chuteRun: the spacing 0.02 m / 10 (%g)" % spacing)
    check(gsphDictionary.number(os.path.join(case, "system", "controlDict"), "endTime") == 4, "chuteRun: endTime 4")
    refused = os.path.join(top, "chute2")
    code, out = script(chute, refused, "23", "10", "slope", "4")
    check(code != 0 and "slope" in out and "endTime" in out and not os.path.exists(refused),
          "chuteRun: an unknown setting is refused naming the valid ones, no folder made (%s)" % out.strip())


def width_averaged_missing_field(top):
    """channel3D's widthAveraged on a time without positions: it names the field, no traceback."""
    case = os.path.join(top, "widthAveraged")
    shutil.copytree(os.path.join(TUTORIALS, "granularDamBreak", "channel3D", "system"), os.path.join(case, "system"))
    os.makedirs(os.path.join(case, "0.01"))
    with open(os.path.join(case, "0.01", "type"), "w") as f:
        f.write("FoamFile\n{\n    version 2.0;\n    format ascii;\n    class labelField;\n    object type;\n}\n\n"
                "2\n(\n0\n1\n)\n")
    proc = subprocess.run([os.path.join(TUTORIALS, "granularDamBreak", "channel3D", "widthAveraged")], cwd=case,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=dict(os.environ, GSPH_PROJECT_DIR=ROOT))
    out = proc.stdout.decode(errors="replace")
    check(proc.returncode == 1 and "no field 'position'" in out and "Traceback" not in out,
          "widthAveraged without positions: names the field, no traceback (%s)" % out.strip()[-200:])


def table_scripts(top):
    """The sweep's and the axisymmetric tutorial's tables read a run's deposit.dat: they print the sweep's
    laws and the column's (from deposit.dat) beside the run's deposit, and a run without deposit.dat, or
    one without an entry, exits naming the file (and the entry) with no traceback."""
    reference = os.path.join(TUTORIALS, "granularDamBreak", "a3.2", "reference", "surfaceSample", "deposit.dat")
    text = open(reference).read()
    runs = {"channel_a3.2_s0.004": text, "axisymmetric": text.replace("h0/l0", "h0/R0").replace("l0 = ", "R0 = "),
            "noHeight": "".join(l for l in text.splitlines(True) if not l.startswith("height"))}
    for name, content in runs.items():
        os.makedirs(os.path.join(top, name, "postProcessing", "surfaceSample"))
        with open(os.path.join(top, name, "postProcessing", "surfaceSample", "deposit.dat"), "w") as f:
            f.write(content)
        os.makedirs(os.path.join(top, name, "system"))
        with open(os.path.join(top, name, "system", "particleGenDict"), "w") as f:
            f.write("spacing     0.004;\n")
    sweep = os.path.join(TUTORIALS, "granularDamBreak", "aspectRatioSweep", "sweepTable")
    column = os.path.join(TUTORIALS, "granularDamBreak", "axisymmetricColumn", "columnTable")
    code, out = script(sweep, os.path.join(top, "channel_a3.2_s0.004"))
    row = [l.split() for l in out.splitlines() if l.startswith("channel ")]
    check(code == 0 and len(row) == 1 and row[0][:6] == ["channel", "0.004", "3.2", "2.747", "3.509", "1.533"]
          and row[0][7:9] == ["4.126", "1.592"] and row[0][10:12] == ["4.995", "1.162"],
          "sweepTable: the run's runout 2.747 (farthest 3.509) and height 1.533, Lube's 4.126 and 1.592, "
          "Lajeunesse's 4.995 and 1.162 at a = 3.2 (%s)" % out.strip()[-200:])
    code, out = script(column, os.path.join(top, "axisymmetric"))
    check(code == 0 and "3.2 0.053 2.7474 3.5094 4.1259 -33.4 1.5326 1.5924 -3.8 0.004" in out,
          "columnTable: the run's deposit beside the laws deposit.dat gives, and its spacing (%s)" % out.strip()[-120:])
    for table in (sweep, column):
        missing = os.path.join(top, "noRun")
        code, out = script(table, missing)
        check(code != 0 and os.path.join(missing, "postProcessing", "surfaceSample", "deposit.dat") in out
              and "Traceback" not in out,
              "%s without deposit.dat: exits naming it, no traceback (%s)" % (os.path.basename(table), out.strip()[-160:]))
    code, out = script(column, os.path.join(top, "noHeight"))
    check(code != 0 and "h0/R0" in out and "Traceback" not in out,
          "columnTable on a 2D deposit.dat: names the entry it lacks, no traceback (%s)" % out.strip()[-160:])
    code, out = script(sweep, os.path.join(top, "noHeight"))
    check(code != 0 and "^height" in out and "noHeight" in out and "Traceback" not in out,
          "sweepTable on a deposit.dat without its height: names the file and the entry, no traceback (%s)"
          % out.strip()[-160:])
    speed_error_table(top, os.path.join(top, "channel_a3.2_s0.004"))


def speed_error_table(top, run):
    """bin/speedErrorTable prints a run's row from its solver log, deposit.dat and the comparison -rsm names
    (at the times that comparison has), wherever -rsm stands among the folders; a bad option, -rsm without a
    name, no folder, or runs compared at different times are refused."""
    with open(os.path.join(run, "log.granularSPHFoam"), "w") as f:
        f.write("    particles            : 1164 (material 546, boundary 618)\n    steps                : 24374\n"
                "    wall time            : 6.9 s\n    particle-steps per s : 4.1e+06\n")
    for name, times, rsms in (("rsmCompare", "t=1 t=2 t=3 final", "0.1 0.2 0.3 0.4"),
                              ("rsmCompareFinest", "t=1 t=2 t=3 final", "0.01 0.02 0.03 0.04"),
                              ("twoTimes", "t=1 final", "0.5 0.6")):
        os.makedirs(os.path.join(run, "postProcessing", name))
        with open(os.path.join(run, "postProcessing", name, "rsmTable.dat"), "w") as f:
            f.write("# run particles material %s\nrun 1164 546 %s\n" % (times, rsms))
    table = os.path.join(ROOT, "bin", "speedErrorTable")
    for args, rsms in (((run,), "0.1 0.2 0.3 0.4"), (("-rsm", "rsmCompareFinest", run), "0.01 0.02 0.03 0.04"),
                       ((run, "-rsm", "rsmCompareFinest"), "0.01 0.02 0.03 0.04"), ((run, "-rsm", "twoTimes"), "0.5 0.6")):
        code, out = script(table, *args)
        rows = [l.split() for l in out.splitlines() if not l.startswith("#")]
        labels = "RSM t=1 final" if "twoTimes" in args else "RSM t=1 2 3 final"
        check(code == 0 and len(rows) == 1 and rows[0][1:7] == ["1164", "24374", "6.9", "4.1e+06", "0.198613", "0.0812251"]
              and " ".join(rows[0][7:]) == rsms and out.splitlines()[0].endswith(labels),
              "speedErrorTable %s: the run's row with the RSMs %s (%s)" % (" ".join(args[-2:]), rsms, out.strip()[-200:]))
    other = os.path.join(top, "otherTimes")
    shutil.copytree(run, other)
    shutil.rmtree(os.path.join(other, "postProcessing", "rsmCompare"))
    shutil.copytree(os.path.join(other, "postProcessing", "twoTimes"), os.path.join(other, "postProcessing", "rsmCompare"))
    for args, named in (((run, "-bogus"), "unknown option '-bogus'"), ((run, "-rsm"), "-rsm takes"),
                        ((run, other), "same times"),
                        (("-rsm", "rsmCompare"), "usage"), ((run, "-rsm", "missing"), "missing/rsmTable.dat")):
        code, out = script(table, *args)
        check(code != 0 and named in out and "Traceback" not in out,
              "speedErrorTable %s: refused naming %s, no traceback (%s)" % (" ".join(args[-2:]), named, out.strip()[-160:]))


def law_curves(kind, low, high):
    """The rows (lists of floats) that depositLawCurves prints for kind over [low, high]."""
    code, out = script(os.path.join(ROOT, "bin", "depositLawCurves"), kind, low, high)
    check(code == 0, "depositLawCurves %s %g %g: exit 0 (%s)" % (kind, low, high, out.strip()[-160:]))
    return [[float(v) for v in l.split()] for l in out.splitlines() if not l.startswith("#")]


def figure(script_name, tutorial, tables, top):
    """Run a tutorial's gnuplot script in a postProcessing folder holding tables {file: text}; the png's size."""
    folder = os.path.join(top, tutorial + "Figure", "postProcessing")
    os.makedirs(folder)
    for name, text in tables.items():
        with open(os.path.join(folder, name), "w") as f:
            f.write(text)
    proc = subprocess.run(["gnuplot", os.path.join(TUTORIALS, "granularDamBreak", tutorial, script_name)],
                          cwd=folder, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    out = proc.stdout.decode(errors="replace")
    png = os.path.join(folder, script_name.replace(".gp", ".png"))
    check(proc.returncode == 0 and "error" not in out.lower() and os.path.isfile(png) and os.path.getsize(png) > 0,
          "%s/%s: drawn from %s without an error (%s)" % (tutorial, script_name, " ".join(tables), out.strip()[-200:]))


def deposit_law_figures(top):
    """depositLawCurves over a range: its a axis, its break points, its Balmforth & Kerswell lines, its
    refusals; the sweep's and the axisymmetric tutorial's figures drawn from its curves and their tables."""
    rows = law_curves("plane", 0.4, 15)
    a = [r[0] for r in rows]
    check(a[0] == 0.4 and a[-1] == 15 and all(x < y for x, y in zip(a, a[1:])) and len(rows) >= 200
          and all(len(r) == 7 for r in rows), "plane: %d rows of 7 columns, a rising strictly from 0.4 to 15" % len(rows))
    near = [r[2] for r in rows if abs(r[0] - 1.15) < 1e-6]
    check(len(near) == 3 and near[:2] == [1.15, 1.15] and abs(near[2] - 1.15 ** 0.4) < 1e-6,
          "plane: Lube's height at its break a = 1.15 from both sides, a up to it and a^0.4 just above (%s)" % near)
    at_three = [r[3] for r in rows if abs(r[0] - 3) < 1e-6]
    check(len(at_three) == 3 and abs(at_three[0] - 5.4) < 1e-6
          and all(abs(v - 2.3 * 3 ** (2 / 3)) < 1e-6 for v in at_three[1:]),
          "plane: Lajeunesse's runout jump at a = 3 drawn from both sides, 1.8 a below it, 2.3 a^(2/3) from it (%s)"
          % at_three)
    through = 1.9 * 3.2 ** (2 / 3)
    check(all(abs(r[5] - through * (r[0] / 3.2) ** 0.9) < 1e-6 * r[5]
              and abs(r[6] - through * (r[0] / 3.2) ** 0.65) < 1e-6 * r[6] for r in rows),
          "plane: the slopes 0.9 and 0.65 drawn through Lube's runout at a = 3.2 (%.4f)" % through)
    rows = law_curves("axisymmetric", 0.3, 6)
    check(all(len(r) == 3 for r in rows) and [r[2] for r in rows if r[0] > 0.74] == [0.74] * sum(r[0] > 0.74 for r in rows)
          and any(abs(r[0] - 0.74) < 1e-6 for r in rows),
          "axisymmetric: 3 columns, Lajeunesse's height standing at 0.74 above a = 0.74, the break point drawn")
    for args, named in ((("sideways", "1", "2"), "plane axisymmetric"), (("plane", "0", "2"), "A_MIN"),
                        (("plane", "3", "2"), "below A_MAX"), (("plane", "1"), "usage"),
                        (("plane", "0.5", "1e308"), "not a finite number"),
                        (("axisymmetric", "1e-320", "1"), "not a finite number")):
        code, out = script(os.path.join(ROOT, "bin", "depositLawCurves"), *args)
        check(code == 1 and named in out and "Traceback" not in out and len(out.strip().splitlines()) == 1,
              "depositLawCurves %s: refused naming %s (%s)" % (" ".join(args), named, out.strip()[-160:]))
    for tutorial, table, kind, low, high, gp, data, run in (
            ("aspectRatioSweep", "sweepTable", "plane", 0.4, 15, "sweep.gp", "sweep.dat", "channel_a3.2_s0.004"),
            ("axisymmetricColumn", "columnTable", "axisymmetric", 0.3, 6, "columns.gp", "columns.dat", "axisymmetric")):
        code, rows = script(os.path.join(TUTORIALS, "granularDamBreak", tutorial, table), os.path.join(top, run))
        code_laws, laws = script(os.path.join(ROOT, "bin", "depositLawCurves"), kind, low, high)
        check(code == 0 and code_laws == 0, "%s and depositLawCurves %s: exit 0" % (table, kind))
        figure(gp, tutorial, {data: rows, "laws.dat": laws}, top)


def half_channel(run, case, model):
    """Set up wallFrictionRun's half channel MODEL at 24.8 deg in case; return its particleGenDict
    and the upper corners of its tank and column."""
    code, out = script(run, case, model, "24.8")
    check(code == 0, "wallFrictionRun sets up the half channel %s (%s)" % (model, out.strip()))
    generator = os.path.join(case, "system", "particleGenDict")
    return (generator, gsphDictionary.vector(generator, "max", within="tank"),
            gsphDictionary.vector(generator, "max", within="column"))


def wall_friction_run(top):
    run = os.path.join(TUTORIALS, "granularDamBreak", "channel3D", "wallFrictionRun")
    solid = os.path.join(top, "wall3D")
    code, out = script(run, solid, "3D", "12")
    check(code == 0, "wallFrictionRun sets up 3D at 12 deg (%s)" % out.strip())
    walls = os.path.join(solid, "constant", "boundaryProperties")
    check(gsphDictionary.number(walls, "thetaW", within="sideWalls") == 12, "wallFrictionRun: the 3D side walls at 12 deg")
    control = os.path.join(solid, "system", "controlDict")
    h0 = gsphDictionary.number(control, "referenceLength")
    end = gsphDictionary.number(control, "endTime")
    check(abs(end - 5 * math.sqrt(h0 / 9.81)) < 1e-5, "wallFrictionRun: 3D endTime 5 tau_c (%g s)" % end)
    check(gsphDictionary.entry(control, "writeVtk") == "no"
          and not os.path.exists(os.path.join(solid, "system", "rsmCompareDict")),
          "wallFrictionRun: no VTK and no reference surfaces")
    code, out = script(run, solid, "3D", "35")
    check(code == 0 and gsphDictionary.number(walls, "thetaW", within="sideWalls") == 12
          and not os.path.exists(solid + ".setup"),
          "wallFrictionRun: a folder already set up is left as it is, and no scratch folder stays (%s)" % out.strip())
    half = os.path.join(top, "wallHalf")
    generator, tank, column = half_channel(run, half, "3Dhalf0.002")
    check(gsphDictionary.number(generator, "spacing") == 0.002 and tank == [0.4, 0.0225, 0.2]
          and column == [0.053, 0.0225, 0.1696],
          "wallFrictionRun: the half channel at 2 mm, its tank and column ending at W/2 (%s, %s)" % (tank, column))
    check(gsphDictionary.entry(generator, "walls") == "(left right back bottom)"
          and "front" not in gsphDictionary.block(generator, "wallGroups"),
          "wallFrictionRun: the half channel has no front wall (%s)" % gsphDictionary.entry(generator, "walls"))
    check(gsphDictionary.number(os.path.join(half, "constant", "boundaryProperties"), "y", within="symmetryPlane")
          == 0.0225 and gsphDictionary.number(os.path.join(half, "constant", "boundaryProperties"), "thetaW",
                                              within="sideWalls") == 24.8,
          "wallFrictionRun: the half channel's symmetry plane at y = W/2, its wall at 24.8 deg")
    squat = os.path.join(top, "wallHalfSquat")
    generator, tank, column = half_channel(run, squat, "3Dhalf0.004a1.2")
    gate = [gsphDictionary.number(generator, key, within="gate") for key in ("x", "top")]
    check(abs(column[0] - 0.1 / 1.2) < 1e-6 and column[1:] == [0.0225, 0.1] and tank == [0.4, 0.0225, 0.13]
          and abs(gate[0] - 0.1 / 1.2) < 1e-6 and gate[1] == 0.13,
          "wallFrictionRun: the a = 1.2 column 0.0833 x 0.1 m, the tank and gate to 0.13 m (%s, %s, %s)"
          % (column, tank, gate))
    control = os.path.join(squat, "system", "controlDict")
    tau_c = math.sqrt(0.1 / 9.81)
    check(gsphDictionary.number(control, "referenceLength") == 0.1
          and abs(gsphDictionary.number(control, "endTime") - 10 * tau_c) < 1e-5
          and abs(gsphDictionary.number(control, "writeInterval") - tau_c / 4) < 1e-6,
          "wallFrictionRun: the a = 1.2 column to 10 of its tau_c, written every tau_c/4")
    for model, named in (("3Dhalf0.004a5", "taller than the tutorial's"), ("3Dhalf0.004a0.3", "does not fit")):
        refused = os.path.join(top, "wallRefused")
        code, out = script(run, refused, model, "24.8")
        check(code != 0 and named in out and not os.path.exists(refused) and not os.path.exists(refused + ".setup"),
              "wallFrictionRun: %s is refused naming why, no folder made (%s)" % (model, out.strip()))
    planar = os.path.join(top, "wall2D")
    code, out = script(run, planar, "2D0.002", "20.9")
    check(code == 0, "wallFrictionRun sets up 2D at 2 mm, 20.9 deg (%s)" % out.strip())
    sides = os.path.join(planar, "constant", "sidewallProperties")
    check(gsphDictionary.entry(sides, "sidewallFriction") == "coulomb"
          and gsphDictionary.number(sides, "thetaW") == 20.9 and gsphDictionary.number(sides, "width") == 0.045,
          "wallFrictionRun: the 2D side walls at 20.9 deg, 45 mm apart")
    check(gsphDictionary.number(os.path.join(planar, "system", "particleGenDict"), "spacing") == 0.002,
          "wallFrictionRun: the 2D spacing")
    plane = os.path.join(top, "wallNone")
    code, out = script(run, plane, "2D0.004", "0")
    check(code == 0 and gsphDictionary.entry(os.path.join(plane, "constant", "sidewallProperties"),
                                             "sidewallFriction") == "none",
          "wallFrictionRun: 2D at 0 deg is plane strain (%s)" % out.strip())
    for args, named in ((("2E", "12"), "2D<spacing"), (("3D", "95"), "0 <= THETA < 90")):
        refused = os.path.join(top, "wallRefused")
        code, out = script(run, refused, *args)
        check(code != 0 and named in out and not os.path.exists(refused),
              "wallFrictionRun: %s %s is refused naming what it takes, no folder made (%s)"
              % (args[0], args[1], out.strip()))


def shell(path, *args):
    """Run a tutorial's bash script with args; return (exit code, output)."""
    proc = subprocess.run(["bash", path] + list(args), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          env=dict(os.environ, GSPH_PROJECT_DIR=ROOT))
    return proc.returncode, proc.stdout.decode(errors="replace")


def allrun_options(top):
    for allrun in sorted(glob.glob(os.path.join(TUTORIALS, "*", "Allrun")) + glob.glob(os.path.join(TUTORIALS, "*", "*", "Allrun*"))):
        folder = os.path.dirname(allrun)
        name = os.path.relpath(allrun, TUTORIALS)
        copy = os.path.join(top, "scripts", os.path.relpath(folder, TUTORIALS))
        if not os.path.isdir(copy):
            shutil.copytree(folder, copy, symlinks=True)
        os.makedirs(os.path.join(copy, "postProcessing"), exist_ok=True)
        open(os.path.join(copy, "postProcessing", "kept"), "w").close()
        script_copy = os.path.join(copy, os.path.basename(allrun))
        before = snapshot(copy)
        code, out = shell(script_copy, "-bogus")
        check(code == 1 and "unknown option '-bogus'" in out and snapshot(copy) == before,
              "%s -bogus: refused naming it, nothing run or written (%s)" % (name, out.strip()[-200:]))
        code, out = shell(script_copy, "-help")
        check(code == 0 and out.strip() and "unknown option" not in out and snapshot(copy) == before,
              "%s -help: its usage, nothing run (%s)" % (name, out.strip().splitlines()[:1]))
        clean = os.path.join(copy, "Allclean")
        if os.path.exists(clean):
            code, out = shell(clean, "--dry-run")
            check(code == 1 and "takes no arguments" in out and snapshot(copy) == before,
                  "%s --dry-run: refused, nothing removed" % os.path.relpath(os.path.join(folder, "Allclean"), TUTORIALS))
    # The treatment study (a script beside the collapses, not an Allrun) refuses as they do, before it makes its folder.
    study = os.path.join(top, "scripts", "treatmentStudy")
    shutil.copy(os.path.join(TUTORIALS, "granularDamBreak", "treatmentStudy"), study)
    for args, code_expected, named in ((("-bogus",), 1, "unknown option '-bogus'"), (("-help",), 0, "-resolutions"),
                                       (("one", "two"), 1, "one FOLDER at most")):
        code, out = shell(study, *args)
        check(code == code_expected and named in out and not os.path.exists(os.path.join(top, "scripts", "treatmentStudy.run"))
              and not os.path.exists(os.path.join(top, "scripts", "one")),
              "treatmentStudy %s: exit %d naming %s, no folder made (%s)" % (" ".join(args), code_expected, named,
                                                                            out.strip()[-160:]))
    # The top-level Allrun checks its option before it builds or cleans anything.
    code, out = shell(os.path.join(ROOT, "Allrun"), "-bogus")
    check(code == 1 and "unknown option '-bogus'" in out and "Allwmake" not in out and "Building" not in out,
          "Allrun -bogus: refused before building (%s)" % out.strip()[-200:])
    channel = os.path.join(top, "scripts", "granularDamBreak", "channel3D")
    before = snapshot(channel)
    code, out = shell(os.path.join(channel, "Allrun"), "-wallFrictions", "12", "abc")
    check(code == 1 and "'abc'" in out and snapshot(channel) == before,
          "channel3D/Allrun -wallFrictions 12 abc: refused before the 12 deg runs (%s)" % out.strip()[-200:])
    code, out = shell(os.path.join(channel, "Allrun"), "-halfWidth", "0.004", "0.05")
    check(code == 1 and "'0.05'" in out and snapshot(channel) == before,
          "channel3D/Allrun -halfWidth 0.004 0.05: refused before the 4 mm run (%s)" % out.strip()[-200:])
    for args, named in ((("-halfWidth", "abc", "0.004"), "'abc'"), (("-halfWidth", "a5", "0.004"), "taller")):
        code, out = shell(os.path.join(channel, "Allrun"), *args)
        check(code == 1 and named in out and snapshot(channel) == before,
              "channel3D/Allrun %s: refused before any run (%s)" % (" ".join(args), out.strip()[-200:]))


def main():
    top = tempfile.mkdtemp(prefix="gsph_setup_")
    allrun_options(top)
    width_averaged_missing_field(top)
    dictionary_module(top)
    sweep_run(top)
    column_run(top)
    chute_run(top)
    wall_friction_run(top)
    table_scripts(top)
    deposit_law_figures(top)
    shutil.rmtree(top, ignore_errors=True)


if __name__ == "__main__":
    main()
