"""``ftvib section``: cross-section properties computed from the [section] table.

Prints the thin-walled properties of the section (area, centroid S, shear centre M,
``Jy, Jz, Jd, CM, zM``), the beam fields it gives in SI and in the paper's technical units,
the mass per length and polar mass moment ``ThetaM`` about S with the non-structural
masses, and where the mass centre lies (the paper's model puts it at S).  ``--check``
also computes the true solid section by finite elements (``sectionproperties``, optional:
``pip install ftvib[sections]``) on a mesh refined to convergence, and prints the relative
differences beside the order ``t/b`` that thin-walled theory neglects
(:mod:`ftvib.checks.section_fe`).

No equation of the paper is implemented here: the printed beam fields ``Jy, Jz, Jd, CM,
zM, m, ThetaM`` are the coefficients of the paper's Eqs. (4a-c) and (5a-c), computed by
:mod:`ftvib.crosssection`.

``--json`` prints ``{"source", "shape", "dimensions", "properties", "beam", "mass",
"warnings", "check"}`` (values in SI; ``check`` is ``null`` without ``--check``, else
:meth:`~ftvib.checks.section_fe.SectionCheck.as_dict`).
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from ftvib.checks.section_fe import CONVERGED, SectionCheck, compare
from ftvib.cli.options import add_config_argument, add_json_argument, print_json
from ftvib.crosssection import SectionInput
from ftvib.free.mass_centre import mass_centre_shift
from ftvib.input.config import Config, load_config
from ftvib.model.beam import BEAM_FIELDS
from ftvib.model.errors import InputError
from ftvib.model.units import SI_UNITS, registry

#: Coupled modes ``n = 1..`` whose frequencies with the neglected coupling are printed.
SHIFT_MODES = 3


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``section`` parser."""
    p = sub.add_parser(
        "section",
        help="cross-section properties from the [section] table",
        description=__doc__.splitlines()[0].split(": ", 1)[1],
    )
    add_config_argument(p)
    p.add_argument(
        "--check",
        action="store_true",
        help="compare with a finite-element analysis (needs: pip install ftvib[sections])",
    )
    add_json_argument(p)
    p.set_defaults(func=run)


def load_section(path: str | None) -> tuple[Config, SectionInput]:
    """Load the input file and its section; InputError if it has no ``[section]`` table."""
    config = load_config(path)
    if config.section is None:
        raise InputError(
            "--config",
            f"{config.source_name} has no [section] table (see docs/sections.md for its keys)",
        )
    return config, config.section


def run(args: argparse.Namespace) -> int:
    """Print the section's properties; return 0."""
    config, section = load_section(args.config)
    check: SectionCheck | None = None
    if args.check:
        check = compare(section.props)
    if args.json:
        print_json(_as_json(config, section, check))
    else:
        sys.stdout.write(_as_text(config, section, check))
    return 0


def _technical(key: str, value: float) -> tuple[str, float]:
    kind, unit, _ = BEAM_FIELDS[key]
    return unit, float(registry().Quantity(value, SI_UNITS[kind]).to(unit).magnitude)


def _as_json(config: Config, section: SectionInput, check: SectionCheck | None) -> dict[str, Any]:
    p, mass = section.props, section.mass
    return {
        "source": config.source_name,
        "shape": section.shape,
        "dimensions": section.dimensions,
        "properties": {
            "A": p.A,
            "yS": p.yS,
            "zS": p.zS,
            "yM": p.yM,
            "zM_coord": p.zM_coord,
            "Jy_own": p.Jy_own,
            "Jz_own": p.Jz_own,
            "CM_secondary": p.CM_secondary,
            "max_t_over_b": p.max_t_over_b,
        },
        "beam": config.beam.as_dict(),
        "mass": {
            "density": section.density,
            "steel_m": mass.steel_m,
            "steel_ThetaM": mass.steel_ThetaM,
            "extras": [
                {"name": x.name, "mass": x.mass, "z": x.z, "y": x.y, "polar": x.polar}
                for x in section.extras
            ],
            "zG": mass.zG,
            "offset": mass.offset,
            "coupling": section.coupling,
        },
        "warnings": list(section.warnings),
        "check": None if check is None else check.as_dict(),
    }


