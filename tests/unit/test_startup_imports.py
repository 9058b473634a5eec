"""Light commands import only what they use (issue: start-up cost of a warm command).

Coverage: ``ftvib --help``, ``ftvib frequencies`` and ``ftvib response``, run once in the
test's process (which generates their kernels in the session's cache folder and reads their
quantity texts) and then in a fresh interpreter that lists the heavy libraries it imported: none of SymPy, matplotlib, Jinja or latex2mathml
ever, no SciPy for these commands, and no pint once the quantity texts have been read
once (:mod:`ftvib.model.unit_memo`).  The memo returns exactly what pint computed: the
fresh run prints the same text as the first.
"""

from __future__ import annotations

import subprocess
import sys

import pytest

from ftvib.cli.main import main

#: Never imported by a light command.
HEAVY = ("sympy", "matplotlib", "jinja2", "latex2mathml", "scipy")

MOVING = ["--load", "1500 kp", "--eccentricity", "1 m", "--speed", "20 m/s"]

_PROBE = """
import sys
from ftvib.cli.main import main
try:
    code = main(sys.argv[1:])
except SystemExit as exc:
    code = exc.code
sys.stdout.flush()
print("\\nIMPORTED", *sorted({m.split(".")[0] for m in sys.modules}))
raise SystemExit(code)
"""


def _run(argv: list[str]) -> tuple[str, set[str]]:
    run = subprocess.run(
        [sys.executable, "-c", _PROBE, *argv], capture_output=True, text=True, timeout=600
    )
    assert run.returncode == 0, run.stderr[-500:]
    output, _, imported = run.stdout.rpartition("\nIMPORTED")
    return output, set(imported.split())


@pytest.mark.parametrize(
    "argv", [["--help"], ["frequencies"], ["response", *MOVING]], ids=["help", "freq", "resp"]
)
def test_light_commands_import_no_heavy_library(
    argv: list[str], capsys: pytest.CaptureFixture[str]
) -> None:
    try:  # in this process: generates the kernels and reads the quantity texts once
        main(argv)
    except SystemExit:
        pass
    warm = capsys.readouterr().out
    output, imported = _run(argv)
    assert not imported & {*HEAVY, "pint"}
    assert output == warm


def test_a_new_quantity_text_still_goes_through_pint() -> None:
    # A text not seen before (a speed nobody used) is parsed by pint, and remembered.
    argv = ["response", *MOVING[:4], "--speed", "20.125 m/s"]
    first, imported = _run(argv)
    assert "pint" in imported
    second, imported = _run(argv)
    assert "pint" not in imported and second == first
