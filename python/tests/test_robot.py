"""Robot scenes built in Python against `catcheck robot FILE --json`."""

import json

import pytest

import catcheck
from catcheck import Composite, TransitionSystem

SCENES = ["theories/rigid_gripper.json", "theories/jamming_gripper.json",
          "theories/too_soft_gripper.json", "theories/clumsy_gripper.json",
          "theories/gripper_s7_composite.json", "theories/gripper_s7.json"]

# Added to every --json document of the CLI; an older CLI lacks them.
NEW_KEYS = {"command", "catcheck_version"}


def same_keys(ours, cli):
    extra = set(ours) - set(cli)
    assert extra <= NEW_KEYS, extra
    assert set(cli) <= set(ours)


def from_theory(path):
    """The composite of a theory file, rebuilt from Python objects."""
    entries = json.load(open(path))["entries"]
    systems = {e["name"]: TransitionSystem(e["states"], e["steps"], e["initial"], name=e["name"])
               for e in entries if e["kind"] == "transition_system"}
    (c,) = [e for e in entries if e["kind"] == "composite"]
    parts = {}
    for part, p in c["parts"].items():
        parts[part] = (p["projection"], systems[p["system"]]) if "system" in p else p["projection"]
    return Composite(c["states"], c["steps"], c["initial"], parts, name=c["name"])


@pytest.mark.parametrize("path", SCENES)
def test_robot_of_a_file_is_the_cli_document(cli, root, monkeypatch, path):
    monkeypatch.chdir(root)
    want = cli.json("robot", path, ok=(0, 1, 3))
    got = catcheck.robot(path)
    same_keys(got, want)
    assert got["command"] == "robot" and got["catcheck_version"] == catcheck.__version__
    for k in want:
        assert got[k] == want[k], k


@pytest.mark.parametrize("path", SCENES[:5])
def test_a_composite_built_in_python_is_checked_as_its_file(cli, root, tmp_path, path):
    system = from_theory(root / path)
    got = catcheck.robot(system)
    want = cli.json("robot", path, ok=(0, 1, 3))
    same_keys(got, want)
    assert [d["holds"] for d in got["definitions"]] == [d["holds"] for d in want["definitions"]]
    assert got["definitions"] == want["definitions"]
    assert (got["holds"], got["verdict_def"]) == (want["holds"], want["verdict_def"])
    # Its theory file, written out, is read by the CLI to the same document.
    f = tmp_path / "scene.json"
    f.write_text(system.to_json())
    again = cli.json("robot", f, ok=(0, 1, 3))
    assert again["definitions"] == got["definitions"]


def test_a_small_scene_from_scratch(cli, tmp_path):
    # A gripper that closes on a box and lifts it: a hard robot (Def. 10), hence soft.
    arm = TransitionSystem(["open", "closed", "up"], [("open", "closed"), ("closed", "up"),
                                                      ("up", "closed"), ("closed", "open")],
                           "open", name="arm")
    scene = Composite(["open/rest", "closed/held", "up/lifted"],
                      [(0, 1), (1, 2), (2, 1), (1, 0)], 0,
                      parts={"robot": (["open", "closed", "up"], arm),
                             "target": ["rest", "held", "lifted"]}, name="lift")
    r = catcheck.robot(scene)
    assert r["holds"] is True and r["verdict_def"] == 14
    assert [d["def"] for d in r["definitions"]] == [9, 10, 11, 12, 13, 14]
    f = tmp_path / "lift.json"
    f.write_text(scene.to_json())
    assert cli.json("robot", f)["definitions"] == r["definitions"]


def test_bad_scenes_raise_the_readers_errors(cli, tmp_path):
    bad = Composite(["a", "b"], [("a", "c")], "a", parts={"robot": ["x", "y"]}, name="bad")
    f = tmp_path / "bad.json"
    f.write_text(bad.to_json())
    msg = cli.error("robot", f)
    with pytest.raises(catcheck.CatcheckError) as e:
        catcheck.robot(bad)
    # The same message, but for the file's name.
    assert str(e.value).split(": ", 1)[1] == msg.split(": ", 1)[1]
    short = Composite(["a", "b"], [("a", "b")], "a", parts={"robot": ["x"]})
    with pytest.raises(catcheck.CatcheckError, match="expected 2 labels"):
        catcheck.robot(short)
    no_robot = Composite(["a"], [], "a", parts={"target": ["x"]})
    with pytest.raises(catcheck.CatcheckError, match="robot"):
        catcheck.robot(no_robot)
    with pytest.raises(TypeError):
        TransitionSystem(["a", 3], [], "a")
    with pytest.raises(TypeError):
        TransitionSystem(["a"], [("a",)], "a")
    with pytest.raises(TypeError):
        Composite(["a"], [], "a", parts=["robot"])
    with pytest.raises(catcheck.CatcheckError, match="cannot read"):
        catcheck.robot(tmp_path / "missing.json")
