"""Long calls stop on a signal (Ctrl-C is SIGINT; SIGALRM with a handler raising
KeyboardInterrupt stands in for it here) and leave the interpreter usable."""

import pathlib
import signal
import sys
import time

import pytest

import catcheck
from catcheck import Category

ROOT = pathlib.Path(__file__).resolve().parents[2]
ROOT_SEARCH = str(ROOT / "theories" / "search.json")


def discrete(k):
    """The discrete category on k objects: k^k functors to itself."""
    return Category.from_table([[i if i == j else k for j in range(k)] for i in range(k)])


class Alarm:
    """SIGALRM raising KeyboardInterrupt, armed once a named function of the extension has
    started (a profile hook sees its call), so that the signal always finds it running, at any
    load: no call below can end within the delay, whatever the machine's speed (each test gives
    its input's uninterrupted time). The handler notes whether that function was still running
    when the signal's exception was raised: a function that does not stop on a signal would end
    first, and the exception would come after its return (which fails the test, without
    measuring any time)."""

    def __init__(self):
        self.inside = []  # one entry per signal: was the function running when it was raised?
        self.running = False
        self.code = None

    def handler(self, signum, frame):
        # Raised inside the function (its own check for signals), the innermost Python frame is
        # its caller's; raised on the function's return, it is the profile hook's (the hook is
        # Python code, run before `running` is cleared) or a later one's.
        self.inside.append(self.running and frame is not None and frame.f_code is not self.code)
        raise KeyboardInterrupt

    def profile(self, name, seconds):
        def hook(frame, event, arg):
            if getattr(arg, "__name__", None) != name:
                return
            if event == "c_call":
                self.running = True
                signal.setitimer(signal.ITIMER_REAL, seconds)
            elif event in ("c_return", "c_exception"):
                self.running = False
                signal.setitimer(signal.ITIMER_REAL, 0)

        self.code = hook.__code__
        return hook


@pytest.fixture
def alarm():
    a = Alarm()
    old = signal.signal(signal.SIGALRM, a.handler)
    yield a
    sys.setprofile(None)
    signal.setitimer(signal.ITIMER_REAL, 0)
    signal.signal(signal.SIGALRM, old)


def stopped_within(call, alarm, name, seconds=0.3):
    """Runs `call`, which calls the extension's function `name` once; the alarm goes off
    `seconds` after that function starts and must stop it while it runs."""
    alarm.inside.clear()
    sys.setprofile(alarm.profile(name, seconds))
    try:
        with pytest.raises(KeyboardInterrupt):
            call()
    finally:
        sys.setprofile(None)
        signal.setitimer(signal.ITIMER_REAL, 0)
    assert alarm.inside == [True], f"{name}: the signal came after it returned"


def test_counting_functors_is_interrupted(alarm):
    d = discrete(12)  # 12^12 ≈ 8.9e12 functors: hours of search
    stopped_within(lambda: catcheck.count_functors(d, d), alarm, "count_functors")
    # The interpreter and the package still work.
    assert catcheck.count_functors(discrete(3), discrete(3)) == 27


def test_isomorphism_search_is_interrupted_or_fast(alarm):
    # Not every search is long: a decided answer before the alarm is fine too (its return
    # disarms the alarm).
    a = discrete(12)
    sys.setprofile(alarm.profile("is_isomorphic", 0.3))
    try:
        assert catcheck.is_isomorphic(a, a) is True
    except KeyboardInterrupt:
        assert alarm.inside == [True]
    finally:
        sys.setprofile(None)
        signal.setitimer(signal.ITIMER_REAL, 0)


def test_simulate_is_interrupted(alarm):
    stopped_within(lambda: catcheck.simulate(runs=100000, cycles=3000, threads=2), alarm,
                   "simulate_lists")
    assert catcheck.simulate(runs=1, cycles=3)["runs"] == 1


# Each call below runs for several seconds uninterrupted on its input (measured on the shared
# 2-core machine under a load average of 3 to 5, and given in each test); the alarm at 0.3 s
# must stop it well before that, and the package must work afterwards.


def z2_table(k):
    """The composition table of the group (Z/2)^k (xor), rows sharing Python's int objects."""
    n = 1 << k
    ints = list(range(n))
    return [[ints[i ^ j] for j in range(n)] for i in range(n)]


