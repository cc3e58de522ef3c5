"""A short a = 3.2 collapse (8 mm, 0.05 s): the run the sanitizer
configuration (./Alltest, second stage) executes under AddressSanitizer and
UndefinedBehaviorSanitizer. Any memory error or undefined behaviour aborts the
solver and fails the test; otherwise it must end cleanly with every field
finite and the mass unchanged."""

import math

from gsphcase import *

case = temporary_case("granularDamBreak/a3.2")
set_entry(case, "system/particleGenDict", "spacing", "0.008")
set_entry(case, "system/controlDict", "endTime", "0.05")
set_entry(case, "system/controlDict", "writeInterval", "0.025")
# The tutorial's snapshots at 0.04 s and beyond: only those the 0.05 s run reaches.
set_entry(case, "system/surfaceSampleDict", "snapshotTimes", "(0.04)")
run("particleGen", case)
log = run("granularSPHFoam", case, threads=2)
check("End" in log, "the solver ends with End")
last = read_time(case, times(case)[-1])
check(all(math.isfinite(c) for v in last["velocity"] for c in v), "every velocity is finite")
check(sorted(material(read_time(case, "0"), "mass")) == sorted(material(last, "mass")), "mass conserved exactly")
run("surfaceSample", case, "-noPlots")
