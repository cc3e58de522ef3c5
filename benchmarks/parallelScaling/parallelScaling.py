#!/usr/bin/env python3
"""Parallel scaling of granularSPHFoam on the 3D channel collapse
(tutorials/granularDamBreak/channel3D, 0.01 s from rest: about 250 steps at 4 mm):

  strong  the 4 mm case (48 162 particles) serially on 1 and 2 OpenMP threads,
          and under mpirun on 1, 2 and 4 ranks of 1 thread (4 ranks share 2 cores:
          their times say nothing, their halo and messages do);
  halo    2 ranks at 8, 6, 4 and 3 mm: halo copies per real particle and the
          doubles sent per step, against the particle count;
  weak    1 rank on the 45 mm wide channel against 2 ranks on one twice as wide.

Each run's figures come from the solver's own summary (particle-steps per s,
wall time, halo, seconds computing and communicating per rank). Writes the
table to results.dat in the folder given (default: a temporary one).
Usage: parallelScaling.py [work folder]    (after ./Allwmake)"""

import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BIN = os.path.join(ROOT, "platform", "bin")
TUTORIAL = os.path.join(ROOT, "tutorials", "granularDamBreak", "channel3D")
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMP_WAIT_POLICY="passive")


def set_entry(path, key, value):
    with open(path) as f:
        text = f.read()
    text, n = re.subn(r"^(\s*)" + re.escape(key) + r"(\s+)[^;]*;", lambda m: m.group(1) + key + m.group(2) + value + ";",
                      text, count=1, flags=re.MULTILINE)
    if n == 0:
        text += "\n%s %s;\n" % (key, value)
    with open(path, "w") as f:
        f.write(text)


def prepare(work, label, spacing, width=0.045):
    case = os.path.join(work, label)
    shutil.copytree(TUTORIAL, case, ignore=shutil.ignore_patterns("[0-9]*", "processor*", "VTK", "log.*", "postProcessing"))
    control = os.path.join(case, "system", "controlDict")
    set_entry(control, "endTime", "0.01")
    set_entry(control, "writeInterval", "0.01")
    set_entry(control, "writeVtk", "no")
    generator = os.path.join(case, "system", "particleGenDict")
    set_entry(generator, "spacing", str(spacing))
    with open(generator) as f:
        text = f.read().replace("0.045", "%g" % width)
    with open(generator, "w") as f:
        f.write(text)
    subprocess.run([os.path.join(BIN, "particleGen"), "-case", case], check=True, stdout=subprocess.DEVNULL)
    return case


def run(case, ranks, threads):
    """Run the case from its time 0 (decomposed if ranks > 0) and return the summary's figures."""
    for entry in os.listdir(case):
        if entry.startswith("processor") or (entry[0].isdigit() and entry != "0"):
            shutil.rmtree(os.path.join(case, entry))
    env = dict(ENV, OMP_NUM_THREADS=str(threads))
    solver = os.path.join(BIN, "granularSPHFoam")
    if ranks:
        with open(os.path.join(case, "system", "decomposeParDict"), "w") as f:
            f.write("numberOfSubdomains %d;\nmethod recursiveBisection;\nmaxImbalance 1.1;\n" % ranks)
        subprocess.run([os.path.join(BIN, "decomposePar"), "-case", case], check=True, stdout=subprocess.DEVNULL)
        command = ["mpirun", "-np", str(ranks), "--oversubscribe", "--bind-to", "none", solver, "-case", case, "-parallel"]
    else:
        command = [solver, "-case", case]
    out = subprocess.run(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, check=True).stdout.decode()
    figure = lambda pattern: float(re.search(pattern, out).group(1))
    result = {
        "particles": int(figure(r"particles\s*:\s*(\d+)")),
        "steps": int(figure(r"steps\s*:\s*(\d+)")),
        "wall": figure(r"wall time\s*:\s*([0-9.eE+-]+)"),
        "rate": figure(r"particle-steps per s\s*:\s*([0-9.eE+-]+)"),
    }
    if ranks:
        result["halo"] = figure(r"copies per real particle mean ([0-9.eE+-]+)")
        result["haloMax"] = figure(r"copies per real particle mean [0-9.eE+-]+, largest ([0-9.eE+-]+)")
        result["kib"] = figure(r"sent per step per rank mean ([0-9.eE+-]+) KiB")
        m = re.search(r"computing ([0-9. eE+-]+), communicating ([0-9. eE+-]+)", out)
        result["computing"] = [float(v) for v in m.group(1).split()]
        result["communicating"] = [float(v) for v in m.group(2).split()]
    return result


def main():
    work = sys.argv[1] if len(sys.argv) > 1 else tempfile.mkdtemp(prefix="gsph_scaling_")
    os.makedirs(work, exist_ok=True)
    rows = []

    def row(kind, label, spacing, ranks, threads, r):
        line = "%-7s %-14s %6.3f %3d %2d %8d %5d %8.2f %10.3e" % (kind, label, spacing, ranks, threads, r["particles"],
                                                                  r["steps"], r["wall"], r["rate"])
        if ranks:
            line += " %7.4f %7.4f %9.1f  %s | %s" % (r["halo"], r["haloMax"], r["kib"],
                                                     " ".join("%.2f" % c for c in r["computing"]),
                                                     " ".join("%.2f" % c for c in r["communicating"]))
        print(line, flush=True)
        rows.append(line)

    case = prepare(work, "strong", 0.004)
    for label, ranks, threads in (("serial-1t", 0, 1), ("serial-2t", 0, 2), ("np1", 1, 1), ("np2", 2, 1), ("np4", 4, 1)):
        row("strong", label, 0.004, ranks, threads, run(case, ranks, threads))
    for spacing in (0.008, 0.006, 0.003):
        case = prepare(work, "halo%g" % spacing, spacing)
        row("halo", "np2", spacing, 2, 1, run(case, 2, 1))
    wide = prepare(work, "weak", 0.004, width=0.09)
    row("weak", "np2-wide", 0.004, 2, 1, run(wide, 2, 1))
    with open(os.path.join(work, "results.dat"), "w") as f:
        f.write("# kind label spacing ranks threads particles steps wall_s particle_steps_per_s "
                "[halo_per_particle_mean largest KiB_per_step_per_rank  computing_s per rank | communicating_s per rank]\n")
        f.write("\n".join(rows) + "\n")
    print("wrote " + os.path.join(work, "results.dat"))


if __name__ == "__main__":
    main()
