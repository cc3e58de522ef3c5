#!/usr/bin/env python3
"""Restart: a run to T in one go and a run to T/2 resumed to T (startFrom
latestTime) write identical time directories, bit for bit (binary writeFormat);
the resumed run says it started from T/2.  This holds for the Verlet scheme
with a carried stress (granular a = 3.2 collapse, elastoPlastic: the stress
leaps with the velocity) and without (water dam break), whose level n-1 and
Euler cycle are written with every time.  startFrom startTime with the startTime
of a written time resumes from that time and again ends bit for bit identical;
a time written by the predictor-corrector resumed with Verlet starts the
scheme's history afresh with a note and keeps the stress;
startFrom startTime with a time that was not written is a fatal error, and so
is a start time whose run state is another time's or missing, has no place in
the Euler cycle beside its history, a negative step index or a rest time after
it, or which lacks one of the carried fields or holds a value of one that is not
finite (an entry of the run state that no model keeps gets a note, and the run
goes on as before); a run through a link to its folder names its VTK
series after the folder, so resumed through either path it keeps one
series; a restart never rewrites its start time, nor a
run its initial conditions, so a case whose later times are removed runs again
alike; purgeWrite removes a start time whose name is rounded above its time."""

import filecmp
import os
import re
import shutil
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gsphcase import (case_folder, check, copy_case, run, same_time_directory, set_binary_value,  # noqa: E402
                      set_entry, snapshot, snapshot_changes, stale_entries, times)

TUTORIAL = "granularDamBreak/a3.2"
CONTROL = "system/controlDict"
T = "0.04"
HALF = "0.02"


def same_vtk(a, b, what):
    """Check VTK/ of case b holds the same files, with the same bytes, as that of case a."""
    va, vb = os.path.join(a, "VTK"), os.path.join(b, "VTK")
    check(sorted(os.listdir(va)) == sorted(os.listdir(vb)),
          "%s: VTK/ holds the same files (%s)" % (what, " ".join(sorted(os.listdir(vb)))))
    differ = [f for f in os.listdir(va)
              if not filecmp.cmp(os.path.join(va, f), os.path.join(vb, f), shallow=False)]
    check(not differ, "%s: VTK/ files identical bit for bit%s"
          % (what, " (differ: %s)" % " ".join(differ) if differ else ""))


def replace_in(path, old, new):
    """Replace the text old, which must be there, by new in the file path."""
    with open(path) as f:
        text = f.read()
    check(old in text, "setup: %r in %s" % (old, path))
    with open(path, "w") as f:
        f.write(text.replace(old, new))


def resub_in(path, pattern, new):
    """Replace the one match of the regular expression pattern by new in the file path."""
    with open(path) as f:
        text, count = re.subn(pattern, new, f.read())
    check(count == 1, "setup: one %r in %s" % (pattern, path))
    with open(path, "w") as f:
        f.write(text)


def no_leftovers(case):
    """Check no temporary or set-aside entry is left in case."""
    check(not stale_entries(case), "no temporary or set-aside entries left in %s" % os.path.basename(case))


