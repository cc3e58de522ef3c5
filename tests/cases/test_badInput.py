#!/usr/bin/env python3
"""Bad input battery: every defect is a fresh copy of a small granularDamBreak/a3.2
case with exactly one thing wrong.  For each, the application (particleGen or
granularSPHFoam) must exit with code 1 (not a signal, not 0), print "FATAL ERROR",
name the file (and the line and key where there is one), and write nothing: no
new time directory, no VTK/ folder, no partial or temporary entries, no change
to any file of the case.  particleGen errors leave no 0/ directory."""

import os
import re
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gsphcase import (BIN, case_folder, check, execute, fail, field_layout, is_temporary, run,  # noqa: E402
                      set_binary_value, set_entry, snapshot, snapshot_changes)

TUTORIAL = "granularDamBreak/a3.2"
CONTROL = "system/controlDict"
SCHEMES = "system/sphSchemes"
GEN = "system/particleGenDict"
PHYS = "constant/physicalProperties"
RHEO = "constant/rheologyProperties"
BOUND = "constant/boundaryProperties"
PPROPS = "constant/particleProperties"
SIDE = "constant/sidewallProperties"

GARBAGE = bytes([0x00, 0x9f, 0xff, 0x01, 0xfe, 0x7f, 0x80, 0x02, 0xc3, 0x28]) * 7


# --------------------------------------------------------------------------- #
# Editing helpers: each returns the 1-based line of the edit where useful.
# --------------------------------------------------------------------------- #

def path_of(case, rel):
    return os.path.join(case, rel)


def read_text(case, rel):
    with open(path_of(case, rel)) as f:
        return f.read()


def write_text(case, rel, text):
    with open(path_of(case, rel), "w") as f:
        f.write(text)


def line_at(text, index):
    return text.count("\n", 0, index) + 1


def replace(case, rel, old, new):
    """Replace the first occurrence of old; return the line where it started."""
    text = read_text(case, rel)
    at = text.find(old)
    if at < 0:
        fail("setup: %r not found in %s" % (old, rel))
    write_text(case, rel, text[:at] + new + text[at + len(old):])
    return line_at(text, at)


def entry_line(case, rel, key):
    """The line of the first entry 'key ...' of a dictionary file."""
    text = read_text(case, rel)
    m = re.search(r"^\s*" + re.escape(key) + r"(?!\w)", text, re.MULTILINE)
    if not m:
        fail("setup: no entry %s in %s" % (key, rel))
    return line_at(text, m.start() + len(m.group(0)) - len(key))


def set_value(case, rel, key, value):
    """Set entry key to value (set_entry); return the entry's line."""
    set_entry(case, rel, key, value)
    return entry_line(case, rel, key)


def replace_line(case, rel, key, new_line):
    """Replace the whole line of entry key by new_line; return its line number."""
    n = entry_line(case, rel, key)
    lines = read_text(case, rel).split("\n")
    lines[n - 1] = new_line
    write_text(case, rel, "\n".join(lines))
    return n


def delete_entry(case, rel, key):
    text = read_text(case, rel)
    new, count = re.subn(r"^\s*" + re.escape(key) + r"\s[^;]*;[^\n]*\n", "", text, count=1,
                         flags=re.MULTILINE)
    if count != 1:
        fail("setup: could not delete %s from %s" % (key, rel))
    write_text(case, rel, new)


def append(case, rel, text):
    """Append text; return the line of its first non-blank character."""
    old = read_text(case, rel)
    with open(path_of(case, rel), "a") as f:
        f.write(text)
    return line_at(old + text, len(old) + len(text) - len(text.lstrip()))


def remove(case, rel):
    p = path_of(case, rel)
    if os.path.isdir(p):
        shutil.rmtree(p)
    else:
        os.remove(p)


def link_in_place(case, rel, target):
    """Put a symbolic link to target (relative to rel's folder) in place of rel."""
    remove(case, rel)
    os.symlink(target, path_of(case, rel))


def link_loop_in_place(case, rel):
    """Put two symbolic links that lead to each other in place of rel."""
    link_in_place(case, rel, os.path.basename(rel) + ".loop")
    os.symlink(os.path.basename(rel), path_of(case, rel + ".loop"))


def folder_in_place(case, rel):
    """Put an empty folder in place of rel."""
    remove(case, rel)
    os.makedirs(path_of(case, rel))


def write_bytes(case, rel, data):
    with open(path_of(case, rel), "wb") as f:
        f.write(data)


def read_bytes(case, rel):
    with open(path_of(case, rel), "rb") as f:
        return f.read()


def edit_count(case, rel, delta):
    data = read_bytes(case, rel)
    a, b, _ = field_layout(data)
    n = int(data[a:b])
    write_bytes(case, rel, data[:a] + str(n + delta).encode() + data[b:])


def set_binary(case, rel, index, fmt, value):
    """Overwrite value number index of a binary field file (struct format fmt)."""
    set_binary_value(path_of(case, rel), index, fmt, value)


def binary_value(case, rel, index, fmt):
    """Value number index of a binary field file (struct format fmt)."""
    import struct
    data = read_bytes(case, rel)
    _, _, body = field_layout(data)
    size = struct.calcsize(fmt)
    return struct.unpack(fmt, data[body + index * size: body + (index + 1) * size])[0]


def drop_last_value(case, rel, size):
    """Remove the last value of a binary field file and lower its count to match."""
    data = read_bytes(case, rel)
    a, b, _ = field_layout(data)
    n = int(data[a:b])
    cut = data[:a] + str(n - 1).encode() + data[b:]
    write_bytes(case, rel, cut[:-2 - size] + cut[-2:])


