"""A tutorial copied out of the source tree, as an OpenFOAM user copies one
to their run folder (cp -r $GSPH_TUTORIALS/granularDamBreak/a3.2 $GSPH_RUN):
  1. sourcing etc/bashrc prints nothing and sets GSPH_PROJECT_DIR,
     GSPH_TUTORIALS, GSPH_RUN and GSPH_BIN (first on PATH), and `run`
     makes and enters $GSPH_RUN;
  2. without it, the copy's Allrun and Allclean stop at once with a message
     naming etc/bashrc, exit non-zero and write nothing;
  3. with it, the copy's Allrun runs (at 8 mm) to the RSM table, a second
     Allrun refuses to redo what is done, and Allclean leaves the copy exactly
     as it was copied, every file with its bytes."""

import os
import shutil
import subprocess
import tempfile

from gsphcase import ROOT, TUTORIALS, check, files_of, same_time_directory, set_entry, snapshot


def shell(command, cwd, env):
    """(exit code, output) of a bash command."""
    proc = subprocess.run(["bash", "-c", command], cwd=cwd, env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, timeout=600)
    return proc.returncode, proc.stdout.decode(errors="replace")


def main():
    top = tempfile.mkdtemp(prefix="gsph_copied_")
    env = {k: v for k, v in os.environ.items() if not k.startswith("GSPH_")}
    env["PATH"] = "/usr/local/bin:/usr/bin:/bin"
    env["OMP_NUM_THREADS"] = "1"
    env["HOME"] = top
    bashrc = os.path.join(ROOT, "etc", "bashrc")

    # 1. the environment file
    rc, out = shell(". '%s'" % bashrc, top, env)
    check(rc == 0 and out == "", "sourcing etc/bashrc succeeds and prints nothing (%r)" % out[:200])
    rc, out = shell(". '%s' && echo \"$GSPH_PROJECT_DIR|$GSPH_TUTORIALS|$GSPH_RUN|$GSPH_BIN\" "
                    "&& command -v granularSPHFoam && run && pwd" % bashrc, top, env)
    lines = out.split()
    project, tutorials, run_dir, bin_dir = lines[0].split("|")
    check(os.path.samefile(project, ROOT), "GSPH_PROJECT_DIR is the source tree")
    check(os.path.samefile(tutorials, TUTORIALS), "GSPH_TUTORIALS is its tutorials")
    check(run_dir == os.path.join(top, "granularSPH", "run"), "GSPH_RUN defaults to ~/granularSPH/run")
    check(lines[1] == os.path.join(bin_dir, "granularSPHFoam"), "the applications are first on PATH")
    check(lines[2] == run_dir and os.path.isdir(run_dir), "run makes and enters $GSPH_RUN")

    # 2. a copy without the environment
    case = os.path.join(run_dir, "myCollapse")
    source = os.path.join(TUTORIALS, "granularDamBreak", "a3.2")
    results = shutil.ignore_patterns("[0-9]*", "VTK", "postProcessing", "log.*", "spacing0.00*")
    # The tutorial as shipped: any results a run left in the tree are not copied
    # (only at its top: reference/ keeps its numbered sample folders).
    shutil.copytree(source, case, ignore=lambda d, names: results(d, names) if d == source else
                    {n for n in names if n == "particleProperties"})
    set_entry(case, "system/particleGenDict", "spacing", "0.008")
    pristine = os.path.join(top, "pristine")
    shutil.copytree(case, pristine)
    before = snapshot(case)
    for script in ("Allrun", "Allclean"):
        rc, out = shell("./" + script, case, env)
        check(rc != 0 and "etc/bashrc" in out, "without etc/bashrc the copy's %s stops naming it: %s"
              % (script, out.strip()))
    check(snapshot(case) == before, "and writes nothing")

    # 3. a copy with it
    rc, out = shell(". '%s' && ./Allrun" % bashrc, case, env)
    check(rc == 0, "with etc/bashrc the copy's Allrun runs (exit %d)%s" % (rc, "" if rc == 0 else ": " + out[-2000:]))
    check(os.path.isfile(os.path.join(case, "postProcessing", "rsmCompare", "rsmTable.dat")),
          "it ran to the RSM table")
    rc, out = shell(". '%s' && ./Allrun" % bashrc, case, env)
    check(rc != 0 and "already run" in out, "a second Allrun refuses to redo a finished step")
    rc, out = shell(". '%s' && ./Allclean" % bashrc, case, env)
    check(rc == 0, "Allclean runs")
    check(files_of(case) == files_of(pristine), "Allclean leaves the same files as were copied")
    same_time_directory(pristine, case, "the cleaned copy")
    shutil.rmtree(top, ignore_errors=True)


if __name__ == "__main__":
    main()