def _as_text(config: Config, section: SectionInput, check: SectionCheck | None) -> str:
    p, mass, beam = section.props, section.mass, config.beam
    out = [
        f"section: {section.shape} from {config.source_name} ({len(p.plates)} plates, "
        "thin-walled centre-line theory)",
        f"area A = {p.A:.6g} m^2; centroid S at (y, z) = ({p.yS:.6g}, {p.zS:.6g}) m; "
        f"shear centre M at ({p.yM:.6g}, {p.zM_coord:.6g}) m",
        "",
        f"{'field':<7} {'SI':<26} {'technical':<26} meaning",
    ]
    for key in ("Jy", "Jz", "Jd", "CM", "zM", "m", "ThetaM"):
        value = getattr(beam, key)
        unit, tech = _technical(key, value)
        si = f"{value:.6g} {SI_UNITS[BEAM_FIELDS[key][0]].replace('**', '^')}"
        out.append(f"{key:<7} {si:<26} {f'{tech:.6g} {unit}':<26} {BEAM_FIELDS[key][2]}")
    out += [
        f"(zM > 0: M above S.  Jy, Jz include the plates' own L t^3/12 = {p.Jy_own:.3g}, "
        f"{p.Jz_own:.3g} m^4; CM includes secondary warping {p.CM_secondary:.3g} m^6)",
        "",
        f"mass: steel {mass.steel_m:.6g} kg/m (density {section.density:g} kg/m^3)"
        + "".join(f", {x.name} {x.mass:.6g} kg/m at z = {x.z:.4g} m" for x in section.extras),
        f"mass centre G at z = {mass.zG:.6g} m, {mass.offset:+.4g} m above S "
        f"(d sqrt(m/ThetaM) = {section.coupling:+.3g}; the paper's model puts G at S)",
    ]
    model = config.model
    if model is not None and "mass_centre" in model.names:
        origin = "the section's" if "mass_centre" in model.from_section else "given"
        out.append(
            f"coupled frequencies (rad/s) of the paper's model / of the model in force "
            f"([model] mass_centre = {model.mass_centre:.6g} m, {origin}; the model's own "
            "frequencies, as ftvib frequencies computes them):"
        )
        shifts = mass_centre_shift(beam, float(model.mass_centre or 0.0), SHIFT_MODES)
    elif mass.offset != 0:
        out.append("coupled frequencies (rad/s) without / with the neglected coupling m d:")
        shifts = mass_centre_shift(beam, mass.offset, SHIFT_MODES)
    else:
        shifts = []
    for n, lo, hi, lo_d, hi_d in shifts:
        out.append(
            f"  n = {n}: {lo:.5g} / {lo_d:.5g} ({100 * (lo_d / lo - 1):+.2f} %), "
            f"{hi:.5g} / {hi_d:.5g} ({100 * (hi_d / hi - 1):+.2f} %)"
        )
    out += [f"warning: {w}" for w in section.warnings]
    if check is not None:
        state = "converged" if check.converged else "NOT converged"
        out += [
            "",
            "finite-element check (sectionproperties) on the true solid (plates with their "
            "overlaps and corner blocks):",
            f"  mesh {state} after {check.refinements} refinements ({check.elements} triangles, "
            f"largest {check.mesh_area:.3g} m^2; Jd, CM, zM changed < "
            f"{100 * CONVERGED:g} % in the last one)",
            f"  thin-walled theory predicts differences of order t/b = {check.t_over_b:.3g} "
            f"({100 * check.t_over_b:.2g} %)",
            f"  {'':<3} {'thin-walled':<14} {'FE':<14} {'difference':<22} in units of t/b",
        ]
        for c in check:
            scale = " of the depth" if c.name == "zM" else ""
            ratio = c.rel / check.t_over_b
            out.append(
                f"  {c.name:<3} {c.thin:<14.6g} {c.fe:<14.6g} {f'{100 * c.rel:+.3f} %{scale}':<22} "
                f"{ratio:+.2f}"
            )
    return "\n".join(out) + "\n"
