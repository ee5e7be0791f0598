"""The Python module against the command line: every answer equals the command's --format json
output parsed with parse_float=Decimal, on the project's files, the shared cases and generated
networks; the module's own rules (exact bounds, errors, pickling) on their own.

Run by ctest (`python`), with PYTHONPATH at BUILD/python and STN the binary."""

import concurrent.futures
import decimal
import fractions
import json
import os
import pathlib
import pickle
import random
import subprocess
import sys
import warnings

import pytest

import stn

ROOT = pathlib.Path(__file__).resolve().parents[2]
BINARY = os.environ.get("STN", str(ROOT / "build" / "apps" / "stn"))
SHARED = ROOT.parent / "shared" / "cases"

NETWORK_FILES = sorted(
    p for folder in ("data", "data/literature", "data/formats", "data/stnu")
    for p in (ROOT / folder).iterdir()
    if p.is_file() and p.suffix not in (".md", ".txt", ".rmpl") and "plan" not in p.name)
if SHARED.is_dir():
    NETWORK_FILES += sorted(p for p in SHARED.rglob("*") if p.is_file() and p.suffix != ".md")


def cli(*args, stdin=None):
    """The command's exit status, standard output and standard error."""
    run = subprocess.run([BINARY, *args], input=stdin, capture_output=True, timeout=120)
    return run.returncode, run.stdout.decode(), run.stderr.decode()


def parsed(text):
    return json.loads(text, parse_float=decimal.Decimal)


def error_message(stderr):
    """The message of `stn: error: MESSAGE` (the first error line)."""
    for line in stderr.splitlines():
        if line.startswith("stn: error: "):
            return line[len("stn: error: "):]
    raise AssertionError(f"no error in {stderr!r}")


def same_as_cli(call, args, path):
    """call() answers as `stn ARGS PATH` does: the same JSON, "no" raised with check's
    answer, or bad input raised with the command line's message."""
    status, out, err = cli(*args, str(path))
    if status == 2:
        with pytest.raises(stn.Error) as raised:
            call()
        assert str(raised.value) == error_message(err)
        return None
    if status == 1 and args[0] in ("apsp", "minimize", "schedule"):
        with pytest.raises(stn.No):
            call()
        return None
    assert status == 0 or args[0] in ("check", "dispatch"), err
    answer = call()
    return status, out, answer


def without_lines(value):
    """The answer without the "line" of each constraint (for a network that has no file)."""
    if isinstance(value, dict):
        return {k: without_lines(v) for k, v in value.items() if k != "line"}
    if isinstance(value, list):
        return [without_lines(v) for v in value]
    return value


def read_or_none(path):
    try:
        return stn.read(path)
    except stn.Error:
        return None


@pytest.mark.parametrize("path", NETWORK_FILES, ids=lambda p: str(p.relative_to(p.parents[1])))
def test_every_file_answers_as_the_command_line(path):
    status, out, err = cli("check", "--format", "json", str(path))
    net = read_or_none(path)
    if net is None:
        with pytest.raises(stn.Error) as raised:
            stn.read(path)
        assert str(raised.value) == error_message(err)
        return
    if status == 2:
        with pytest.raises(stn.Error) as raised:
            stn.check(net)
        assert str(raised.value) == error_message(err)
        return
    assert stn.check(net) == parsed(out)
    if "contingent_links" in parsed(out):
        for question in ("strong", "none"):
            _, out, _ = cli("check", "--format", "json", "--controllability", question, str(path))
            assert stn.check(net, controllability=question) == parsed(out)
    result = same_as_cli(lambda: stn.apsp(net), ("apsp",), path)
    if result:
        assert result[2] == parsed(result[1])
    result = same_as_cli(lambda: stn.minimize(net).dumps(), ("minimize",), path)
    if result:
        assert result[2] == result[1]
    result = same_as_cli(lambda: stn.schedule(net), ("schedule", "--format", "json"), path)
    if result:
        assert result[2] == parsed(result[1])
    names = net.timepoints
    for question in ([], ["--all"], names[:1], names[:2], names[-2:]):
        status, out, err = cli("explain", "--format", "json", str(path), *question)
        a, b = (question + [None, None])[:2] if question != ["--all"] else (None, None)
        call = lambda: stn.explain(net, a, b, all=question == ["--all"])  # noqa: E731
        if status == 2:
            with pytest.raises(stn.Error) as raised:
                call()
            assert str(raised.value) == error_message(err)
        else:
            assert call() == parsed(out), question
    for fmt in stn.FORMATS:
        status, out, err = cli("convert", "--to", fmt, str(path))
        if status == 0:
            # What the writer could not hold: the command line's notes, Python's warnings.
            with warnings.catch_warnings(record=True) as warned:
                warnings.simplefilter("always")
                assert net.dumps(fmt) == out
            assert len(warned) == err.count(f"stn: note: {fmt}: ")


