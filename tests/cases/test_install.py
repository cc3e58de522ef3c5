"""The installation, as a user gets it:
  1. `cmake --install` of the Release build into a temporary prefix puts the
     applications in bin/ (the 3D build in bin/3d/), the libraries and the
     package config in lib/, the
     headers in include/granularSPH/ and the environment file, RunFunctions,
     CleanFunctions, the python modules and the tutorials (without results)
     in share/granularSPH/;
  2. another CMake project (tests/installed) finds it with
     find_package(granularSPH), links granularSPH::granularSPH and runs;
  3. with the installed etc/bashrc sourced, a tutorial copied out of the
     installation runs from its Allrun (the installed applications, found on
     PATH) and its Allclean leaves it as it was copied; the aspect-ratio
     sweep's sweepRun, copied out, sets a column up from the installed a3.2
     tutorial with the installed dictionary, laws and arguments modules
     (gsphDictionary.py, gsphDepositLaws.py, gsphArguments.py, and
     gsphFailure.py, which they end a failed script with), and the installed
     depositLawCurves samples the laws and refuses a bad range;
  4. cpack builds the .deb from the same rules: it holds the same files under
     /usr, declares its Debian dependencies (the shared libraries the
     binaries link, found by dpkg-shlibdeps, and gnuplot, python3 and the
     headers' packages), and, unpacked into a throw-away root, its solver runs;
  5. a 3D case (the 3D hydrostatic tank) run with the installed environment:
     bin/particleGen and bin/granularSPHFoam hand it to their 3D build."""

import os
import shutil
import subprocess
import tempfile

from gsphcase import ROOT, check, fail, files_of, reached_end, same_time_directory, set_entry

BUILD = os.environ.get("GSPH_BUILD", os.path.join(ROOT, "build"))


def sh(command, cwd=None, env=None):
    """Run a shell command; fail with its output unless it exits 0; return its output."""
    proc = subprocess.run(["bash", "-c", command], cwd=cwd, env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, timeout=600)
    out = proc.stdout.decode(errors="replace")
    if proc.returncode != 0:
        print(out[-3000:])
        fail("'%s' exited %d" % (command, proc.returncode))
    return out


