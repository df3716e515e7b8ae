"""``python -m saen.sweep``: the variants of ``saen sweep`` as Ray tasks.

Each variant is one Ray task that calls :func:`saen.sweep_variant` — the
Rust function each ``saen sweep`` worker thread runs: variant ``k`` of seed
``S`` is drawn from ``(S, k)`` alone, simulated and judged by the
scenario's ``[[outcomes]]`` in Rust. The driver collects the results and
prints :func:`saen.sweep_report`'s text (``saen sweep``'s own): so the
success rate, Wilson interval, worst variant and per-variant JSON are those
of ``saen sweep`` for the same seed, whichever worker ran which variant.

Without ``--address`` it starts a local Ray instance (``--num-cpus``
workers, default all cores); ``--address auto`` joins the cluster that
``ray start --head`` started on this machine, ``--address HOST:PORT`` a
remote one (docs/python.md). Every node needs ``saen`` installed (``pip
install './crates/saen-py[ray]'``) and the task's files: at the same
absolute path (a shared file system), or shipped with ``--working-dir``.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path
from typing import Sequence

from saen._saen import SaenError, VariantRun, sweep_check, sweep_report, sweep_variant


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="python -m saen.sweep",
        description="Run N randomized variants of a task's scenario as Ray tasks and judge "
        "each by the scenario's outcomes: success rate, interval, worst variant "
        "(the report of `saen sweep`).",
    )
    p.add_argument("task", help="the task file (TOML)")
    p.add_argument("--scenario", help="scenario file (default: the task's `scenario`)")
    p.add_argument("--variants", type=int, required=True, help="number of variants (indices 0 to N-1)")
    p.add_argument("--seed", type=int, default=0, help="seed the variants are drawn from (default 0)")
    p.add_argument("--until", type=float, default=40.0, help="simulated time per variant, s (default 40)")
    p.add_argument("--out", help="write the results as JSON here (as `saen sweep --out`)")
    p.add_argument(
        "--address",
        help="Ray cluster to join: `auto` (the one `ray start` runs here) or HOST:PORT; "
        "default: start a local Ray instance",
    )
    p.add_argument(
        "--num-cpus",
        type=int,
        help="workers of the local Ray instance (default: all cores; not with --address)",
    )
    p.add_argument(
        "--working-dir",
        help="ship this directory to every worker (Ray runtime_env; .git and target/ left out); "
        "the task's path is then taken relative to it",
    )
    p.add_argument("-q", "--quiet", action="store_true", help="no line per finished variant")
    return p


def _worker_paths(args: argparse.Namespace) -> tuple[str, str | None]:
    """The task and scenario paths as the workers see them."""
    if args.working_dir is None:
        # Workers need not share the driver's working directory.
        absolute = lambda p: None if p is None else os.path.abspath(p)  # noqa: E731
        return absolute(args.task), absolute(args.scenario)
    base = Path(args.working_dir).resolve()

    def inside(p: str | None) -> str | None:
        if p is None:
            return None
        try:
            return str(Path(p).resolve().relative_to(base))
        except ValueError:
            raise SystemExit(f"error: {p} is not inside --working-dir {args.working_dir}") from None

    return inside(args.task), inside(args.scenario)


def _init_ray(args: argparse.Namespace):
    try:
        import ray
    except ImportError:
        raise SystemExit(
            "error: python -m saen.sweep needs Ray: pip install 'saen[ray]' (or pip install ray)"
        ) from None
    kwargs: dict = {"include_dashboard": False, "log_to_driver": True}
    if args.address is not None:
        kwargs["address"] = args.address
    elif args.num_cpus is not None:
        kwargs["num_cpus"] = args.num_cpus
    if args.working_dir is not None:
        kwargs["runtime_env"] = {"working_dir": args.working_dir, "excludes": [".git", "target"]}
    ray.init(**kwargs)
    return ray


def _variant(task: str, index: int, seed: int, until: float, scenario: str | None) -> VariantRun:
    """One Ray task: variant ``index`` (Ray wraps Python functions, not builtins)."""
    return sweep_variant(task, index, seed, until, scenario)


def run_sweep(
    ray,
    task: str,
    variants: int,
    seed: int = 0,
    until: float = 40.0,
    scenario: str | None = None,
    on_done=None,
) -> tuple[list[VariantRun], float]:
    """Runs variants ``0..variants`` on the connected Ray cluster, one Ray
    task each; returns the results (in completion order) and the wall time (s).
    ``on_done(run)`` is called on the driver as each one arrives."""
    remote = ray.remote(num_cpus=1)(_variant)
    start = time.perf_counter()
    pending = [remote.remote(task, k, seed, until, scenario) for k in range(variants)]
    runs: list[VariantRun] = []
    while pending:
        done, pending = ray.wait(pending, num_returns=1)
        for r in ray.get(done):
            runs.append(r)
            if on_done is not None:
                on_done(r)
    return runs, time.perf_counter() - start


def main(argv: Sequence[str] | None = None) -> int:
    p = _parser()
    args = p.parse_args(argv)
    if not (args.until > 0 and args.until != float("inf")):
        p.error("--until must be a positive number of seconds")
    if args.variants < 1:
        p.error("--variants must be at least 1")
    if args.seed < 0:
        p.error("--seed must be ≥ 0")
    if args.num_cpus is not None and (args.num_cpus < 1 or args.address is not None):
        p.error("--num-cpus must be at least 1, and only for a local Ray instance (no --address)")
    try:
        warning = sweep_check(args.task, args.scenario)
    except SaenError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    if warning:
        print(warning, file=sys.stderr)
    task, scenario = _worker_paths(args)
    ray = _init_ray(args)
    try:
        jobs = int(ray.cluster_resources().get("CPU", 1))

        def progress(r: VariantRun) -> None:
            if not args.quiet:
                result = "pass" if r.success else "FAIL"
                print(f"variant {r.index:>4}: {result} ({r.end}, {r.wall_s:.1f} s wall)", file=sys.stderr)

        runs, wall_s = run_sweep(ray, task, args.variants, args.seed, args.until, scenario, progress)
    finally:
        ray.shutdown()
    report = sweep_report(args.task, runs, args.seed, args.until, jobs, wall_s)
    sys.stdout.write(report.text())
    if args.out:
        try:
            Path(args.out).write_text(report.json() + "\n")
        except OSError as e:
            print(f"error: cannot write {args.out}: {e}", file=sys.stderr)
            return 1
        print(f"results: {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