@pytest.mark.parametrize("path", NETWORK_FILES, ids=lambda p: str(p.relative_to(p.parents[1])))
def test_simulate_runs_as_dispatch(path):
    net = read_or_none(path)
    if net is None:
        return
    for pick, nature, seed in (("earliest", "random", 1), ("random", "latest", 7)):
        status, out, err = cli("dispatch", "--format", "json", "--pick", pick, "--nature", nature,
                               "--seed", str(seed), str(path))
        if status == 2:
            with pytest.raises(stn.Error):
                stn.simulate(net, pick=pick, nature=nature, seed=seed)
            return
        if status == 1:
            with pytest.raises(stn.No):
                stn.simulate(net, pick=pick, nature=nature, seed=seed)
            return
        run = stn.simulate(net, pick=pick, nature=nature, seed=seed)
        assert run["trace"] == [parsed(line) for line in out.splitlines()]
        times = run["schedule"]
        assert set(times) == set(net.timepoints)
        # Every requirement is met by the times the run chose (links: nature's choice, within
        # their bounds too).
        for c in net.constraints:
            difference = times[c.to] - times[c.frm]
            assert c.lower is None or difference >= c.lower, c
            assert c.upper is None or difference <= c.upper, c


FAMILIES = [
    ("random", dict(n=30, m=90)), ("random", dict(n=12, m=40, inconsistent=1)),
    ("chains", dict(width=3, length=8)), ("jobshop", dict(width=3, length=4)),
    ("grid", dict(width=4, length=5)), ("scalefree", dict(n=25, m=75)),
    ("chordal", dict(n=20, width=3)), ("workers", dict(n=30)), ("workers", dict(n=40, dc=True)),
    ("workers", dict(n=40, dc=False)),
]


def gen_args(family, sizes, seed):
    names = {"n": "--timepoints", "m": "--constraints", "width": "--width", "length": "--length",
             "inconsistent": "--inconsistent"}
    args = ["gen", family, "--seed", str(seed)]
    for key, value in sizes.items():
        if key == "dc":
            args.append("--dc" if value else "--not-dc")
        else:
            args += [names[key], str(value)]
    return args


@pytest.mark.parametrize("family,sizes", FAMILIES, ids=lambda x: str(x))
def test_generated_networks_answer_as_the_command_line(family, sizes, tmp_path):
    for seed in range(1, 61):
        net = stn.generate(family, seed=seed, **sizes)
        status, text, err = cli(*gen_args(family, sizes, seed))
        assert status == 0, err
        assert net.dumps() == text
        path = tmp_path / f"{seed}.json"
        path.write_text(text)
        _, out, _ = cli("check", "--format", "json", str(path))
        assert stn.check(stn.read(path)) == parsed(out)
        # A network made in memory has no lines to point at; the rest is the same.
        assert stn.check(net) == without_lines(parsed(out))
        result = same_as_cli(lambda: stn.schedule(net), ("schedule", "--format", "json"), path)
        if result:
            assert result[2] == parsed(result[1])
        if seed <= 10:
            result = same_as_cli(lambda: stn.minimize(net).dumps(), ("minimize",), path)
            if result:
                assert result[2] == result[1]


def random_network(rng, decimals, wide):
    """A small network built in code, bounds as every accepted type."""
    net = stn.Network()
    names = [f"t{i}" for i in range(rng.randint(2, 7))]
    for name in names:
        net.add_timepoint(name)
    net.origin = names[0]
    for k in range(rng.randint(1, 12)):
        a, b = rng.sample(names, 2)
        low = rng.randint(-20, 20) * (10**20 if wide else 1)
        high = low + rng.randint(0, 30) * (10**20 if wide else 1)
        if decimals:
            low, high = decimal.Decimal(low) / 10, fractions.Fraction(high, 4)
        kind = rng.randrange(4)
        lower = None if kind == 1 else (str(low) if kind == 2 else low)
        upper = None if kind == 3 else high
        net.add_constraint(a, b, lower, upper, id=f"c{k}")
    return net


