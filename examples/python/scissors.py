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

# Thumb tip and forefinger pad move together along the pinch line (m/s).
CLOSE_THUMB = (0.0143, 0.0020, -0.0039)
CLOSE_INDEX = (-0.0143, -0.0020, 0.0039)
STILL = (0.0, 0.0, 0.0)


def neg(v: tuple[float, float, float]) -> tuple[float, float, float]:
    return (-v[0], -v[1], -v[2])


def scissors_task() -> saen.Task:
    """tasks/scissors.toml, State by State."""
    b = saen.TaskBuilder("scissors", saen.Model("left-hand-arm"))
    b.scenario(TASKS / "scissors.scenario.toml")
    b.settings(kp=8.0)
    initial = b.state("initial", "1 initial: hold the posture while the servos settle")
    setup = b.state("setup", "2 setup: 9 position points bring the hand into the cutting posture")
    wait = b.state("wait", "3 wait: hold the posture; the operator fits the scissors and touches the little fingertip")
    hold = b.state("hold", "4 hold: wrist fixed, forefinger and thumb keep the rings where they are")
    close = b.state("close", "5 close: thumb tip and forefinger pad move together along the pinch line")
    open_ = b.state("open", "6 open: the velocities inverted, until both fingers are back at the open end")
    move = b.state("move", "7 move: the wrist moves the open scissors 2 cm forward along the cut")

    b.on(initial, saen.TimeUp(0.3), setup)

    posture = {
        "palm.center": (0.625, 0.0, 0.6321),
        "thumb.tip": (0.7236, -0.0602, 0.5363),
        "index.distal.front": (0.7578, -0.0554, 0.5269),
        "index.tip": (0.7586, -0.0553, 0.5009),
        "index.middle.radial": (0.7814, -0.0672, 0.5655),
        "middle.tip": (0.9007, -0.02, 0.5655),
        "ring.tip": (0.8856, 0.02, 0.5715),
        "little.tip": (0.8438, 0.06, 0.5888),
    }
    b.position(setup, "wrist", to=(0.525, 0.0, 0.6621), orientation="hold", duration=1.5)
    for at, to in posture.items():
        b.position(setup, at, to=to, duration=1.5)
    b.on(setup, saen.TimeUp(2.0), wait)

    b.on(wait, saen.ReachedToForce("little.tip", 0.5), hold)

    b.position(hold, "wrist", by=STILL, orientation="hold", duration=0.3)
    b.position(hold, "index.distal.front", by=STILL, duration=0.3)
    b.position(hold, "thumb.tip", by=STILL, duration=0.3)
    b.on(hold, saen.TimeUp(0.3), close)

    for state, thumb, index in ((close, CLOSE_THUMB, CLOSE_INDEX),
                                (open_, neg(CLOSE_THUMB), neg(CLOSE_INDEX))):
        b.velocity(state, "thumb.tip", thumb, ramp=0.1)
        b.velocity(state, "index.distal.front", index, ramp=0.1)
        b.velocity(state, "wrist", STILL, angular=STILL)
        for tip in ("middle.tip", "ring.tip", "little.tip"):
            b.velocity(state, tip, STILL)
    b.on(close, saen.ReachedToForce("index.distal.front", 1.0), open_)
    b.on(close, saen.ReachedToForce("thumb.distal.front", 1.0), open_)
    b.on(close, saen.TimeUp(4.0), open_)  # not in the seed: never hang
    back = saen.All([
        saen.ReachedToPosition("thumb.tip", by=(-0.0210, -0.0030, 0.0058), tolerance=0.004),
        saen.ReachedToPosition("index.distal.front", by=(0.0210, 0.0030, -0.0058), tolerance=0.004),
    ])
    b.on(open_, back, move)
    b.on(open_, saen.TimeUp(4.0), move)

    b.velocity(move, "wrist", (-0.0189, -0.0037, -0.0054), angular=STILL, ramp=0.1)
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
