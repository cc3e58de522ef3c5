"""The command-line arguments of the tutorials' setup scripts: each failure
exits naming the script, the argument and what it takes, before the script
makes anything."""

import math
import os
import sys


def positive(name, text):
    """text as a positive, finite number, or exit naming the argument name."""
    try:
        value = float(text)
    except ValueError:
        value = -1.0
    if not 0 < value < math.inf:
        sys.exit("%s: %s is a positive number, found '%s'" % (os.path.basename(sys.argv[0]) or "python", name, text))
    return value
