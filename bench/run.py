#!/usr/bin/python3
"""scripts/bench: stn side by side with the peers users would pick, on the same files.

Builds a Release stn and the peer programs in bench/, generates the instances (seeded, cached
in bench/cache), runs every tool on every instance alternately, several times, and prints a
table of median wall times, peak memory (from /usr/bin/time) and ratios stn/peer. Timed as
whole processes. --quick uses small instances and one run; --write updates BENCHMARKS.md.
Rows "(128-bit ticks)" run stn with STN_TICKS=128: what a file that needs them costs.
--baseline BIN adds, for every stn row, the same command run by BIN (an older stn), in the
same alternation: its ratio column is new / baseline, an A/B of a change. The "execute" rows
compare dispatch and greedy schedules with minimize on the same file, the "explain" rows explain
with check on the same file; a row times one observed event's answer through
`stn dispatch --observe -` (bench/observe_latency.cpp); the "python" rows time the Python module
in-process beside the command line as a subprocess (bench/python_calls.py); the "session" rows
time `stn session` on a stream of mixed requests (bench/session_stream.py, with unified-planning's
DeltaSTN beside it when STN_DELTA_STN points at its delta_stn.py). The "lanes" rows check the
CSTNU Tool's own benchmark family (`stn gen lanes`, as GraphML), with the Tool beside stn when
STN_CSTNU_TOOL names its jar (or class path: bench/cstnu_tool/build.sh makes one from the Tool's
source) and java is installed (STN_CSTNU_JAVA names another: the Tool 5.0 needs Java 21), its
default DC check (RUL2021) beside stn, whole process and as its own timer reports the check;
"not run" otherwise. The "hard" rows check bench/hard_stnu.py's family, converted to GraphML
(which both read), beside the Tool the same way.
"""
import argparse
import json
import os
import re
import shutil
import signal
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
STN = ROOT / "build-release/apps/stn"
PEERS = ROOT / "build-bench"
CACHE = ROOT / "bench/cache"
PY = ["/usr/bin/python3", str(ROOT / "bench/python_peers.py")]


CONSISTENCY = {0: "consistent", 1: "inconsistent"}


def case(name, target, gen, tools, quick_gen=None, answers=None):
    return {"name": name, "target": target, "gen": gen, "quick_gen": quick_gen or gen, "tools": tools,
            "answers": answers or CONSISTENCY}


WIDE = ["/usr/bin/env", "STN_TICKS=128", str(STN)]


def check_tools(with_python, wide=False):
    tools = {"stn check": [str(STN), "check", "-q"], "Boost BF": [str(PEERS / "boost_bellman_ford")],
             "Boost BF (strong)": [str(PEERS / "boost_bellman_ford_strong")],
             "LEMON BF": [str(PEERS / "lemon_bellman_ford")]}
    if wide:
        tools["stn check (128-bit ticks)"] = WIDE + ["check", "-q"]
    if with_python:
        tools["SciPy BF"] = PY + ["scipy-bellman-ford"]
    return tools


def execute_tools():
    return {"stn minimize": [str(STN), "minimize"], "stn dispatch": [str(STN), "dispatch"],
            "stn schedule greedy": [str(STN), "schedule", "--policy", "greedy"]}


EXECUTE_TARGET = "dispatch, greedy <= 1.2x minimize (ratio >= 0.83)"


def progress_shown(*argv):
    """stn with its progress display forced on, painting into /dev/null (not into the pipe that
    /usr/bin/time reports on): what the display costs the work."""
    return ["/bin/bash", "-c", f'exec "{STN}" {" ".join(argv)} --progress "$0" 2>/dev/null']

