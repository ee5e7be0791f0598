#!/usr/bin/env python3
"""big_file.py FORMAT PATH GB: writes a file of about GB gigabytes in lines of 1 KB around a
network of two timepoints: DIMACS comment lines after one arc, or the same JSON constraint
again and again, each with 1 KB of unknown data."""
import sys

fmt, path, size = sys.argv[1], sys.argv[2], float(sys.argv[3]) * 2**30
if fmt == "dimacs":
    head, line, tail = b"p sp 2 1\na 1 2 5\n", b"c " + b"x" * 1021 + b"\n", b""
else:
    head, tail = b'{"stn": 1, "constraints": [\n', b'{"from": "a", "to": "b", "bounds": [0, 5]}]}\n'
    line = b'{"from": "a", "to": "b", "bounds": [0, 5], "x": "' + b"x" * 966 + b'"},\n'
with open(path, "wb") as out:
    out.write(head)
    block = line * 1024
    for _ in range(int(size // len(block)) + 1):
        out.write(block)
    out.write(tail)
