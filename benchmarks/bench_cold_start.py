"""Cold start: what a command costs on an empty cache, and each derivation step's CPU cost.

Each command (``frequencies``, ``table1``, ``derive``, ``report --format html``) runs in a
fresh process with a fresh, empty ``FTVIB_CACHE_DIR``, ``REPEATS`` times; the CPU time is
the child's user + sys (``os.wait4``), the wall time is ``time.perf_counter``; the median
is reported.  Baseline in the same run: a fresh process running the whole derivation
without the cache (:func:`ftvib.derivation.results.derive_all`, every step, what every cold
command paid before the derivation was split into steps), and cold ``frequencies`` and
``derive`` of the ``--before`` tree (``git archive REV``, default ``main``).

The per-step table runs each step's build once, in order, in one fresh process
(``time.process_time``, so each step's time excludes the steps before it, which it finds in
the in-process memo).  With ``--before REV`` (default ``main``) the same is measured on
the same tree (its ``derivation/results.py`` builders and its equation audit, grouped
into the same steps), so before and after are one run.

Goals (issue 13): cold ``frequencies`` and ``table1`` <= 4 s CPU, cold ``derive`` <= 10 s,
cold ``report`` <= 25 s.  Writes ``benchmarks/results/cold_start.json``.  Run with
``python benchmarks/bench_cold_start.py [--before REV] [--repeats N]``.
"""

from __future__ import annotations

import argparse
import io
import json
import os
import statistics
import subprocess
import sys
import tarfile
import tempfile
import time
from pathlib import Path
from subprocess import DEVNULL

from _results import row, write_result

ROOT = Path(__file__).resolve().parent.parent
REPEATS = 3
GOALS = {"frequencies": 4.0, "table1": 4.0, "derive": 10.0, "report": 25.0}
COMMANDS = {
    "frequencies": ["-m", "ftvib", "frequencies"],
    "table1": ["-m", "ftvib", "table1"],
    "derive": ["-m", "ftvib", "derive", "--json"],
    "report": ["-m", "ftvib", "report", "--quiet", "--format", "html", "--out", "{out}"],
}
#: The commands also timed on the ``--before`` tree (which derives everything first).
BEFORE_COMMANDS = ("frequencies", "derive")
BASELINE = ["-c", "from ftvib.derivation.results import derive_all; derive_all()"]

#: Per-step CPU of the current tree: each step's build, in order, in one process.
STEP_TIMES = """
import json, time
t0 = time.process_time()
from ftvib.derivation.steps import STEPS
out = {"import": time.process_time() - t0}
for step in STEPS:
    t0 = time.process_time()
    step.build()
    out[step.name] = time.process_time() - t0
print(json.dumps(out))
"""

#: The same on the tree before the steps (``results._builders()`` and the audit), grouped
#: by the step that derives each object now.
STEP_TIMES_BEFORE = """
import json, sys, time
t0 = time.process_time()
from ftvib.derivation import results
from ftvib.derivation.compare_printed import audit_equations
out = {"import": time.process_time() - t0}
group = json.loads(sys.argv[1])
for name, build in results._builders().items():
    t0 = time.process_time()
    build()
    step = group[name]
    out[step] = out.get(step, 0.0) + time.process_time() - t0
t0 = time.process_time()
audit_equations()
out["audit"] = time.process_time() - t0
print(json.dumps(out))
"""


def _run(args: list[str], env: dict[str, str], cwd: Path = ROOT) -> tuple[float, float]:
    """CPU (user + sys of the child) and wall seconds of ``python args``."""
    t0 = time.perf_counter()
    proc = subprocess.Popen(
        [sys.executable, *args], env=env, cwd=cwd, stdout=DEVNULL, stderr=DEVNULL
    )
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t0
    proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode != 0:
        raise SystemExit(f"{' '.join(args)} exited {proc.returncode}")
    return usage.ru_utime + usage.ru_stime, wall