CASES = [
    case("check random 1M/5M", "<= 1.2 s, <= Boost", ["random", "-n", "1000000", "-m", "2500000"],
         check_tools(True, wide=True),
         ["random", "-n", "100000", "-m", "250000"]),
    case("check random 1M/5M, arcs shuffled", "<= 0.5x strong Boost", ["random", "-n", "1000000", "-m", "2500000", "--shuffle-arcs"],
         check_tools(False), ["random", "-n", "100000", "-m", "250000", "--shuffle-arcs"]),
    case("check chains 1000x1000", "<= 2 s, >= 10x Boost/LEMON", ["chains", "--width", "1000", "--length", "1000"],
         check_tools(False), ["chains", "--width", "100", "--length", "1000"]),
    case("check grid 16x62500", "<= 2 s, >= 10x Boost/LEMON", ["grid", "--width", "16", "--length", "62500"],
         check_tools(False), ["grid", "--width", "16", "--length", "6250"]),
    case("check inconsistent 1M/5M", "<= 0.5 s", ["random", "-n", "1000000", "-m", "2500000", "--inconsistent", "1"],
         check_tools(True), ["random", "-n", "100000", "-m", "250000", "--inconsistent", "1"]),
    case("check JSON 5M constraints", "<= 2.5 s, <= 1.5 GB", ["random", "-n", "1000000", "-m", "5000000", "--to", "json"],
         {"stn check": [str(STN), "check", "-q"], "stn check (128-bit ticks)": WIDE + ["check", "-q"]},
         ["random", "-n", "100000", "-m", "500000", "--to", "json"]),
    case("schedule 1M/5M", "<= 1 s beyond reading", ["random", "-n", "1000000", "-m", "2500000"],
         {"stn schedule": [str(STN), "schedule", "--format", "json"], "stn check": [str(STN), "check", "-q"]},
         ["random", "-n", "100000", "-m", "250000"]),
    case("apsp n=10000 m=50000", "<= 8 s (Boost ~20 s)", ["random", "-n", "10000", "-m", "25000"],
         {"stn apsp": [str(STN), "apsp"], "Boost Johnson": [str(PEERS / "boost_johnson")], "SciPy Johnson": PY + ["scipy-johnson"]},
         ["random", "-n", "2000", "-m", "5000"]),
    case("apsp dense n=5000 (Floyd-Warshall)", "<= 12 s", ["random", "-n", "5000", "-m", "3000000"],
         {"stn apsp": [str(STN), "apsp", "--algorithm", "floyd-warshall", "--format", "table"],
          "Boost Floyd": [str(PEERS / "boost_johnson"), "--floyd"]},
         ["random", "-n", "800", "-m", "80000"]),
    case("minimize random n=10000 m=60000", "<= 12 s, O(n+m) memory", ["random", "-n", "10000", "-m", "60000"],
         {"stn minimize": [str(STN), "minimize"], "stn minimize (128-bit ticks)": WIDE + ["minimize"]},
         ["random", "-n", "2000", "-m", "12000"]),
    case("minimize jobshop n=50000", "<= 5 min, <= 2 GB", ["jobshop", "--width", "50", "--length", "500"],
         {"stn minimize": [str(STN), "minimize"]}, ["jobshop", "--width", "10", "--length", "250"]),
    case("explain random 1M/5M", "about the time of check (ratio >= 0.7)",
         ["random", "-n", "1000000", "-m", "2500000"],
         {"stn check": [str(STN), "check", "-q"], "stn explain FILE 1 500000": [str(STN), "explain", "{}", "1", "500000"]},
         ["random", "-n", "100000", "-m", "250000"]),
    case("explain inconsistent 1M/5M (repairs)", "a few checks (ratio >= 0.4)",
         ["random", "-n", "1000000", "-m", "2500000", "--inconsistent", "1"],
         {"stn check": [str(STN), "check", "-q"], "stn explain": [str(STN), "explain"]},
         ["random", "-n", "100000", "-m", "250000", "--inconsistent", "1"]),
    case("progress shown, check 1M/5M", "no slower (ratio >= 0.98)", ["random", "-n", "1000000", "-m", "2500000"],
         {"stn check": [str(STN), "check", "-q"], "stn check --progress": progress_shown("check", "-q")},
         ["random", "-n", "100000", "-m", "250000"]),
    case("progress shown, minimize n=10000", "no slower (ratio >= 0.98)", ["random", "-n", "10000", "-m", "60000"],
         {"stn minimize": [str(STN), "minimize"], "stn minimize --progress": progress_shown("minimize")},
         ["random", "-n", "2000", "-m", "12000"]),
    case("execute jobshop n=4000", EXECUTE_TARGET, ["jobshop", "--width", "20", "--length", "100"],
         execute_tools(), ["jobshop", "--width", "10", "--length", "100"]),
    case("execute chains 100x80", EXECUTE_TARGET, ["chains", "--width", "100", "--length", "80"],
         execute_tools(), ["chains", "--width", "20", "--length", "80"]),
    case("execute chains 1000x100 (100,000 events)", EXECUTE_TARGET, ["chains", "--width", "1000", "--length", "100"],
         execute_tools(), ["chains", "--width", "100", "--length", "100"]),
    case("execute jobshop n=20000", EXECUTE_TARGET, ["jobshop", "--width", "20", "--length", "500"],
         execute_tools(), ["jobshop", "--width", "10", "--length", "250"]),
]

