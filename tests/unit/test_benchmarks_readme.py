"""The README's performance table is generated from ``benchmarks/results/*.json``.

Coverage: the table in README.md is the one ``benchmarks/readme_table.py`` writes from the
result files in the repository (its ``--check``); every row of ``_results.ROWS`` appears
once, measured or "not measured"; a goal is met only when every limit of its row holds
(seconds, ratio to the baseline, peak memory), and a limit without a number to judge fails;
unknown and duplicated rows are refused; a stale table fails ``--check``.
"""

from __future__ import annotations

import importlib
import json
from pathlib import Path
from types import ModuleType

import pytest

BENCHMARKS = Path(__file__).resolve().parents[2] / "benchmarks"


@pytest.fixture
def bench(monkeypatch: pytest.MonkeyPatch) -> tuple[ModuleType, ModuleType]:
    """``(readme_table, _results)`` imported as the scripts import them (from benchmarks/)."""
    monkeypatch.syspath_prepend(str(BENCHMARKS))
    return importlib.import_module("readme_table"), importlib.import_module("_results")


def _write(folder: Path, name: str, *rows: dict) -> None:
    (folder / f"{name}.json").write_text(json.dumps({"rows": list(rows)}), encoding="utf-8")


def test_readme_table_is_current(bench: tuple[ModuleType, ModuleType]) -> None:
    readme_table, _ = bench
    assert readme_table.main(["--check"]) == 0


def test_every_row_once_measured_or_not(
    bench: tuple[ModuleType, ModuleType], tmp_path: Path
) -> None:
    readme_table, results = bench
    _write(
        tmp_path,
        "frequencies",
        results.row(
            "determinant",
            cpu_s=0.5,
            wall_s=0.55,
            baseline="mpmath",
            baseline_cpu_s=0.4,
            baseline_wall_s=0.41,
            repeats=3,
            statistic="best",
        ),
    )
    lines = readme_table.table(tmp_path).splitlines()
    body = lines[3:-1]  # markers and header off
    assert len(body) == len(results.ROWS)
    for spec, line in zip(results.ROWS, body, strict=True):
        assert line.startswith(f"| {spec.what} |")
        measured = spec.key == "determinant"
        assert ("not measured" in line) is not measured
    (det,) = [line for line in body if "determinant" in line]
    assert "| 0.5 s / 0.55 s (best of 3) | mpmath | 0.4 s / 0.41 s |" in det
    assert "| yes |" in det and "results/frequencies.json" in det


def _entry(results: ModuleType, key: str, **kw: float | None) -> dict:
    base = {"cpu_s": 1.0, "wall_s": 1.0, "baseline_cpu_s": 1.0, "baseline_wall_s": 1.0}
    base.update(kw)
    peaks = {k: base.pop(k) for k in ("peak_mib", "baseline_peak_mib") if k in base}
    return results.row(key, baseline="b", repeats=1, statistic="median", **base, **peaks)  # type: ignore[arg-type]


def test_goal_limits(bench: tuple[ModuleType, ModuleType]) -> None:
    readme_table, results = bench
    spec = results.ROW_BY_KEY
    met = readme_table.goal_met
    # Seconds: at the limit meets it, above does not.
    assert met(spec["audit"], _entry(results, "audit", cpu_s=2.0))
    assert not met(spec["audit"], _entry(results, "audit", cpu_s=2.01))
    # The test-suite row is judged on wall time, not CPU.
    assert met(spec["tests"], _entry(results, "tests", cpu_s=400.0, wall_s=150.0))
    assert not met(spec["tests"], _entry(results, "tests", cpu_s=10.0, wall_s=151.0))
    # Ratio and memory: both must hold, and a missing peak cannot meet a memory limit.
    ok = {"cpu_s": 0.7, "baseline_cpu_s": 0.36, "peak_mib": 300.0}
    assert met(spec["bulk"], _entry(results, "bulk", **ok))
    assert not met(spec["bulk"], _entry(results, "bulk", **{**ok, "cpu_s": 0.73}))
    assert not met(spec["bulk"], _entry(results, "bulk", **{**ok, "peak_mib": 301.0}))
    assert not met(spec["bulk"], _entry(results, "bulk", **{**ok, "peak_mib": None}))
    assert not met(spec["bulk"], _entry(results, "bulk", **{**ok, "baseline_cpu_s": None}))


def test_unknown_and_duplicate_rows_are_refused(
    bench: tuple[ModuleType, ModuleType], tmp_path: Path
) -> None:
    readme_table, results = bench
    with pytest.raises(ValueError, match="unknown performance row"):
        results.row("nope", cpu_s=1, wall_s=1, baseline="-", baseline_cpu_s=None,
                    baseline_wall_s=None, repeats=1, statistic="median")  # fmt: skip
    _write(tmp_path, "a", {"row": "nope"})
    with pytest.raises(ValueError, match="a.json: unknown performance row 'nope'"):
        readme_table.table(tmp_path)
    (tmp_path / "a.json").unlink()
    _write(tmp_path, "a", _entry(results, "audit"))
    _write(tmp_path, "b", _entry(results, "audit"))
    with pytest.raises(ValueError, match="'audit' is in both a.json and b.json"):
        readme_table.table(tmp_path)


def test_a_stale_table_fails_the_check(
    bench: tuple[ModuleType, ModuleType], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    readme_table, _ = bench
    readme = tmp_path / "README.md"
    text = readme_table.README.read_text(encoding="utf-8")
    stale = readme_table.replace_table(text, readme_table.BEGIN + "\n" + readme_table.END)
    readme.write_text(stale, encoding="utf-8")
    monkeypatch.setattr(readme_table, "README", readme)
    assert readme_table.main(["--check"]) == 1
    assert readme_table.main([]) == 0  # rewriting makes it current again
    assert readme.read_text(encoding="utf-8") == text
