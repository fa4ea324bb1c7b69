#!/usr/bin/env python3
"""Writes the scene files theories/{rigid_gripper,jamming_gripper,too_soft_gripper}.json.

The bag of the universal gripper is the block model with B = 3 blocks over M = 3 areas
(10 arrangements; a move takes one block to a neighbouring area). The target is a flat box:
the bag fits it exactly in the flat arrangement (1,1,1). Run from the repository root:
    python3 scripts/make_scenes.py
"""
import json

M, B = 3, 3
FIT = (1, 1, 1)


def arrangements(m, b):
    if m == 1:
        return [(b,)]
    return [(c,) + rest for c in range(b, -1, -1) for rest in arrangements(m - 1, b - c)]


def moves(a):
    out = []
    for i in range(len(a) - 1):
        for src, dst in ((i, i + 1), (i + 1, i)):
            if a[src] > 0:
                b = list(a)
                b[src] -= 1
                b[dst] += 1
                out.append(tuple(b))
    return out


def name(a):
    return "(" + ",".join(map(str, a)) + ")"


ARR = arrangements(M, B)


class Scene:
    def __init__(self):
        self.states, self.robot, self.target, self.steps = [], [], [], []
        self.index = {}

    def state(self, label, robot, target):
        if label not in self.index:
            self.index[label] = len(self.states)
            self.states.append(label)
            self.robot.append(robot)
            self.target.append(target)
        return label

    def step(self, a, b):
        self.steps.append([a, b])

    def entry(self, name, initial, description, robot_system=None):
        robot = {"projection": self.robot}
        if robot_system:
            robot["system"] = robot_system
        return {"kind": "composite", "name": name, "description": description,
                "states": self.states, "initial": initial, "steps": self.steps,
                "parts": {"robot": robot, "target": {"projection": self.target}}}


def write(path, description, entries):
    with open(path, "w") as f:
        json.dump({"catcheck": 1, "description": description, "entries": entries}, f, indent=1,
                  ensure_ascii=False)
        f.write("\n")


def bag(s, vac, height, target):
    for a in ARR:
        s.state(f"{name(a)} {vac} {height}", f"{vac} {height}", target)


def soft_moves(s, vac, height):
    for a in ARR:
        for b in moves(a):
            s.step(f"{name(a)} {vac} {height}", f"{name(b)} {vac} {height}")


# Rigid gripper: a hard robot with dynamics of its own.
arm = {"kind": "transition_system", "name": "arm",
       "description": "The rigid gripper alone: jaws open or closed, arm down or raised, and a drop over the bin.",
       "states": ["open", "closed", "raised", "released"], "initial": "open",
       "steps": [["open", "closed"], ["closed", "open"], ["closed", "raised"],
                 ["raised", "closed"], ["raised", "released"]]}
s = Scene()
pairs = [("open", "resting"), ("closed", "held"), ("raised", "lifted"), ("released", "in bin")]
for r, t in pairs:
    s.state(f"{r} / {t}", r, t)
for a, b in arm["steps"]:
    ta = dict(pairs)[a]
    tb = dict(pairs)[b]
    s.step(f"{a} / {ta}", f"{b} / {tb}")
write("theories/rigid_gripper.json",
      "A rigid two-finger gripper picking a box and dropping it into a bin. Every gripper state "
      "fixes the box's state (open: resting, closed: held, raised: lifted, released: in the bin), "
      "so the composite is isomorphic to the robot: a hard robot (Def. 10), hence soft. The robot "
      "comes with dynamics of its own (the entry arm), so the projection onto it is checked to be "
      "a functor. Every state is critical: from each state the composite can do exactly what the box can.",
      [arm, s.entry("pick_and_place", "open / resting",
                    "The rigid gripper and the box.", robot_system="arm")])

# Universal gripper with jamming.
s = Scene()
bag(s, "soft", "down", "down")
fit = name(FIT)
s.state(f"{fit} jammed down", "jammed down", "down")
s.state(f"{fit} jammed up", "jammed up", "lifted")
soft_moves(s, "soft", "down")
s.step(f"{fit} soft down", f"{fit} jammed down")
s.step(f"{fit} jammed down", f"{fit} jammed up")
s.step(f"{fit} jammed up", f"{fit} jammed down")
write("theories/jamming_gripper.json",
      "A universal (jamming) gripper: a bag of 3 grains over 3 areas (10 arrangements, a grain "
      "moves to a neighbouring area) pressed onto a flat box, which the bag fits exactly in the "
      "flat arrangement (1,1,1). When the bag has conformed the vacuum is switched on: it freezes "
      "the arrangement for good, and the box, now gripped, can be lifted and put down again. The "
      "robot acts at the resolution of its vacuum and arm (soft/jammed, down/up), so many "
      "arrangements have one meaning for it: soft, not hard. The two jammed states are critical "
      "(from them the composite moves exactly as the box does), and every state can reach them: "
      "effectively soft and effective.",
      [s.entry("jamming", f"{name((3, 0, 0))} soft down", "The bag, the vacuum, the arm and the box.")])