# Dynamic controllability on the workers STNUs (k = n/10 links), each side of the boundary:
# the cost of the question beside plain consistency (the links as constraints) on the same file.
DC_TARGETS = {500: "", 1000: "<= 0.05 s", 2500: "<= 0.12 s", 5000: "", 10000: "<= 10 s, <= 2 GB"}
for n, target in DC_TARGETS.items():
    for side in ("dc", "not-dc"):
        CASES.append(case(f"check STNU workers n={n}, {side.replace('-', ' ').upper()}", target,
                          ["workers", "-n", str(n), f"--{side}", "--to", "json"],
                          {"stn check (dynamic)": [str(STN), "check", "-q"],
                           "stn check --algorithm morris2014": [str(STN), "check", "-q", "--algorithm", "morris2014"],
                           "stn check --controllability strong": [str(STN), "check", "-q", "--controllability", "strong"],
                           "stn check --controllability none (as an STN)":
                               [str(STN), "check", "-q", "--controllability", "none"]},
                          ["workers", "-n", str(n // 5), f"--{side}", "--to", "json"],
                          {0: "controllable", 1: "not controllable"}))

# The CSTNU Tool's benchmark family, drawn as its generator draws it, read as the Tool writes it.
TOOL_JAR = os.environ.get("STN_CSTNU_TOOL")
TOOL_JAVA = os.environ.get("STN_CSTNU_JAVA", "java")
TOOL = "CSTNU Tool (whole process)"
TOOL_TIMER = "CSTNU Tool (its own timer: the check)"


def tool_argv():
    """The Tool's DC check of a GraphML file, or nothing when it is not there."""
    if TOOL_JAR and shutil.which(TOOL_JAVA):
        return [TOOL_JAVA, "-cp", TOOL_JAR, "it.univr.di.cstnu.algorithms.STNU", "{}"]
    return None

LANES_TARGETS = {1000: "<= 0.04 s (Tool 0.72-0.83 s)", 2500: "<= 0.10 s (Tool 3.8 s)", 10000: ""}
for n, target in LANES_TARGETS.items():
    for side in ("dc", "not-dc"):
        tools = {"stn check (dynamic)": [str(STN), "check", "-q"],
                 "stn check --algorithm morris2014": [str(STN), "check", "-q", "--algorithm", "morris2014"]}
        if tool_argv():
            tools[TOOL] = tool_argv()
        CASES.append(case(f"check STNU lanes n={n}, {side.replace('-', ' ').upper()}", target,
                          ["lanes", "-n", str(n), f"--{side}", "--to", "graphml"], tools,
                          ["lanes", "-n", str(n // 5), f"--{side}", "--to", "graphml"],
                          {0: "controllable", 1: "not controllable"}))
        CASES[-1]["needs_tool"] = True

# The hard family (bench/hard_stnu.py N N/10 10N 1000 3: requirements between timepoints at most
# 30 apart in numbering, links up to 20 wide), DC at these sizes, as GraphML.
HARD_TARGETS = {1000: "<= 0.03 s (20x the Tool's warm 0.64 s)", 2500: "<= 0.38 s (20x the Tool's warm 7.6 s)",
                10000: "<= 2 s"}
for n, target in HARD_TARGETS.items():
    tools = {"stn check (dynamic)": [str(STN), "check", "-q"]}
    if n <= 2500:
        tools["stn check --algorithm morris2014"] = [str(STN), "check", "-q", "--algorithm", "morris2014"]
    if tool_argv():
        tools[TOOL] = tool_argv()
    CASES.append(case(f"check STNU hard n={n}, DC", target, ["hard", str(n), "--to", "graphml"], tools,
                      ["hard", str(n // 5), "--to", "graphml"], {0: "controllable", 1: "not controllable"}))
    CASES[-1]["needs_tool"] = True

# Executing STNUs, DC instances: the dispatchable form and a simulated run (nature random),
# beside the DC check of the same file that both begin with. On the workers family, and on the
# Tool's lanes family (the form's size, against the Tool's minDispESTNU's 5,278-5,320 edges at
# n = 1,000, is in BENCHMARKS.md).
EXECUTE_STNU_TARGETS = {("workers", "json"): {1000: "form <= 1 s (CSTNU Tool FD_STNU: 10-15 s)", 2500: ""},
                        ("lanes", "graphml"): {1000: "form <= 1 s (the Tool's minDispESTNU: 135-160 s)",
                                               2500: "form <= 5 s"}}
for (family, fmt), targets in EXECUTE_STNU_TARGETS.items():
    for n, target in targets.items():
        CASES.append(case(f"execute STNU {family} n={n}, DC", target,
                          [family, "-n", str(n), "--dc", "--to", fmt],
                          {"stn minimize (dispatchable form)": [str(STN), "minimize"],
                           "stn dispatch --nature random": [str(STN), "dispatch", "--nature", "random"],
                           "stn check (dynamic)": [str(STN), "check", "-q"]},
                          [family, "-n", str(n // 5), "--dc", "--to", fmt]))

# One observed event answered: `stn dispatch --observe -` fed a whole run, one event at a time.
LATENCY = {"name": "observe 100,000 events, one at a time", "target": "median <= 20 us per event",
           "gen": ["chains", "--width", "1000", "--length", "100"],
           "quick_gen": ["chains", "--width", "100", "--length", "100"]}


def build():
    subprocess.run([str(ROOT / "scripts/setup")], check=True)
    subprocess.run([str(ROOT / "scripts/build"), "build-release"], check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", str(ROOT / "build-release"), "--target", "stn_session_latency"], check=True,
                   stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "-S", str(ROOT / "bench"), "-B", str(PEERS), "-DCMAKE_BUILD_TYPE=Release"], check=True,
                   stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", str(PEERS), "-j", str(os.cpu_count())], check=True, stdout=subprocess.DEVNULL)


def instance(gen):
    fmt = gen[gen.index("--to") + 1] if "--to" in gen else "dimacs"
    name = "_".join(a.strip("-") for a in gen if a not in ("--to", fmt)) + "." + fmt
    path = CACHE / name
    if not path.exists():
        CACHE.mkdir(parents=True, exist_ok=True)
        args = [a for a in gen if a not in ("--to", fmt)]
        if args[0] == "hard":  # bench/hard_stnu.py's family, in JSON, then converted
            n = int(args[1])
            family = subprocess.run(["/usr/bin/python3", str(ROOT / "bench/hard_stnu.py"), str(n), str(n // 10),
                                     str(10 * n), "1000", "3"], check=True, capture_output=True).stdout
            subprocess.run([str(STN), "convert", "--to", fmt, "-o", str(path), "-"], input=family, check=True,
                           stderr=subprocess.DEVNULL)
        else:
            subprocess.run([str(STN), "gen", *args, "--seed", "1", "--to", fmt, "-o", str(path)], check=True)
    return path


def measure(argv, path, timeout):
    """(seconds, peak MB, exit status, report) of one whole-process run; the report is None but
    for the CSTNU Tool: its own timer ("The global execution time has been N ns") and its
    verdict, from its output."""
    # A session of its own, so that a timeout kills the tool too, not only /usr/bin/time.
    # The file goes where the command says {}, else last.
    argv = [str(path) if a == "{}" else a for a in argv] if "{}" in argv else [*argv, str(path)]
    # Wall time by the clock here (to the millisecond; /usr/bin/time's %e has 10 ms steps).
    started = time.perf_counter()
    timed = argv[0] == TOOL_JAVA
    process = subprocess.Popen(["/usr/bin/time", "-f", "%e %M", *argv],
                               stdout=subprocess.PIPE if timed else subprocess.DEVNULL,
                               stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        stdout, stderr = process.communicate(timeout=timeout)
        elapsed = time.perf_counter() - started
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        process.communicate()
        return None, None, "timeout", None
    kb = stderr.strip().splitlines()[-1].split()[-1]
    if not timed:
        return elapsed, int(kb) / 1024, process.returncode, None
    own = re.search(r"global execution time has been (\d+) ns", stdout)
    verdict = "not controllable" if "is NOT dynamic controllable" in stdout else \
        "controllable" if "is dynamic controllable" in stdout else "no verdict"
    return elapsed, int(kb) / 1024, process.returncode, (int(own.group(1)) / 1e9 if own else None, verdict)


def observe_latency(gen, runs):
    """The row of LATENCY: a simulated run of the plan, fed back as observations."""
    path = instance(gen)
    observations = path.with_suffix(".observed")
    if not observations.exists():
        trace = subprocess.run([str(STN), "dispatch", "--format", "json", str(path)], check=True,
                               capture_output=True, text=True).stdout
        steps = (json.loads(line) for line in trace.splitlines())
        observations.write_text("".join(f"{step['events'][0]} {step['time']}\n" for step in steps))
    tools = {"stn dispatch --observe -": [str(STN), str(path)], "echo (the pipes alone)": ["--echo"]}
    results = {tool: [] for tool in tools}
    for _ in range(runs):
        for tool, argv in tools.items():  # alternate, as the other cases do
            out = subprocess.run([str(PEERS / "observe_latency"), str(observations), *argv],
                                 capture_output=True, text=True)
            fields = out.stdout.split()
            results[tool].append((float(fields[3]), float(fields[5]), int(fields[1]), out.returncode))
    rows = []
    for tool, runs_of in results.items():
        median = statistics.median(r[0] for r in runs_of)
        p99 = statistics.median(r[1] for r in runs_of)
        answered, status = runs_of[-1][2], runs_of[-1][3]
        rows.append(f"| {LATENCY['name']} | {' '.join(gen)} | {LATENCY['target']} | {tool} | | | | "
                    f"{answered} answered{'' if status == 0 else ' (refusals!)'}: median {median:.1f} us, "
                    f"99th percentile {p99:.1f} us |")
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="small instances, one run: a few minutes")
    parser.add_argument("--runs", type=int, default=3, help="runs per tool and instance (median reported)")
    parser.add_argument("--only", help="run the cases whose name contains one of these (comma-separated)")
    parser.add_argument("--timeout", type=float, help="seconds before a run counts as a timeout (600; --quick: 30)")
    parser.add_argument("--peer-timeout", type=float, help="a shorter timeout for the peers (default: --timeout)")
    parser.add_argument("--write", action="store_true", help="write the table into BENCHMARKS.md")
    parser.add_argument("--baseline", type=Path, help="an older stn binary: every stn row also run by it (A/B)")
    options = parser.parse_args()
    runs = 1 if options.quick else options.runs
    options.timeout = options.timeout or (30 if options.quick else 600)
    build()
    lines = ["| case | instance | target | tool | median s | peak MB | stn / tool | answer |",
             "|---|---|---|---|---:|---:|---:|---|"]
    print("\n".join(lines), flush=True)
    for c in CASES:
        if options.only and not any(part in c["name"] for part in options.only.split(",")):
            continue
        gen = c["quick_gen"] if options.quick else c["gen"]
        path = instance(gen)
        described = " ".join(a for a in gen if a not in ("--to", "json", "graphml"))
        tools = dict(c["tools"])
        if options.baseline:
            for tool, argv in c["tools"].items():
                if tool.startswith("stn") and "128-bit" not in tool and argv[0] == str(STN):
                    tools[tool + " (baseline)"] = [str(options.baseline.resolve())] + argv[1:]
        samples = {tool: [] for tool in tools}
        for run in range(runs):
            for tool, argv in tools.items():  # alternate the tools, run by run
                seconds = samples[tool][0][0] if samples[tool] else 0
                if run > 0 and (seconds is None or seconds > 60):
                    continue  # a timeout, or a run over a minute: once is enough
                limit = options.timeout if tool.startswith("stn") else (options.peer_timeout or options.timeout)
                samples[tool].append(measure(argv, path, limit))
        first = next(iter(c["tools"]))
        medians = {}
        for tool, runs_of in samples.items():
            times = [t for t, _, _, _ in runs_of if t is not None]
            medians[tool] = statistics.median(times) if len(times) == len(runs_of) else None
        for tool, runs_of in samples.items():
            median, peak = medians[tool], max((m for _, m, _, _ in runs_of if m is not None), default=None)
            status = runs_of[-1][2]
            answers = CONSISTENCY if tool.endswith("(as an STN)") else c["answers"]
            answer = (runs_of[-1][3] or (None, ""))[1] if tool == TOOL else answers.get(status, str(status))
            # A baseline row compares with the same command of this stn; the rest with the first.
            against = tool.removesuffix(" (baseline)").removesuffix(" (128-bit ticks)") \
                if tool.endswith((" (baseline)", " (128-bit ticks)")) else first
            ratio = f"{medians[against] / median:.2f}" if median and medians[against] and tool != against else ""
            head = f"| {c['name']} | {described} | {c['target']} | {tool} |"
            limit = options.timeout if tool.startswith("stn") else (options.peer_timeout or options.timeout)
            shown = f"{median:.3f}" if median is not None and median < 1 else f"{median:.2f}" if median else ""
            row = f"{head} {shown} | {peak:.0f} | {ratio} | {answer} |" if median is not None else \
                  f"{head} > {limit:.0f} | | | timeout |"
            lines.append(row)
            print(row, flush=True)
            own = [report[0] for _, _, _, report in runs_of if report and report[0] is not None]
            if tool == TOOL and own:
                mine = statistics.median(own)
                ratio = f"{medians[first] / mine:.2f}" if medians[first] else ""
                row = f"| {c['name']} | {described} | {c['target']} | {TOOL_TIMER} | {mine:.3f} | | {ratio} | |"
                lines.append(row)
                print(row, flush=True)
        if c.get("needs_tool") and TOOL not in tools:
            row = f"| {c['name']} | {described} | {c['target']} | {TOOL} | | | | not run (STN_CSTNU_TOOL: its jar) |"
            lines.append(row)
            print(row, flush=True)
    if not options.only or any(part in LATENCY["name"] for part in options.only.split(",")):
        for row in observe_latency(LATENCY["quick_gen"] if options.quick else LATENCY["gen"], runs):
            lines.append(row)
            print(row, flush=True)
    if not options.only or "python" in options.only:
        python = subprocess.run(["/usr/bin/python3", str(ROOT / "bench/python_calls.py"), str(STN.parents[1]),
                                 *(["--quick"] if options.quick else [])], capture_output=True, text=True)
        for row in python.stdout.splitlines():
            lines.append(row)
            print(row, flush=True)
    if not options.only or "session" in options.only:
        session = subprocess.run(["/usr/bin/python3", str(ROOT / "bench/session_stream.py"), str(STN), str(CACHE),
                                  *(["--quick"] if options.quick else [])], capture_output=True, text=True)
        for row in session.stdout.splitlines():
            lines.append(row)
            print(row, flush=True)
    if options.write:
        text = (ROOT / "BENCHMARKS.md").read_text()
        start, end = text.index("<!-- table -->"), text.index("<!-- end -->")
        (ROOT / "BENCHMARKS.md").write_text(text[:start] + "<!-- table -->\n" + "\n".join(lines) + "\n" + text[end:])
    return 0


if __name__ == "__main__":
    sys.exit(main())