def discrete_file(path, k):
    """A theory file with the explicit discrete category `D` of k objects."""
    with open(path, "w") as f:
        f.write('{"catcheck":1,"entries":[{"kind":"category","name":"D","objects":[')
        f.write(",".join(f'"o{i}"' for i in range(k)))
        f.write('],"arrows":[]}]}')
    return path


@pytest.fixture(scope="module")
def z2_10():
    return Category.from_table(z2_table(10))


@pytest.fixture(scope="module")
def discrete_3m(tmp_path_factory):
    # 3,000,000 objects, 32 MB.
    return discrete_file(tmp_path_factory.mktemp("interrupt") / "discrete.json", 3_000_000)


def test_canon_is_interrupted_in_both_forms(alarm, z2_10):
    # canon of Z2^10 took 45 s (a group: every row a permutation); lexmin longer.
    stopped_within(lambda: catcheck.canon(z2_10), alarm, "canon")
    stopped_within(lambda: catcheck.canon(z2_10, lexmin=True), alarm, "canon")
    small = Category.from_table(z2_table(2))
    assert catcheck.canon(small).n_arrows == 4
    assert catcheck.canon(small, lexmin=True).to_line() == (
        "[[0, 1, 2, 3], [1, 0, 3, 2], [2, 3, 0, 1], [3, 2, 1, 0]]")


def test_from_table_of_a_big_table_is_interrupted(alarm):
    # Z2^12: 16,777,216 entries; from_table took 10.6 s (conversion of the lists, reading,
    # the kernel's axiom check). Stopped in the conversion and, later, in the worker.
    rows = z2_table(12)
    for seconds in (0.3, 2.0):
        stopped_within(lambda: Category.from_table(rows), alarm, "from_table", seconds=seconds)
    assert Category.from_table(z2_table(3)).n_arrows == 8


def test_from_file_of_a_big_file_is_interrupted(alarm, discrete_3m):
    # Early (reading) and late (building the category) in the call: the late alarm is set from
    # how long a whole call takes on this machine now (1.2 s idle on 2 cores; it was 5.5 to 6.9 s
    # before the reader's walker stopped building a path per value), so it lands inside the call
    # on a fast machine as on a loaded one.
    start = time.monotonic()
    Category.from_file(discrete_3m)
    whole = time.monotonic() - start
    stopped_within(lambda: Category.from_file(discrete_3m), alarm, "from_file",
                   seconds=min(0.3, whole / 4))
    stopped_within(lambda: Category.from_file(discrete_3m), alarm, "from_file",
                   seconds=whole / 2)
    assert Category.from_file(ROOT_SEARCH, "Z6").n_arrows == 6


def test_skeleton_of_a_big_category_is_interrupted(alarm, discrete_3m):
    c = Category.from_file(discrete_3m)
    # Its skeleton (every phase linear in 3,000,000 objects) took 17.6 s.
    stopped_within(lambda: catcheck.skeleton(c), alarm, "skeleton")
    assert catcheck.skeleton(Category.from_file(ROOT_SEARCH, "Z6")).n_arrows == 6


def test_the_largest_exact_count_is_interrupted(alarm):
    # B + M - 1 = 2^27 - 1, the largest exact count: 15.4 s (it took over 10 minutes, holding
    # the GIL, before the counts went to Python through their limbs instead of decimal).
    stopped_within(lambda: catcheck.count(2**26, 0), alarm, "count")
    assert catcheck.count(1024, 7)["transitions"] == 48048


def test_robot_of_a_big_scene_is_interrupted(alarm):
    # A cycle of 300,000 states with a robot part of its own: robot took 22 s (the reading,
    # the categories of mobility, Definitions 9-14).
    k = 300_000
    states = [f"s{i}" for i in range(k)]
    steps = [(i, i + 1) for i in range(k - 1)] + [(k - 1, 0)]
    arm = catcheck.TransitionSystem(states, steps, 0, name="arm")
    scene = catcheck.Composite(states, steps, 0, parts={"robot": (states, arm),
                                                       "target": ["t"] * k}, name="scene")
    stopped_within(lambda: catcheck.robot(scene), alarm, "robot_json")
    assert catcheck.robot(ROOT / "theories" / "jamming_gripper.json")["holds"] is True