def to_ascii(case, rel, name):
    """Rewrite a binary scalarField file as ascii (one value a line); return its lines."""
    import struct
    data = read_bytes(case, rel)
    a, b, body = field_layout(data)
    n = int(data[a:b])
    values = struct.unpack("<%dd" % n, data[body:body + 8 * n])
    lines = ["FoamFile", "{", "    version     2.0;", "    format      ascii;",
             "    class       scalarField;", "    object      %s;" % name, "}", str(n), "("]
    lines += [repr(v) for v in values] + [")"]
    return lines


def ascii_defect(case, rel, name, edit):
    """Write field rel as ascii after edit(lines) -> line number of the defect."""
    lines = to_ascii(case, rel, name)
    line = edit(lines)
    write_text(case, rel, "\n".join(lines) + "\n")
    return line


def header_only(case, rel):
    text = read_text(case, rel)
    write_text(case, rel, text[:text.index("}") + 1] + "\n// nothing but the header\n")


# --------------------------------------------------------------------------- #
# Running and checking
# --------------------------------------------------------------------------- #

class Defect:
    def __init__(self, name, app, mutate, file=None, key=None, words=(), line=True):
        self.name = name
        self.app = app          # "particleGen" or "granularSPHFoam"
        self.mutate = mutate    # f(case) -> line number or None
        self.file = file        # relative path the message must name (None: no file)
        self.key = key          # key name the message must name
        self.words = words      # further words the message must contain
        self.line = line        # False: do not check the line even if mutate returns one


def try_defect(defect, base_solver, base_gen, work):
    base = base_gen if defect.app == "particleGen" else base_solver
    case = os.path.join(work, re.sub(r"\W+", "_", defect.name))
    shutil.copytree(base, case, symlinks=True)
    line = defect.mutate(case)
    before = snapshot(case)
    start = time.time()
    rc, out = execute(defect.app, case, timeout=60)
    after = snapshot(case)
    problems = []
    if rc is None:
        problems.append("did not finish within 60 s")
    elif rc < 0:
        problems.append("killed by signal %d" % -rc)
    elif rc != 1:
        problems.append("exit code %d, expected 1" % rc)
    if "FATAL ERROR" not in out:
        problems.append("no 'FATAL ERROR' in the output")
    if defect.file is not None:
        full = os.path.normpath(os.path.join(case, defect.file))
        if full not in out:
            problems.append("the message does not name the file %s" % full)
    if defect.line and isinstance(line, int) and line > 0:
        if not re.search(r"\bline %d\b" % line, out):
            problems.append("the message does not name line %d" % line)
    if defect.key is not None:
        if not re.search(r"'(?:[\w./]*/)?%s'" % re.escape(defect.key), out):
            problems.append("the message does not name the key '%s'" % defect.key)
    for w in defect.words:
        if w not in out:
            problems.append("the message does not contain %r" % w)
    added, removed, changed = snapshot_changes(before, after)
    if added or removed or changed:
        problems.append("it wrote to the case: added %s, removed %s, changed %s"
                        % (added, removed, changed))
    names = [os.path.basename(k) for k in after]
    if any(is_temporary(n) for n in names):
        problems.append("a temporary entry is left: %s" % [n for n in names if is_temporary(n)])
    if os.path.exists(os.path.join(case, "VTK")):
        problems.append("a VTK/ folder exists")
    if defect.app == "particleGen":
        if os.path.exists(os.path.join(case, "0")):
            problems.append("particleGen left a 0/ directory")
        if os.path.isfile(os.path.join(case, PPROPS)):
            problems.append("particleGen left %s" % PPROPS)
    elapsed = time.time() - start
    if problems:
        message = [l for l in out.splitlines() if l.strip()]
        fatal = [i for i, l in enumerate(message) if "FATAL ERROR" in l]
        shown = message[fatal[0]:fatal[0] + 4] if fatal else message[-6:]
        print("FAIL [%s] %s (%.2f s)\n    %s\n    output: %s"
              % (defect.app, defect.name, elapsed, "\n    ".join(problems), " | ".join(shown)))
        return False
    shutil.rmtree(case)
    print("ok: [%s] %s (%.2f s)" % (defect.app, defect.name, elapsed))
    return True


# --------------------------------------------------------------------------- #
# The defects
# --------------------------------------------------------------------------- #

