"""catcheck: exact verification of finite categories, applied to soft robotics.

The Python package of the Rust library ``catcheck`` (built with pyo3 and maturin). Categories
are always checked: ``Category.from_table`` and ``Category.from_file`` refuse a table that breaks
the axioms with ``InvalidCategory``, whose ``violations`` list the counterexamples as
``catcheck check`` prints them. Every error is a ``CatcheckError`` (a ``ValueError``) with the
message the command-line program prints for the same input, or a ``TypeError`` for an argument
of the wrong type.

Long calls release the GIL and can be interrupted with Ctrl-C (``KeyboardInterrupt``): the
functor searches, ``is_isomorphic``, ``equivalence``, ``Category.from_file`` and
``Category.from_table`` (reading and the axiom check), ``skeleton`` (of an explicit category),
``canon``, ``count``, ``robot`` and ``simulate``.
"""

import json as _json

from . import _catcheck
from ._catcheck import (
    CatcheckError,
    Category,
    InvalidCategory,
    canon,
    count,
    count_functors,
    equivalence,
    find_functor,
    is_isomorphic,
    skeleton,
)

__version__ = _catcheck.__version__

__all__ = [
    "CatcheckError",
    "Category",
    "Composite",
    "InvalidCategory",
    "TransitionSystem",
    "canon",
    "count",
    "count_functors",
    "equivalence",
    "find_functor",
    "is_isomorphic",
    "robot",
    "simulate",
    "skeleton",
]


def simulate(target="A", smin=2, smax=7, runs=1000, cycles=3000, seed=1, threads=0,
             n=1024, waves=8, unit=0.015625):
    """Run the gripper simulation of Section 3 (``catcheck gripper simulate``).

    Returns a dict of NumPy arrays, one entry per cycle ``0..=cycles``: ``cycle`` (int64),
    ``ra_mean``, ``ra_sem`` and ``particles_mean`` (float64), the columns of the CLI's CSV for
    the same arguments (the CSV prints them with 8, 8 and 4 decimals), and ``runs`` and
    ``threads`` (ints). ``target`` is ``"A"`` or ``"B"`` (TARGET A or B, either case). The
    result does not depend on ``threads`` (0: all cores). Ctrl-C stops it between runs.
    """
    import numpy as np

    d = _catcheck.simulate_lists(str(target), smin, smax, runs, cycles, seed, threads, n,
                                 waves, unit)
    return {
        "cycle": np.asarray(d["cycle"], dtype=np.int64),
        "ra_mean": np.asarray(d["ra_mean"], dtype=np.float64),
        "ra_sem": np.asarray(d["ra_sem"], dtype=np.float64),
        "particles_mean": np.asarray(d["particles_mean"], dtype=np.float64),
        "runs": d["runs"],
        "threads": d["threads"],
    }


def _labels(values, what):
    out = list(values)
    for i, s in enumerate(out):
        if not isinstance(s, str):
            raise TypeError(f"{what}[{i}]: expected a state name (str), found {s!r}")
    return out


def _state_ref(s, what):
    if isinstance(s, bool) or not isinstance(s, (str, int)):
        raise TypeError(f"{what}: expected a state name or index, found {s!r}")
    return s


class TransitionSystem:
    """A transition system: named states, one-step transitions and an initial state.

    ``states`` is a list of state names, ``steps`` a list of pairs ``(from, to)`` of state names
    or indices into ``states``, ``initial`` a state name or index. Its category of mobility is
    the reachability preorder from ``initial`` (the theory file's ``transition_system`` kind,
    docs/theory-format.md). The reader checks it when it is used (``robot``).
    """

    kind = "transition_system"

    def __init__(self, states, steps, initial, name="system", description=None):
        self.name = str(name)
        self.states = _labels(states, "states")
        self.steps = []
        for i, st in enumerate(steps):
            try:
                a, b = st
            except (TypeError, ValueError):
                raise TypeError(f"steps[{i}]: expected a pair (from, to), found {st!r}") from None
            self.steps.append([_state_ref(a, f"steps[{i}][0]"), _state_ref(b, f"steps[{i}][1]")])
        self.initial = _state_ref(initial, "initial")
        self.description = description

    def entry(self):
        """This system as an entry of a theory file (a dict)."""
        e = {"kind": self.kind, "name": self.name, "states": self.states,
             "steps": self.steps, "initial": self.initial}
        if self.description is not None:
            e["description"] = str(self.description)
        return e

    def entries(self):
        """The entries of a theory file holding this system (and the systems it refers to)."""
        return [self.entry()]

    def to_theory(self):
        """A theory file (a dict; ``json.dump`` it to get a file ``catcheck`` reads)."""
        return {"catcheck": 1, "entries": self.entries()}

    def to_json(self):
        """The theory file as JSON text."""
        return _json.dumps(self.to_theory())

    def __repr__(self):
        return (f"<catcheck.{type(self).__name__} {self.name!r}: {len(self.states)} states, "
                f"{len(self.steps)} steps>")


class Composite(TransitionSystem):
    """A composite system (the theory file's ``composite`` kind): a transition system whose
    states project onto its parts.

    ``parts`` maps a part name (``"robot"``, ``"target"``, ...) to its projection: the list of
    the part's state names, one per composite state, in the order of ``states``. A part with
    dynamics of its own is given as ``(projection, TransitionSystem)``; the projection onto it is
    then checked to be a functor. ``catcheck.robot`` needs a ``"robot"`` part.
    """

    kind = "composite"

    def __init__(self, states, steps, initial, parts, name="composite", description=None):
        super().__init__(states, steps, initial, name=name, description=description)
        if not isinstance(parts, dict):
            raise TypeError(f"parts: expected a dict of part name to projection, found {parts!r}")
        self.parts = {}
        for part, spec in parts.items():
            system = None
            if isinstance(spec, tuple) and len(spec) == 2 and isinstance(spec[1], TransitionSystem):
                spec, system = spec
            self.parts[str(part)] = (_labels(spec, f"parts[{part!r}]"), system)

    def entry(self):
        e = super().entry()
        parts = {}
        for part, (proj, system) in self.parts.items():
            p = {"projection": proj}
            if system is not None:
                p["system"] = system.name
            parts[part] = p
        e["parts"] = parts
        return e

    def entries(self):
        out = []
        for _, system in self.parts.values():
            if system is not None and all(x["name"] != system.name for x in out):
                out.append(system.entry())
        out.append(self.entry())
        return out


def robot(system, name=None):
    """Definitions 9-14 for a robot scene, as ``catcheck robot FILE --json`` reports them.

    ``system`` is a ``Composite`` (with a ``"robot"`` part and optionally a ``"target"`` part),
    or the path of a theory file (``name``: its composite entry). Returns the same document as
    the command: ``scene``, ``summary``, ``definitions`` (one dict per definition, with
    ``def``, ``name``, ``holds`` and ``detail``), ``verdict_def``, ``holds``, ``command`` and
    ``catcheck_version``. Ctrl-C stops its searches.
    """
    if isinstance(system, TransitionSystem):
        return _catcheck.robot_json(system.to_json(), system.name, name or system.name)
    import os

    return _catcheck.robot_file(os.fspath(system), name)
