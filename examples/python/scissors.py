"""The seed's scissors task (§5.1) built in Python, run in the simulator,
and its integrated error E and watched forces plotted with matplotlib.

    python examples/python/scissors.py --out scissors.png [--until 40] [--record run.mcap]

The task is the same network as tasks/scissors.toml (7 States, looping
hold → close → open → move → hold), written with saen.TaskBuilder; the
objects and the scripted operator come from tasks/scissors.scenario.toml.
Directions are in the robot base frame (x forward, z up).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import saen

TASKS = Path(__file__).resolve().parents[2] / "tasks"

# Closing: the thumb's pad moves toward ring b along the line between the
# rings, forefinger and middle finger the other way (m/s).
CLOSE_THUMB = (0.00029, -0.00285, -0.00958)
CLOSE_FINGERS = (-0.00015, 0.00143, 0.00479)
# Spreading forefinger and middle finger apart inside ring b (m).
SPREAD = (-0.00012, 0.00114, 0.00383)
STILL = (0.0, 0.0, 0.0)
# The hand on its side, thumb up, fingertips 17° up: the wrist frame turned
# −1.8708 rad about x.
ON_ITS_SIDE = ((1.0, 0.0, 0.0),
               (0.0, -0.2955237158062132, 0.9553354036128299),
               (0.0, -0.9553354036128299, -0.2955237158062132))


def neg(v: tuple[float, float, float]) -> tuple[float, float, float]:
    return (-v[0], -v[1], -v[2])


def scissors_task() -> saen.Task:
    """tasks/scissors.toml, State by State."""
    b = saen.TaskBuilder("scissors", saen.Model("left-hand-arm"))
    b.scenario(TASKS / "scissors.scenario.toml")
    b.settings(kp=8.0)
    initial = b.state("initial", "1 initial: hold the posture while the servos settle")
    setup = b.state("setup", "2 setup: 9 position points bring the hand into the cutting posture")
    wait = b.state("wait", "3 wait: hold the posture; the operator threads the scissors on and touches the little fingertip")
    hold = b.state("hold", "4 hold: wrist fixed; forefinger and middle finger spread apart inside ring b until it presses the forefinger's outer side")
    close = b.state("close", "5 close: the thumb moves toward ring b, forefinger and middle finger toward ring a; the other fingers and the wrist stay still")
    open_ = b.state("open", "6 open: the velocities inverted, until the thumb is 16 mm back (the open end) and ring b presses the back of the forefinger")
    move = b.state("move", "7 move: the wrist moves the open scissors 2 cm forward along the blades")

    b.on(initial, saen.TimeUp(0.3), setup)

    posture = {
        "palm.center": (0.6250, -0.0287, 0.6710),
        "thumb.tip": (0.7443, -0.0167, 0.8017),
        "thumb.distal.front": (0.7241, -0.0007, 0.7892),
        "index.tip": (0.7920, -0.1470, 0.7704),
        "index.middle.radial": (0.7667, -0.0802, 0.7654),
        "middle.tip": (0.8028, -0.1731, 0.7366),
        "ring.tip": (0.6529, -0.0998, 0.6720),
        "little.tip": (0.6565, -0.0914, 0.6276),
    }
    b.position(setup, "wrist", to=(0.525, 0.0, 0.6621), orientation=ON_ITS_SIDE, duration=1.5)
    for at, to in posture.items():
        b.position(setup, at, to=to, duration=1.5)
    b.on(setup, saen.TimeUp(2.0), wait)

    b.on(wait, saen.ReachedToForce("little.tip", 0.5), hold)

    b.position(hold, "wrist", by=STILL, orientation="hold", duration=0.5)
    b.position(hold, "index.proximal.radial", by=SPREAD, duration=0.8)
    b.position(hold, "middle.proximal.ulnar", by=neg(SPREAD), duration=0.8)
    b.on(hold, saen.ReachedToForce("index.proximal.radial", 0.5), close)
    b.on(hold, saen.TimeUp(2.0), close)  # not in the seed: go on without scissors

    for state, thumb, fingers in ((close, CLOSE_THUMB, CLOSE_FINGERS),
                                  (open_, neg(CLOSE_THUMB), neg(CLOSE_FINGERS))):
        b.velocity(state, "thumb.distal.front", thumb, ramp=0.1)
        b.velocity(state, "index.proximal.radial", fingers, ramp=0.1)
        b.velocity(state, "middle.proximal.ulnar", fingers, ramp=0.1)
        b.velocity(state, "wrist", STILL, angular=STILL)
        for tip in ("ring.tip", "little.tip"):
            b.velocity(state, tip, STILL)
    b.on(close, saen.ReachedToForce("thumb.distal.front", 12.0), open_)
    b.on(close, saen.ReachedToForce("index.distal.front", 12.0), open_)
    b.on(close, saen.TimeUp(4.0), open_)  # not in the seed: never hang
    back = saen.All([
        saen.ReachedToPosition("thumb.distal.front", by=(-0.0005, 0.0046, 0.0153), tolerance=0.006),
        saen.ReachedToForce("index.proximal.back", 1.0),
    ])
    b.on(open_, back, move)
    b.on(open_, saen.TimeUp(4.0), move)

    b.velocity(move, "wrist", (0.02, 0.0, 0.0), angular=STILL, ramp=0.1)
    b.on(move, saen.TimeUp(1.0), hold)
    return b.build(initial)


def plot(run: saen.Run, out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax_e, ax_f) = plt.subplots(2, 1, sharex=True, figsize=(10, 6))
    ax_e.semilogy(run.time, run.E.clip(min=1e-12), lw=0.8)
    ax_e.set_ylabel("E (eq. 11)")
    for t in run.transitions[1:]:
        ax_e.axvline(t.t, color="0.85", lw=0.5, zorder=0)
    for k, name in enumerate(run.watched):
        ax_f.plot(run.time, run.forces[:, k], lw=0.8, label=name)
    ax_f.set_ylabel("normal force [N]")
    ax_f.set_xlabel("simulated time [s]")
    ax_f.legend(loc="upper right", fontsize="small")
    fig.suptitle(f"scissors: {run.summary['loops']} loops, "
                 f"cut {run.metrics.get('cut_length_m', float('nan')):.3f} m")
    fig.tight_layout()
    fig.savefig(out, dpi=120)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, required=True, help="plot file (.png, .svg, .pdf)")
    ap.add_argument("--until", type=float, default=40.0, help="simulated seconds")
    ap.add_argument("--record", type=Path, help="also write an MCAP run record here")
    args = ap.parse_args()
    run = saen.run(scissors_task(), until=args.until, record=args.record)
    for t in run.transitions:
        print(f"{t.t:8.3f} s  {t.from_state or '':>8} → {t.to_state:<8} {t.event}")
    s = run.summary
    print(f"loops completed: {s['loops']}; peak E {s['peak_E']:.3e} at {s['peak_E_time']:.3f} s")
    for name, value in run.metrics.items():
        print(f"{name}: {value:.4f}")
    print(f"end: {s['end']}; {s['sim_time']:.2f} s simulated in {s['wall_time']:.2f} s wall")
    plot(run, args.out)
    print(f"plot: {args.out}")


if __name__ == "__main__":
    main()