@pytest.mark.parametrize("decimals,wide", [(False, False), (True, False), (False, True)])
def test_networks_built_in_code_answer_as_the_command_line(decimals, wide, tmp_path):
    rng = random.Random(11 + decimals + 2 * wide)
    conflicts = 0
    for round in range(120):
        net = random_network(rng, decimals, wide)
        text = net.dumps()
        assert net.tick_bits == (128 if wide else 64)
        path = tmp_path / "net.json"
        path.write_text(text)
        status, out, err = cli("check", "--format", "json", "--witness", str(path))
        assert stn.check(net, witness=True) == without_lines(parsed(out)), err
        assert stn.check(stn.read(path), witness=True) == parsed(out)
        conflicts += status == 1
        status, out, err = cli("apsp", str(path))
        if status == 0:
            assert stn.apsp(net) == parsed(out)
        else:
            with pytest.raises(stn.Inconsistent) as raised:
                stn.apsp(net)
            assert raised.value.answer == stn.check(net) == without_lines(parsed(
                cli("check", "--format", "json", str(path))[1]))
    assert conflicts > 10


def test_the_lecture_built_in_code():
    net = stn.Network()
    net.add_constraint("A", "B", 1, 10, id="AB")
    net.add_constraint("C", "B", 1, 1, id="CB")
    net.add_constraint("B", "D", 1, 1, id="BD")
    net.add_constraint("A", "C", 0, None, id="AC")
    net.origin = "A"
    assert stn.check(net)["consistent"] is True
    windows = stn.schedule(net)["windows"]
    assert windows == {"A": [0, 0], "B": [1, 10], "C": [0, 9], "D": [2, 11]}
    assert stn.check(stn.read(ROOT / "data" / "lecture-abcd.json")) == stn.check(net)
    net.add_constraint("A", "D", None, decimal.Decimal("1.5"), id="deadline")
    answer = stn.check(net)
    assert answer["consistent"] is False
    assert answer["negative_cycle"]["sum"] == decimal.Decimal("-0.5")
    with pytest.raises(stn.Inconsistent):
        stn.schedule(net)


def test_stnu_examples_of_data_readme():
    deadline = stn.read(ROOT / "data" / "stnu" / "deadline.json")
    answer = stn.check(deadline)
    assert answer["controllable"] is False and answer["cycle"]["sum"] == -10
    assert stn.check(stn.read(ROOT / "data" / "stnu" / "deadline-loose.json"),
                     controllability="strong")["controllable"] is True
    sample = stn.read(ROOT / "data" / "stnu" / "sample.json")
    assert stn.check(sample)["controllable"] is True
    assert stn.check(sample, controllability="strong")["controllable"] is False
    with pytest.raises(stn.Uncontrollable):
        stn.minimize(deadline)


def test_bounds_are_exact_or_refused():
    net = stn.Network()
    net.add_constraint("A", "B", 2.5, "1e3")
    net.add_constraint("A", "C", fractions.Fraction(1, 8), decimal.Decimal("0.1250"))
    assert net.constraints[0][2:4] == (decimal.Decimal("2.5"), 1000)
    assert net.constraints[1][2:4] == (decimal.Decimal("0.125"), decimal.Decimal("0.125"))
    for bad, kind in ((1 / 3, ValueError), (fractions.Fraction(1, 3), ValueError),
                      (float("nan"), ValueError), ("ten", ValueError), (True, TypeError),
                      ([1], TypeError), (decimal.Decimal("Infinity"), ValueError)):
        with pytest.raises(kind):
            net.add_constraint("A", "B", bad, None)
    assert len(net) == 3 and list(net) == ["A", "B", "C"]


def test_bad_input_and_bad_arguments():
    bad = b'{"stn": 1, "constraints": [\n  {"from": "A", "to": "B", "bounds": [1, ]}]}'
    with pytest.raises(stn.Error) as raised:
        stn.loads(bad, name="x.json")
    status, _, err = cli("check", "-", stdin=bad)
    assert status == 2
    assert str(raised.value) == error_message(err).replace("<stdin>", "x.json")
    with pytest.raises(stn.Error):
        stn.read(ROOT / "no-such-file.json")
    with pytest.raises(stn.Error):
        stn.loads("")
    net = stn.read(ROOT / "data" / "lecture-abcd.json")
    with pytest.raises(ValueError):
        stn.check(net, controllability="dynamc")
    with pytest.raises(TypeError):
        stn.check("data/lecture-abcd.json")
    with pytest.raises(ValueError):
        stn.generate("chains", n=10)
    with pytest.raises(stn.Error):
        stn.generate("chains")  # needs width and length: the command line's message
    with pytest.raises(ValueError):
        stn.loads("{}", format="yaml")


