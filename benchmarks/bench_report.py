"""Timing of `ftvib report` for the paper's bridge: cold cache, warm cache, and a baseline.

* cold: ``ftvib report`` in a fresh process with an empty ``FTVIB_CACHE_DIR`` (the
  derivation, the kernels and every figure are computed and cached);
* warm: the same command again with that cache (sections and figures from the cache);
* recompute: again with ``FTVIB_REPORT_CACHE=off``: the derivation and kernels from the
  cache, every section computed and every figure drawn (the warm cost without the report's
  own caches);
* baseline: :func:`ftvib.reports.write_report` of the renderer's sample context
  (:func:`ftvib.reports.sample.sample_context`, two figures) in a fresh process, the cost of
  rendering alone, so the ratios say how much the real report adds.

All runs write the same formats (html, tex, plus pdf when latexmk and pdflatex are
installed).  The issue's targets: cold under 60 s, warm under 15 s on a 2-core machine.
Writes ``benchmarks/results/report.json`` with the wall times, the ratios and the per-step
elapsed times of the runs (from the command's progress lines), their CPU times (user +
system of the process and its children: comparable when the machine is shared, where wall
times are not) and the load average before and after.  Run with
``python benchmarks/bench_report.py``.
"""

from __future__ import annotations

import os
import re
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _results import RESULTS, write_result

from ftvib.reports import latex_available

_BASELINE = """
import sys
from ftvib.reports import write_report
from ftvib.reports.sample import sample_context
write_report(sys.argv[1], sample_context(), sys.argv[2].split(","))
"""

_STEP = re.compile(r"^ftvib report: \[\s*([0-9.]+) s\] (.*)$")


def _run(args: list[str], env: dict[str, str]) -> tuple[float, float, str]:
    """Wall time, CPU time (user + system, the process and its children) and stderr."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    proc = subprocess.run(args, env=env, capture_output=True, text=True, check=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, proc.stderr


def _steps(stderr: str) -> list[dict[str, object]]:
    out = []
    for line in stderr.splitlines():
        m = _STEP.match(line)
        if m:
            out.append({"elapsed_s": float(m.group(1)), "step": m.group(2)})
    return out


def main() -> dict:
    """Run cold, warm and baseline; write and return the results."""
    formats = ["html", "tex"] + (["pdf"] if latex_available() else [])
    with tempfile.TemporaryDirectory(prefix="ftvib-bench-") as tmp:
        env = {**os.environ, "FTVIB_CACHE_DIR": str(Path(tmp) / "cache")}
        env.pop("FTVIB_REPORT_CACHE", None)
        cmd = [sys.executable, "-m", "ftvib", "report", "--format", ",".join(formats)]
        load_before = os.getloadavg()
        cold, cold_cpu, cold_err = _run([*cmd, "--out", str(Path(tmp) / "cold")], env)
        warm, warm_cpu, warm_err = _run([*cmd, "--out", str(Path(tmp) / "warm")], env)
        # Warm derivation and kernels, but every section recomputed and every figure redrawn.
        nocache_env = {**env, "FTVIB_REPORT_CACHE": "off"}
        recompute, recompute_cpu, recompute_err = _run(
            [*cmd, "--out", str(Path(tmp) / "recompute")], nocache_env
        )
        base_env = {**env, "FTVIB_CACHE_DIR": str(Path(tmp) / "cache-baseline")}
        baseline, baseline_cpu, _ = _run(
            [sys.executable, "-c", _BASELINE, str(Path(tmp) / "sample"), ",".join(formats)],
            base_env,
        )
        load_after = os.getloadavg()
        same = all(
            (Path(tmp) / "cold" / f).read_bytes() == (Path(tmp) / d / f).read_bytes()
            for f in ("report.html", "report.tex")
            for d in ("warm", "recompute")
        )
    result = {
        "case": "ftvib report (the paper's bridge, default input)",
        "formats": formats,
        "cold_s": cold,
        "warm_s": warm,
        "recompute_s": recompute,
        "baseline_sample_s": baseline,
        "cpu_s": {
            "cold": cold_cpu,
            "warm": warm_cpu,
            "recompute": recompute_cpu,
            "baseline_sample": baseline_cpu,
        },
        "cold_over_baseline": cold / baseline,
        "warm_over_baseline": warm / baseline,
        "recompute_over_baseline": recompute / baseline,
        "targets_s": {"cold": 60.0, "warm": 15.0},
        "byte_identical_cold_warm_recompute": same,
        "load_average_before_after": [load_before, load_after],
        "cold_steps": _steps(cold_err),
        "warm_steps": _steps(warm_err),
        "recompute_steps": _steps(recompute_err),
    }
    write_result(
        "report",
        result,
        timing="wall clock (time.perf_counter) and CPU time (getrusage of the children: user + "
        "system) of one fresh `ftvib report` process per run",
    )
    return result


if __name__ == "__main__":
    r = main()
    print(
        f"cold {r['cold_s']:.1f} s, warm {r['warm_s']:.1f} s, recompute {r['recompute_s']:.1f} s, "
        f"baseline {r['baseline_sample_s']:.1f} s (formats {','.join(r['formats'])}); "
        f"wrote {RESULTS / 'report.json'}"
    )
