"""count and simulate against the command-line program."""

import csv
import io
import sys
import threading
import time

import numpy as np
import pytest

import catcheck


@pytest.mark.parametrize("n, scale, blocks", [(1024, 5, None), (1024, 0, None), (64, 3, 5),
                                               (1048576, 4, None)])
def test_count_is_the_cli_count(cli, n, scale, blocks):
    args = ["count", "--n", n, "--scale", scale] + (["--blocks", blocks] if blocks else [])
    want = cli.json(*args, ok=(0,))
    got = catcheck.count(n, scale, blocks)
    assert type(got["states"]) is int and type(got["transitions"]) is int
    # The exact values, also beyond Python's 4300-digit limit of int(str) (39,454 digits here):
    # the package does not convert through str, so only this comparison needs the limit lifted.
    limit = getattr(sys, "get_int_max_str_digits", lambda: 0)()
    if limit:
        sys.set_int_max_str_digits(0)
    try:
        assert str(got["states"]) == want["states"]
        assert str(got["transitions"]) == want["transitions"]
    finally:
        if limit:
            sys.set_int_max_str_digits(limit)
    for k in ["n", "scale", "areas", "blocks", "method", "exact", "log10_states",
              "log10_transitions"]:
        assert got[k] == want[k], k


@pytest.mark.parametrize("n, scale, blocks", [(3, 1, None), (1024, 11, None), (0, 0, None),
                                               (2 ** 41, 1, None), (1024, 2, 2 ** 41),
                                               (2 ** 30, 3, None)])
def test_count_errors_are_the_cli_messages(cli, n, scale, blocks):
    extra = ["--blocks", blocks] if blocks else []
    msg = cli.error("count", "--n", n, "--scale", scale, *extra)
    with pytest.raises(catcheck.CatcheckError) as e:
        catcheck.count(n, scale, blocks)
    assert str(e.value) == msg

def test_count_refuses_wrong_types():
    with pytest.raises(OverflowError):
        catcheck.count(-1, 2)
    with pytest.raises(TypeError):
        catcheck.count("1024", 2)


def cli_csv(cli, *args):
    text = cli.run("gripper", "simulate", *map(str, args), ok=(0,)).stdout
    rows = list(csv.reader(io.StringIO(text)))
    assert rows[0] == ["cycle", "ra_mean", "ra_sem", "particles_mean"]
    return rows[1:]


@pytest.mark.parametrize("target, smin, smax, runs, cycles, seed", [
    ("A", 2, 7, 5, 60, 1), ("B", 3, 6, 3, 40, 7), ("a", 2, 7, 1, 30, 2)])
def test_simulate_is_the_cli_csv(cli, target, smin, smax, runs, cycles, seed):
    rows = cli_csv(cli, "--target", target.lower(), "--smin", smin, "--smax", smax, "--runs",
                   runs, "--cycles", cycles, "--seed", seed)
    s = catcheck.simulate(target=target, smin=smin, smax=smax, runs=runs, cycles=cycles,
                          seed=seed, threads=2)
    for k in ["cycle", "ra_mean", "ra_sem", "particles_mean"]:
        assert isinstance(s[k], np.ndarray) and s[k].shape == (cycles + 1,)
    assert s["cycle"].dtype == np.int64 and s["ra_mean"].dtype == np.float64
    # The arrays printed as the CSV prints them are the CSV, line for line.
    ours = [[str(t), f"{a:.8f}", f"{b:.8f}", f"{p:.4f}"] for t, a, b, p in
            zip(s["cycle"], s["ra_mean"], s["ra_sem"], s["particles_mean"])]
    assert ours == rows
    # And they do not depend on the thread count.
    one = catcheck.simulate(target=target, smin=smin, smax=smax, runs=runs, cycles=cycles,
                            seed=seed, threads=1)
    assert np.array_equal(one["ra_mean"], s["ra_mean"])


@pytest.mark.parametrize("kw, text", [
    ({"target": "C"}, 'target "C"'), ({"runs": 0}, "--runs 0"), ({"n": 1000}, "--n 1000"),
    ({"threads": 5000}, "--threads 5000"), ({"smin": 9}, "--smin 9 is greater than --smax 7"),
    ({"smax": 12}, "--smax 12 is beyond")])
def test_simulate_refuses_bad_arguments(kw, text):
    args = {"cycles": 5, "runs": 1, **kw}
    with pytest.raises(catcheck.CatcheckError, match=text):
        catcheck.simulate(**args)
    with pytest.raises(TypeError):
        catcheck.simulate(runs="many")
    with pytest.raises(OverflowError):
        catcheck.simulate(runs=-1)


def test_simulate_releases_the_gil():
    # While a simulation of about a second runs in another thread, Python code keeps running.
    done = []
    t = threading.Thread(target=lambda: done.append(
        catcheck.simulate(runs=40, cycles=3000, threads=1)))
    t.start()
    ticks = 0
    while t.is_alive():
        ticks += 1
        time.sleep(0.001)
    t.join()
    assert done and done[0]["runs"] == 40
    assert ticks > 50, ticks
