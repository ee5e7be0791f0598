"""Simple Temporal Networks in Python: the library of the `stn` command line, in-process.

Every answer is what the matching command prints with ``--format json``, as Python values:
objects as ``dict``, arrays as ``list``, ``null`` as ``None``, integers as ``int`` and every
other number as an exact ``decimal.Decimal``. So, for any network file F,

    json.loads(`stn check --format json F`, parse_float=decimal.Decimal) == stn.check(stn.read(F))

A "no" is an answer: ``stn.check(net)["consistent"] is False`` with the evidence inside. The
commands that need a "yes" to go on (apsp, minimize, schedule, simulate) raise ``stn.No``
(``Inconsistent`` or ``Uncontrollable``) with check's answer in ``.answer``. Bad input raises
``stn.Error`` with the command line's message and place (``FILE:LINE:COL: ...``).

Long work releases the GIL, so threads check many networks at once; a Network pickles.
"""

from __future__ import annotations

import decimal
import fractions
import json
import os
import tempfile
import warnings as _warnings
from typing import Any, Iterator, NamedTuple, Optional, Union

from . import _stn

__all__ = [
    "Error", "No", "Inconsistent", "Uncontrollable", "Network", "Constraint", "read", "loads",
    "check", "apsp", "minimize", "schedule", "simulate", "explain", "generate", "Dispatcher",
    "Refused", "Session",
    "FORMATS",
]

Error = _stn.Error
Error.__doc__ = "Bad input or a bad request, with the command line's message and place."

#: The network formats, as ``--from`` and ``--to`` spell them.
FORMATS = ("json", "dimacs", "plain", "graphml", "heatlab", "tpn")

Bound = Union[int, decimal.Decimal, fractions.Fraction, str, float, None]


class No(Exception):
    """The network has no answer of the kind asked; ``answer`` is check's answer (a dict)."""

    def __init__(self, message: str, answer: dict):
        super().__init__(message)
        self.answer = answer


class Inconsistent(No):
    """The network is inconsistent: ``answer["negative_cycle"]`` holds the conflict."""


class Uncontrollable(No):
    """The network with contingent links is not controllable as asked; the certificate is in
    ``answer``."""


class Refused(Exception):
    """An execution the plan does not allow (the state is unchanged): ``reason`` in the
    command line's words, ``answer`` dispatch's JSON line of the refusal (``violates``: the
    constraints it would break)."""

    def __init__(self, answer: dict):
        super().__init__(f"refused: {answer['refused']} at {answer['time']}: {answer['reason']}")
        self.reason = answer["reason"]
        self.answer = answer


class Constraint(NamedTuple):
    """A constraint ``lower <= t(to) - t(frm) <= upper`` (None: unbounded)."""

    frm: str
    to: str
    lower: Optional[Union[int, decimal.Decimal]]
    upper: Optional[Union[int, decimal.Decimal]]
    id: Optional[str] = None
    contingent: bool = False


def _parsed(text: str) -> Any:
    return json.loads(text, parse_float=decimal.Decimal)


def _choice(option: str, value: str, choices: tuple) -> str:
    if not isinstance(value, str):
        raise TypeError(f"{option}: expected a string, one of {', '.join(choices)}; got {value!r}")
    if value not in choices:
        raise ValueError(f"{option}: {value!r} is not one of {', '.join(choices)}")
    return value


def _threads(threads: int) -> int:
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 0:
        raise ValueError(f"threads: expected an int 0 or more (0: all cores), got {threads!r}")
    return threads


def _seed(seed: int) -> int:
    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2**64:
        raise ValueError(f"seed: expected an int in [0, 2**64), got {seed!r}")
    return seed


