# %% [markdown]
# # Fig. 4D from Python, and the gripper scenes
#
# A notebook in the "percent" format (each `# %%` is a cell; Jupyter opens it with jupytext, or
# run it as a script: `python python/examples/fig4d.py [OUT.png]` from the repository root).
# Needs `pip install ./python matplotlib`.

# %%
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import catcheck

out = sys.argv[1] if len(sys.argv) > 1 else "fig4d.png"

# %% [markdown]
# Mean `R_a` over 1000 runs of 3000 cycles, TARGET A, for `S_min = 2, 3, 4, 5` (the paper's red,
# green, blue and cyan), seed 1: the arguments of `catcheck gripper fig4`'s panel D.

# %%
t0 = time.time()
curves = {smin: catcheck.simulate(target="A", smin=smin, smax=7, runs=1000, cycles=3000, seed=1)
          for smin in (2, 3, 4, 5)}
print(f"simulated 4 x 1000 runs x 3000 cycles in {time.time() - t0:.1f} s")


def crossover(coarse, fine):
    """The first cycle from which `fine` stays below `coarse` (catcheck::gripper::crossover)."""
    not_below = np.nonzero(fine >= coarse)[0]
    if len(not_below) == 0 or not_below[-1] + 1 >= len(fine):
        return None
    last = not_below[-1]
    return int(last + 1) if np.any(fine[: last + 1] > coarse[: last + 1]) else None


ra = {k: c["ra_mean"] for k, c in curves.items()}
cross = [crossover(ra[k + 1], ra[k]) for k in (4, 3, 2)]
print("crossovers 5->4, 4->3, 3->2:", cross, "(paper: 375, 888, 1398)")
same = int(np.argmax([len({ra[k][t] for k in ra}) > 1 for t in range(3001)]))
print("first cycle at which the curves differ:", same)
print("final R_a:", {k: round(float(v[-1]), 4) for k, v in ra.items()})

# %%
fig, ax = plt.subplots(figsize=(7, 4.5))
for smin, color in zip((2, 3, 4, 5), ("red", "green", "blue", "cyan")):
    c = curves[smin]
    ax.plot(c["cycle"], c["ra_mean"], color=color, lw=1.2, label=f"$S_{{min}}$ = {smin}")
    ax.fill_between(c["cycle"], c["ra_mean"] - c["ra_sem"], c["ra_mean"] + c["ra_sem"],
                    color=color, alpha=0.2, lw=0)
for t in cross:
    if t is not None:
        ax.axvline(t, color="gray", ls=":", lw=0.8)
ax.set_xlabel("cycle")
ax.set_ylabel("mean $R_a$ (1000 runs)")
ax.set_title("Fig. 4D: TARGET A, $S_{max}$ = 7; dotted: crossovers " +
             ", ".join(str(t) for t in cross))
ax.set_xlim(0, 3000)
ax.set_ylim(0, None)
ax.legend()
fig.tight_layout()
fig.savefig(out, dpi=120)
print("wrote", out)

# %% [markdown]
# The gripper scenes of `theories/`: Definitions 9-14 (`catcheck robot FILE`), the verdict of
# Def. 14 with a target part.

# %%
for path in ["theories/rigid_gripper.json", "theories/jamming_gripper.json",
             "theories/too_soft_gripper.json", "theories/clumsy_gripper.json",
             "theories/gripper_s7_composite.json"]:
    r = catcheck.robot(path)
    marks = " ".join(f"{d['def']}:{'yes' if d['holds'] else 'no' if d['holds'] is False else '?'}"
                     for d in r["definitions"])
    print(f"{path}: Def. {r['verdict_def']} {'holds' if r['holds'] else 'fails'}  ({marks})")

# %% [markdown]
# A scene of one's own: a gripper that closes on a box and lifts it, its arm with dynamics of its
# own, the box's state derived from the projection.

# %%
arm = catcheck.TransitionSystem(["open", "closed", "up"],
                                [("open", "closed"), ("closed", "up"), ("up", "closed"),
                                 ("closed", "open")], "open", name="arm")
lift = catcheck.Composite(["open/rest", "closed/held", "up/lifted"],
                          [(0, 1), (1, 2), (2, 1), (1, 0)], 0,
                          parts={"robot": (["open", "closed", "up"], arm),
                                 "target": ["rest", "held", "lifted"]}, name="lift")
r = catcheck.robot(lift)
for d in r["definitions"]:
    print(f"Def. {d['def']:<2} {d['name']}: {d['detail'][:90]}")