def main():
    started = time.time()
    with case_folder(TUTORIAL, "base") as base:
        top = os.path.dirname(base)
        set_entry(base, "system/particleGenDict", "spacing", "0.008")
        set_entry(base, CONTROL, "writeInterval", "0.01")
        set_entry(base, CONTROL, "writeFormat", "binary")
        set_entry(base, CONTROL, "startFrom", "latestTime")
        run("particleGen", base)

        # One go to T.
        full = copy_case(base, top, "full")
        set_entry(full, CONTROL, "endTime", T)
        out = run("granularSPHFoam", full)
        check("Starting from time 0:" in out, "the uninterrupted run starts from time 0")
        check(times(full) == ["0", "0.01", "0.02", "0.03", T],
              "the uninterrupted run wrote 0 0.01 0.02 0.03 %s (%s)" % (T, " ".join(times(full))))
        # The initial conditions are left as particleGen wrote them, the gate
        # (removed at t = 0) included, so the case runs again from them alike.
        same_time_directory(os.path.join(base, "0"), os.path.join(full, "0"),
                            "time 0 after the run and as particleGen wrote it")
        rerun = copy_case(full, top, "rerun")
        for name in times(rerun)[1:]:
            shutil.rmtree(os.path.join(rerun, name))
        shutil.rmtree(os.path.join(rerun, "VTK"), ignore_errors=True)
        out = run("granularSPHFoam", rerun)
        check("Starting from time 0:" in out, "the case run again, its later times removed, starts from time 0")
        same_time_directory(os.path.join(full, T), os.path.join(rerun, T),
                            "final time %s of the case run again from its initial conditions" % T)
        fields = os.listdir(os.path.join(full, HALF))
        check("stressXY0" in fields and "velocity0X" in fields,
              "time %s holds the Verlet history of the stress and the velocity (stressXY0, velocity0X)" % HALF)

        # To T/2, then resumed to T.
        resumed = copy_case(base, top, "resumed")
        set_entry(resumed, CONTROL, "endTime", HALF)
        out = run("granularSPHFoam", resumed)
        check(times(resumed)[-1] == HALF, "the first half ends with time %s" % HALF)
        same_time_directory(os.path.join(full, HALF), os.path.join(resumed, HALF),
                            "time %s of the first half and of the uninterrupted run" % HALF)
        set_entry(resumed, CONTROL, "endTime", T)
        out = run("granularSPHFoam", resumed)
        m = re.search(r"Starting from time (\S+):", out)
        check(m is not None and m.group(1) == HALF,
              "the resumed run's log says it started from time %s (%s)" % (HALF, m and m.group(1)))
        check(re.search(r"simulated time\s*:\s*0\.02 s", out) is not None,
              "the resumed run simulated only the second half")
        check(times(resumed) == times(full), "the resumed run wrote the same times")
        same_time_directory(os.path.join(full, T), os.path.join(resumed, T),
                            "final time %s of the resumed and the uninterrupted run" % T)
        same_time_directory(os.path.join(full, "0.03"), os.path.join(resumed, "0.03"),
                            "time 0.03 of the resumed and the uninterrupted run")
        no_leftovers(resumed)
        same_vtk(full, resumed, "the resumed run")

        # The first half through a link to the case folder, the second through
        # its own path: one VTK series, named after the folder the link reaches.
        linked = copy_case(base, top, "linked")
        link = os.path.join(top, "linked", "link")
        os.symlink("case", link)
        set_entry(linked, CONTROL, "endTime", HALF)
        run("granularSPHFoam", link)
        set_entry(linked, CONTROL, "endTime", T)
        run("granularSPHFoam", linked)
        same_vtk(full, linked, "the run through a link to its folder, resumed through the folder's own path")

        # startFrom startTime, from a written time of a finished run: rewrites
        # the later times with the same bytes.
        again = copy_case(full, top, "again")
        set_entry(again, CONTROL, "startFrom", "startTime")
        set_entry(again, CONTROL, "startTime", "0.01")
        out = run("granularSPHFoam", again)
        m = re.search(r"Starting from time (\S+):", out)
        check(m is not None and m.group(1) == "0.01",
              "startFrom startTime 0.01 starts from time 0.01 (%s)" % (m and m.group(1)))
        check(out.rstrip().endswith("End"), "it runs to the end")
        check(times(again) == times(full), "it rewrites the same times")
        same_time_directory(os.path.join(full, T), os.path.join(again, T),
                            "final time %s after startFrom startTime 0.01" % T)
        same_time_directory(os.path.join(full, HALF), os.path.join(again, HALF),
                            "time %s after startFrom startTime 0.01" % HALF)
        no_leftovers(again)
        same_vtk(full, again, "the run from startTime 0.01")

        # startFrom startTime 0 on a fresh case behaves like latestTime there.
        fresh = copy_case(base, top, "fresh")
        set_entry(fresh, CONTROL, "startFrom", "startTime")
        set_entry(fresh, CONTROL, "startTime", "0")
        set_entry(fresh, CONTROL, "endTime", HALF)
        out = run("granularSPHFoam", fresh)
        check("Starting from time 0:" in out, "startFrom startTime 0 starts from time 0")
        same_time_directory(os.path.join(full, HALF), os.path.join(fresh, HALF),
                            "time %s after startFrom startTime 0" % HALF)

        # startFrom startTime with a time that has no directory: fatal, nothing written.
        missing = copy_case(full, top, "missing")
        set_entry(missing, CONTROL, "startFrom", "startTime")
        set_entry(missing, CONTROL, "startTime", "0.015")
        before = times(missing)
        out = run("granularSPHFoam", missing, expect=1)
        check("FATAL ERROR" in out and os.path.join(missing, CONTROL) in out,
              "startFrom startTime 0.015 (not written) is a fatal error naming the controlDict")
        check(times(missing) == before, "and it writes no time directory")

        # purgeWrite removes a start time whose name is rounded above its exact
        # time (as after a stop by a signal), like any other written time.
        rounded = copy_case(base, top, "rounded")
        set_entry(rounded, CONTROL, "endTime", "0.0123456789")
        run("granularSPHFoam", rounded)
        check(times(rounded)[-1] == "0.0123457", "the run to 0.0123456789 s ends with time 0.0123457 (%s)"
              % times(rounded)[-1])
        set_entry(rounded, CONTROL, "endTime", T)
        set_entry(rounded, CONTROL, "purgeWrite", "1")
        run("granularSPHFoam", rounded)
        check(times(rounded) == ["0", T], "resumed with purgeWrite 1, it keeps 0 and %s only (%s)"
              % (T, " ".join(times(rounded))))

        # A finished run run again: nothing to run, and nothing written.
        before = snapshot(full)
        out = run("granularSPHFoam", full)
        added, removed, changed = snapshot_changes(before, snapshot(full))
        check("nothing to run" in out and not (added or removed or changed),
              "the finished run run again says there is nothing to run and writes nothing (added %s, changed %s)"
              % (added, changed))

        # A restart leaves its start time as the run that wrote it left it, even
        # in a copy under another name, which starts a VTK series of its own.
        renamed = os.path.join(top, "renamed")
        shutil.copytree(full, renamed)
        set_entry(renamed, CONTROL, "startFrom", "startTime")
        set_entry(renamed, CONTROL, "startTime", HALF)
        before = snapshot(os.path.join(renamed, HALF))
        run("granularSPHFoam", renamed)
        added, removed, changed = snapshot_changes(before, snapshot(os.path.join(renamed, HALF)))
        check(not (added or removed or changed),
              "the start time %s is not rewritten (added %s, removed %s, changed %s)" % (HALF, added, removed, changed))
        same_time_directory(os.path.join(full, T), os.path.join(renamed, T),
                            "final time %s of the renamed copy resumed from %s" % (T, HALF))

        # A model changed for the resumed run: its fields, all absent, start afresh, with a note: a
        # treatment (viscosityCap carries no stress), or the time scheme (the predictor-corrector keeps no
        # history), whose history of the stress starts afresh with it while the stress is kept.
        for label, dictionary, key, first, then, note, kept in (
                ("changedModel", "constant/rheologyProperties", "stressTreatment", "viscosityCap", "elastoPlastic",
                 "none of the fields of the stress treatment", None),
                ("changedScheme", "system/sphSchemes", "timeScheme", "predictorCorrector", "verlet",
                 "none of the fields of the time scheme", "stress treatment")):
            changed = copy_case(base, top, label)
            set_entry(changed, dictionary, key, first)
            set_entry(changed, CONTROL, "endTime", HALF)
            run("granularSPHFoam", changed)
            set_entry(changed, dictionary, key, then)
            set_entry(changed, CONTROL, "endTime", T)
            out = run("granularSPHFoam", changed)
            check(note in out and (kept is None or kept not in out) and times(changed)[-1] == T,
                  "%s resumed as %s: a note that its fields start afresh (%s), and the run ends at %s"
                  % (first, then, "the stress kept" if kept else "the stress too", T))

        # An entry of the run state that no model of this run keeps: a note naming it, and the run as before.
        noted = copy_case(full, top, "notedEntry")
        set_entry(noted, CONTROL, "startFrom", "startTime")
        set_entry(noted, CONTROL, "startTime", HALF)
        with open(os.path.join(noted, HALF, "uniform", "time"), "a") as f:
            f.write("foo    1;\n")
        out = run("granularSPHFoam", noted)
        check("holds 'foo'" in out and "ignored" in out, "an unknown run-state entry: a note names it (%s)" % out[-300:])
        same_time_directory(os.path.join(full, T), os.path.join(noted, T),
                            "final time %s resumed from a run state with an unknown entry" % T)

        # A damaged start time: a fatal error naming what is wrong, and nothing written.
        for label, damage, words in (
                ("another time's state", lambda d: replace_in(os.path.join(d, "uniform", "time"), "value       0.02;",
                                                              "value       0.5;"), ("uniform", "'value'", "0.5")),
                ("no run state", lambda d: os.remove(os.path.join(d, "uniform", "time")), ("uniform", "missing")),
                ("a carried field missing", lambda d: os.remove(os.path.join(d, "stressXY0")), ("'stressXY0'",)),
                ("a carried field not finite", lambda d: set_binary_value(os.path.join(d, "stressXX"), 40, "<d", float("nan")),
                 ("stressXX", "finite", "particle 40")),
                ("its Euler cycle's entry misspelt", lambda d: replace_in(os.path.join(d, "uniform", "time"),
                                                                     "verletStepsSinceEuler", "verletSteps"),
                 ("'verletStepsSinceEuler'", "missing")),
                ("a negative step index", lambda d: resub_in(os.path.join(d, "uniform", "time"), r"index\s+\d+;",
                                                             "index -5;"), ("'index'", "-5")),
                ("a rest time after the start", lambda d: resub_in(os.path.join(d, "uniform", "time"),
                                                                   r"restSince\s+\S+;", "restSince 5;"),
                 ("'restSince'", "found 5"))):
            damaged = copy_case(full, top, "damaged_" + label.replace(" ", "_").replace("'", ""))
            set_entry(damaged, CONTROL, "startFrom", "startTime")
            set_entry(damaged, CONTROL, "startTime", HALF)
            damage(os.path.join(damaged, HALF))
            before = snapshot(damaged)
            out = run("granularSPHFoam", damaged, expect=1)
            check("FATAL ERROR" in out and os.path.join(damaged, HALF) in out and all(w in out for w in words),
                  "start time with %s: a fatal error naming its directory and %s\n%s" % (label, words, out[-500:]))
            added, removed, changed = snapshot_changes(before, snapshot(damaged))
            check(not (added or removed or changed), "start time with %s: nothing written" % label)

    verlet_restart()
    print("restart test took %.1f s" % (time.time() - started))