def _decimal_text(value: decimal.Decimal) -> str:
    text = format(value, "f")
    if "." in text:
        text = text.rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def _bound_text(value: Bound, what: str) -> Optional[str]:
    """A bound as the exact decimal text STN JSON holds; a float only when it is exactly a
    short decimal (at most 15 significant digits, as a program prints one)."""
    if value is None:
        return None
    if isinstance(value, bool):
        raise TypeError(f"{what}: expected a number, got {value!r}")
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if value != value or value in (float("inf"), float("-inf")):
            raise ValueError(f"{what}: {value!r} is not a finite number (None is unbounded)")
        written = decimal.Decimal(repr(value))
        if len(written.as_tuple().digits) > 15:
            raise ValueError(
                f"{what}: the float {value!r} is not exactly a short decimal; pass a "
                "decimal.Decimal, a fractions.Fraction or a str to say which number is meant")
        return _decimal_text(written)
    if isinstance(value, fractions.Fraction):
        denominator, twos, fives = value.denominator, 0, 0
        while denominator % 2 == 0:
            denominator, twos = denominator // 2, twos + 1
        while denominator % 5 == 0:
            denominator, fives = denominator // 5, fives + 1
        if denominator != 1:
            raise ValueError(f"{what}: {value} has no exact decimal form (ticks are decimals)")
        places = max(twos, fives)
        scaled = value * 10**places
        return _decimal_text(decimal.Decimal(scaled.numerator).scaleb(-places))
    if isinstance(value, decimal.Decimal):
        if not value.is_finite():
            raise ValueError(f"{what}: {value} is not a finite number (None is unbounded)")
        return _decimal_text(value)
    if isinstance(value, str):
        try:
            number = decimal.Decimal(value.strip())
        except decimal.InvalidOperation:
            raise ValueError(f"{what}: {value!r} is not a decimal number") from None
        return _bound_text(number, what)
    raise TypeError(
        f"{what}: expected an int, Decimal, Fraction, str or float, got {type(value).__name__}")


def _json_text(value: Any) -> str:
    """JSON with exact numbers: Decimals as their digits."""
    if isinstance(value, dict):
        return "{" + ", ".join(json.dumps(k) + ": " + _json_text(v) for k, v in value.items()) + "}"
    if isinstance(value, list):
        return "[" + ", ".join(_json_text(v) for v in value) + "]"
    if isinstance(value, decimal.Decimal):
        return _decimal_text(value)
    return json.dumps(value)


