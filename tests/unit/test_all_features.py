"""All four optional tables in one input file: ``examples/bridge_all_features.toml``.

Coverage: the example parses with ``[section]``, ``[damping]``, ``[loads]`` and
``[vehicle]``, and its beam is the one computed from ``[section]``; every command that
reads an input file runs on it (in-process through ``ftvib.cli.main.main``, small ``--modes``)
and the damped ones record the config's damping; the four optional report sections build
without failures on the section's beam and say that they use the damping.  Both report
tests inspect one full report (``ftvib report``, about 100 s on 2 cores), built once per
session in this process (``all_features_report`` of ``conftest.py``).  ``ftvib audit``
is not run: it audits the paper's printed inputs (about 35 s) whatever the file.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from cli_tools import run
from report_tools import SessionReport

from ftvib.input.config import load_config
from ftvib.input.section import parse_section
from ftvib.model.beam import paper_beam

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "bridge_all_features.toml"
F = str(EXAMPLE)
DAMPED = {"model": "modal", "ratio": 0.02}


def test_example_has_all_four_tables_and_the_section_beam() -> None:
    import tomllib

    cfg = load_config(F)
    assert None not in (cfg.section, cfg.damping, cfg.loads, cfg.vehicle)
    _, props = parse_section(tomllib.loads(EXAMPLE.read_text(encoding="utf-8"))["section"])
    for key, value in props.items():
        assert getattr(cfg.beam, key) == value, key
    assert cfg.beam.span == 30.0 and cfg.beam.zM < 0  # a U-trough: M below S
    assert cfg.beam.Jz != paper_beam().Jz
    assert cfg.damping.ratio == 0.02
    assert len(cfg.loads.axles) == 6 and {a.e for a in cfg.loads.axles} == {1.75, -1.75}
    assert cfg.vehicle.vehicle.Mv == 22e3 and cfg.vehicle.modes == 8


@pytest.mark.parametrize(
    ("argv", "damped"),
    [
        (["config", "--check", F], None),
        (["section", "--config", F], None),
        (["frequencies", "--config", F], None),
        (["sweep", "--parameter", "Jz", "--steps", "3", "--config", F], None),
        (["table1", "--modes", "4", "--config", F], None),  # the paper's undamped Table 1
        (
            ["response", "--load", "300 kN", "--eccentricity", "1.75 m", "--speed", "22 m/s",
             "--modes", "8", "--config", F],
            True,
        ),
        (
            ["speed-sweep", "--load", "300 kN", "--eccentricity", "1.75 m", "--from", "5 m/s",
             "--to", "50 m/s", "--steps", "4", "--modes", "8", "--config", F],
            True,
        ),
        (["convoy", "--modes", "8", "--config", F], True),
        (
            ["convoy", "--sweep", "--from", "5 m/s", "--to", "50 m/s", "--steps", "4",
             "--modes", "8", "--config", F],
            True,
        ),
        (["vehicle", "--modes", "4", "--config", F], True),
    ],
)  # fmt: skip
def test_every_command_runs_on_the_example(
    argv: list[str], damped: bool | None, capsys: pytest.CaptureFixture[str]
) -> None:
    code, out, err = run(capsys, *argv, "--json")
    # The section's mass centre lies 0.14 m below S: `section` warns about the coupling the
    # paper's model neglects (docs/sections.md); the sweeps' few speeds are too coarse for
    # their resonance peaks, which they say; nothing else may write to stderr.
    assert code == 0, err
    allowed = {"section": "the mass centre", "speed-sweep": "", "convoy": ""}
    for line in err.splitlines():
        assert argv[0] in allowed and line.startswith("ftvib: warning: " + allowed[argv[0]])
        assert argv[0] == "section" or "too coarse for the peak" in line
    data = json.loads(out)
    if damped:
        assert data["damping"] == DAMPED
    if argv[0] in ("convoy", "vehicle"):
        assert data["inputs"]["beam"] == "config [beam] + [section]"
        assert data["inputs"]["damping"] == "config [damping]"
        assert data["inputs"]["config"] == F
    code, out, err = run(capsys, *argv)  # the text output runs too
    assert code == 0 and out


@pytest.mark.slow
@pytest.mark.xdist_group("all_features_report")  # one worker builds the session's report
def test_optional_report_sections_use_the_section_beam_and_the_damping(
    all_features_report: SessionReport,
) -> None:
    """The four sections of the session's report of the example: built, none failed, on the
    section's beam with the config's damping (the steps its ``ReportData`` computed)."""
    from ftvib.reports.content import active_sections

    cfg = load_config(F)
    assert {"crosssection", "damping", "convoy", "vehicle"} <= set(active_sections(cfg))
    data = all_features_report.data
    assert data.beam == cfg.beam
    sections = {s["id"]: s for s in all_features_report.context["sections"]}
    text = {}
    for name in ("crosssection", "damping", "convoy", "vehicle"):
        assert not [f for f in all_features_report.failures if f.startswith(f"{name}:")], name
        text[name] = " ".join(b.get("text", "") for b in sections[name]["blocks"])
    # The sections' computations ran on the beam from [section] with the config's damping.
    convoy = data.step("convoy response", lambda: None)
    vehicle = data.step("sprung-mass vehicle: integration and moving force", lambda: None)
    assert convoy.beam == cfg.beam and convoy.damping == cfg.damping
    assert vehicle.vehicle.beam == cfg.beam and vehicle.force.damping == cfg.damping
    assert "damped by the input's [damping] table (damping ratio 0.02" in text["convoy"]
    assert "damped by the input's [damping] table (damping ratio 0.02" in text["vehicle"]


@pytest.mark.slow
@pytest.mark.xdist_group("all_features_report")
def test_full_report_has_all_four_optional_sections(all_features_report: SessionReport) -> None:
    """``ftvib report`` on the example: every section, none failed (about 100 s); the
    report is the session's (``all_features_report`` of ``conftest.py``, in this process)."""
    from ftvib.reports.content import convoy, crosssection, damping, vehicle

    html = (all_features_report.out / "report.html").read_text(encoding="utf-8")
    for mod in (crosssection, damping, convoy, vehicle):
        assert mod.TITLE in html, mod.TITLE
    assert "could not be computed" not in html
    assert all_features_report.failures == ()
    assert not any("failed" in line for line in all_features_report.progress)
