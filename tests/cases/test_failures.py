#!/usr/bin/env python3
"""Failures: a run that goes wrong stops with a clear message.
(a) c0 0.5 with maxCo 1.0 blows up: exit 1, FATAL ERROR naming a particle and a
    time; the last good time directory is still there and complete.
(b) minDeltaT above the natural step: exit 1, the message says the time step
    fell below minDeltaT; a minDeltaT below every natural step does not stop a
    healthy run (the steps shortened to land on write times are no failure).
(c) a domain tighter than the column's runout: exit 1, the particle left the
    domain; without the domain entry the same run goes on.
(d) a viscous-limited step under Verlet (unstable for an explicit viscous
    term) gets a warning naming predictorCorrector; under the
    predictor-corrector it does not.
(e) a block thrown at the floor at 8 m/s with c0 = 2 m/s (four times the
    sound speed; the walls' contact on, as by default) goes through it: exit
    1, the message names the particle, the wall's group and the time; the
    last good time is complete. With c0 = 20 m/s the same block stays in the
    tank to the same time, and so does (c)'s material that runs off the open
    end of its floor and falls past it."""

import math
import os
import re
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gsphcase import (case_folder, check, copy_case, execute, incomplete, report_problems,  # noqa: E402
                      run, set_entry, soft_check, stale_entries, times)

TUTORIAL = "granularDamBreak/a3.2"
CONTROL = "system/controlDict"
GEN = "system/particleGenDict"
PHYS = "constant/physicalProperties"
BOUND = "constant/boundaryProperties"


def solve(case):
    """Run the solver on case: (exit code, output), exit code None if it ran past 120 s."""
    return execute("granularSPHFoam", case, timeout=120)


def fatal_part(out):
    i = out.find("FATAL ERROR")
    return out[i:] if i >= 0 else ""


def check_stopped(case, out, rc, what, words, particle=True):
    """The common checks of a run that went wrong; returns the time it failed at."""
    message = fatal_part(out)
    check(rc == 1, "%s: exit code 1 (got %s)" % (what, rc))
    check(message != "", "%s: FATAL ERROR" % what)
    print("    " + " | ".join(l.strip() for l in message.splitlines()[:4] if l.strip()))
    for w in words:
        check(w in message, "%s: the message says %r" % (what, w))
    if particle:
        check(re.search(r"particle \d+", message) is not None, "%s: the message names a particle" % what)
    stamps = re.findall(r"at time ([-+]?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?)", message)
    check(stamps != [], "%s: the message names a time" % what)
    failed_at = float(stamps[-1])
    names = times(case)
    check(names and float(names[-1]) <= failed_at + 1e-12,
          "%s: no time directory after the failure time %g (latest %s)" % (what, failed_at, names[-1]))
    why = incomplete(case, names[-1], finite=True)
    check(not why, "%s: the last good time %s is still there, complete and finite%s"
          % (what, names[-1], " (" + why + ")" if why else ""))
    stale = stale_entries(case)
    check(not stale, "%s: no temporary entries left (%s)" % (what, " ".join(stale)))
    return failed_at