class Network:
    """A temporal network: timepoints and constraints ``lower <= t(to) - t(frm) <= upper``,
    some of them contingent links (durations nature chooses). Read one with ``stn.read`` or
    ``stn.loads``, or build one here. Only what is asked for is copied into Python objects."""

    def __init__(self) -> None:
        self._handle = None
        self._doc: Optional[dict] = {"stn": 1, "timepoints": [], "constraints": []}
        self._names: Optional[set] = set()
        self.warnings: list = []  #: what the reader warned of, located, as the CLI says it
        self.notes: list = []  #: what the reader left out or ignored

    @classmethod
    def _of(cls, handle, warnings=(), notes=()) -> "Network":
        network = cls.__new__(cls)
        network._handle, network._doc, network._names = handle, None, None
        network.warnings, network.notes = list(warnings), list(notes)
        return network

    # The two forms: the library's (a handle) and the Python one (an STN JSON document). Each
    # is made from the other when needed; a change to the document drops the handle.
    def _document(self) -> dict:
        if self._doc is None:
            doc = _parsed(self._handle.dumps("json")[0].decode())
            doc.setdefault("timepoints", [])
            doc.setdefault("constraints", [])
            self._doc, self._names = doc, set(doc["timepoints"])
        return self._doc

    def _library(self):
        if self._handle is None:
            self._handle = _stn.read_text("<python>", _json_text(self._doc), "json", False,
                                          False, False)[0]
        return self._handle

    def _changed(self) -> None:
        self._handle = None

    def add_timepoint(self, name: str) -> str:
        """Adds a timepoint (nothing when it is there already); returns its name."""
        if not isinstance(name, str) or not name:
            raise TypeError(f"a timepoint's name is a non-empty str, got {name!r}")
        doc = self._document()
        if name not in self._names:
            self._names.add(name)
            doc["timepoints"].append(name)
            self._changed()
        return name

    def add_constraint(self, frm: str, to: str, lower: Bound = None, upper: Bound = None, *,
                       id: Optional[str] = None, contingent: bool = False) -> None:
        """Adds ``lower <= t(to) - t(frm) <= upper`` (None: unbounded; new timepoints are
        added). Bounds are exact: int, Decimal, Fraction with a decimal form, str, or a float
        that is exactly a short decimal. ``contingent``: a link whose duration nature picks."""
        lower_text = _bound_text(lower, "lower")
        upper_text = _bound_text(upper, "upper")
        if id is not None and not isinstance(id, str):
            raise TypeError(f"id: expected a str, got {id!r}")
        self.add_timepoint(frm)
        self.add_timepoint(to)
        constraint: dict = {}
        if id is not None:
            constraint["id"] = id
        constraint.update({"from": frm, "to": to, "bounds": [
            None if lower_text is None else decimal.Decimal(lower_text),
            None if upper_text is None else decimal.Decimal(upper_text)]})
        if contingent:
            constraint["contingent"] = True
        self._document()["constraints"].append(constraint)
        self._changed()
        if contingent:
            self._library()  # a link the STNU model refuses is an error here, at its place

    @property
    def origin(self) -> Optional[str]:
        """The timepoint at time 0, or None."""
        return self._document().get("origin")

    @origin.setter
    def origin(self, name: Optional[str]) -> None:
        doc = self._document()
        if name is None:
            doc.pop("origin", None)
        else:
            self.add_timepoint(name)
            doc["origin"] = name
        self._changed()

    @property
    def timepoints(self) -> list:
        """The timepoints' names, in order."""
        return list(self._document()["timepoints"])

    @property
    def constraints(self) -> list:
        """The constraints, in order, as Constraint tuples (bounds int or Decimal)."""
        result = []
        for c in self._document()["constraints"]:
            lower, upper = c.get("bounds", [None, None])
            result.append(Constraint(c["from"], c["to"], lower, upper, c.get("id"),
                                     bool(c.get("contingent", False))))
        return result

    @property
    def tick_bits(self) -> int:
        """64, or 128 when the network's numbers need 128-bit ticks."""
        return self._library().tick_bits

    def __len__(self) -> int:
        if self._doc is not None:
            return len(self._doc["timepoints"])
        return self._handle.timepoint_count

    def __iter__(self) -> Iterator[str]:
        return iter(self.timepoints)

    def __repr__(self) -> str:
        handle = self._library()
        return f"<stn.Network: {handle.timepoint_count} timepoints, " \
               f"{handle.constraint_count} constraints>"

    def dumps(self, format: str = "json") -> str:
        """The network as `stn convert --to FORMAT` writes it. What the format cannot hold is
        said with a warning (as the command line's notes)."""
        text, dropped = self._library().dumps(_choice("format", format, FORMATS))
        for what in dropped:
            _warnings.warn(f"{format}: {what}", stacklevel=2)
        return text.decode()

    def write(self, path: Union[str, os.PathLike], format: str = "json") -> None:
        """Writes the network to ``path`` in ``format``; the file is replaced only when the
        whole text is written."""
        text = self.dumps(format)
        folder = os.path.dirname(os.path.abspath(path))
        handle, temporary = tempfile.mkstemp(dir=folder, prefix=".stn-")
        try:
            with os.fdopen(handle, "w") as out:
                out.write(text)
            os.replace(temporary, path)
        except BaseException:
            if os.path.exists(temporary):
                os.unlink(temporary)
            raise

    def __reduce__(self):
        return (loads, (self.dumps("json"), "json"))


def _read_format(format: Optional[str]) -> str:
    return "auto" if format is None else _choice("format", format, FORMATS)


def read(path: Union[str, os.PathLike], format: Optional[str] = None, *,
         edges_only: bool = False, keep_derived: bool = False) -> Network:
    """Reads a network from a file in any format the command line reads (detected, or
    ``format`` as ``--from``). ``edges_only`` and ``keep_derived`` as the options of that
    name. The reader's warnings are issued as Python warnings and kept in ``.warnings``."""
    handle, warned, notes = _stn.read_file(os.fspath(path), _read_format(format),
                                          bool(edges_only), bool(keep_derived))
    for warning in warned:
        _warnings.warn(warning, stacklevel=2)
    return Network._of(handle, warned, notes)