def defects():
    S, G = "granularSPHFoam", "particleGen"
    d = []
    add = d.append

    # -- dictionary syntax -------------------------------------------------- #
    add(Defect("controlDict: missing semicolon", S,
               lambda c: replace_line(c, CONTROL, "endTime", "endTime         0.02"),
               CONTROL, "endTime", ["';'"]))
    add(Defect("controlDict: unbalanced braces (runUntilRest not closed)", S,
               lambda c: (replace(c, CONTROL, "duration        0.1;\n}", "duration        0.1;\n"),
                          entry_line(c, CONTROL, "runUntilRest"))[1],
               CONTROL, "runUntilRest", ["brace"]))
    add(Defect("sphSchemes: unbalanced braces (extra '}')", S,
               lambda c: replace(c, SCHEMES, "viscousTerm", "}\nviscousTerm"),
               SCHEMES, None, ["brace"]))
    add(Defect("physicalProperties: unbalanced parentheses", S,
               lambda c: replace_line(c, PHYS, "g", "g       (0 -9.81;"),
               PHYS, "g", ["parenthes"]))
    add(Defect("physicalProperties: unbalanced parentheses (extra ')')", S,
               lambda c: replace_line(c, PHYS, "g", "g       (0 -9.81));"),
               PHYS, "g", ["parenthes"]))
    add(Defect("controlDict: unterminated comment", S,
               lambda c: append(c, CONTROL, "/* a comment that never ends\nmaxDeltaT 1e-3;\n"),
               CONTROL, None, ["comment"]))
    add(Defect("rheologyProperties: unterminated comment", S,
               lambda c: replace(c, RHEO, "stressTreatment elastoPlastic;",
                                 "/* stressTreatment viscosityCap;\nstressTreatment elastoPlastic;"),
               RHEO, None, ["comment"]))
    add(Defect("boundaryProperties: missing semicolon", S,
               lambda c: replace_line(c, BOUND, "motion  fixed", "        motion  fixed"),
               BOUND, "motion", ["';'"]))
    add(Defect("particleGenDict: missing semicolon", G,
               lambda c: replace_line(c, GEN, "spacing", "spacing     0.008"),
               GEN, "spacing", ["';'"]))
    add(Defect("particleGenDict: unbalanced parentheses", G,
               lambda c: replace_line(c, GEN, "min     (0 0)", "    min     (0 0;"),
               GEN, "min", ["parenthes"]))
    add(Defect("particleGenDict: unbalanced braces (blocks not closed)", G,
               lambda c: (replace(c, GEN, "    }\n}\n\ngate", "    }\n\ngate"),
                          entry_line(c, GEN, "blocks"))[1],
               GEN, "blocks", ["brace"]))

    # -- wrong types -------------------------------------------------------- #
    add(Defect("controlDict: endTime abc", S,
               lambda c: set_value(c, CONTROL, "endTime", "abc"),
               CONTROL, "endTime", ["abc"]))
    add(Defect('controlDict: endTime "0.5" (a number in quotes)', S,
               lambda c: set_value(c, CONTROL, "endTime", '"0.5"'), CONTROL, "endTime",
               ["a quoted string: write a number without the quotes"]))
    add(Defect("controlDict: maxCo (1 2)", S,
               lambda c: set_value(c, CONTROL, "maxCo", "(1 2)"),
               CONTROL, "maxCo", ["(1 2)"]))
    add(Defect("controlDict: writeVtk maybe", S,
               lambda c: set_value(c, CONTROL, "writeVtk", "maybe"),
               CONTROL, "writeVtk", ["maybe"]))
    add(Defect("controlDict: purgeWrite 1.5", S,
               lambda c: set_value(c, CONTROL, "purgeWrite", "1.5"),
               CONTROL, "purgeWrite", ["integer"]))
    add(Defect("physicalProperties: g a scalar", S,
               lambda c: set_value(c, PHYS, "g", "9.81"),
               PHYS, "g", ["vector"]))
    add(Defect("physicalProperties: g with three components", S,
               lambda c: set_value(c, PHYS, "g", "(0 -9.81 0)"),
               PHYS, "g", ["vector"]))
    add(Defect("particleGenDict: spacing a word", G,
               lambda c: set_value(c, GEN, "spacing", "small"),
               GEN, "spacing", ["small"]))

    # -- out of range and non-physical values -------------------------------- #
    add(Defect("particleGenDict: negative spacing", G,
               lambda c: set_value(c, GEN, "spacing", "-0.008"),
               GEN, "spacing", ["-0.008"]))
    add(Defect("particleGenDict: wallLayers 0", G,
               lambda c: set_value(c, GEN, "wallLayers", "0"),
               GEN, "wallLayers"))
    add(Defect("particleGenDict: tank max below min", G,
               lambda c: replace_line(c, GEN, "max     (0.4 0.2)", "    max     (0.4 -0.2);"),
               GEN, "max"))
    add(Defect("particleGenDict: block outside the tank", G,
               lambda c: replace_line(c, GEN, "max     (0.053 0.1696)", "        max     (0.053 0.3);"),
               GEN, "max", ["column"]))
    add(Defect("particleGenDict: fitBoxes not a switch", G,
               lambda c: set_value(c, GEN, "fitBoxes", "maybe"),
               GEN, "fitBoxes", ["maybe", "switch"]))
    add(Defect("particleGenDict: unknown wall", G,
               lambda c: set_value(c, GEN, "walls", "(left middle bottom)"),
               GEN, "walls", ["middle"]))
    add(Defect("physicalProperties: zero rho0 (particleGen)", G,
               lambda c: set_value(c, PHYS, "rho0", "0"),
               PHYS, "rho0"))
    add(Defect("physicalProperties: zero rho0", S,
               lambda c: set_value(c, PHYS, "rho0", "0"),
               PHYS, "rho0"))
    add(Defect("physicalProperties: negative c0", S,
               lambda c: set_value(c, PHYS, "c0", "-20"),
               PHYS, "c0"))
    add(Defect("physicalProperties: gamma 0.5", S,
               lambda c: set_value(c, PHYS, "gamma", "0.5"),
               PHYS, "gamma"))
    add(Defect("rheologyProperties: mu2 < muS (theta2 < thetaS)", S,
               lambda c: set_value(c, RHEO, "theta2", "15"),
               RHEO, "theta2", ["mu2"]))
    add(Defect("rheologyProperties: alphaR 0", S,
               lambda c: set_value(c, RHEO, "alphaR", "0"),
               RHEO, "alphaR"))
    add(Defect("rheologyProperties: negative grain diameter d", S,
               lambda c: set_value(c, RHEO, "d", "-1.15e-3"),
               RHEO, "d"))
    add(Defect("rheologyProperties: phi 1.5", S,
               lambda c: set_value(c, RHEO, "phi", "1.5"),
               RHEO, "phi"))
    add(Defect("controlDict: maxCo 1.5", S,
               lambda c: set_value(c, CONTROL, "maxCo", "1.5"),
               CONTROL, "maxCo", ["1.5"]))
    add(Defect("controlDict: endTime before startTime", S,
               lambda c: (set_value(c, CONTROL, "startTime", "0.05"),
                          set_value(c, CONTROL, "endTime", "0.02"))[1],
               CONTROL, "endTime", ["startTime"]))
    add(Defect("controlDict: negative writeInterval", S,
               lambda c: set_value(c, CONTROL, "writeInterval", "-0.01"),
               CONTROL, "writeInterval"))
    add(Defect("controlDict: negative endTime", S,
               lambda c: set_value(c, CONTROL, "endTime", "-1"),
               CONTROL, "endTime"))
    add(Defect("controlDict: minDeltaT above maxDeltaT", S,
               lambda c: set_value(c, CONTROL, "minDeltaT", "1e-2"),
               CONTROL, "minDeltaT"))
    add(Defect("controlDict: writePrecision 0", S,
               lambda c: set_value(c, CONTROL, "writePrecision", "0"),
               CONTROL, "writePrecision"))
    add(Defect("controlDict: runUntilRest speedFraction 2", S,
               lambda c: set_value(c, CONTROL, "speedFraction", "2"),
               CONTROL, "speedFraction"))
    add(Defect("sphSchemes: hFactor 10", S,
               lambda c: set_value(c, SCHEMES, "hFactor", "10"),
               SCHEMES, "hFactor"))
    add(Defect("sphSchemes: negative artificial viscosity", S,
               lambda c: set_value(c, SCHEMES, "alpha", "-0.1"),
               SCHEMES, "alpha"))
    add(Defect("sphSchemes: densityDiffusion delta 2", S,
               lambda c: set_value(c, SCHEMES, "delta", "2"),
               SCHEMES, "delta"))
    add(Defect("boundaryProperties: domain max below min", S,
               lambda c: append(c, BOUND, "\ndomain\n{\n    min (-1 -1);\n    max (1 -2);\n}\n") and
               entry_line(c, BOUND, "max"),
               BOUND, "max"))

    add(Defect("boundaryProperties: outlet max below min", S,
               lambda c: append(c, BOUND, "\noutlets\n{\n    bin\n    {\n        min (-1 -1);\n"
                                          "        max (1 -2);\n    }\n}\n") + 5,
               BOUND, "max", ["outlet 'bin'"]))
    add(Defect("boundaryProperties: outlets without a box", S,
               lambda c: append(c, BOUND, "\noutlets\n{\n}\n"),
               BOUND, "outlets", ["no outlet box"]))
    # The floor's lowest wall particles are at y = -0.010 m, the kernel's reach 0.0104 m.
    add(Defect("boundaryProperties: an outlet within the kernel's reach of the floor", S,
               lambda c: append(c, BOUND, "\noutlets\n{\n    bin { min (0.1 -1); max (0.3 -0.015); }\n}\n") + 2,
               BOUND, "bin", ["outlet 'bin'", "kernel's reach"]))
    # The default domain is the start's particles' box grown by half its size: down to y = -0.12 m.
    add(Defect("boundaryProperties: an outlet below the domain", S,
               lambda c: append(c, BOUND, "\noutlets\n{\n    bin { min (0.1 -2); max (0.3 -1); }\n}\n") + 2,
               BOUND, "bin", ["outlet 'bin' lies outside the domain", "along y"]))
    add(Defect("boundaryProperties: an outlet over the material", S,
               lambda c: append(c, BOUND, "\noutlets\n{\n    bin { min (0.02 0.05); max (0.03 0.1); }\n}\n") + 2,
               BOUND, "bin", ["outlet 'bin'", "of material at the start"]))
    add(Defect("particleGenDict: an opening that cuts no wall", G,
               lambda c: append(c, GEN, "\nopenings\n{\n    hole\n    {\n        min (0.1 0.05);\n"
                                        "        max (0.12 0.06);\n    }\n}\n") + 4,
               GEN, "min", ["opening 'hole'", "cuts no wall"]))
    add(Defect("particleGenDict: an opening's plug in the walls' group", G,
               lambda c: append(c, GEN, "\nopenings\n{\n    hole\n    {\n        min (0.1 -0.1);\n"
                                        "        max (0.12 0);\n        plugGroup 1;\n    }\n}\n") + 6,
               GEN, "plugGroup", ["walls' group"]))
    add(Defect("particleGenDict: an opening's plug in the gate's group", G,
               lambda c: append(c, GEN, "\nopenings\n{\n    hole\n    {\n        min (0.1 -0.1);\n"
                                        "        max (0.12 0);\n        plugGroup 2;\n    }\n}\n"),
               GEN, "x", ["plugGroup", "gate"], line=False))

    # -- unknown model names: the message lists the valid ones --------------- #
    add(Defect("rheologyProperties: rheology muX", S,
               lambda c: set_value(c, RHEO, "rheology", "muX"),
               RHEO, "rheology", ["muX", "muIRegularised", "muI", "newtonian"]))
    add(Defect("rheologyProperties: stressTreatment unknown", S,
               lambda c: set_value(c, RHEO, "stressTreatment", "stressMagic"),
               RHEO, "stressTreatment", ["stressMagic", "elastoPlastic", "stressRelaxation", "viscosityCap"]))
    add(Defect("rheologyProperties: inertialNumberDensity unknown", S,
               lambda c: set_value(c, RHEO, "inertialNumberDensity", "solid"),
               RHEO, "inertialNumberDensity", ["grain", "bulk"]))
    add(Defect("sphSchemes: kernel unknown", S,
               lambda c: set_value(c, SCHEMES, "kernel", "gaussianBell"),
               SCHEMES, "kernel", ["gaussianBell", "wendlandC2", "cubicSpline", "quinticSpline"]))
    add(Defect("sphSchemes: densityDiffusion model unknown", S,
               lambda c: set_value(c, SCHEMES, "model", "antuono"),
               SCHEMES, "model", ["antuono", "fourtakas", "molteniColagrossi"]))
    add(Defect("sphSchemes: viscousTerm unknown", S,
               lambda c: set_value(c, SCHEMES, "viscousTerm", "turbulent"),
               SCHEMES, "viscousTerm", ["stressTensor", "laminar"]))
    add(Defect("controlDict: writeFormat unknown", S,
               lambda c: set_value(c, CONTROL, "writeFormat", "hdf5"),
               CONTROL, "writeFormat", ["ascii", "binary"]))
    add(Defect("controlDict: writeControl unknown", S,
               lambda c: set_value(c, CONTROL, "writeControl", "clockTime"),
               CONTROL, "writeControl", ["adjustableRunTime", "timeStep"]))
    add(Defect("boundaryProperties: motion unknown", S,
               lambda c: replace_line(c, BOUND, "motion  removed", "        motion  wobbling;"),
               BOUND, "motion", ["wobbling", "fixed", "removed"]))
    add(Defect("boundaryProperties: wall condition unknown", S,
               lambda c: replace_line(c, BOUND, "motion  fixed", "        motion  fixed;\n        wall    rough;") + 1,
               BOUND, "wall", ["rough", "noSlip", "coulomb"]))
    add(Defect("boundaryProperties: coulomb wall without its friction", S,
               lambda c: replace_line(c, BOUND, "motion  fixed", "        motion  fixed;\n        wall    coulomb;") + 1,
               BOUND, "wall", ["'muW'", "'thetaW'"]))
    add(Defect("boundaryProperties: friction of a noSlip wall", S,
               lambda c: replace_line(c, BOUND, "motion  fixed", "        motion  fixed;\n        muW     0.3;") + 1,
               BOUND, "muW", ["coulomb"]))
    add(Defect("boundaryProperties: coulomb wall friction out of range", S,
               lambda c: replace_line(c, BOUND, "motion  fixed",
                                      "        motion  fixed;\n        wall    coulomb;\n        muW     -0.2;") + 2,
               BOUND, "muW", ["-0.2"]))
    add(Defect("boundaryProperties: a translating coulomb wall", S,
               lambda c: replace_line(c, BOUND, "motion  fixed",
                                      "        motion  translating;\n        velocity (0.1 0);\n"
                                      "        wall    coulomb;\n        muW     0.3;") + 2,
               BOUND, "wall", ["at rest"]))
    add(Defect("boundaryProperties: particles on both sides of a symmetry plane", S,
               lambda c: append(c, BOUND, "\nsymmetryPlane\n{\n    x 0.2;\n}\n") + 2,
               BOUND, "x", ["both sides", "symmetry plane"]))
    add(Defect("boundaryProperties: a symmetry plane 0.75 spacings beyond the walls' last row (a gap in them there)", S,
               lambda c: append(c, BOUND, "\nsymmetryPlane\n{\n    x -0.026;\n}\n") + 2,
               BOUND, "x", ["symmetry plane", "gap of 0.012000 m", "leaks"]))
    add(Defect("boundaryProperties: a symmetry plane in a periodic direction", S,
               lambda c: append(c, BOUND, "\nperiodic\n{\n    x (-0.1 0.5);\n}\nsymmetryPlane\n{\n    x -0.1;\n}\n")
               + 6,
               BOUND, "x", ["periodic"]))
    add(Defect("particleGenDict: lattice unknown", G,
               lambda c: set_value(c, GEN, "lattice", "hexagonal"),
               GEN, "lattice", ["hexagonal", "square", "staggered"]))

    # -- misspelt keys: the message suggests the right one -------------------- #
    add(Defect("controlDict: maxco", S,
               lambda c: replace_line(c, CONTROL, "maxCo", "maxco           0.2;"),
               CONTROL, "maxco", ["'maxCo'"]))
    add(Defect("boundaryProperties: muw", S,
               lambda c: replace_line(c, BOUND, "motion  fixed",
                                      "        motion  fixed;\n        wall    coulomb;\n        muw     0.3;") + 2,
               BOUND, "muw", ["'muW'"]))
    add(Defect("controlDict: writeIntervall", S,
               lambda c: replace_line(c, CONTROL, "writeInterval", "writeIntervall   0.01;"),
               CONTROL, "writeIntervall", ["'writeInterval'"]))
    add(Defect("sphSchemes: hfactor", S,
               lambda c: replace_line(c, SCHEMES, "hFactor", "hfactor             1.3;"),
               SCHEMES, "hfactor", ["'hFactor'"]))
    add(Defect("rheologyProperties: phii", S,
               lambda c: replace_line(c, RHEO, "phi", "    phii                    0.62;"),
               RHEO, "phii", ["'phi'"]))
    add(Defect("particleGenDict: spaceing", G,
               lambda c: replace_line(c, GEN, "spacing", "spaceing    0.008;"),
               GEN, "spaceing", ["'spacing'"]))

    # -- missing required keys --------------------------------------------- #
    add(Defect("controlDict: no endTime", S,
               lambda c: delete_entry(c, CONTROL, "endTime"),
               CONTROL, "endTime"))
    add(Defect("physicalProperties: no rho0", S,
               lambda c: delete_entry(c, PHYS, "rho0"),
               PHYS, "rho0"))
    add(Defect("rheologyProperties: no I0", S,
               lambda c: delete_entry(c, RHEO, "I0"),
               RHEO, "I0"))
    add(Defect("rheologyProperties: no thetaS and no muS", S,
               lambda c: delete_entry(c, RHEO, "thetaS"),
               RHEO, None, ["thetaS", "muS"]))
    add(Defect("particleGenDict: no spacing", G,
               lambda c: delete_entry(c, GEN, "spacing"),
               GEN, "spacing"))

    # -- missing, empty and garbage files ----------------------------------- #
    add(Defect("no controlDict", S, lambda c: remove(c, CONTROL), CONTROL))
    add(Defect("no physicalProperties", S, lambda c: remove(c, PHYS), PHYS))
    add(Defect("no sphSchemes", S, lambda c: remove(c, SCHEMES), SCHEMES))
    add(Defect("no rheologyProperties", S, lambda c: remove(c, RHEO), RHEO))
    add(Defect("no particleProperties", S, lambda c: remove(c, PPROPS), PPROPS))
    add(Defect("no time directory", S, lambda c: remove(c, "0"), ".", None, ["time director"]))
    add(Defect("no particleGenDict", G, lambda c: remove(c, GEN), GEN))
    add(Defect("no physicalProperties (particleGen)", G, lambda c: remove(c, PHYS), PHYS))
    add(Defect("empty controlDict", S, lambda c: write_text(c, CONTROL, ""), CONTROL, None, ["empty"]))
    add(Defect("sphSchemes with only its header", S, lambda c: header_only(c, SCHEMES),
               SCHEMES, None, ["empty"]))
    add(Defect("empty particleGenDict", G, lambda c: write_text(c, GEN, "\n\n"), GEN, None, ["empty"]))
    add(Defect("binary garbage in controlDict", S,
               lambda c: (write_bytes(c, CONTROL, read_bytes(c, CONTROL) + b"\n" + GARBAGE),
                          read_text_lines(c, CONTROL))[1],
               CONTROL, None, ["binary"]))
    add(Defect("binary garbage in physicalProperties", S,
               lambda c: write_bytes(c, PHYS, GARBAGE) or 1, PHYS, None, ["binary"]))
    add(Defect("binary garbage in particleGenDict", G,
               lambda c: write_bytes(c, GEN, GARBAGE) or 1, GEN, None, ["binary"]))
    add(Defect("directory instead of controlDict", S,
               lambda c: (remove(c, CONTROL), os.mkdir(path_of(c, CONTROL))) and None, CONTROL))

    # -- field files ------------------------------------------------------ #
    add(Defect("0/position truncated (half the values)", S,
               lambda c: write_bytes(c, "0/position", read_bytes(c, "0/position")[
                   :field_layout(read_bytes(c, "0/position"))[2]
                   + (len(read_bytes(c, "0/position")) - field_layout(read_bytes(c, "0/position"))[2]) // 2]),
               "0/position", None, ["truncated"]))
    add(Defect("0/density truncated inside its header", S,
               lambda c: write_bytes(c, "0/density", read_bytes(c, "0/density")[:40]),
               "0/density"))
    add(Defect("0/velocity cut just before its closing ')'", S,
               lambda c: write_bytes(c, "0/velocity", read_bytes(c, "0/velocity")[:-2]),
               "0/velocity"))
    add(Defect("0/density count one too many", S,
               lambda c: edit_count(c, "0/density", +1), "0/density"))
    add(Defect("0/velocity count one too few", S,
               lambda c: edit_count(c, "0/velocity", -1), "0/velocity"))
    add(Defect("0/type count one too few", S,
               lambda c: edit_count(c, "0/type", -1), "0/type"))
    add(Defect("0/mass count not a number", S,
               lambda c: write_bytes(c, "0/mass", re.sub(rb"\n\d+\n\(", b"\n5x9\n(", read_bytes(c, "0/mass"), 1))
               or read_bytes(c, "0/mass")[:read_bytes(c, "0/mass").index(b"5x9")].count(b"\n") + 1,
               "0/mass"))
    add(Defect("0/mass replaced by binary garbage", S,
               lambda c: write_bytes(c, "0/mass", GARBAGE), "0/mass"))
    add(Defect("0/position header overwritten by garbage", S,
               lambda c: write_bytes(c, "0/position", GARBAGE[:30] + read_bytes(c, "0/position")[30:]),
               "0/position"))
    add(Defect("0/position garbage after the values", S,
               lambda c: write_bytes(c, "0/position", read_bytes(c, "0/position")[:-2] + GARBAGE),
               "0/position"))
    add(Defect("0/position wrong class", S,
               lambda c: write_bytes(c, "0/position", read_bytes(c, "0/position").replace(
                   b"vectorField", b"scalarField", 1)), "0/position"))
    add(Defect("0/density: one value fewer and a count to match", S,
               lambda c: drop_last_value(c, "0/density", 8), "0", None, ["density"]))
    add(Defect("0/density ascii, a value that is not a number", S,
               lambda c: ascii_defect(c, "0/density", "density",
                                      lambda l: (l.__setitem__(20, "1.5.5e3"), 21)[1]),
               "0/density", None, ["1.5.5e3"]))
    add(Defect("0/density ascii, truncated", S,
               lambda c: ascii_defect(c, "0/density", "density", lambda l: (l.__delitem__(slice(100, None)), 0)[1]),
               "0/density", None, ["truncated"]))
    add(Defect("0/density ascii, count one too many", S,
               lambda c: ascii_defect(c, "0/density", "density",
                                      lambda l: (l.__setitem__(7, str(int(l[7]) + 1)), len(l))[1]),
               "0/density"))
    add(Defect("0/density ascii, count one too few", S,
               lambda c: ascii_defect(c, "0/density", "density",
                                      lambda l: (l.__setitem__(7, str(int(l[7]) - 1)), len(l) - 1)[1]),
               "0/density"))
    add(Defect("0/density empty", S, lambda c: write_bytes(c, "0/density", b""), "0/density"))
    add(Defect("0/velocity missing", S, lambda c: remove(c, "0/velocity"), "0", None, ["velocity"]))
    add(Defect("0/id missing", S, lambda c: remove(c, "0/id"), "0", None, ["'id'"]))
    add(Defect("0/uniform/time garbage", S,
               lambda c: write_bytes(c, "0/uniform/time", GARBAGE) or 1, "0/uniform/time", None, ["binary"]))
    add(Defect("0/type of a particle is 7", S,
               lambda c: set_binary(c, "0/type", 3, "<i", 7), "0", None, ["type", "7"]))
    add(Defect("0/density of a particle negative", S,
               lambda c: set_binary(c, "0/density", 5, "<d", -1550.0), "0", None, ["density"]))
    add(Defect("constant/particleProperties a folder", G,
               lambda c: os.makedirs(path_of(c, PPROPS)), PPROPS, None, ["a folder"]))
    # What stands in place of a dictionary is named, and an optional one is not taken as absent.
    add(Defect("system/controlDict a loop of symbolic links", S,
               lambda c: link_loop_in_place(c, "system/controlDict"), "system/controlDict", None,
               ["a symbolic link that leads to no file"]))
    add(Defect("constant/sidewallProperties a symbolic link to nothing", S,
               lambda c: link_in_place(c, "constant/sidewallProperties", "nowhere"),
               "constant/sidewallProperties", None, ["a symbolic link that leads to no file"]))
    add(Defect("constant/boundaryProperties a folder", S,
               lambda c: folder_in_place(c, "constant/boundaryProperties"), "constant/boundaryProperties", None,
               ["found a folder"]))
    add(Defect("system/particleGenDict a loop of symbolic links", G,
               lambda c: link_loop_in_place(c, GEN), GEN, None, ["a symbolic link that leads to no file"]))
    add(Defect("particleGenDict: a wall named twice", G,
               lambda c: replace(c, GEN, "walls       (left right bottom);", "walls       (left left bottom);"),
               GEN, "walls", ["named twice"]))
    add(Defect("particleGenDict: a gate through the column", G,
               lambda c: replace(c, GEN, "x       0.053;", "x       0.03;"), GEN, "gate/x", ["cuts the material"]))
    add(Defect("particleGenDict: spacing larger than the tank", G,
               lambda c: set_value(c, GEN, "spacing", "1"), GEN, "spacing", ["smallest extent"]))
    add(Defect("particleGenDict: spacing too small to number the sites", G,
               lambda c: set_value(c, GEN, "spacing", "1e-6"), GEN, "spacing", ["lattice sites"]))
    add(Defect("sidewallProperties: both muW and thetaW", S,
               lambda c: (replace(c, SIDE, "thetaW  24.8;", "thetaW  24.8;\n    muW 0.4;"),
                          entry_line(c, SIDE, "muW"))[1],
               SIDE, "muW", ["exactly one of"]))
    add(Defect("particleGenDict: the gate in a wall's group", G,
               lambda c: replace(c, GEN, "x       0.053;", "x       0.053;\n    group   3;")
               and append(c, GEN, "\nwallGroups\n{\n    left 3;\n}\n") and None, GEN, "gate/group", ["left wall"]))
    add(Defect("particleProperties: a spacing not the particles'", S,
               lambda c: set_value(c, PPROPS, "spacing", "0.004"), PPROPS, "spacing", ["not of this spacing"]))
    add(Defect("particleProperties: nMaterial misspelt", S,
               lambda c: replace(c, PPROPS, "nMaterial ", "nMaterials"), PPROPS, "nMaterials",
               ["did you mean 'nMaterial'"]))
    add(Defect("controlDict: a FoamFile header entry misspelt", S,
               lambda c: replace(c, CONTROL, "    format      ascii;", "    formt       ascii;"), CONTROL, "formt",
               ["did you mean 'format'"]))
    add(Defect("particleProperties: nMaterial not the particles'", S,
               lambda c: set_value(c, PPROPS, "nMaterial", "999"), PPROPS, "nMaterial",
               ["material particles, not the 999 that particleGen recorded"]))
    add(Defect("particleProperties: nBoundary not the particles'", S,
               lambda c: set_value(c, PPROPS, "nBoundary", "7"), PPROPS, "nBoundary",
               ["boundary particles, not the 7 that particleGen recorded"]))
    add(Defect("particleProperties: materialMass not the particles'", S,
               lambda c: set_value(c, PPROPS, "materialMass", "12.5"), PPROPS, "materialMass",
               ["not the 12.5 that particleGen recorded"]))
    add(Defect("boundaryProperties: a periodic range twice the particles'", S,
               lambda c: (append(c, BOUND, "\nperiodic\n{\n    x (-0.4 0.45);\n}\n"), entry_line(c, BOUND, "x"))[1],
               BOUND, "periodic/x", ["gap"]))
    add(Defect("0/id: two particles with one id", S,
               lambda c: set_binary(c, "0/id", 5, "<i", binary_value(c, "0/id", 6, "<i")), "0", None,
               ["'id'", "two particles"]))
    add(Defect("0/velocity of a particle not a number", S,
               lambda c: set_binary(c, "0/velocity", 7, "<d", float("nan")), "0", None, ["'velocity'", "finite"]))
    add(Defect("0/stressXX (an initial stress) of a particle not a number", S,
               lambda c: write_bytes(c, "0/stressXX", read_bytes(c, "0/density").replace(b"density;", b"stressXX;"))
               or set_binary(c, "0/stressXX", 9, "<d", float("nan")), "0/stressXX", None,
               ["'stressXX'", "finite", "particle 9"]))
    add(Defect("0/position of a particle infinite", S,
               lambda c: set_binary(c, "0/position", 8, "<d", float("inf")), "0", None, ["'position'", "finite"]))
    add(Defect("boundaryProperties: two boundaries in one group", S,
               lambda c: replace(c, BOUND, "group   2;", "group   1;"), BOUND, "group", ["walls"]))
    add(Defect("boundaryProperties: a boundary whose group has no particle", S,
               lambda c: replace(c, BOUND, "group   2;", "group   5;"), BOUND, "group", ["no boundary particle"]))
    add(Defect("boundaryProperties: domain excluding the walls", S,
               lambda c: append(c, BOUND, "\ndomain\n{\n    min (0 0);\n    max (1 1);\n}\n") and None,
               BOUND, "domain/min", ["leaves out"]))
    # -- the side walls bounded by the material's friction ------------------ #
    add(Defect("sidewallProperties: limitByMaterialFriction not a switch", S,
               lambda c: (replace(c, SIDE, "thetaW  24.8;", "thetaW  24.8;\n    limitByMaterialFriction maybe;"),
                          entry_line(c, SIDE, "limitByMaterialFriction"))[1],
               SIDE, "limitByMaterialFriction"))
    add(Defect("sidewallProperties: limitByMaterialFriction without the stress tensor's mu(I)", S,
               lambda c: (set_value(c, SCHEMES, "viscousTerm", "none"),
                          replace(c, SIDE, "thetaW  24.8;", "thetaW  24.8;\n    limitByMaterialFriction yes;"),
                          entry_line(c, SIDE, "limitByMaterialFriction"))[2],
               SIDE, "limitByMaterialFriction", ["mu(I)", "stressTensor"]))

    return d


def read_text_lines(case, rel):
    """The line number of the last line of a (possibly binary) file."""
    return read_bytes(case, rel).count(b"\n") + 1


def main():
    for app in ("particleGen", "granularSPHFoam"):
        if not os.access(os.path.join(BIN, app), os.X_OK):
            fail("no executable %s in %s" % (app, BIN))
    started = time.time()
    with case_folder(TUTORIAL, "base") as base_gen:
        top = os.path.dirname(base_gen)
        set_entry(base_gen, GEN, "spacing", "0.008")
        set_entry(base_gen, CONTROL, "endTime", "0.02")
        set_entry(base_gen, CONTROL, "writeInterval", "0.01")
        base_solver = os.path.join(top, "base_solver")
        shutil.copytree(base_gen, base_solver)
        run("particleGen", base_solver)
        check(os.path.isdir(os.path.join(base_solver, "0")), "particleGen wrote the base case's 0/")
        work = os.path.join(top, "defects")
        os.mkdir(work)

        # The unmodified case must work, else every check below is meaningless.
        sane = os.path.join(top, "sane")
        shutil.copytree(base_solver, sane)
        out = run("granularSPHFoam", sane)
        check("End" in out and os.path.isdir(os.path.join(sane, "0.02")),
              "the unmodified case runs to endTime")
        check("Note: the gate" not in out, "a gate that boundaryProperties lists gets no note")

        # A gate that boundaryProperties leaves out stays, a fixed wall: the run says so.
        kept = os.path.join(top, "gateKept")
        shutil.copytree(base_solver, kept)
        text = read_text(kept, BOUND)
        gate = re.search(r"\n    gate\n    \{[^}]*\}", text)
        check(gate is not None, "setup: the gate's entry found in %s" % BOUND)
        write_text(kept, BOUND, text[:gate.start()] + text[gate.end():])
        out = run("granularSPHFoam", kept)
        check("Note: the gate's group 2" in out and "the gate stays, a fixed wall" in out,
              "a gate that boundaryProperties does not list gets a note that it stays")

        # The command line: an abbreviation is not guessed, a stray word is refused.
        for args, words in ((["-o"], "unrecognised option '-o'"), (["stray"], "belongs to none")):
            case = os.path.join(work, "commandLine" + args[0])
            shutil.copytree(base_gen, case)
            out = run("particleGen", case, *args, expect=1)
            check("FATAL ERROR" in out and words in out and not os.path.exists(os.path.join(case, "0")),
                  "particleGen %s: refused (%s), nothing written" % (" ".join(args), words))
        # A file given as the case: named as what it is.
        control = os.path.join(base_solver, CONTROL)
        proc = subprocess.run([os.path.join(BIN, "granularSPHFoam"), "-case", control], stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT)
        out = proc.stdout.decode(errors="replace")
        check(proc.returncode == 1 and "is not a folder" in out and "-case" in out,
              "granularSPHFoam -case on a file: refused, saying it is not a folder (%s)" % out.strip()[-160:])
        # A byte-order mark before the header, as some editors write: read as the same dictionary.
        marked = os.path.join(work, "byteOrderMark")
        shutil.copytree(base_solver, marked)
        with open(os.path.join(marked, CONTROL), "rb") as f:
            text = f.read()
        with open(os.path.join(marked, CONTROL), "wb") as f:
            f.write(b"\xef\xbb\xbf" + text)
        out = run("granularSPHFoam", marked)
        check("End" in out, "a controlDict that starts with a UTF-8 byte-order mark is read as without it")

        battery = defects()
        failed = [x.name for x in battery if not try_defect(x, base_solver, base_gen, work)]
        print("%d defects, %d failed, %.1f s" % (len(battery), len(failed), time.time() - started))
        check(len(battery) >= 30, "at least 30 bad inputs tried")
        if failed:
            fail("%d bad inputs not handled as required: %s" % (len(failed), "; ".join(failed)))


if __name__ == "__main__":
    main()
