#!/usr/bin/python3
"""scripts/big-input: stn reads a 5 GB file in memory for the network, not for the text.

Makes two files of about 5 GB (cached in bench/cache) around one network of 1,000,000
timepoints and 2,500,000 interval constraints: DIMACS with a 1 KB comment after every arc line,
and JSON with 2 KB of unknown data in every constraint, as files from other tools carry. Runs
`stn check` on each and on the bare network, and prints wall time and peak resident memory:
the peaks should match the bare network's, plus the 64 MB that the reader keeps mapped.
"""
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
STN = ROOT / "build-release/apps/stn"
CACHE = ROOT / "bench/cache"
GEN = ["random", "-n", "1000000", "-m", "2500000", "--seed", "1"]
TARGET = 5 * 10**9


def bare(fmt):
    path = CACHE / f"big_bare.{fmt}"
    if not path.exists():
        CACHE.mkdir(parents=True, exist_ok=True)
        subprocess.run([str(STN), "gen", *GEN, "--to", fmt, "-o", str(path)], check=True)
    return path


def padded(fmt):
    """The bare file with padding spread over its lines, up to about TARGET bytes."""
    path = CACHE / f"big_5gb.{fmt}"
    if path.exists():
        return path
    source = bare(fmt)
    lines = source.read_text().splitlines()
    if fmt == "dimacs":
        arcs = sum(1 for line in lines if line.startswith("a "))
        comment = "c " + "x" * (TARGET // arcs - 2)
        pad = lambda line: line + "\n" + comment if line.startswith("a ") else line
    else:
        constraints = sum(1 for line in lines if line.lstrip().startswith('{"from"'))
        extra = ', "x-provenance": "' + "x" * (TARGET // constraints - 22) + '"}'
        pad = lambda line: line.replace("]}", "]" + extra, 1) if line.lstrip().startswith('{"from"') else line
    temporary = path.with_suffix(".tmp")
    with open(temporary, "w") as out:
        for line in lines:
            out.write(pad(line) + "\n")
    temporary.rename(path)
    return path


def measure(path):
    result = subprocess.run(["/usr/bin/time", "-f", "%e %M", str(STN), "check", "-q", str(path)],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    seconds, kb = result.stderr.strip().splitlines()[-1].split()
    return float(seconds), int(kb) / 1024, result.returncode


def main():
    subprocess.run([str(ROOT / "scripts/build"), "build-release"], check=True, stdout=subprocess.DEVNULL)
    print("| file | size MB | stn check s | peak MB | exit |")
    print("|---|---:|---:|---:|---:|")
    for fmt in ("dimacs", "json"):
        for path in (bare(fmt), padded(fmt)):
            seconds, peak, status = measure(path)
            size = os.path.getsize(path) / 2**20
            print(f"| {path.name} | {size:.0f} | {seconds:.2f} | {peak:.0f} | {status} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