def loads(text: Union[str, bytes], format: Optional[str] = None, *, name: str = "<string>",
          edges_only: bool = False, keep_derived: bool = False) -> Network:
    """Reads a network from text, as ``read`` does from a file (``name`` in messages)."""
    if isinstance(text, str):
        text = text.encode()
    if not isinstance(text, (bytes, bytearray)):
        raise TypeError(f"loads: expected str or bytes, got {type(text).__name__}")
    handle, warned, notes = _stn.read_text(name, bytes(text), _read_format(format),
                                          bool(edges_only), bool(keep_derived), True)
    for warning in warned:
        _warnings.warn(warning, stacklevel=2)
    return Network._of(handle, warned, notes)


def _network(net: Network) -> Any:
    if not isinstance(net, Network):
        raise TypeError(f"expected a stn.Network, got {type(net).__name__}")
    return net._library()


def _refused(status: int, text: str) -> Any:
    """The answer, or the "no" raised with check's answer."""
    answer = _parsed(text)
    if status == 0:
        return answer
    if answer.get("consistent") is False:
        raise Inconsistent("inconsistent: the constraints conflict (answer['negative_cycle'])",
                           answer)
    raise Uncontrollable("not controllable as asked (the certificate is in .answer)", answer)


def check(net: Network, controllability: str = "dynamic", algorithm: str = "rul",
          witness: bool = False) -> dict:
    """``stn check --format json``: consistency, or with contingent links dynamic (or strong)
    controllability. ``controllability``: dynamic, strong or none (the links as plain
    constraints); ``algorithm``: rul or morris2014; ``witness``: a schedule when there is one.
    A "no" is an answer: ``check(net)["consistent"] is False``, the conflict inside."""
    status, text = _network(net).check(
        _choice("controllability", controllability, ("dynamic", "strong", "none")),
        _choice("algorithm", algorithm, ("rul", "morris2014")), bool(witness))
    return _parsed(text)


def apsp(net: Network, algorithm: str = "auto", threads: int = 0, as_array: bool = False) -> Any:
    """``stn apsp --format json``: the minimal network, the tightest bound between every two
    timepoints, as STN JSON (a dict). ``as_array``: instead, ``(names, upper, scale)`` with
    ``upper`` a numpy int64 matrix (``upper[i, j]``: t(j) - t(i) <= upper[i, j] / scale;
    ``numpy.iinfo(numpy.int64).max`` where unbounded; a matrix of Python ints, dtype object,
    when the network needs 128-bit ticks). Raises Inconsistent on a conflict."""
    status, text = _network(net).apsp(
        _choice("algorithm", algorithm, ("auto", "johnson", "floyd-warshall")), _threads(threads))
    answer = _refused(status, text)
    return _as_array(answer, net.tick_bits) if as_array else answer


def _as_array(answer: dict, tick_bits: int):
    import numpy

    names = answer.get("timepoints") or []
    index = {name: i for i, name in enumerate(names)}
    places = max((abs(decimal.Decimal(b).as_tuple().exponent)
                  for c in answer["constraints"] for b in c["bounds"]
                  if isinstance(b, decimal.Decimal)), default=0)
    scale = 10**places
    unbounded = numpy.iinfo(numpy.int64).max
    upper = numpy.full((len(names), len(names)), unbounded,
                       dtype=numpy.int64 if tick_bits == 64 else object)
    numpy.fill_diagonal(upper, 0)
    for c in answer["constraints"]:
        i, j = index[c["from"]], index[c["to"]]
        lower, high = c["bounds"]
        if high is not None:
            upper[i, j] = int(decimal.Decimal(high) * scale)
        if lower is not None:
            upper[j, i] = int(-decimal.Decimal(lower) * scale)
    return names, upper, scale