def test_a_network_pickles_and_converts_back():
    net = stn.read(ROOT / "data" / "formats" / "rovers.stnu")
    again = pickle.loads(pickle.dumps(net))
    assert again.dumps() == net.dumps()
    assert stn.check(again) == stn.check(net)
    heatlab = stn.loads(net.dumps("heatlab"))
    assert stn.check(heatlab)["controllable"] == stn.check(net)["controllable"]


def test_apsp_as_array():
    names, upper, scale = stn.apsp(stn.read(ROOT / "data" / "lecture-abcd.json"), as_array=True)
    assert names == ["A", "B", "C", "D"] and scale == 1
    assert upper[0, 1] == 10 and upper[1, 0] == -1 and upper[0, 3] == 11
    names, upper, scale = stn.apsp(stn.read(ROOT / "data" / "doubles.json"), as_array=True)
    assert upper.dtype == object and scale == 10**17
    answer = stn.apsp(stn.read(ROOT / "data" / "doubles.json"))
    for c in answer["constraints"]:
        high = c["bounds"][1]
        if high is not None:
            assert upper[names.index(c["from"]), names.index(c["to"])] == high * scale


def test_threads_check_at_once():
    nets = [stn.generate("workers", n=200, seed=s) for s in range(1, 9)]
    alone = [stn.check(n) for n in nets]
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        assert list(pool.map(stn.check, nets)) == alone


@pytest.mark.parametrize("example,argument,expected", [
    ("verdict_and_run.py", "data/formats/rovers.stnu", "dynamically controllable: True"),
    ("verdict_and_run.py", "data/stnu/deadline.json", "why not: a cycle of weight -10"),
    ("many_stnus.py", "20", "of 20 drawn STNUs are dynamically controllable"),
])
def test_the_examples_run(example, argument, expected):
    run = subprocess.run([sys.executable,
                          str(ROOT / "examples" / "python" / example), argument],
                         capture_output=True, cwd=ROOT, timeout=120, env=os.environ)
    assert run.returncode == 0, run.stderr.decode()
    assert expected in run.stdout.decode()


@pytest.mark.parametrize("path", NETWORK_FILES, ids=lambda p: str(p.relative_to(p.parents[1])))
def test_dispatcher_answers_as_dispatch_observe(path):
    net = read_or_none(path)
    if net is None:
        return
    status, out, _ = cli("dispatch", "--format", "json", "--nature", "latest", str(path))
    if status != 0:
        with pytest.raises((stn.No, stn.Error)):
            stn.Dispatcher(net)
        return
    # The run the simulation made, reported back event by event (the first member of each
    # unit): each answer is the line `dispatch --observe` prints for it.
    steps = [parsed(line) for line in out.splitlines()]
    observed = "".join(f"{s['events'][0]} {s['time']}\n" for s in steps)
    status, out, err = cli("dispatch", "--format", "json", "--observe", "-", str(path),
                           stdin=observed.encode())
    assert status == 0, err
    expected = [parsed(line) for line in out.splitlines()]
    executive = stn.Dispatcher(net)
    assert expected[0] == {"enabled": {name: executive.window(name) for name in executive.enabled()}}
    answers = [executive.observe(s["events"][0], s["time"]) for s in steps]
    assert answers == expected[1:len(answers) + 1]
    assert executive.done
    assert {k: v for k, v in executive.schedule.items()} == stn.simulate(
        net, nature="latest")["schedule"]


def test_dispatcher_refuses_as_dispatch_does():
    path = ROOT / "data" / "lecture-abcd.json"
    executive = stn.Dispatcher(stn.read(path), pick="latest")
    assert executive.next() == {"event": "A", "time": 0, "window": [0, 0]}
    executive.execute("A", 0)
    with pytest.raises(stn.Refused) as raised:
        executive.execute("B", 12)
    _, out, _ = cli("dispatch", "--format", "json", "--observe", "-", str(path),
                    stdin=b"A 0\nB 12\n")
    assert raised.value.answer == parsed(out.splitlines()[2])
    assert executive.window("B") == [1, 10]  # unchanged by the refusal
    with pytest.raises(stn.Error):
        executive.execute("nobody", 1)
    step = executive.next()
    executive.execute(step["event"], step["time"])
    assert executive.schedule["A"] == 0 and not executive.done