# Too soft: the grains are so fine that the jammed bag still creeps.
s = Scene()
bag(s, "soft", "down", "down")
bag(s, "jammed", "down", "down")
s.state(f"{fit} jammed up", "jammed up", "lifted")
soft_moves(s, "soft", "down")
soft_moves(s, "jammed", "down")
for a in ARR:
    s.step(f"{name(a)} soft down", f"{name(a)} jammed down")
s.step(f"{fit} jammed down", f"{fit} jammed up")
s.step(f"{fit} jammed up", f"{fit} jammed down")
for b in moves(FIT):
    s.step(f"{fit} jammed up", f"{name(b)} jammed down")
write("theories/too_soft_gripper.json",
      "The universal gripper of jamming_gripper.json with grains so fine that the vacuum cannot "
      "lock them: jammed, the bag still creeps one grain at a time, so the box can be lifted when "
      "the bag happens to fit, but a grain's creep lets it drop again. The robot is soft (its "
      "category of mobility is equivalent to the composite's), but no state is critical: from "
      "every state the composite can do more than the box, so no state has an arrow to a critical "
      "state. Too soft to be effective.",
      [s.entry("creeping", f"{name((3, 0, 0))} soft down", "The bag with fine grains, the vacuum, the arm and the box.")])

# Clumsy: the vacuum can be switched on before the bag has conformed, and freezes it for good.
s = Scene()
bag(s, "soft", "down", "down")
bag(s, "jammed", "down", "down")
s.state(f"{fit} jammed up", "jammed up", "lifted")
soft_moves(s, "soft", "down")
for a in ARR:
    s.step(f"{name(a)} soft down", f"{name(a)} jammed down")
s.step(f"{fit} jammed down", f"{fit} jammed up")
s.step(f"{fit} jammed up", f"{fit} jammed down")
write("theories/clumsy_gripper.json",
      "The universal gripper of jamming_gripper.json with a careless controller: the vacuum can be "
      "switched on in any arrangement, and freezes the bag for good. Jammed in the flat "
      "arrangement, the box is gripped and can be lifted: those two states are critical. Jammed in "
      "any other arrangement, the box cannot be lifted and nothing moves any more: a dead end with "
      "no arrow to a critical state, so the category is not effective. Nor is the robot soft: "
      "from the robot's view (vacuum and arm) every jammed-down state looks alike, but in the "
      "composite they are nine different dead ends.",
      [s.entry("clumsy", f"{name((3, 0, 0))} soft down", "The bag, a careless vacuum, the arm and the box.")])

# The universal gripper at scale 7 for N = 1024, as a composite with a target (the composite
# version of theories/gripper_s7.json): the bag is the block model at scale 7 (8 grains over 8
# areas), the robot sees it at scale 8 (4 areas) together with its vacuum and arm, the target is
# a flat box which the bag fits in the flat arrangement.
ARR7 = arrangements(8, 8)
index = {a: i for i, a in enumerate(ARR7)}
fit7 = (1,) * 8
n7 = len(ARR7)
jd, ju = n7, n7 + 1
steps = [[index[a], index[b]] for a in ARR7 for b in moves(a)]
steps += [[index[fit7], jd], [jd, ju], [ju, jd]]


def coarse(a):
    return tuple(a[2 * i] + a[2 * i + 1] for i in range(len(a) // 2))


robot = [f"{name(coarse(a))} soft down" for a in ARR7] + [
    f"{name(coarse(fit7))} jammed down", f"{name(coarse(fit7))} jammed up"]
target = ["down"] * n7 + ["down", "lifted"]
entry = {"kind": "composite", "name": "gripper_s7",
         "description": "The bag, the vacuum, the arm and the box; states are named by the bag's arrangement at scale 7, the vacuum and the arm, and the steps are given by state index.",
         "states": [f"{name(a)} soft down" for a in ARR7] + [f"{name(fit7)} jammed down", f"{name(fit7)} jammed up"],
         "initial": index[(8, 0, 0, 0, 0, 0, 0, 0)], "steps": steps,
         "parts": {"robot": {"projection": robot}, "target": {"projection": target}}}
with open("theories/gripper_s7_composite.json", "w") as f:
    json.dump({"catcheck": 1, "description":
               "The universal gripper of theories/gripper_s7.json as a composite with a target. The bag is the block model at scale 7 for N = 1024 (8 grains over 8 areas: 6,435 arrangements, 48,048 moves); the robot acts at scale 8, seeing the bag's 4 coarse areas together with its vacuum and arm; the target is a flat box, which the bag fits in the flat arrangement (1,1,1,1,1,1,1,1). There the vacuum freezes the bag and the box can be lifted and put down. Soft (the coarse-grained view is an equivalence), not hard, two critical states, effective.",
               "entries": [entry]}, f, separators=(",", ":"))
    f.write("\n")