def main():
    started = time.time()
    with case_folder(TUTORIAL, "base") as base:
        top = os.path.dirname(base)
        set_entry(base, GEN, "spacing", "0.008")
        set_entry(base, CONTROL, "endTime", "0.05")
        set_entry(base, CONTROL, "writeInterval", "0.01")
        set_entry(base, CONTROL, "writeVtk", "no")

        # (a) a tiny sound speed with a huge Courant number blows up.
        case = copy_case(base, top, "blowUp")
        set_entry(case, PHYS, "c0", "0.5")
        set_entry(case, CONTROL, "maxCo", "1.0")
        set_entry(case, CONTROL, "maxDeltaT", "1")
        set_entry(case, CONTROL, "endTime", "1")
        run("particleGen", case)
        rc, out = solve(case)
        failed_at = check_stopped(case, out, rc, "(a) c0 0.5, maxCo 1", [])
        check(float(times(case)[-1]) > 0, "(a) it wrote good times before it failed at %g" % failed_at)

        # (b) minDeltaT above the natural step (about 5e-5 s here).
        case = copy_case(base, top, "minDeltaT")
        set_entry(case, CONTROL, "minDeltaT", "1e-4")
        run("particleGen", case)
        rc, out = solve(case)
        check_stopped(case, out, rc, "(b) minDeltaT 1e-4", ["minDeltaT", "time step"], particle=False)

        # ... but a minDeltaT below every natural step is no failure: with
        # maxDeltaT 3e-5 (below the acoustic limit, so every natural step is
        # 3e-5 s) and minDeltaT 2.5e-5, the run must go on even where the
        # solver shortens steps to land on the write times.
        case = copy_case(base, top, "minDeltaTBelow")
        set_entry(case, CONTROL, "maxDeltaT", "3e-5")
        set_entry(case, CONTROL, "minDeltaT", "2.5e-5")
        set_entry(case, CONTROL, "endTime", "0.02")
        run("particleGen", case)
        rc, out = solve(case)
        soft_check(rc == 0 and out.rstrip().endswith("End") and times(case)[-1] == "0.02",
                   "(b) minDeltaT 2.5e-5 below every natural step (3e-5): the run reaches endTime 0.02 "
                   "(exit %s%s)" % (rc, ": " + " | ".join(fatal_part(out).splitlines()[1:3]).strip()
                                    if rc else ""))

        # (c) a domain tighter than the runout: a tank open on the right, the
        # material runs out of it past x = 0.09.
        open_tank = copy_case(base, top, "openTankBase")
        set_entry(open_tank, GEN, "max", "(0.08 0.2)")          # the tank's max
        set_entry(open_tank, GEN, "walls", "(left bottom)")
        set_entry(open_tank, CONTROL, "endTime", "0.5")
        run("particleGen", open_tank)
        case = copy_case(open_tank, top, "domain")
        with open(os.path.join(case, BOUND), "a") as f:
            f.write("\ndomain\n{\n    min (-0.1 -0.1);\n    max (0.09 0.3);\n}\n")
        rc, out = solve(case)
        failed_at = check_stopped(case, out, rc, "(c) domain max (0.09 0.3)", ["left the domain", "(0.09 0.3)"])
        check(float(times(case)[-1]) > 0, "(c) it wrote good times before it failed at %g" % failed_at)
        m = re.search(r"particle \d+ at \(([^ ()]+) ([^ ()]+)\)", fatal_part(out))
        check(m is not None and not (-0.1 <= float(m.group(1)) <= 0.09 and -0.1 <= float(m.group(2)) <= 0.3),
              "(c) the position it names is outside the domain (%s)" % (m and m.group(0)))

        # Without the domain entry the same run gets past that time.
        case = copy_case(open_tank, top, "noDomain")
        set_entry(case, CONTROL, "endTime", "%.6g" % (math.ceil(failed_at * 100) / 100))
        rc, out = solve(case)
        check(rc == 0 and out.rstrip().endswith("End"),
              "(c) without the domain entry the run goes on to %s (exit %s)" % (times(case)[-1], rc))

        # (d) a scheme unstable for the limit that sets the step is warned
        # about: a viscosity cap high enough for the viscous limit to bind,
        # under Verlet (the tutorial's scheme) and under the predictor-corrector.
        for scheme, warned in (("verlet", True), ("predictorCorrector", False)):
            case = copy_case(base, top, "viscousLimit_" + scheme)
            set_entry(case, "constant/rheologyProperties", "stressTreatment", "viscosityCap")
            set_entry(case, "constant/rheologyProperties", "etaMax", "500")
            set_entry(case, "system/sphSchemes", "timeScheme", scheme)
            # A few hundred steps: long enough to be warned, short of Verlet's
            # instability, which at 8 mm takes the run out of the domain by 0.01 s.
            set_entry(case, CONTROL, "endTime", "0.002")
            run("particleGen", case)
            rc, out = solve(case)
            # The first step of both runs starts from the same state, where the
            # viscous limit binds (0.125 h^2 rho/eta_max is 4e-5 s, the acoustic 1e-4 s).
            check(rc == 0 and out.rstrip().endswith("End"), "(d) %s: the run ends (exit %s)" % (scheme, rc))
            warning = [l for l in out.splitlines() if l.startswith("Warning:")]
            check(bool(warning) == warned and (not warned or "predictorCorrector" in warning[0]),
                  "(d) %s: %s" % (scheme, warning[0] if warning else "no warning"))

        # (e) a block thrown at the floor faster than sound goes through it.
        thrown = copy_case(base, top, "thrownBase")
        gen = os.path.join(thrown, GEN)
        with open(gen) as f:
            text = f.read()
        text = re.sub(r"column\s*\{[^}]*\}", "column { min (0.15 0.016); max (0.25 0.1); velocity (0 -8); }", text)
        text = re.sub(r"\ngate\s*\{[^}]*\}", "\n", text)
        with open(gen, "w") as f:
            f.write(text)
        bound = os.path.join(thrown, BOUND)
        with open(bound) as f:
            text = f.read()
        with open(bound, "w") as f:
            f.write(re.sub(r"\n\s*gate\s*\{[^}]*\}", "\n", text))
        set_entry(thrown, CONTROL, "writeInterval", "0.002")
        set_entry(thrown, CONTROL, "endTime", "0.02")
        for c0, through in (("2", True), ("20", False)):
            case = copy_case(thrown, top, "thrown_c0_" + c0)
            set_entry(case, PHYS, "c0", c0)
            run("particleGen", case)
            rc, out = solve(case)
            check("Through-wall test: " in out, "(e) c0 %s: the log names the through-wall test" % c0)
            if through:
                failed_at = check_stopped(case, out, rc, "(e) c0 2, thrown at 8 m/s",
                                          ["went through the wall of boundary group 1", "raise c0"])
                check(float(times(case)[-1]) > 0, "(e) it wrote good times before it failed at %g" % failed_at)
            else:
                check(rc == 0 and out.rstrip().endswith("End") and times(case)[-1] == "0.02",
                      "(e) c0 20: the block stays in the tank to 0.02 s (exit %s%s)"
                      % (rc, ": " + " | ".join(fatal_part(out).splitlines()[1:3]).strip() if rc else ""))

        print("failures test took %.1f s" % (time.time() - started))
        report_problems()


if __name__ == "__main__":
    main()