def _cold(args: list[str], repeats: int, tree: Path | None = None) -> dict[str, object]:
    """Median CPU and wall seconds of ``repeats`` runs, each with an empty cache.

    With ``tree``, the ftvib of that source tree runs (first on ``PYTHONPATH``, and the
    current folder, which ``python -m`` puts first).
    """
    cpu, wall = [], []
    for _ in range(repeats):
        with tempfile.TemporaryDirectory() as tmp:
            env = dict(os.environ, FTVIB_CACHE_DIR=str(Path(tmp) / "cache"))
            if tree is not None:
                env["PYTHONPATH"] = str(tree)
            argv = [a.replace("{out}", str(Path(tmp) / "out")) for a in args]
            c, w = _run(argv, env, cwd=tree or ROOT)
        cpu.append(c)
        wall.append(w)
    return {
        "cpu_median_s": round(statistics.median(cpu), 2),
        "wall_median_s": round(statistics.median(wall), 2),
        "cpu_all_s": [round(c, 2) for c in cpu],
    }


def _json_of(args: list[str], env: dict[str, str], cwd: Path) -> dict[str, float]:
    out = subprocess.run(
        [sys.executable, *args], env=env, cwd=cwd, check=True, capture_output=True, text=True
    )
    return {k: round(v, 2) for k, v in json.loads(out.stdout.splitlines()[-1]).items()}


def _export(revision: str, into: Path) -> Path:
    """``git archive revision`` of this repository, unpacked into ``into``; return it."""
    archive = subprocess.run(
        ["git", "archive", revision], cwd=ROOT, check=True, capture_output=True
    ).stdout
    into.mkdir()
    with tarfile.open(fileobj=io.BytesIO(archive)) as tar:
        tar.extractall(into, filter="data")
    return into


def _step_table(before: Path | None) -> dict[str, dict[str, float]]:
    """Step -> CPU seconds now (and on the ``before`` tree)."""
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, FTVIB_CACHE_DIR=str(Path(tmp) / "cache"))
        table = {"after": _json_of(["-c", STEP_TIMES], env, Path(tmp))}
        if before is not None:
            sys.path.insert(0, str(ROOT))
            from ftvib.derivation.steps import STEPS

            group = {o: s.name for s in STEPS for o in s.outputs}
            env_old = dict(env, PYTHONPATH=str(before))
            table["before"] = _json_of(
                ["-c", STEP_TIMES_BEFORE, json.dumps(group)], env_old, Path(tmp)
            )
    return table


def rows(result: dict) -> list[dict]:
    """The README rows of a result.

    Each cold command against the same command on the ``--before`` tree where that was
    measured in the run, else against the whole derivation run cold (``derive_all``).
    """
    out = []
    for name in ("frequencies", "table1", "derive", "report"):
        ours = result["commands_cold"][name]
        before = result["commands_cold_before"].get(name)
        base = before or result["baseline_derive_all_cold"]
        out.append(
            row(
                f"cold-{name}",
                cpu_s=ours["cpu_median_s"],
                wall_s=ours["wall_median_s"],
                baseline=f"the same, on {result['before_revision']} (before)"
                if before
                else "the whole derivation, cold (derive_all)",
                baseline_cpu_s=base["cpu_median_s"],
                baseline_wall_s=base["wall_median_s"],
                repeats=len(ours["cpu_all_s"]),
                statistic="median",
            )
        )
    return out


def main() -> dict:
    """Run the benchmark and write the results file."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--before", default="main", help="git revision of the 'before' tree")
    parser.add_argument("--repeats", type=int, default=REPEATS)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        before = _export(args.before, Path(tmp) / "before") if args.before else None
        steps = _step_table(before)
        commands = {name: _cold(cmd, args.repeats) for name, cmd in COMMANDS.items()}
        baseline = _cold(BASELINE, args.repeats)
        old = {
            name: _cold(COMMANDS[name], args.repeats, before)
            for name in BEFORE_COMMANDS
            if before is not None
        }
    result = {
        "commands_cold": commands,
        "baseline_derive_all_cold": baseline,
        "commands_cold_before": old,
        "steps_cpu_s": steps,
        "goals_cpu_s": GOALS,
        "met": {n: commands[n]["cpu_median_s"] <= g for n, g in GOALS.items()},  # type: ignore[operator]
        "before_revision": args.before,
    }
    write_result(
        "cold_start",
        result,
        timing=f"CPU user+sys of the child (os.wait4) and wall (perf_counter), median of "
        f"{args.repeats} fresh processes, each with an empty FTVIB_CACHE_DIR; steps: "
        "time.process_time in one process",
        rows=rows(result),
    )
    print(json.dumps(result, indent=2))
    return result


if __name__ == "__main__":
    main()
