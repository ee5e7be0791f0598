#!/usr/bin/python3
"""bench/python_calls.py BUILD [--quick]: the Python module's rows of scripts/bench, as table rows.

- stn.check in-process on STNUs of 5 to 220 timepoints (the sizes of RCPSP/max j10-j30), each
  read once, median per call; beside `stn check -q` run as a subprocess on the same files (what
  a Python user does today with a jar or a binary), median per call; the ratio.
- stn.read + stn.check on a large random network, beside `stn check -q` on the same file.
- A batch of checks on 2 threads beside 1 thread (the GIL released while stn works).
"""
import concurrent.futures
import random
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

build = Path(sys.argv[1])
quick = "--quick" in sys.argv
sys.path.insert(0, str(build / "python"))
import stn  # noqa: E402

binary = str(build / "apps" / "stn")


def row(case, instance, target, tool, seconds, ratio, answer):
    shown = f"{seconds:.6f}" if seconds < 0.01 else f"{seconds:.3f}"
    print(f"| {case} | {instance} | {target} | {tool} | {shown} | | {ratio} | {answer} |", flush=True)


with tempfile.TemporaryDirectory() as scratch:
    rng = random.Random(1)
    files, networks = [], []
    for k in range(20 if quick else 60):
        n = rng.choice([5, 10, 20, 34, 34, 50, 100, 220])
        net = stn.generate("workers", n=max(n, 10), seed=k + 1)
        path = Path(scratch) / f"{k}.json"
        net.write(path)
        files.append(path)
        networks.append(stn.read(path))
    per_call = []
    for net in networks:
        calls = 20
        started = time.perf_counter()
        for _ in range(calls):
            answer = stn.check(net)
        per_call.append((time.perf_counter() - started) / calls)
    subprocess_call = []
    for path in files:
        started = time.perf_counter()
        subprocess.run([binary, "check", "-q", str(path)])
        subprocess_call.append(time.perf_counter() - started)
    inprocess, outside = statistics.median(per_call), statistics.median(subprocess_call)
    described = f"{len(files)} workers STNUs, 10-220 timepoints"
    target = "median <= 0.1 ms a call, >= 20x a subprocess"
    row("python: check a small STNU", described, target, "stn.check (in-process, read once)",
        inprocess, f"{outside / inprocess:.1f}", "median per call")
    row("python: check a small STNU", described, target, "stn check -q (a subprocess)", outside, "",
        "median per call")

    n = 100_000 if quick else 1_000_000
    big = Path(scratch) / "big.json"
    subprocess.run([binary, "gen", "random", "-n", str(n), "-m", str(3 * n), "-o", str(big)],
                   check=True, stderr=subprocess.DEVNULL)
    times = {"python": [], "cli": []}
    for _ in range(1 if quick else 3):
        started = time.perf_counter()
        stn.check(stn.read(big))
        times["python"].append(time.perf_counter() - started)
        started = time.perf_counter()
        subprocess.run([binary, "check", "-q", str(big)])
        times["cli"].append(time.perf_counter() - started)
    python, cli = statistics.median(times["python"]), statistics.median(times["cli"])
    described = f"gen random -n {n} -m {3 * n}"
    target = "stn.read + stn.check within 1.2x of stn check (ratio >= 0.83)"
    row("python: read and check a big file", described, target, "stn.read + stn.check", python,
        "", "")
    row("python: read and check a big file", described, target, "stn check -q", cli,
        f"{python / cli:.2f}", "python / cli")

    batch = [stn.generate("workers", n=2000, seed=s) for s in range(1, 9 if quick else 17)]
    measured = {}
    for threads in (1, 2):
        started = time.perf_counter()
        with concurrent.futures.ThreadPoolExecutor(threads) as pool:
            list(pool.map(stn.check, batch))
        measured[threads] = time.perf_counter() - started
    described = f"{len(batch)} workers STNUs of 2,000 timepoints"
    row("python: a batch on threads", described, "2 threads faster than 1", "1 thread",
        measured[1], "", "")
    row("python: a batch on threads", described, "2 threads faster than 1", "2 threads",
        measured[2], f"{measured[1] / measured[2]:.2f}", "1 thread / 2 threads")