def clean_env():
    """The environment without this project's variables (a fresh shell)."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("GSPH_")}
    env["PATH"] = "/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin"
    env["OMP_NUM_THREADS"] = "1"
    return env


def main():
    top = tempfile.mkdtemp(prefix="gsph_install_")
    prefix = os.path.join(top, "prefix")

    # 1. cmake --install
    sh("cmake --install '%s' --prefix '%s'" % (BUILD, prefix))
    for path in ("bin/granularSPHFoam", "bin/particleGen", "bin/surfaceSample", "bin/rsmCompare",
                 "bin/decomposePar", "bin/reconstructPar", "bin/3d/decomposePar", "bin/3d/reconstructPar",
                 "bin/3d/granularSPHFoam", "bin/3d/particleGen", "bin/3d/surfaceSample", "bin/3d/rsmCompare",
                 "lib/libgranularSPH.so", "lib/libgranularSPH3D.so", "lib/cmake/granularSPH/granularSPHConfig.cmake",
                 "lib/cmake/granularSPH/granularSPHTargets.cmake", "include/granularSPH/sph/SphSystem.H",
                 "include/granularSPH/core/Dimension.H", "share/granularSPH/etc/bashrc",
                 "share/granularSPH/bin/RunFunctions", "share/granularSPH/bin/CleanFunctions",
                 "share/granularSPH/bin/gsphFields.py", "share/granularSPH/bin/gsphDictionary.py",
                 "share/granularSPH/bin/gsphDepositLaws.py", "share/granularSPH/bin/gsphArguments.py",
                 "share/granularSPH/bin/gsphResults.py", "share/granularSPH/bin/gsphFailure.py",
                 "share/granularSPH/bin/speedErrorTable", "share/granularSPH/bin/depositLawCurves",
                 "share/granularSPH/tutorials/granularDamBreak/a3.2/Allrun",
                 "share/granularSPH/tutorials/granularDamBreak/a3.2/reference/surfaceSample/deposit.dat"):
        check(os.path.exists(os.path.join(prefix, path)), "installed %s" % path)
    tutorials = os.path.join(prefix, "share", "granularSPH", "tutorials")
    shipped = files_of(tutorials)
    leftovers = [f for f in shipped if "/log." in f or "/VTK/" in f or "/runs/" in f
                 or (f.split("/")[-2][:1].isdigit() and "/reference/" not in f)]
    check(not leftovers, "the installed tutorials hold no results (%s)" % " ".join(leftovers[:5]))

    # 2. an external project
    external = os.path.join(top, "external")
    sh("cmake -S '%s' -B '%s' -DCMAKE_PREFIX_PATH='%s' -DCMAKE_BUILD_TYPE=Release > /dev/null"
       % (os.path.join(ROOT, "tests", "installed"), external, prefix))
    sh("cmake --build '%s' > /dev/null" % external)
    out = sh("'%s'" % os.path.join(external, "kernelSum"))
    print(out.strip())
    check("sum of W V" in out, "an external project built against the installation runs")

    # 3. a tutorial copied out of the installation, run with the installed environment
    run_dir = os.path.join(top, "run")
    case = os.path.join(run_dir, "myCollapse")
    shutil.copytree(os.path.join(tutorials, "granularDamBreak", "a3.2"), case)
    set_entry(case, "system/particleGenDict", "spacing", "0.008")
    pristine = os.path.join(top, "pristine")
    shutil.copytree(case, pristine)
    bashrc = os.path.join(prefix, "share", "granularSPH", "etc", "bashrc")
    env = clean_env()
    out = sh(". '%s' && command -v granularSPHFoam && ./Allrun" % bashrc, cwd=case, env=env)
    check(os.path.join(prefix, "bin", "granularSPHFoam") in out,
          "the installed environment puts the installed applications on PATH")
    check(os.path.isfile(os.path.join(case, "postProcessing", "rsmCompare", "rsmTable.dat")),
          "the copied tutorial ran its Allrun to the RSM table")
    sh(". '%s' && ./Allclean" % bashrc, cwd=case, env=env)
    check(files_of(case) == files_of(pristine), "Allclean leaves the copied tutorial as it was copied")
    same_time_directory(pristine, case, "the cleaned tutorial")
    # A setup script copied out with the installed environment finds the installed dictionary module.
    sweep = os.path.join(run_dir, "sweep")
    shutil.copytree(os.path.join(tutorials, "granularDamBreak", "aspectRatioSweep"), sweep)
    sh(". '%s' && ./sweepRun column 2 planeStrain 0.004" % bashrc, cwd=sweep, env=env)
    check("sidewallFriction none;" in open(os.path.join(sweep, "column", "constant", "sidewallProperties")).read(),
          "a copied sweep's sweepRun sets a column up from the installed a3.2 tutorial and dictionary module")
    # The installed law sampler runs with the installed modules (its figures' curves), and fails as they do.
    curves = sh(". '%s' && \"$GSPH_PROJECT_DIR/bin/depositLawCurves\" plane 0.5 0.6" % bashrc, cwd=run_dir, env=env)
    first = [l.split()[:5] for l in curves.splitlines() if l.strip() and not l.startswith("#")][:1]
    check(first == [["0.5", "0.6", "0.5", "0.9", "0.5"]],
          "the installed depositLawCurves samples the laws from a = 0.5: Lube 1.2 a and a, Lajeunesse 1.8 a and a (%s)"
          % first)
    proc = subprocess.run(["bash", "-c", ". '%s' && \"$GSPH_PROJECT_DIR/bin/depositLawCurves\" plane 0 2" % bashrc],
                          cwd=run_dir, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    check(proc.returncode == 1 and proc.stdout.decode().strip() == "depositLawCurves: A_MIN is a positive number, found '0'",
          "the installed depositLawCurves refuses a bad range through the installed gsphFailure (%s)"
          % proc.stdout.decode().strip())

    # 4. the .deb
    packages = os.path.join(top, "package")
    sh("cpack -G DEB -B '%s' --config '%s' > /dev/null" % (packages, os.path.join(BUILD, "CPackConfig.cmake")))
    debs = [f for f in os.listdir(packages) if f.startswith("granularsph_") and f.endswith(".deb")]
    check(len(debs) == 1, "cpack built one package (%s)" % " ".join(debs))
    deb = os.path.join(packages, debs[0])
    contents = sh("dpkg-deb -c '%s'" % deb)
    for path in ("./usr/bin/granularSPHFoam", "./usr/bin/3d/granularSPHFoam", "./usr/lib/libgranularSPH.so",
                 "./usr/lib/libgranularSPH3D.so", "./usr/lib/cmake/granularSPH/",
                 "./usr/include/granularSPH/sph/SphSystem.H", "./usr/share/granularSPH/etc/bashrc",
                 "./usr/share/granularSPH/tutorials/granularDamBreak/a3.2/Allrun"):
        check(path in contents, "the package holds %s" % path)
    depends = sh("dpkg-deb -f '%s' Depends" % deb).strip()
    print("Depends: " + depends)
    for dep in ("libstdc++6", "libgomp1", "libboost-program-options", "gnuplot", "python3", "libeigen3-dev",
                "libboost-mpi", "openmpi-bin"):
        check(dep in depends, "the package depends on %s" % dep)
    root = os.path.join(top, "root")
    sh("dpkg-deb -x '%s' '%s'" % (deb, root))
    out = sh("'%s' -help" % os.path.join(root, "usr", "bin", "granularSPHFoam"), env=clean_env())
    check("granularSPHFoam" in out, "the packaged solver runs from the unpacked root")

    # 5. a 3D case run with the installed applications: bin/ hands it to bin/3d/
    case3d = os.path.join(run_dir, "tank3d")
    shutil.copytree(os.path.join(tutorials, "verification", "hydrostaticTank3D"), case3d)
    set_entry(case3d, "system/controlDict", "endTime", "0.005")
    set_entry(case3d, "system/controlDict", "writeInterval", "0.005")
    out = sh(". '%s' && particleGen -case '%s' && granularSPHFoam -case '%s'" % (bashrc, case3d, case3d),
             env=clean_env())
    check(out.count("Dimension : 3") == 2 and "End" in out,
          "the installed particleGen and granularSPHFoam run their 3D build on a 3D case")

    # 6. the same case decomposed, run on two ranks with runParallel and reconstructed
    with open(os.path.join(case3d, "system", "decomposeParDict"), "w") as f:
        f.write("numberOfSubdomains 2;\nmethod recursiveBisection;\n")
    set_entry(case3d, "system/controlDict", "endTime", "0.01")
    env = dict(clean_env(), OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               GSPH_MPIRUN_ARGS="--oversubscribe --bind-to none")
    out = sh(". '%s' && . \"$GSPH_PROJECT_DIR/bin/RunFunctions\" && decomposePar -time 0.005 && "
             "runParallel granularSPHFoam && reconstructPar -latestTime && cat log.granularSPHFoam"
             % bashrc, cwd=case3d, env=env)
    check("nProcs : 2" in out and "Dimension : 3" in out and reached_end(out),
          "runParallel runs the installed 3D solver on two ranks")
    check(os.path.isfile(os.path.join(case3d, "0.01", "position")), "reconstructPar merged the decomposed run's last time")
    shutil.rmtree(top, ignore_errors=True)


if __name__ == "__main__":
    main()
