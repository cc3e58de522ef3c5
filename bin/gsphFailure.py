"""How the tutorials' and tests' python modules end a script that cannot go
on: one message on standard error, prefixed by the running script's name
(so that a user sees which of several scripts in an Allrun refused), and a
non-zero exit, never a traceback."""

import os
import sys


def fail(message):
    """Exit with status 1 and message, prefixed by the running script's name."""
    sys.exit("%s: %s" % (os.path.basename(sys.argv[0]) or "python", message))
