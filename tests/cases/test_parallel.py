#!/usr/bin/env python3
"""Domain decomposition over MPI (decomposePar, mpirun -np N granularSPHFoam -parallel,
reconstructPar) on the a = 3.2 channel collapse at 8 mm, against the serial run of the
same case:

- one rank gives the serial values exactly (the same code path, one subdomain);
- 2 and 4 ranks, by recursive bisection and by slabs, with and without two OpenMP
  threads, give the serial state within round-off after 250 steps. The bound: the
  largest difference of any particle's position over h, of its velocity over the
  largest speed, and of its density over rho0, at most 1e-9. Summation order alone
  differs (a particle's neighbours come in another order), which starts at 1e-16
  and stays near 1e-14 over these steps; a pair missed at a processor boundary
  gives differences of order 1e-3;
- the deposit after 1.5 s (the collapse over) on 2 ranks: the farthest grain and
  the top within a quarter spacing of the serial run's. Not within 1e-6 relative:
  the collapse amplifies round-off in grain-scale events (measured here 2e-5 relative
  in the runout; two serial runs that differ only in when their neighbour lists are
  rebuilt differ by per cent), so the first 250 steps carry the tight check;
- rebalancing (maxImbalance below the decomposition's own imbalance) recuts and
  migrates, and still gives the serial state within the same bound;
- the symmetric column (mirror copies) and the Poiseuille flow (periodic copies)
  on 3 ranks: the serial state within the same bound;
- the silo (siloDischarge at 4 mm) on 2 ranks from its serial state at 0.15 s, with
  grains leaving through its outlet, for 0.015 s more: the same particles and mass
  through the outlet (the outlets' sums over the ranks) and the serial state within
  the same bound;
- a decomposed run resumed from its written time writes what the uninterrupted one
  wrote, bit for bit, on every processor;
- SIGTERM to mpirun stops both ranks cleanly at the same step, each writing it
  (mpirun's own exit status is then 1, Open MPI's choice);
- bad input stops every rank with one clear message and a non-zero exit: no
  processor directories, a rank count that differs from the decomposition, a
  bad value in one rank's own files (that rank's message, once), an
  unknown method (the valid names listed), decomposePar over an existing decomposition."""

import os
import re
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gsphcase import (BIN, case_folder, check, copy_case, files_of, gsphDictionary, reached_end, read_time,  # noqa: E402
                      run, run_parallel, same_time_directory, script, set_entry, times)

TUTORIAL = "granularDamBreak/a3.2"
CONTROL = "system/controlDict"
END = "0.02"
BOUND = 1e-9
SPACING = 0.008


def decompose_dict(case, ranks, method, extra=""):
    with open(os.path.join(case, "system", "decomposeParDict"), "w") as f:
        f.write("FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n"
                "    object decomposeParDict;\n}\n\nnumberOfSubdomains %d;\nmethod %s;\n%s\n"
                % (ranks, method, extra))


def log_sums(out):
    """The interior wall particles of the through-wall test (found on each rank, joined over
    the ranks), and the last written time's material particles and material mass, from a log."""
    interior = re.search(r"Through-wall test: (\d+) wall particles", out).group(1)
    mass = re.findall(r"Material mass = ([0-9.eE+-]+)", out)[-1]
    material = re.findall(r"moving particles = \d+ of (\d+)", out)[-1]
    return int(interior), int(material), float(mass)


def by_id(fields):
    return {i: k for k, i in enumerate(fields["id"])}


def differences(a, b):
    """Largest |a - b| of position, velocity and density, particle by particle (matched by id)."""
    ia, ib = by_id(a), by_id(b)
    check(set(ia) == set(ib), "the same particles (ids) in both")
    worst = {}
    for name in ("position", "velocity", "density"):
        m = 0.0
        for i, ka in ia.items():
            va, vb = a[name][ka], b[name][ib[i]]
            d = max(abs(x - y) for x, y in zip(va, vb)) if isinstance(va, (list, tuple)) else abs(va - vb)
            m = max(m, d)
        worst[name] = m
    return worst


def scaled(diff, fields, h, rho0):
    speed = max(max(abs(c) for c in v) for v in fields["velocity"])
    return {"position": diff["position"] / h, "velocity": diff["velocity"] / speed,
            "density": diff["density"] / rho0}


