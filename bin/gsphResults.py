"""Reading the numbers that a case's runs wrote to their result files
(surfaceSample's deposit.dat, widthAveraged.dat, particleProperties) from
the tutorials' table scripts, so that each script does not carry its own
reader. A missing file, or one without what a pattern asks for, exits
naming the script, the file and the pattern, and what makes the file."""

import re

from gsphFailure import fail


def text(path, made_by):
    """The result file at path, or exit naming it and made_by (what writes it: 'run Allrun -halfWidth')."""
    try:
        with open(path) as f:
            return f.read()
    except OSError as e:
        fail("cannot read %s (%s); %s" % (path, e.strerror, made_by))


def strings(path, pattern, made_by):
    """Every text that pattern's one group matches in the result file at path (^ and $ at each line),
    or exit naming the file and the pattern if none does."""
    found = re.findall(pattern, text(path, made_by), re.MULTILINE)
    if not found:
        fail("%s has nothing that matches '%s'; %s" % (path, pattern, made_by))
    return found


def numbers(path, pattern, made_by):
    """Every number that pattern's one group matches in the result file at path, as strings does."""
    found = strings(path, pattern, made_by)
    try:
        return [float(v) for v in found]
    except ValueError:
        fail("%s: '%s' matches '%s', which is not a number" % (path, pattern, found[0]))


def number(path, pattern, made_by):
    """The first number that pattern's one group matches in the result file at path (as numbers)."""
    return numbers(path, pattern, made_by)[0]