def minimize(net: Network, algorithm: str = "fast", threads: int = 0) -> Network:
    """``stn minimize``: the minimal dispatchable network (with contingent links, the
    dispatchable form an executive runs), as a Network. Raises Inconsistent or
    Uncontrollable when there is none."""
    status, text, form = _network(net).minimize(
        _choice("algorithm", algorithm, ("fast", "filter")), _threads(threads))
    if status != 0:
        _refused(status, text)
    return Network._of(form)


def explain(net: Network, a: Optional[str] = None, b: Optional[str] = None, *,
            all: bool = False, limit: int = 10) -> dict:
    """``stn explain --format json [A [B]]``: with ``a`` and ``b``, the tightest bounds on
    t(b) - t(a), each with the chain of input constraints behind it; with ``a`` alone, its
    window and why; with neither, on an inconsistent network the conflict and the least
    repair of each of its bounds (``all``: every minimal conflict, up to ``limit``), on an
    STNU its certificate. An answer, never raised: ``consistent`` or ``controllable`` says."""
    for name, value in (("a", a), ("b", b)):
        if value is not None and (not isinstance(value, str) or not value):
            raise TypeError(f"{name}: expected a timepoint's name, got {value!r}")
    if b is not None and a is None:
        raise ValueError("b without a: name a first")
    if isinstance(limit, bool) or not isinstance(limit, int) or limit < 1:
        raise ValueError(f"limit: expected an int 1 or more, got {limit!r}")
    status, text = _network(net).explain(a or "", b or "", bool(all), limit)
    return _parsed(text)


_PICKS = ("earliest", "latest", "middle", "random")


def schedule(net: Network, policy: str = "earliest", pick: str = "earliest", seed: int = 1,
             threads: int = 0) -> dict:
    """``stn schedule --format json``: a time for every timepoint and each one's window.
    ``policy``: earliest, latest or greedy (an executive's run, times chosen by ``pick`` with
    ``seed``). With contingent links, the one schedule of strong controllability. Raises
    Inconsistent or Uncontrollable when there is none."""
    policy = _choice("policy", policy, ("earliest", "latest", "greedy"))
    if policy != "greedy" and (pick != "earliest" or seed != 1):
        raise ValueError("pick and seed apply to policy='greedy' only")
    status, text = _network(net).schedule(policy, _choice("pick", pick, _PICKS), _seed(seed),
                                          _threads(threads))
    return _refused(status, text)


def simulate(net: Network, pick: str = "earliest", nature: str = "random", seed: int = 1,
             threads: int = 0, decimals: int = 3) -> dict:
    """``stn dispatch --simulate --format json``: the executive runs the plan on a simulated
    clock (an STNU's dispatchable form, nature choosing each duration by ``nature``).
    Returns ``{"trace": [...], "schedule": {name: time}}``: the trace's JSON lines and the
    time every timepoint ran at; ``decimals``: the places of the times picked, as dispatch's
    ``--decimals``. Raises Inconsistent or Uncontrollable when it cannot run."""
    if isinstance(decimals, bool) or not isinstance(decimals, int):
        raise TypeError(f"decimals: expected an int, got {decimals!r}")
    status, text, trace = _network(net).simulate(
        _choice("pick", pick, _PICKS), _choice("nature", nature, _PICKS), _seed(seed),
        _threads(threads), decimals)
    if status != 0 and not trace:
        _refused(status, text)
    return {"trace": [_parsed(line) for line in trace], "schedule": _parsed(text)}


