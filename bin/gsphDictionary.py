"""Reading and editing granularSPH's dictionary files (the OpenFOAM-style
'key value;' and 'name { ... }' entries of system/ and constant/) from the
tutorials' and tests' python scripts, so that each script does not carry
its own patterns. Every failure exits naming the script, the file and the
key or pattern."""

import os
import re
import sys


def _fail(message):
    """Exit with message, prefixed by the running script's name."""
    sys.exit("%s: %s" % (os.path.basename(sys.argv[0]) or "python", message))


def text(path):
    """The dictionary at path with its // comments removed."""
    try:
        with open(path) as f:
            return re.sub(r"//[^\n]*", "", f.read())
    except OSError as e:
        _fail("cannot read %s (%s)" % (path, e.strerror))


def entry(path, key, within=None):
    """The value of the first 'key value;' in the dictionary at path (inside the
    block named within, if given), as a string."""
    body = block(path, within) if within else text(path)
    m = re.search(r"(?<![\w.])" + re.escape(key) + r"\s+([^;{}]*?)\s*;", body)
    if not m:
        _fail("%s: no entry '%s'%s" % (path, key, " in %s" % within if within else ""))
    return m.group(1)


def number(path, key, within=None):
    """The value of entry key (see entry) as a number."""
    value = entry(path, key, within)
    try:
        return float(value)
    except ValueError:
        _fail("%s: entry '%s' is '%s', not a number" % (path, key, value))


def vector(path, key, within=None):
    """The value of entry key (see entry), a '(x y ...)' list, as a list of numbers."""
    value = entry(path, key, within)
    m = re.fullmatch(r"\(\s*([^()]*?)\s*\)", value)
    try:
        return [float(v) for v in m.group(1).split()]
    except (AttributeError, ValueError):
        _fail("%s: entry '%s' is '%s', not a list of numbers" % (path, key, value))


def block(path, name):
    """The text between the braces of the first block 'name { ... }' (without nested blocks)."""
    m = re.search(r"(?<![\w.])" + re.escape(name) + r"\s*\{([^{}]*)\}", text(path))
    if not m:
        _fail("%s: no block '%s'" % (path, name))
    return m.group(1)


def set_entry(path, key, value):
    """Replace the value of the first entry 'key ...;' that starts a line of the
    dictionary at path, keeping its indentation, or append 'key value;'."""
    with open(path) as f:
        content = f.read()
    pattern = re.compile(r"^(\s*)" + re.escape(key) + r"(\s+)[^;]*;", re.MULTILINE)
    if pattern.search(content):
        content = pattern.sub(lambda m: m.group(1) + key + m.group(2) + value + ";", content, count=1)
    else:
        content += "\n%s %s;\n" % (key, value)
    with open(path, "w") as f:
        f.write(content)


def edit(path, pattern, replacement):
    """Replace the one match of the regular expression pattern (multiline, dot
    matching newlines) in the file at path; exit if there is none."""
    with open(path) as f:
        content = f.read()
    new, count = re.subn(pattern, replacement, content, count=1, flags=re.MULTILINE | re.DOTALL)
    if count != 1:
        _fail("%r not found in %s" % (pattern, path))
    with open(path, "w") as f:
        f.write(new)
