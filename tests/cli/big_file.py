#!/usr/bin/env python3
"""big_file.py FORMAT PATH GB: writes a file of about GB gigabytes in lines of 1 KB around a
network of two timepoints and one constraint: DIMACS comment lines after the arc, or in JSON
objects of 1 KB under an unknown key (data from another tool)."""
import sys

fmt, path, size = sys.argv[1], sys.argv[2], float(sys.argv[3]) * 2**30
if fmt == "dimacs":
    head, line, tail = b"p sp 2 1\na 1 2 5\n", b"c " + b"x" * 1021 + b"\n", b""
else:
    head = b'{"stn": 1, "constraints": [{"from": "a", "to": "b", "bounds": [0, 5]}], "x-tool": [\n'
    line, tail = b'{"x": "' + b"x" * 1013 + b'"},\n', b"{}]}\n"
with open(path, "wb") as out:
    out.write(head)
    block = line * 1024
    for _ in range(int(size // len(block)) + 1):
        out.write(block)
    out.write(tail)