def verlet_restart():
    """The water dam break (timeScheme verlet) resumed at a write time that
    falls inside an Euler cycle ends bit for bit as the uninterrupted run."""
    with case_folder("waterDamBreak", "verletBase") as base:
        top = os.path.dirname(base)
        set_entry(base, "system/particleGenDict", "spacing", "0.04")
        set_entry(base, CONTROL, "writeInterval", "0.01")
        set_entry(base, CONTROL, "writeVtk", "no")
        run("particleGen", base)
        full = copy_case(base, top, "verletFull")
        set_entry(full, CONTROL, "endTime", T)
        out = run("granularSPHFoam", full)
        check("time scheme verlet" in out, "the water dam break runs the Verlet scheme")
        steps = int(re.search(r"steps\s*:\s*(\d+)", out).group(1))
        check(steps % 40 != 0, "the run does not end on an Euler step (%d steps)" % steps)
        fields = os.listdir(os.path.join(full, HALF))
        check("velocity0X" in fields and "density0" in fields,
              "time %s holds the Verlet history (velocity0X, density0)" % HALF)
        resumed = copy_case(base, top, "verletResumed")
        set_entry(resumed, CONTROL, "endTime", HALF)
        run("granularSPHFoam", resumed)
        set_entry(resumed, CONTROL, "endTime", T)
        out = run("granularSPHFoam", resumed)
        check("Starting from time %s:" % HALF in out, "the Verlet run resumed from %s" % HALF)
        for name in ("0.03", T):
            same_time_directory(os.path.join(full, name), os.path.join(resumed, name),
                                "Verlet: time %s of the resumed and the uninterrupted run" % name)


if __name__ == "__main__":
    main()