class Dispatcher:
    """The online executive of ``stn dispatch --observe``, one call per event: the Muscettola,
    Morris & Tsamardinos dispatcher on the network's minimal dispatchable form (an STNU's
    dispatchable form, nature's ends observed). Each execution answers as dispatch's JSON
    trace line (the windows it narrowed, the events it enabled), or raises Refused. Raises
    Inconsistent or Uncontrollable when the network cannot be run."""

    def __init__(self, net: Network, *, pick: str = "earliest", seed: int = 1,
                 threads: int = 0, decimals: int = 3):
        if isinstance(decimals, bool) or not isinstance(decimals, int):
            raise TypeError(f"decimals: expected an int, got {decimals!r}")
        status, text, executive = _network(net).execution(
            _choice("pick", pick, _PICKS), _seed(seed), _threads(threads), decimals)
        if status != 0:
            _refused(status, text)
        self._executive = executive

    def enabled(self) -> list:
        """The enabled events (one member of each rigid unit), by name."""
        return self._executive.enabled()

    def window(self, tp: str) -> list:
        """The event's window from now on, ``[earliest, latest]`` (None: unbounded)."""
        return _parsed(self._executive.window(tp))

    def next(self) -> Optional[dict]:
        """The step the executive would take next, ``{"event", "time", "window"}``, its time
        chosen by ``pick``; None when every event has run or nothing can run yet."""
        return _parsed(self._executive.next())

    def _run(self, tp: str, time: Bound, observed: bool) -> dict:
        status, line = self._executive.execute(tp, _bound_text(time, "time"), observed)
        answer = _parsed(line)
        if status != 0:
            raise Refused(answer)
        return answer

    def execute(self, tp: str, time: Bound) -> dict:
        """Runs the executive's event ``tp`` at ``time``: what changed, as dispatch's line."""
        return self._run(tp, time, False)

    def observe(self, tp: str, time: Bound) -> dict:
        """Takes ``tp`` as reported at ``time`` (nature's contingent ends, or any event run by
        others), as ``dispatch --observe`` reads a line."""
        return self._run(tp, time, True)

    @property
    def done(self) -> bool:
        """Every event has run."""
        return self._executive.done

    @property
    def schedule(self) -> dict:
        """The time of every event so far (None: not yet run)."""
        return _parsed(self._executive.schedule())


