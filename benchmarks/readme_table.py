"""Write the README's performance table from the result files, or check that it is current.

Reads the ``rows`` of every ``benchmarks/results/*.json`` (written with
:func:`_results.row`), and writes one Markdown table row per entry of :data:`_results.ROWS`
between the markers ``<!-- performance:begin -->`` and ``<!-- performance:end -->`` of
``README.md``.  A row that no result file holds yet is shown as "not measured".  Whether a
goal is met is judged here, from the numbers and the limits of :data:`_results.ROWS`.

Run from the repository root::

    python benchmarks/readme_table.py          # rewrite the README's table
    python benchmarks/readme_table.py --check  # exit 1 if the README's table is not current
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from _results import RESULTS, ROW_BY_KEY, ROWS, Row

from ftvib.cache import atomic_write_text

README = Path(__file__).resolve().parents[1] / "README.md"
BEGIN = "<!-- performance:begin -->"
END = "<!-- performance:end -->"

HEADER = (
    "| what | ftvib CPU / wall | baseline | baseline CPU / wall | goal | met | measured by |",
    "|---|---|---|---|---|---|---|",
)


def measured_rows(results: Path = RESULTS) -> dict[str, tuple[str, dict[str, Any]]]:
    """``{row key: (result file name, row)}`` of every result file's ``rows``.

    Raises
    ------
    ValueError
        If a row names a key not in :data:`_results.ROWS` or two files hold the same row.
    """
    found: dict[str, tuple[str, dict[str, Any]]] = {}
    for path in sorted(results.glob("*.json")):
        for entry in json.loads(path.read_text(encoding="utf-8")).get("rows", []):
            key = entry["row"]
            if key not in ROW_BY_KEY:
                raise ValueError(f"{path.name}: unknown performance row {key!r}")
            if key in found:
                raise ValueError(f"row {key!r} is in both {found[key][0]} and {path.name}")
            found[key] = (path.name, entry)
    return found


def _seconds(value: float | None) -> str:
    if value is None:
        return "—"
    return f"{value:.3g} s" if value < 100 else f"{value:.0f} s"


def _pair(times: dict[str, Any]) -> str:
    text = f"{_seconds(times.get('cpu_s'))} / {_seconds(times.get('wall_s'))}"
    if times.get("peak_mib") is not None:
        text += f", {times['peak_mib']:.0f} MiB"
    return text


def goal_met(spec: Row, entry: dict[str, Any]) -> bool:
    """Whether ``entry`` meets every limit of ``spec`` (a limit it cannot be judged on fails)."""
    ours, base = entry["ftvib"], entry["baseline"]
    on = "wall_s" if spec.goal_on == "wall" else "cpu_s"
    checks = []
    if spec.goal_seconds is not None:
        checks.append(ours[on] is not None and ours[on] <= spec.goal_seconds)
    if spec.goal_ratio is not None:
        checks.append(
            ours[on] is not None
            and base.get(on) is not None
            and ours[on] <= spec.goal_ratio * base[on]
        )
    if spec.goal_peak_mib is not None:
        peak = ours.get("peak_mib")
        checks.append(peak is not None and peak <= spec.goal_peak_mib)
    return all(checks)


def table(results: Path = RESULTS) -> str:
    """The Markdown table (with its markers) for the result files in ``results``."""
    found = measured_rows(results)
    lines = [BEGIN, *HEADER]
    for spec in ROWS:
        if spec.key not in found:
            cells = [spec.what, "not measured", "—", "—", spec.goal, "—", f"`{spec.command}`"]
        else:
            name, entry = found[spec.key]
            note = f"{entry['statistic']} of {entry['repeats']}"
            cells = [
                spec.what,
                f"{_pair(entry['ftvib'])} ({note})",
                entry["baseline"]["name"],
                _pair(entry["baseline"]),
                spec.goal,
                "yes" if goal_met(spec, entry) else "**no**",
                f"`{spec.command}` → `results/{name}`",
            ]
        lines.append("| " + " | ".join(cells) + " |")
    lines.append(END)
    return "\n".join(lines)


def replace_table(readme: str, new_table: str) -> str:
    """``readme`` with the text from :data:`BEGIN` to :data:`END` replaced by ``new_table``."""
    start, end = readme.find(BEGIN), readme.find(END)
    if start < 0 or end < start:
        raise ValueError(f"README.md has no {BEGIN} ... {END} markers")
    return readme[:start] + new_table + readme[end + len(END) :]


def main(argv: list[str] | None = None) -> int:
    """Rewrite the README's table, or with ``--check`` report whether it is current."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if the table is stale")
    args = parser.parse_args(argv)
    readme = README.read_text(encoding="utf-8")
    current = replace_table(readme, table())
    if args.check:
        if current != readme:
            print(
                "README.md's performance table differs from benchmarks/results/*.json: "
                "run python benchmarks/readme_table.py",
                file=sys.stderr,
            )
            return 1
        return 0
    if current != readme:
        atomic_write_text(README, current)
    return 0


if __name__ == "__main__":
    sys.exit(main())