def session_stream(names, count, seed):
    """Random requests of every op over `names` (and a few new timepoints), as JSON lines."""
    rng = random.Random(seed)
    lines = []
    for k in range(count):
        a, b = rng.choice(names + ["n1", "n2"]), rng.choice(names + ["n1"])
        roll = rng.random()
        if roll < 0.4:
            low = rng.randrange(-20, 20)
            bounds = [low, low + rng.randrange(0, 30)]
            if rng.random() < 0.2:
                bounds[rng.randrange(2)] = None
            if rng.random() < 0.2:
                bounds[1] = f"{bounds[1]}.5" if bounds[1] is not None else None
            lines.append(json.dumps({"op": "add", "id": f"q{k}", "from": a, "to": b}) [:-1]
                         + ", \"bounds\": [" + ", ".join("null" if x is None else str(x) for x in bounds) + "]}")
        elif roll < 0.5:
            lines.append(json.dumps({"op": "remove", "id": f"q{rng.randrange(k + 1)}"}))
        elif roll < 0.6:
            lines.append(json.dumps({"op": rng.choice(["push", "pop"])}))
        elif roll < 0.75:
            lines.append(json.dumps({"op": "bound", "from": a, "to": b, "tag": k}))
        elif roll < 0.85:
            lines.append(json.dumps({"op": "window", "timepoint": a}))
        elif roll < 0.9:
            lines.append(json.dumps({"op": rng.choice(["schedule", "stats", "check", "hello"])}))
        else:
            lines.append(json.dumps({"op": "add", "from": a})[: rng.randrange(5, 20)])  # garbage
    return lines


@pytest.mark.parametrize("path", [p for p in NETWORK_FILES if p.suffix == ".json"][:12], ids=lambda p: p.name)
def test_session_answers_as_stn_session(path):
    network = stn.read(path)
    status, out, err = cli("session", str(path), stdin=b"")
    if status != 0:
        with pytest.raises(stn.Inconsistent if status == 1 else stn.Error):
            stn.Session(network)
        return
    lines = session_stream(network.timepoints or ["a"], 120, len(path.name))
    status, out, err = cli("session", str(path), stdin="".join(line + "\n" for line in lines).encode())
    assert status == 0, err
    session = stn.Session(network)
    expected = out.splitlines()
    assert len(expected) == len(lines)
    for line, answer in zip(lines, expected):
        assert session.request(line) == parsed(answer), line


def test_session_methods():
    session = stn.Session(origin="start")
    assert session.request({"op": "hello"}) == {"ok": True, "protocol": 1, "timepoints": 1,
                                                "constraints": 0}
    assert session.add("start", "a", 1, 5, id="sa") == {"consistent": True}
    assert session.add("a", "b", decimal.Decimal("0.5"), None, id="ab") == {"consistent": True}
    assert session.bound("start", "b") == [decimal.Decimal("1.5"), None]
    assert session.window("b") == [decimal.Decimal("1.5"), None]
    assert session.push() == 1
    refused = session.add("b", "start", 0, 1)
    assert refused["consistent"] is False and refused["conflict"][0]["from"] == "start"
    session.tighten("sa", 2, 3)
    assert session.window("a") == [2, 3]
    assert session.pop() == 0
    assert session.window("a") == [1, 5]
    session.remove("ab")
    assert session.stats()["constraints"] == 1
    assert session.check()["consistent"] is True
    assert session.explain("start", "a")["upper"]["bound"] == 5
    assert set(session.schedule()) == {"start", "a", "b"}
    assert [c.id for c in session.network().constraints] == ["sa"]
    with pytest.raises(stn.Error, match="no constraint has id"):
        session.remove("ab")
    with pytest.raises(stn.Error, match="pop without a push"):
        session.pop()
    assert session.request("{bad")["ok"] is False


def test_session_goes_on_in_wider_ticks():
    session = stn.Session(stn.read(ROOT / "data" / "lecture-abcd.json"))
    assert session.tick_bits == 64
    before = session.bound("A", "D")
    session.push()
    assert session.add("A", "E", 0, "100000000000000000000", id="far")["consistent"] is True
    assert session.tick_bits == 128
    assert session.bound("A", "E") == [0, 100000000000000000000]
    assert session.bound("A", "D") == before
    session.pop()
    assert session.request({"op": "window", "timepoint": "E"})["ok"] is False


def test_readme_python_examples(monkeypatch):
    """The README's Python examples print what it shows (run from the project's root)."""
    import doctest
    import re
    monkeypatch.chdir(ROOT)
    blocks = re.findall(r"```python\n(.*?)```", (ROOT / "README.md").read_text(), re.S)
    assert blocks
    names: dict = {}  # the blocks go on from one another, as a reader's session does
    for number, block in enumerate(blocks):
        test = doctest.DocTestParser().get_doctest(block, names, f"README block {number}", "README.md", 0)
        runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
        runner.run(test, clear_globs=False)
        names.update(test.globs)
        assert runner.failures == 0, f"README block {number}"
