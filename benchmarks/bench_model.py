"""The model with optional energy terms (``[model]``): cold derivation and warm frequencies.

Timed, each as a fresh process (CPU = user + sys of the child, wall = time.perf_counter;
medians of ``--repeats`` runs):

* cold, empty cache each run: the derivation of every model object with all three terms on
  (``results.model_equations`` of the four ``model_*`` steps: equations of motion, modal
  matrices and roots, characteristic polynomial and fork column, member matrices), then
  ``ftvib frequencies`` with all terms on (derivation of what it reads, its kernels and
  the table); baseline in the same run: cold ``ftvib frequencies`` of the paper's model;
* warm (one untimed run first): ``ftvib frequencies`` of the paper's model now and on the
  ``--before`` tree (``git archive REV``, default ``main``), to show the paper's warm path
  is unchanged in speed, and ``ftvib frequencies`` with all terms on.

Goal: cold derivation with all terms under 30 s CPU.  Writes ``benchmarks/results/model.json``
(no README row).  Run with ``python benchmarks/bench_model.py [--before REV] [--repeats N]``.
"""

from __future__ import annotations

import argparse
import os
import statistics
import tempfile
from pathlib import Path

from _results import show, write_result
from bench_cold_start import ROOT, _cold, _export, _run

MODEL_TOML = """
[model]
mass_centre = "0.3 m"
axial_force = "-20 MN"
area = "0.62 m^2"
density = "7850 kg/m^3"
"""

DERIVE_ALL_TERMS = (
    "from dataclasses import fields\n"
    "from ftvib.derivation.results import ModelEquations, model_equations\n"
    "d = model_equations(frozenset({'mass_centre', 'axial_force', 'rotary_inertia'}))\n"
    "[getattr(d, f.name) for f in fields(ModelEquations) if f.name != 'terms']\n"
)

TIMING = (
    "each a fresh process: CPU = user + sys of the child (os.wait4), wall = time.perf_counter; "
    "medians of the repeats (warm: after one untimed run)"
)


def _warm(args: list[str], repeats: int, tree: Path | None = None) -> dict[str, object]:
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, FTVIB_CACHE_DIR=str(Path(tmp) / "cache"))
        if tree is not None:
            env["PYTHONPATH"] = str(tree)
        cwd = tree or ROOT
        _run(args, env, cwd)
        runs = [_run(args, env, cwd) for _ in range(repeats)]
    return {
        "cpu_median_s": round(statistics.median(c for c, _ in runs), 3),
        "wall_median_s": round(statistics.median(w for _, w in runs), 3),
        "cpu_all_s": [round(c, 3) for c, _ in runs],
    }


def main() -> dict:
    """Run the benchmark and write ``benchmarks/results/model.json``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--before", default="main", help="git revision of the baseline tree")
    parser.add_argument("--repeats", type=int, default=3)
    opts = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        config = Path(tmp) / "model.toml"
        base = (ROOT / "ftvib" / "data" / "paper_bridge.toml").read_text(encoding="utf-8")
        config.write_text(base + MODEL_TOML, encoding="utf-8")
        before = _export(opts.before, Path(tmp) / "before")
        freq = ["-m", "ftvib", "frequencies"]
        result = {
            "case": "the paper's bridge with all three optional terms on",
            "goal": "cold derivation with all terms <= 30 s CPU; warm paper frequencies unchanged",
            "cold": {
                "derivation_all_terms": _cold(["-c", DERIVE_ALL_TERMS], opts.repeats),
                "frequencies_all_terms": _cold([*freq, "--config", str(config)], opts.repeats),
                "baseline_frequencies_paper": _cold(freq, opts.repeats),
            },
            "warm": {
                "frequencies_paper": _warm(freq, 5 * opts.repeats),
                "frequencies_paper_before": _warm(freq, 5 * opts.repeats, before),
                "frequencies_all_terms": _warm([*freq, "--config", str(config)], 5 * opts.repeats),
            },
            "before": opts.before,
        }
    cold = result["cold"]["derivation_all_terms"]["cpu_median_s"]  # type: ignore[index]
    result["met"] = {"cold_derivation_below_30_s_cpu": cold <= 30.0}
    return write_result("model", result, TIMING)


if __name__ == "__main__":
    show(main())