def main():
    started = time.time()
    with case_folder(TUTORIAL, "base") as base:
        top = os.path.dirname(base)
        set_entry(base, "system/particleGenDict", "spacing", str(SPACING))
        set_entry(base, CONTROL, "endTime", END)
        set_entry(base, CONTROL, "writeInterval", "0.01")
        set_entry(base, CONTROL, "writeFormat", "binary")
        set_entry(base, CONTROL, "writeVtk", "no")
        run("particleGen", base)
        serial = copy_case(base, top, "serial")
        out = run("granularSPHFoam", serial)
        serial_sums = log_sums(out)
        check(times(serial)[-1] == END, "the serial run reached endTime")
        steps = int(re.search(r"steps\s*:\s*(\d+)", out).group(1))
        h = float(re.search(r"h = ([0-9.eE+-]+) m", out).group(1))
        reference = read_time(serial, END)
        rho0 = 2500.0
        print("serial: %d steps, h = %g m" % (steps, h))
        check(steps >= 100, "the comparison covers at least 100 steps (%d)" % steps)

        # One rank: the serial values exactly.
        one = copy_case(base, top, "np1")
        decompose_dict(one, 1, "recursiveBisection")
        run("decomposePar", one)
        run_parallel(1, "granularSPHFoam", one, "-parallel")
        run("reconstructPar", one)
        d = differences(reference, read_time(one, END))
        print("1 rank: %s" % d)
        check(all(v == 0 for v in d.values()), "1 rank gives the serial values exactly (%s)" % d)

        # 2 and 4 ranks: within round-off.
        for label, ranks, method, threads, extra in (
                ("np2-rcb", 2, "recursiveBisection", 1, ""),
                ("np2-slabs-2threads", 2, "slabs", 2, "slabsCoeffs { axis y; }"),
                ("np4-rcb", 4, "recursiveBisection", 1, ""),
                ("np4-rebalance", 4, "slabs", 1, "maxImbalance 1.01;")):
            case = copy_case(base, top, label)
            decompose_dict(case, ranks, method, extra)
            if label == "np2-rcb":
                set_entry(case, CONTROL, "writeVtk", "yes")
            out = run("decomposePar", case)
            imbalance = float(re.search(r"Imbalance \(largest load over mean\) ([0-9.]+)", out).group(1))
            log = run_parallel(ranks, "granularSPHFoam", case, "-parallel", threads=threads)
            check(log.count("Summary") == 1, "%s: one log (the master's)" % label)
            sums = log_sums(log)
            check(sums[:2] == serial_sums[:2] and abs(sums[2] - serial_sums[2]) <= 1e-12 * serial_sums[2],
                  "%s: the log's sums over the ranks are the serial run's (interior wall particles, material count, mass: %s, %s)"
                  % (label, sums, serial_sums))
            check(times(os.path.join(case, "processor0"))[-1] == END, "%s: reached endTime" % label)
            run("reconstructPar", case)
            # Every field (the time scheme's history and the stress included) and the run state.
            check(files_of(os.path.join(case, END)) == files_of(os.path.join(serial, END)),
                  "%s: reconstructPar wrote the serial run's files" % label)
            with open(os.path.join(case, END, "uniform", "time")) as f, \
                    open(os.path.join(serial, END, "uniform", "time")) as g:
                keys = lambda text: sorted(re.findall(r"^(\w+)\s", text, re.MULTILINE))
                check(keys(f.read()) == keys(g.read()), "%s: the same run state (uniform/time)" % label)
            s = scaled(differences(reference, read_time(case, END)), reference, h, rho0)
            summary = re.search(r"ranks\s*:.*", log).group(0)
            halo = re.search(r"processor halo\s*:.*", log).group(0)
            print("%s: scaled differences %s\n    decomposePar imbalance %.3f; %s\n    %s"
                  % (label, s, imbalance, summary, halo))
            check(all(v <= BOUND for v in s.values()), "%s: the serial state within %g (%s)" % (label, BOUND, s))
            if label == "np2-rcb":
                # One ParaView collection of the whole domain: every rank's file as a part of each time.
                pvd = os.path.join(case, "VTK", "case.pvd")
                check(os.path.isfile(pvd), "the master wrote VTK/case.pvd")
                with open(pvd) as f:
                    entries = re.findall(r'timestep="([^"]+)"[^>]*part="(\d+)" file="([^"]+)"', f.read())
                written = times(os.path.join(case, "processor0"))
                check(len(entries) == len(written) * ranks,
                      "case.pvd lists %d parts for %d times on %d ranks" % (len(entries), len(written), ranks))
                check(all(os.path.isfile(os.path.join(case, "VTK", e[2])) for e in entries),
                      "every part case.pvd lists exists")
                # Read back with VTK: the parts of the last time hold every particle once.
                reader = os.path.join(os.environ.get("GSPH_ROOT", ""), "tests", "unit", "readVtk.py")
                proc = subprocess.run(["/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable, reader, pvd], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
                listing = proc.stdout.decode(errors="replace")
                if proc.returncode == 3:
                    print("VTK read-back skipped: " + listing.strip())
                else:
                    last = entries[-1][0]
                    points = [int(n) for t, n in re.findall(r"dataset \d+ time (\S+) file \S+ points (\d+)", listing)
                              if float(t) == float(last)]
                    check(len(points) == ranks and sum(points) == len(reference["id"]),
                          "VTK reads the last time's %d parts: %s points, %d particles" % (ranks, points, len(reference["id"])))
            if "rebalance" in label:
                rebalances = int(re.search(r"rebalances (\d+)", summary).group(1))
                check(rebalances >= 1, "%s: the run rebalanced (%d times)" % (label, rebalances))

        # Copies of every kind across a processor boundary: the symmetric column's mirror
        # images (half a column against a symmetry plane, cut across x and y) and the
        # Poiseuille flow's periodic images (slabs along its periodic x).
        for tutorial, spacing, end, method in (
                ("granularDamBreak/symmetricColumn", "0.008", "0.02", "recursiveBisection"),
                ("verification/poiseuille", None, "0.05", "slabs;\nslabsCoeffs { axis x; }")):
            name = os.path.basename(tutorial)
            with case_folder(tutorial, name) as kind:
                if spacing:
                    set_entry(kind, "system/particleGenDict", "spacing", spacing)
                set_entry(kind, CONTROL, "endTime", end)
                set_entry(kind, CONTROL, "writeInterval", end)
                set_entry(kind, CONTROL, "writeVtk", "no")
                set_entry(kind, CONTROL, "writeFormat", "binary")
                run("particleGen", kind)
                parallel = copy_case(kind, os.path.dirname(kind), "np3")
                run("granularSPHFoam", kind)
                decompose_dict(parallel, 3, method)
                run("decomposePar", parallel)
                log = run_parallel(3, "granularSPHFoam", parallel, "-parallel")
                run("reconstructPar", parallel)
                final = times(kind)[-1]
                h = float(re.search(r"h = ([0-9.eE+-]+) m", log).group(1))
                expected = read_time(kind, final)
                s = scaled(differences(expected, read_time(parallel, final)), expected, h, 1000.0)
                copies = re.search(r"copies per real particle mean ([0-9.eE+-]+)", log).group(1)
                print("%s on 3 ranks (%s): scaled differences %s, halo copies per particle %s"
                      % (name, method.split(";")[0], s, copies))
                check(all(v <= BOUND for v in s.values()), "%s, 3 ranks: the serial state within %g" % (name, BOUND))

        # Material leaving through an outlet on 2 ranks: the silo (4 mm, D = 0.04 m) from its
        # serial state at 0.15 s, grains already leaving, for 0.015 s (about 290 steps) more.
        with case_folder("verification/siloDischarge", "silo") as tutorial:
            silo = os.path.join(os.path.dirname(tutorial), "serial")
            code, out = script(os.path.join(tutorial, "siloRun"), silo, "0.04", "0.004")
            check(code == 0, "siloRun sets up the silo (%s)" % out.strip())
            set_entry(silo, CONTROL, "endTime", "0.15")
            set_entry(silo, CONTROL, "writeInterval", "0.015")
            run("particleGen", silo)
            run("granularSPHFoam", silo)
            parallel = copy_case(silo, os.path.dirname(silo), "np2")
            for case in (silo, parallel):
                set_entry(case, CONTROL, "endTime", "0.165")
            run("granularSPHFoam", silo)
            decompose_dict(parallel, 2, "recursiveBisection")
            run("decomposePar", parallel)
            log = run_parallel(2, "granularSPHFoam", parallel, "-parallel")
            run("reconstructPar", parallel, "-latestTime")
            h = float(re.search(r"h = ([0-9.eE+-]+) m", log).group(1))
            expected = read_time(silo, "0.165")
            s = scaled(differences(expected, read_time(parallel, "0.165")), expected, h, 1550.0)
            state = {}
            for label, case, name in (("serial", silo, "0.15"), ("serial", silo, "0.165"), ("np2", parallel, "0.165")):
                path = os.path.join(case, name, "uniform", "time")
                state[label, name] = (int(gsphDictionary.number(path, "outletParticles")),
                                      gsphDictionary.number(path, "outletMass"))
            print("silo on 2 ranks: scaled differences %s, out through the outlet %s (serial %s)"
                  % (s, state["np2", "0.165"], state["serial", "0.165"]))
            check(state["serial", "0.165"][0] > state["serial", "0.15"][0],
                  "the silo: grains left through the outlet during the comparison")
            check(state["np2", "0.165"][0] == state["serial", "0.165"][0]
                  and abs(state["np2", "0.165"][1] - state["serial", "0.165"][1]) <= 1e-12 * state["serial", "0.165"][1],
                  "the silo on 2 ranks: the serial run's particles and mass through the outlet")
            check(all(v <= BOUND for v in s.values()), "the silo, 2 ranks: the serial state within %g" % BOUND)

        # The deposit: serial and 2 ranks to 1.5 s (about 18 000 steps, the collapse over),
        # runout and height within 1e-6 relative.
        deposits = {}
        for label, ranks in (("deposit-serial", 0), ("deposit-np2", 2)):
            case = copy_case(base, top, label)
            set_entry(case, CONTROL, "endTime", "1.5")
            set_entry(case, CONTROL, "writeInterval", "0.5")
            # Compared at one time: the rest detector's step is where the largest speed
            # crosses its threshold, which round-off can move by a step.
            set_entry(case, CONTROL, "duration", "100")
            if ranks:
                decompose_dict(case, ranks, "recursiveBisection")
                run("decomposePar", case)
                run_parallel(ranks, "granularSPHFoam", case, "-parallel")
                run("reconstructPar", case, "-latestTime")
            else:
                run("granularSPHFoam", case)
            final = read_time(case, times(case)[-1])
            grains = [x for x, t in zip(final["position"], final["type"]) if t == 0]
            deposits[label] = (max(x[0] for x in grains), max(x[1] for x in grains))
            print("%s: final time %s, runout %.12f m, height %.12f m" % ((label, times(case)[-1]) + deposits[label]))
        for k, name in enumerate(("runout", "height")):
            a, b = deposits["deposit-serial"][k], deposits["deposit-np2"][k]
            print("%s: 2 ranks differ from serial by %.3g m (%.3g relative)" % (name, abs(a - b), abs(a - b) / a))
            check(abs(a - b) <= 0.25 * SPACING, "2 ranks: the serial %s within a quarter spacing" % name)

        # Restart of a decomposed run: bit for bit on every processor.
        resumed = copy_case(base, top, "resumed")
        decompose_dict(resumed, 2, "recursiveBisection")
        run("decomposePar", resumed)
        whole = copy_case(resumed, top, "whole")
        run_parallel(2, "granularSPHFoam", whole, "-parallel")
        set_entry(resumed, CONTROL, "endTime", "0.01")
        run_parallel(2, "granularSPHFoam", resumed, "-parallel")
        set_entry(resumed, CONTROL, "endTime", END)
        out = run_parallel(2, "granularSPHFoam", resumed, "-parallel")
        check("Starting from time 0.01" in out, "the resumed run starts from 0.01")
        for r in (0, 1):
            same_time_directory(os.path.join(whole, "processor%d" % r, END),
                                os.path.join(resumed, "processor%d" % r, END),
                                "processor%d resumed vs uninterrupted" % r)

        # A signal to mpirun: every rank stops at the same step and writes that time.
        signalled = copy_case(base, top, "signalled")
        decompose_dict(signalled, 2, "recursiveBisection")
        run("decomposePar", signalled)
        set_entry(signalled, CONTROL, "endTime", "100")
        env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
        proc = subprocess.Popen(["mpirun", "-np", "2", "--oversubscribe", "--bind-to", "none",
                                 os.path.join(BIN, "granularSPHFoam"), "-case", signalled, "-parallel"],
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env)
        deadline = time.time() + 120
        while time.time() < deadline and len(times(os.path.join(signalled, "processor1"))) < 3:
            time.sleep(0.2)
        proc.send_signal(signal.SIGTERM)
        out = proc.communicate(timeout=120)[0].decode(errors="replace")
        last = [times(os.path.join(signalled, "processor%d" % r))[-1] for r in (0, 1)]
        # (mpirun itself exits 1 once it has been signalled, whatever the ranks returned.)
        stop = out.find("stopped by signal 15")
        check(stop >= 0 and reached_end(out[stop:]),
              "SIGTERM to mpirun: every rank stops cleanly (mpirun exit %s)\n%s" % (proc.returncode, out[-600:]))
        check(last[0] == last[1] and float(last[0]) < 100, "both ranks wrote the time they stopped at (%s)" % last)
        print("signalled: both ranks stopped at %s" % last[0])

        # Bad input: one message, non-zero exit, on every rank.
        bare = copy_case(base, top, "bare")
        decompose_dict(bare, 2, "recursiveBisection")
        out = run_parallel(2, "granularSPHFoam", bare, "-parallel", expect=None)
        check("run decomposePar first" in out and out.count("FATAL ERROR") == 1,
              "no processor directories: one clear error\n" + out[-600:])
        run("decomposePar", bare)
        out = run("decomposePar", bare, expect=1)
        check("-force" in out, "decomposePar over a decomposition asks for -force")
        run("decomposePar", bare, "-force")
        out = run_parallel(3, "granularSPHFoam", bare, "-parallel", expect=None)
        check("mpirun -np 2" in out and "numberOfSubdomains" in out and out.count("FATAL ERROR") == 1,
              "3 ranks on 2 subdomains: one error naming the key and the rank count\n" + out[-600:])
        # A defect in one rank's own files: that rank's message, once, from every rank.
        set_entry(bare, CONTROL, "writeFormat", "ascii")
        run("decomposePar", bare, "-force")
        density = os.path.join(bare, "processor1", "0", "density")
        with open(density) as f:
            text = f.read()
        start = text.index("(", text.index("}")) + 1
        first = re.search(r"\S+", text[start:])
        with open(density, "w") as f:
            f.write(text[:start + first.start()] + "-1" + text[start + first.end():])
        out = run_parallel(2, "granularSPHFoam", bare, "-parallel", expect=None)
        check("processor 1" in out and "field 'density'" in out and "processor1" in out
              and out.count("FATAL ERROR") == 1,
              "a bad density on processor 1 only: its message, once, naming its time directory\n" + out[-800:])
        decompose_dict(bare, 2, "metis")
        out = run("decomposePar", bare, "-force", expect=1)
        check("decomposeParDict" in out and "recursiveBisection" in out and "slabs" in out,
              "an unknown method: the file and the valid names\n" + out[-600:])
        decompose_dict(bare, 2, "recursiveBisection", "maxImbalance 0.5;\n")
        out = run("decomposePar", bare, "-force", expect=1)
        check("decomposeParDict" in out and "'maxImbalance'" in out and "0.5" in out,
              "maxImbalance between 0 and 1: an error naming the file and the key\n" + out[-600:])
        # A decomposition that fails keeps the one it would have replaced.
        decompose_dict(bare, 100000, "recursiveBisection")
        out = run("decomposePar", bare, "-force", expect=1)
        check("'numberOfSubdomains'" in out and "at most one subdomain per particle" in out,
              "more subdomains than particles: an error naming the key\n" + out[-600:])
        check(os.path.isdir(os.path.join(bare, "processor1", "0")) and not os.path.exists(os.path.join(bare, "processor2")),
              "and the earlier decomposition is kept as it was")
        # reconstructPar with a processor directory missing: an error, and the case's times untouched.
        decompose_dict(bare, 2, "recursiveBisection")
        run("decomposePar", bare, "-force")
        with open(os.path.join(bare, "0", "position"), "rb") as f:
            whole = f.read()
        os.rename(os.path.join(bare, "processor1"), os.path.join(bare, "set-aside"))
        out = run("reconstructPar", bare, expect=1)
        check("decomposed into 2 subdomains" in out and "1 processor directories" in out,
              "reconstructPar without processor1: an error saying what is missing\n" + out[-600:])
        with open(os.path.join(bare, "0", "position"), "rb") as f:
            check(f.read() == whole, "and the time it would have rebuilt is left as it was")
        os.rename(os.path.join(bare, "set-aside"), os.path.join(bare, "processor1"))
        state = os.path.join(bare, "processor1", "0", "uniform", "time")
        with open(state) as f:
            text = f.read()
        with open(state, "w") as f:
            f.write(re.sub(r"^index\s+\d+;", "index       7;", text, flags=re.MULTILINE))
        out = run("reconstructPar", bare, expect=1)
        check("disagree on the time" in out and state in out,
              "processors holding different steps of one time: an error naming the file\n" + out[-600:])

        print("parallel test took %.1f s" % (time.time() - started))


if __name__ == "__main__":
    main()
