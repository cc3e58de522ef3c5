"""Helpers for the case-level tests: copy a tutorial into a temporary folder,
edit its dictionaries, run the applications and read what they wrote.
Plain python3, no third-party modules."""

import contextlib
import filecmp
import math
import os
import re
import shutil
import stat
import subprocess
import sys
import tempfile

ROOT = os.environ.get("GSPH_ROOT", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
sys.path.insert(0, os.path.join(ROOT, "bin"))
from gsphFields import material, read_field, read_time, times  # noqa: E402,F401
import gsphDictionary  # noqa: E402
BIN = os.environ.get("GSPH_BIN", os.path.join(ROOT, "platform", "bin"))
TUTORIALS = os.path.join(ROOT, "tutorials")

# The state fields every complete time directory holds.
STATE = {"position", "velocity", "density", "mass", "type", "group", "id"}

# The failures of soft_check, for report_problems.
problems = []


def fail(message):
    """Report a failed check and exit non-zero."""
    print("FAILED: " + message)
    sys.exit(1)


def check(condition, message):
    """Fail with message unless condition holds; print it as passed otherwise."""
    if not condition:
        fail(message)
    print("ok: " + message)


def soft_check(condition, message):
    """Like check, but carry on: the failures are kept for report_problems."""
    print(("ok: " if condition else "FAILED: ") + message)
    if not condition:
        problems.append(message)
    return condition


def report_problems():
    """Fail, naming them, if any soft_check failed."""
    if problems:
        fail("%d checks failed: %s" % (len(problems), " | ".join(problems)))


def temporary_case(tutorial, name=None):
    """Copy tutorials/<tutorial> (without results) into a new temporary folder."""
    base = tempfile.mkdtemp(prefix="gsph_")
    dest = os.path.join(base, name or os.path.basename(tutorial))
    source = os.path.join(TUTORIALS, tutorial)
    results = shutil.ignore_patterns("[0-9]*", "VTK", "postProcessing", "log.*", "spacing0.*", "runs",
                                     "processor[0-9]*")
    # Results are skipped in the case folder and in any case folder inside it
    # (a folder with a system/; a reference folder keeps its numbered sample
    # directories) and in their constant/ (particleGen's particleProperties).
    def ignored(d, names):
        if d == source or os.path.isdir(os.path.join(d, "system")):
            return results(d, names)
        if os.path.basename(d) == "constant":
            return {"particleProperties"} & set(names)
        return set()
    shutil.copytree(source, dest, ignore=ignored)
    return dest


@contextlib.contextmanager
def case_folder(tutorial, name=None):
    """Copy a tutorial as temporary_case does and yield the copy; its temporary folder is
    removed afterwards, unless the block failed and GSPH_KEEP is set (it is kept and named)."""
    case = temporary_case(tutorial, name)
    top = os.path.dirname(case)
    ok = False
    try:
        yield case
        ok = True
    finally:
        if ok or not os.environ.get("GSPH_KEEP"):
            shutil.rmtree(top, ignore_errors=True)
        else:
            print("cases kept in " + top)


def copy_case(case, top, label):
    """Copy case to top/label/case (always named case: the same VTK file names); return the copy."""
    copy = os.path.join(top, label, "case")
    shutil.copytree(case, copy)
    return copy


def set_entry(case, relative, key, value):
    """Replace (or append) the top-level or nested entry 'key value;' of the case's dictionary file relative."""
    gsphDictionary.set_entry(os.path.join(case, relative), key, value)


def replace_texts(case, relative, replacements):
    """Replace each (old, new) text once in the case's file relative, checking that each old is there."""
    path = os.path.join(case, relative)
    with open(path) as f:
        text = f.read()
    for old, new in replacements:
        check(text.count(old) == 1, "setup: %s has '%s' once" % (relative, old))
        text = text.replace(old, new)
    with open(path, "w") as f:
        f.write(text)


def run(app, case, *args, threads=1, expect=0, timeout=900, env=None):
    """Run an application on case (env: entries that replace the environment's); check its exit code;
    return its output."""
    settings = dict(os.environ, OMP_NUM_THREADS=str(threads))
    settings.update(env or {})
    env = settings
    proc = subprocess.run([os.path.join(BIN, app), "-case", case] + list(args),
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env,
                          timeout=timeout)
    out = proc.stdout.decode(errors="replace")
    if expect is not None and proc.returncode != expect:
        print(out[-4000:])
        fail("%s on %s exited %d, expected %d" % (app, case, proc.returncode, expect))
    return out


def run_parallel(ranks, app, case, *args, threads=1, expect=0, timeout=900):
    """Run an application on case under mpirun -np ranks (--oversubscribe: more ranks than
    cores, and as root where the test machine runs as root); check its exit code; return its output."""
    env = dict(os.environ, OMP_NUM_THREADS=str(threads), OMPI_ALLOW_RUN_AS_ROOT="1",
               OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")
    command = ["mpirun", "-np", str(ranks), "--oversubscribe", "--bind-to", "none",
               os.path.join(BIN, app), "-case", case] + list(args)
    proc = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env, timeout=timeout)
    out = proc.stdout.decode(errors="replace")
    if expect is not None and proc.returncode != expect:
        print(out[-4000:])
        fail("mpirun -np %d %s on %s exited %d, expected %d" % (ranks, app, case, proc.returncode, expect))
    return out


def script(path, *args):
    """Run a python script (a tutorial's setup or analysis script) with args and GSPH_PROJECT_DIR
    set to this project; return (exit code, output)."""
    proc = subprocess.run([sys.executable, path] + [str(a) for a in args], stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, env=dict(os.environ, GSPH_PROJECT_DIR=ROOT))
    return proc.returncode, proc.stdout.decode(errors="replace")


def reached_end(out):
    """True if an mpirun log holds the run's End line. Not necessarily its last line:
    Open MPI's event library may print a warning of its own as it tears down after the
    run has ended (open-mpi/ompi#2004)."""
    return "End" in out.splitlines()


def execute(app, case, timeout):
    """Run an application on case with one thread; return (exit code, output), exit code None
    if it did not finish within timeout seconds."""
    env = dict(os.environ, OMP_NUM_THREADS="1")
    try:
        proc = subprocess.run([os.path.join(BIN, app), "-case", case], stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, env=env, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, "(timed out)"
    return proc.returncode, proc.stdout.decode(errors="replace")


def column_tops(fields, spacing, mirror=False):
    """The highest material particle of each spacing-wide column on the side x > 0
    (of the mirror image x -> -x if mirror), by column index."""
    tops = {}
    for (x, y), k in zip(fields["position"], fields["type"]):
        x = -x if mirror else x
        if k == 0 and x > 0:
            column = int(x // spacing)
            tops[column] = max(tops.get(column, y), y)
    return tops


def hydrostatic_error(pos, pressure, rho0, g, spacing, bands, width, inside):
    """The worst relative difference between the mean pressure and rho0 g d (d the mean depth below
    the surface, the top particle plus half a spacing) over depth bands [lo, lo + width) of the
    particles for which inside(position) holds; the vertical is the last axis. Prints each band."""
    surface = max(x[-1] for x in pos) + 0.5 * spacing
    worst = 0.0
    for lo in bands:
        band = [(pp, surface - x[-1]) for x, pp in zip(pos, pressure)
                if lo <= surface - x[-1] < lo + width and inside(x)]
        mean_p = sum(b[0] for b in band) / len(band)
        exact = rho0 * g * sum(b[1] for b in band) / len(band)
        worst = max(worst, abs(mean_p - exact) / exact)
        print("depth %.2f-%.2f m: p = %.1f Pa, rho0 g d = %.1f Pa (%d particles)"
              % (lo, lo + width, mean_p, exact, len(band)))
    return worst


def fitted_slope(points):
    """The least-squares slope of the points (t, u)."""
    n = len(points)
    tm = sum(t for t, _ in points) / n
    um = sum(u for _, u in points) / n
    return sum((t - tm) * (u - um) for t, u in points) / sum((t - tm) ** 2 for t, _ in points)


def snapshot(case):
    """Every entry below case (hidden ones too) with its kind, size and mtime."""
    entries = {}
    for root, dirs, files in os.walk(case):
        for n in dirs + files:
            p = os.path.join(root, n)
            st = os.lstat(p)
            entries[os.path.relpath(p, case)] = (stat.S_IFMT(st.st_mode), st.st_size, st.st_mtime_ns)
    return entries


def snapshot_changes(before, after):
    """The entries added, removed and changed between two snapshots, each sorted."""
    added = sorted(set(after) - set(before))
    removed = sorted(set(before) - set(after))
    changed = sorted(k for k in set(before) & set(after) if before[k] != after[k])
    return added, removed, changed


def is_temporary(name):
    """True if name is a temporary or set-aside entry of a crash-safe write (.x.tmp.<pid>, .x.old.<pid>)."""
    return re.match(r"^\..*\.(tmp|old)\.\d+$", name) is not None


def stale_entries(case):
    """The temporary and set-aside entries left in case."""
    return [n for n in os.listdir(case) if is_temporary(n)]


def files_of(directory):
    """Relative paths of all files below directory, sorted."""
    found = []
    for root, _, files in os.walk(directory):
        for n in files:
            found.append(os.path.relpath(os.path.join(root, n), directory))
    return sorted(found)


def same_time_directory(a, b, what):
    """Check the time directories a and b hold the same files with the same bytes; print where fields differ."""
    fa, fb = files_of(a), files_of(b)
    check(fa == fb, "%s: the same files (%s)" % (what, " ".join(fa)))
    differ = [f for f in fa if not filecmp.cmp(os.path.join(a, f), os.path.join(b, f), shallow=False)]
    if differ:
        fields_a = read_time(os.path.dirname(a), os.path.basename(a))
        fields_b = read_time(os.path.dirname(b), os.path.basename(b))
        for f in differ:
            diffs = []
            if f in fields_a and f in fields_b:
                diffs = [i for i, (x, y) in enumerate(zip(fields_a[f], fields_b[f])) if x != y]
            if diffs:
                i = diffs[0]
                print("  %s: %d values differ, first at index %d: %r vs %r"
                      % (f, len(diffs), i, fields_a[f][i], fields_b[f][i]))
            else:
                print("  %s differs" % f)
    check(not differ, "%s: every file identical bit for bit%s"
          % (what, " (differ: %s)" % " ".join(differ) if differ else ""))


def field_layout(data):
    """(start of the count, end of the count, start of the values) of a binary field file's bytes."""
    end = data.index(b"}")
    m = re.compile(rb"\s*(\d+)\s*\(").match(data, end + 1)
    return m.start(1), m.end(1), m.end()


def set_binary_value(path, index, fmt, value):
    """Overwrite value number index of the binary field file path (struct format fmt)."""
    import struct
    with open(path, "rb") as f:
        data = bytearray(f.read())
    _, _, body = field_layout(bytes(data))
    size = struct.calcsize(fmt)
    data[body + index * size: body + (index + 1) * size] = struct.pack(fmt, value)
    with open(path, "wb") as f:
        f.write(bytes(data))


def uniform_value(path):
    """The value of the entry 'value' of a uniform/time file, None if it has none or it is no number."""
    value = gsphDictionary.entry(path, "value", required=False)
    try:
        return float(value) if value is not None else None
    except ValueError:
        return None


def incomplete(case, name, expected=STATE, allowed=None, finite=False):
    """Why time directory name of case is incomplete, or "" if it is complete: a field of expected
    missing, a file neither allowed nor expected (if allowed is given), no or a wrong uniform/time,
    a field unreadable (or with a non-finite value, if finite) or fields of different lengths."""
    d = os.path.join(case, name)
    fields = sorted(f for f in os.listdir(d) if os.path.isfile(os.path.join(d, f)) and not f.startswith("."))
    missing = sorted(set(expected) - set(fields))
    if missing:
        return "missing fields %s" % " ".join(missing)
    if allowed is not None:
        extra = sorted(set(fields) - set(allowed) - set(expected))
        if extra:
            return "unexpected files %s" % " ".join(extra)
    uniform = os.path.join(d, "uniform", "time")
    if not os.path.isfile(uniform):
        return "no uniform/time"
    value = uniform_value(uniform)
    if value is None or abs(value - float(name)) > 1e-5 * max(abs(value), 1e-3):
        return "uniform/time says %s" % value
    lengths = set()
    for f in fields:
        try:
            values = read_field(os.path.join(d, f))
        except Exception as e:  # a half-written file
            return "field %s unreadable (%s: %s)" % (f, type(e).__name__, e)
        lengths.add(len(values))
        if finite and not all(math.isfinite(x) for v in values for x in (v if isinstance(v, tuple) else (v,))):
            return "field %s has non-finite values" % f
    if len(lengths) != 1:
        return "fields of different lengths %s" % sorted(lengths)
    return ""
