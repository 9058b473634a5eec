"""``ftvib config``: print the default input file, or check one.

``ftvib config --show`` prints the embedded default (the paper's bridge, Sec. 3.1) as TOML;
``ftvib config --show > my.toml`` followed by ``--config my.toml`` gives the same beam.
``ftvib config --check FILE`` validates a file and prints the beam in SI and in the paper's
technical units (kp, m, s).
"""

from __future__ import annotations

import argparse
import sys

from ftvib.cli.options import add_json_argument, print_json
from ftvib.input.config import Config, default_config_text, load_config
from ftvib.model.beam import ASSUMED_FIELDS, BEAM_FIELDS
from ftvib.model.units import SI_UNITS, registry


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``config`` parser."""
    p = sub.add_parser(
        "config",
        help="print the default input file or check one",
        description=__doc__.splitlines()[0].split(": ", 1)[1],
    )
    group = p.add_mutually_exclusive_group(required=True)
    group.add_argument(
        "--show", action="store_true", help="print the default input file (the paper's bridge)"
    )
    group.add_argument(
        "--check", metavar="FILE", help="validate FILE and print its beam in SI and technical units"
    )
    add_json_argument(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Print the default TOML or the checked beam; return 0."""
    if args.show:
        if args.json:
            config = load_config(None)
            print_json({"source": config.source_name, "toml": config.source_text})
        else:
            sys.stdout.write(default_config_text())
        return 0
    config = load_config(args.check)
    if args.json:
        print_json(_as_json(config))
    else:
        sys.stdout.write(_as_text(config))
    return 0


def _rows(config: Config) -> list[tuple[str, float, str, float, str, str]]:
    ureg = registry()
    rows = []
    for key, (kind, unit, meaning) in BEAM_FIELDS.items():
        value = getattr(config.beam, key)
        technical = float(ureg.Quantity(value, SI_UNITS[kind]).to(unit).magnitude)
        si = SI_UNITS[kind].replace("**", "^")
        rows.append((key, value, si, technical, unit, meaning))
    return rows


def _as_text(config: Config) -> str:
    lines = [
        f"ok: {config.source_name}",
        f"sha256: {config.sha256}",
        f"title: {config.title}",
        "",
        f"{'field':<7} {'SI':<24} {'technical':<24} meaning",
    ]
    for key, value, si, technical, unit, meaning in _rows(config):
        note = " (not printed by the paper)" if key in ASSUMED_FIELDS else ""
        si_text, technical_text = f"{_num(value)} {si}", f"{_num(technical)} {unit}"
        lines.append(f"{key:<7} {si_text:<24} {technical_text:<24} {meaning}{note}")
    lines.append(f"{'CS':<7} {f'{_num(config.beam.CS)} m^6':<24} {'':<24} CM + zM^2 Jz")
    if config.supports is not None:
        lines.append(f"supports: {config.supports.describe()}")
    if config.model is not None:
        model = config.model.as_dict()
        terms = ", ".join(model["terms"]) or "none (the paper's model)"  # type: ignore[arg-type]
        data = ", ".join(f"{k} = {_num(v)}" for k, v in model.items() if isinstance(v, float))
        taken = model["from_section"]
        lines.append(f"model: terms {terms}; {data} (SI)")
        if taken:
            lines.append(f"model: from [section]: {', '.join(taken)}")  # type: ignore[arg-type]
    return "\n".join(lines) + "\n"


def _num(x: float) -> str:
    """Ten significant digits, in the shorter of fixed and exponent notation."""
    fixed = f"{x:.10g}"
    mantissa, exponent = f"{x:.9e}".split("e")
    scientific = f"{mantissa.rstrip('0').rstrip('.')}e{int(exponent):+03d}"
    return min(fixed, scientific, key=len)


def _as_json(config: Config) -> dict[str, object]:
    out: dict[str, object] = {
        "source": config.source_name,
        "sha256": config.sha256,
        "title": config.title,
        "beam_si": {key: value for key, value, *_ in _rows(config)},
        "si_units": {key: si for key, _v, si, *_ in _rows(config)},
        "beam_technical": {
            key: {"value": technical, "unit": unit}
            for key, _v, _s, technical, unit, _m in _rows(config)
        },
        "assumed": list(ASSUMED_FIELDS),
    }
    if config.supports is not None:
        out["supports"] = {
            "left": config.supports.left,
            "right": config.supports.right,
            "spans_m": list(config.supports.spans),
        }
    if config.model is not None:
        out["model"] = config.model.as_dict()
    return out
