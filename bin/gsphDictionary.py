"""Reading and editing granularSPH's dictionary files (the OpenFOAM-style
'key value;' and 'name { ... }' entries of system/ and constant/) from the
tutorials' and tests' python scripts, so that each script does not carry
its own patterns. An entry is a key that starts a statement (a line, or
follows ';', '{' or '}'), so a word inside another entry's value is never
taken for a key; comments (// and /* */) are never read. Every failure exits
naming the script, the file and the key, block or pattern."""

import re

from gsphFailure import fail


def _read(path):
    """The file at path as it is."""
    try:
        with open(path) as f:
            return f.read()
    except OSError as e:
        fail("cannot read %s (%s)" % (path, e.strerror))


def _write(path, content):
    """Write content to the file at path."""
    try:
        with open(path, "w") as f:
            f.write(content)
    except OSError as e:
        fail("cannot write %s (%s)" % (path, e.strerror))


def _blank_comments(content):
    """content with every comment replaced by spaces (newlines kept): the same
    length, so a match in it is at the same place in content."""
    return re.sub(r"//[^\n]*|/\*.*?\*/", lambda m: re.sub(r"[^\n]", " ", m.group(0)), content, flags=re.DOTALL)


def _statement(key):
    """The pattern of key starting a statement (a line, or after ';', '{' or '}')."""
    return r"(?:^|(?<=[;{}]))\s*" + re.escape(key)


def _block_span(code, name, path):
    """(start, end) of the body between the braces of the first block 'name { ... }' in code
    (nested blocks included)."""
    m = re.search(_statement(name) + r"\s*\{", code, re.MULTILINE)
    if not m:
        fail("%s: no block '%s'" % (path, name))
    depth = 0
    for k in range(m.end() - 1, len(code)):
        depth += {"{": 1, "}": -1}.get(code[k], 0)
        if depth == 0:
            return m.end(), k
    fail("%s: block '%s' is not closed" % (path, name))


def text(path):
    """The dictionary at path with its comments blanked out."""
    return _blank_comments(_read(path))


def block(path, name):
    """The text between the braces of the first block 'name { ... }' of the dictionary at path."""
    code = text(path)
    start, end = _block_span(code, name, path)
    return code[start:end]


def entry(path, key, within=None, required=True):
    """The value of the first entry 'key value;' of the dictionary at path, nested ones
    included (inside the first block named within, if given), as a string; None if
    there is none and it is not required."""
    body = block(path, within) if within else text(path)
    m = re.search(_statement(key) + r"\s+([^;{}]*?)\s*;", body, re.MULTILINE)
    if not m:
        if not required:
            return None
        fail("%s: no entry '%s'%s" % (path, key, " in block '%s'" % within if within else ""))
    return m.group(1)


def number(path, key, within=None):
    """The value of entry key (see entry) as a number."""
    value = entry(path, key, within)
    try:
        return float(value)
    except ValueError:
        fail("%s: entry '%s' is '%s', not a number" % (path, key, value))


def vector(path, key, within=None):
    """The value of entry key (see entry), a '(x y ...)' list, as a list of numbers."""
    value = entry(path, key, within)
    m = re.fullmatch(r"\(\s*([^()]*?)\s*\)", value)
    try:
        return [float(v) for v in m.group(1).split()]
    except (AttributeError, ValueError):
        fail("%s: entry '%s' is '%s', not a list of numbers" % (path, key, value))


def set_entry(path, key, value):
    """Replace the value of the first entry 'key ...;' of the dictionary at path (as entry
    finds it, keeping the layout around it), or append 'key value;' if it has none."""
    content = _read(path)
    m = re.search(_statement(key) + r"\s+([^;{}]*);", _blank_comments(content), re.MULTILINE)
    if m:
        content = content[:m.start(1)] + value + content[m.end(1):]
    else:
        content += "\n%s %s;\n" % (key, value)
    _write(path, content)


def edit(path, pattern, replacement):
    """Replace the one match of the regular expression pattern (multiline, dot
    matching newlines) in the file at path; exit if there is none."""
    new, count = re.subn(pattern, replacement, _read(path), count=1, flags=re.MULTILINE | re.DOTALL)
    if count != 1:
        fail("%r not found in %s" % (pattern, path))
    _write(path, new)
