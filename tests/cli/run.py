#!/usr/bin/env python3
"""Command-line tests in the style of cram: run `  $ command` lines, compare the output.

Each tests/cli/cases/*.t file holds commands (`  $ ...`, continued by `  > ...`), each followed
by its expected standard output and standard error, merged (lines indented by two spaces),
and `  [N]` when the exit status N is not 0. Other lines are comments. Commands run with bash
in the repository root, with `stn` on PATH. `--update` rewrites the expected output. The
README's examples (`    $ ...`, indented four spaces) are checked the same way.

`--wide` runs every command with 128-bit ticks from the start (STN_TICKS=128): the answers
must be the same, but for the blocks whose comment says `[int64 ticks]` (memory sizes).
`--int64-only` is for a build without 128-bit ticks (-DSTN_WIDE_TICKS=OFF): a block whose
command says that it needs them is counted as skipped, not failed.
"""
import concurrent.futures
import difflib
import os
import subprocess
import sys
import tempfile
from pathlib import Path


def parse(path):
    """Returns the (prose before it, command, expected lines) blocks and the trailing prose."""
    blocks, prose, command, expected = [], [], None, []
    for line in path.read_text().splitlines():
        if line.startswith("  $ "):
            if command is not None:
                blocks.append((prose_before, command, expected))
            prose_before, prose, command, expected = prose, [], line[4:], []
        elif line.startswith("  > ") and command is not None and not expected:
            command += "\n" + line[4:]
        elif line.startswith("  ") and command is not None and not prose:
            expected.append(line[2:])
        else:
            prose.append(line)
    if command is not None:
        blocks.append((prose_before, command, expected))
    return blocks, prose


def run(command, env, cwd):
    result = subprocess.run(["bash", "-c", command], capture_output=True, env=env, cwd=cwd, timeout=300)
    text = (result.stdout + result.stderr).decode("utf-8", "replace")
    lines = text.splitlines()
    if text and not text.endswith("\n"):
        lines[-1] += " (no-eol)"
    if result.returncode != 0:
        lines.append(f"[{result.returncode}]")
    return lines


def readme_examples(path):
    """The README's `    $ command` lines with the output shown under them. Commands that draw
    with Graphviz or run scripts are shown, not checked."""
    examples, lines = [], path.read_text().splitlines()
    for i, line in enumerate(lines):
        if not line.startswith("    $ ") or "dot -T" in line or line[6:].startswith("scripts/"):
            continue
        shown = []
        for after in lines[i + 1:]:
            if not after.startswith("    ") or after.startswith("    $ "):
                break
            shown.append(after[4:])
        examples.append((line[6:], shown))
    return examples


def check_readme(root, env, int64_only=False):
    """Every example in the README prints what the README shows (exit statuses aside); the
    Python ones when the build has the module."""
    failures = 0
    for command, shown in readme_examples(root / "README.md"):
        if command.startswith("python3 ") and "PYTHONPATH" not in env:
            continue
        actual = [line for line in run(command, env, root) if not (line.startswith("[") and line.endswith("]"))]
        if int64_only and any(NEEDS_WIDE in line for line in actual):
            continue
        if actual != shown:
            failures += 1
            print(f"FAIL README.md: $ {command}")
            sys.stdout.writelines(line + "\n" for line in difflib.unified_diff(shown, actual, "README", "actual", lineterm=""))
    print("ok README.md" if not failures else "checked README.md")
    return failures


# The case files that take longest (gigabyte and hostile inputs, the live executive's clock).
LONGEST = ("huge_files.t", "hostile.t", "live.t", "live_observed.t")

NEEDS_WIDE = "which this build of stn leaves out (configured with -DSTN_WIDE_TICKS=OFF)"


def check_case(case, env, root, update, wide, int64_only=False):
    """Runs one case file in a scratch folder of its own: (failures, report text)."""
    blocks, trailing = parse(case)
    out, report, failures = [], [], 0
    with tempfile.TemporaryDirectory() as scratch:
        env = dict(env, SCRATCH=scratch)
        for prose, command, expected in blocks:
            skipped = wide and any("[int64 ticks]" in line for line in prose)
            actual = expected if skipped else run(command, env, root)
            if int64_only and any(NEEDS_WIDE in line for line in actual):
                actual = expected
            if actual != expected and not update:
                failures += 1
                report.append(f"FAIL {case.name}: $ {command}\n")
                report.extend(line + "\n" for line in difflib.unified_diff(expected, actual, "expected", "actual", lineterm=""))
            out.extend(prose)
            out.append("  $ " + command.replace("\n", "\n  > "))
            out.extend("  " + line for line in (actual if update else expected))
    if update:
        case.write_text("\n".join(out + trailing) + "\n")
    report.append(f"{'updated' if update else 'ok'} {case.name}\n" if not failures or update else f"checked {case.name}\n")
    return failures, "".join(report)


def main():
    stn = Path(sys.argv[1]).resolve()
    update = "--update" in sys.argv
    wide = "--wide" in sys.argv
    int64_only = "--int64-only" in sys.argv
    root = Path(__file__).resolve().parents[2]
    env = dict(os.environ, PATH=f"{stn.parent}:{os.environ['PATH']}", LC_ALL="C")
    # The Python module of the same build, for the README's Python examples.
    python = stn.parents[1] / "python"
    if python.is_dir():
        env["PYTHONPATH"] = str(python)
    if wide:
        env["STN_TICKS"] = "128"
    failures = 0
    cases = sorted((root / "tests/cli/cases").glob("*.t"))
    # The case files run side by side (each in its own scratch folder), the longest first so
    # that no long one starts last, two more at a time than there are cores (the live
    # executive's cases mostly wait on the clock); reported in order.
    first = [case for case in cases if case.name in LONGEST]
    with concurrent.futures.ThreadPoolExecutor(max_workers=(os.cpu_count() or 1) + 2) as pool:
        runs = {case: pool.submit(check_case, case, env, root, update, wide, int64_only)
                for case in first + [case for case in cases if case not in first]}
        for case in cases:
            case_failures, report = runs[case].result()
            failures += case_failures
            sys.stdout.write(report)
    with tempfile.TemporaryDirectory() as scratch:
        failures += check_readme(root, dict(env, SCRATCH=scratch), int64_only)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
