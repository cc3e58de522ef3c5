"""The command-line arguments of the tutorials' setup scripts: each failure
exits naming the script, the argument and what it takes, before the script
makes anything."""

import math

from gsphFailure import fail


def positive(name, text):
    """text as a positive, finite number, or exit naming the argument name."""
    try:
        value = float(text)
    except ValueError:
        value = -1.0
    if not 0 < value < math.inf:
        fail("%s is a positive number, found '%s'" % (name, text))
    return value