class Session:
    """An incremental network, as ``stn session`` keeps one: constraints added, tightened and
    removed one at a time, ``push``/``pop`` to undo, and questions answered in time
    proportional to what they touch (a feasible schedule is kept through every change). Each
    method sends one request of the session protocol and returns its answer (a dict, as the
    command prints it); ``request`` sends any request as a dict or a JSON line and returns the
    answer as it is, ``{"ok": false, ...}`` included. The other methods raise ``stn.Error``
    for a bad request (nothing changed). A constraint that would make the network
    inconsistent is not added: its answer says ``"consistent": False`` with the conflict.
    Raises Inconsistent when the network it starts from is."""

    def __init__(self, net: Optional[Network] = None, *, origin: Optional[str] = None):
        start = Network() if net is None else net
        if not isinstance(start, Network):
            raise TypeError(f"expected a stn.Network or None, got {type(start).__name__}")
        if origin is not None:
            start = loads(start.dumps("json"))
            start.origin = origin
        status, text, session = _network(start).session()
        if status != 0:
            _refused(status, text)
        self._session = session

    @property
    def tick_bits(self) -> int:
        """64, or 128 once a number has needed 128-bit ticks."""
        return self._session.tick_bits

    def request(self, request: Union[dict, str]) -> dict:
        """Sends one request (a dict, or its JSON text) and returns the answer."""
        text = request if isinstance(request, str) else _json_text(request)
        return _parsed(self._session.answer(text))

    def _ask(self, request: dict) -> dict:
        answer = self.request(request)
        if not answer["ok"]:
            raise Error(answer["error"])
        del answer["ok"]
        return answer

    @staticmethod
    def _bounds(lower: Bound, upper: Bound) -> list:
        return [None if text is None else decimal.Decimal(text)
                for text in (_bound_text(lower, "lower"), _bound_text(upper, "upper"))]

    def add(self, frm: str, to: str, lower: Bound = None, upper: Bound = None, *,
            id: Optional[str] = None, contingent: bool = False,
            label: Optional[str] = None) -> dict:
        """Adds ``lower <= t(to) - t(frm) <= upper`` unless it conflicts: ``{"consistent":
        True}``, or ``{"consistent": False, "sum", "conflict": [arcs]}`` (not added)."""
        request: dict = {"op": "add", "from": frm, "to": to, "bounds": self._bounds(lower, upper)}
        if id is not None:
            request["id"] = id
        if contingent:
            request["contingent"] = True
        if label is not None:
            request["label"] = label
        return self._ask(request)

    def remove(self, id: str) -> None:
        """Removes the constraint with this id."""
        self._ask({"op": "remove", "id": id})

    def tighten(self, id: str, lower: Bound = None, upper: Bound = None) -> dict:
        """Gives the constraint new bounds (tighter or looser), unless they conflict."""
        return self._ask({"op": "tighten", "id": id, "bounds": self._bounds(lower, upper)})

    def push(self) -> int:
        """A point to return to; returns the depth."""
        return self._ask({"op": "push"})["depth"]

    def pop(self) -> int:
        """Undoes every change since the last push; returns the depth."""
        return self._ask({"op": "pop"})["depth"]

    def bound(self, frm: str, to: str) -> list:
        """The tightest bounds ``[lower, upper]`` on ``t(to) - t(frm)`` (None: unbounded)."""
        return self._ask({"op": "bound", "from": frm, "to": to})["bounds"]

    def window(self, tp: str) -> list:
        """The timepoint's window ``[earliest, latest]`` from the origin (as stn schedule)."""
        return self._ask({"op": "window", "timepoint": tp})["window"]

    def schedule(self) -> dict:
        """A time for every timepoint that meets every constraint."""
        return self._ask({"op": "schedule"})["schedule"]

    def explain(self, frm: Optional[str] = None, to: Optional[str] = None) -> dict:
        """As stn.explain on the network now."""
        request: dict = {"op": "explain"}
        if frm is not None:
            request["from"] = frm
        if to is not None:
            request["to"] = to
        return self._ask(request)["explain"]

    def check(self) -> dict:
        """As stn.check on the network now (dynamic controllability with contingent links)."""
        return self._ask({"op": "check"})["check"]

    def network(self) -> Network:
        """The network now, as a Network of its own."""
        return loads(_json_text(self._ask({"op": "dump"})["network"]))

    def stats(self) -> dict:
        """Sizes (timepoints, constraints, arcs, depth) and counters of the engine."""
        return self._ask({"op": "stats"})


_FAMILIES = ("random", "chains", "jobshop", "grid", "scalefree", "chordal", "workers")


def generate(family: str, n: Optional[int] = None, m: Optional[int] = None, *,
             width: Optional[int] = None, length: Optional[int] = None, inconsistent: int = 0,
             seed: int = 1, keep_order: bool = False, dc: Optional[bool] = None) -> Network:
    """``stn gen``: a reproducible network of a family. ``n`` timepoints and ``m``
    constraints (random, scalefree; n for chordal and workers), ``width`` and ``length``
    (chains, jobshop, grid; width for chordal), ``inconsistent`` planted negative cycles,
    ``dc`` (workers): the tightest controllable (True) or loosest uncontrollable (False)."""
    family = _choice("family", family, _FAMILIES)
    sized = family in ("random", "scalefree")
    reads = {"n": sized or family in ("chordal", "workers"), "m": sized,
             "width": not sized and family != "workers",
             "length": not sized and family not in ("chordal", "workers")}
    for option, value in (("n", n), ("m", m), ("width", width), ("length", length)):
        if value is not None and not reads[option]:
            raise ValueError(f"{option} does not apply to the {family} family")
        if value is not None and (isinstance(value, bool) or not isinstance(value, int)
                                  or value < 0):
            raise ValueError(f"{option}: expected an int 0 or more, got {value!r}")
    if dc is not None and family != "workers":
        raise ValueError("dc is for the workers family (an STNU)")
    handle = _stn.generate(family, 1000 if n is None else n, 5000 if m is None else m,
                           width or 0, length or 0, inconsistent, bool(keep_order),
                           -1 if dc is None else int(bool(dc)), _seed(seed))
    return Network._of(handle)
