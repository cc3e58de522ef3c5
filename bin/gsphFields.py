#!/usr/bin/python3
"""Reading a granularSPH case from python (plain python3, no third-party
modules): its time directories and the fields in them, ascii or binary.
Used by the tutorials' scripts and the case-level tests; a tutorial finds it
in $GSPH_PROJECT_DIR/bin (etc/bashrc) or in the bin/ of its source tree:
    import gsphFields
    fields = gsphFields.read_time(case, gsphFields.times(case)[-1])
    speeds = gsphFields.material(fields, "speed")
and the front of a deposit sampled as tops in bins of one spacing
(thickness_front, as surfaceSample's frontThickness measures it)."""

import array
import os
import re

from gsphFailure import fail


def times(case):
    """The time directory names of case, sorted by time."""
    names = []
    for n in os.listdir(case):
        try:
            t = float(n)
        except ValueError:
            continue
        if os.path.isdir(os.path.join(case, n)):
            names.append((t, n))
    return [n for _, n in sorted(names)]


def read_field(path):
    """Read a field file (ascii or binary): a list of floats, of tuples, or of ints."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"}")
    header = data[:end].decode()
    kind = re.search(r"class\s+(\w+);", header).group(1)
    binary = re.search(r"format\s+(\w+);", header).group(1) == "binary"
    m = re.compile(rb"\s*(\d+)\s*\(").match(data, end + 1)
    n = int(m.group(1))
    body = m.end()
    if binary:
        if kind == "labelField":
            a = array.array("i")
            a.frombytes(data[body:body + 4 * n])
            return list(a)
        written = re.search(r"dimension\s+(\d);", header)
        if kind == "scalarField":
            comps = 1
        elif written:
            comps = int(written.group(1))
        else:  # files from before the dimension was recorded
            comps = int((len(data) - body - 2) / (8 * n)) if n else 2
        a = array.array("d")
        a.frombytes(data[body:body + 8 * n * comps])
        if kind == "scalarField":
            return list(a)
        return [tuple(a[comps * i:comps * i + comps]) for i in range(n)]
    text = data[body:].decode()
    if kind == "vectorField":
        vals = re.findall(r"\(([^()]*)\)", text)[:n]
        return [tuple(float(x) for x in v.split()) for v in vals]
    tokens = text.replace(")", " ").split()[:n]
    return [int(t) for t in tokens] if kind == "labelField" else [float(t) for t in tokens]


def read_time(case, name):
    """All fields of time directory name of case, as a dict."""
    d = os.path.join(case, name)
    return {f: read_field(os.path.join(d, f)) for f in os.listdir(d)
            if os.path.isfile(os.path.join(d, f)) and not f.startswith(".")}


def material(fields, name):
    """The values of field name for the material particles (type 0); a missing
    field (or type) ends the script naming it, not with a traceback."""
    for needed in (name, "type"):
        if needed not in fields:
            fail("the time directory has no field '%s'" % needed)
    return [v for v, t in zip(fields[name], fields["type"]) if t == 0]


def thickness_front(heights, spacing, thickness):
    """The farthest x where the profile of heights (bin b centred at (b + 1/2) spacing, linear
    between bin centres) is thickness thick: the right edge of the last bin if it is, 0 if none is."""
    for b in range(len(heights) - 1, -1, -1):
        if heights[b] >= thickness:
            if b + 1 < len(heights):
                h0, h1 = heights[b], heights[b + 1]
                return (b + 0.5 + (h0 - thickness) / (h0 - h1)) * spacing
            return (b + 1) * spacing
    return 0.0
