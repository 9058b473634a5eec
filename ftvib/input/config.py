"""TOML input files: the beam of the paper's Sec. 2-3 and the report title.

An input file has one required table and one optional table::

    [beam]                      # exactly these ten keys, each "<number> <unit>"
    span = "50 m"
    E = "2.1e10 kp/m^2"         # any unit of the right dimension: "2.1e6 kp/cm^2", "206 GPa"
    G = "8.1e9 kp/m^2"
    Jy = "0.277 m^4"
    Jz = "1.654 m^4"
    Jd = "6e-5 m^4"
    CM = "0.88 m^6"
    zM = "1.376 m"
    m = "2512 kp*s^2/m^2"
    ThetaM = "1476.6 kp*s^2"

    [report]
    title = "..."               # optional, at most 200 characters
    at = "35 m"                 # optional, with [supports]: the report's point of interest

The optional tables beyond the paper (``[section]``, ``[damping]``, ``[loads]``, ``[vehicle]``,
``[supports]``, ``[model]``) are parsed by their own modules of :mod:`ftvib.input`; with ``spans`` in
``[supports]`` the span is their total and ``[beam]`` has no ``span`` key.

The unit kind of each key is :data:`ftvib.model.beam.BEAM_FIELDS`; values are converted to SI by
:func:`ftvib.model.units.parse_quantity` and checked by :class:`ftvib.model.beam.Beam`.  Every problem
raises :class:`ftvib.model.errors.InputError` naming the field (``beam.Jz``, ``report.title``, or
``config`` for the file as a whole).  The embedded default, ``ftvib/data/paper_bridge.toml``,
is the paper's bridge (Sec. 3.1) and gives exactly :func:`ftvib.model.beam.paper_beam`.
"""

from __future__ import annotations

import hashlib
import stat
import tomllib
from dataclasses import dataclass
from fractions import Fraction
from importlib import resources
from pathlib import Path
from typing import Any

from ftvib.input.damping import parse_damping
from ftvib.input.fields import names, quantity, reject_unknown, toml_type
from ftvib.input.loads import parse_loads
from ftvib.input.model import check_model, parse_model
from ftvib.input.section import parse_section
from ftvib.input.supports import parse_point, parse_spans, parse_supports
from ftvib.input.vehicle import parse_vehicle
from ftvib.model.beam import ASSUMED_FIELDS, BEAM_FIELDS, Beam
from ftvib.model.errors import InputError
from ftvib.model.supports import Supports
from ftvib.model.terms import ModelTerms
from ftvib.model.units import SI_UNITS, exact_quantity, registry

#: Largest input file accepted, in bytes.
MAX_FILE_BYTES = 1_000_000

#: Longest report title accepted, in characters.
MAX_TITLE_CHARS = 200

#: Title used when a file has no ``[report]`` table or no ``title`` in it.
DEFAULT_TITLE = "Flexural-torsional vibration of a thin-walled beam under an eccentric moving load"

#: The package-data file holding the default input (the paper's bridge).
DEFAULT_RESOURCE = "data/paper_bridge.toml"

#: ``source_name`` of the embedded default.
DEFAULT_NAME = "<default: ftvib/data/paper_bridge.toml>"

_TABLES = {
    "beam": "the beam (required)",
    "report": "report options (optional)",
    "section": "cross-section geometry (optional; replaces Jy, Jz, Jd, CM, zM, m, ThetaM of [beam])",
    "damping": "modal damping ratios (optional; default undamped as in the paper)",
    "loads": "axle groups and convoys (optional)",
    "vehicle": "a sprung-mass vehicle (optional)",
    "supports": "end supports and spans (optional; default one span with fork supports)",
    "model": "energy terms beyond the paper's model (optional; default the paper's model)",
}
#: The [beam] keys a [section] table computes (the beam then gives only span, E and G).
SECTION_FIELDS = ("Jy", "Jz", "Jd", "CM", "zM", "m", "ThetaM")
_REPORT_KEYS = ("title", "at")


@dataclass(frozen=True)
class Config:
    """A validated input file.

    Attributes
    ----------
    beam : Beam
        The beam in SI units.
    title : str
        The report title.
    source_text : str
        The TOML text the beam was read from (for the report's reproducibility appendix).
    source_name : str
        Where the text came from: a file path or :data:`DEFAULT_NAME`.
    section, damping, loads, vehicle, supports, model : object or None
        The optional tables beyond the paper, each parsed by its own module
        (:func:`ftvib.input.section.parse_section`, :func:`ftvib.input.damping.parse_damping`,
        :func:`ftvib.input.loads.parse_loads`, :func:`ftvib.input.vehicle.parse_vehicle`, which returns a
        :class:`ftvib.vehicle.VehicleInput`, :func:`ftvib.input.supports.parse_supports` and
        :func:`ftvib.input.model.parse_model`).
    """

    beam: Beam
    title: str
    source_text: str
    source_name: str
    #: The ``[section]`` table (:class:`ftvib.crosssection.SectionInput`), or ``None``.
    section: Any = None
    #: The ``[damping]`` table (:class:`ftvib.forced.damping.Damping`), or ``None`` (undamped).
    damping: Any = None
    #: The ``[loads]`` table (:class:`ftvib.loads.axles.Convoy`), or ``None``.
    loads: Any = None
    #: The ``[vehicle]`` table (:class:`ftvib.vehicle.VehicleInput`), or ``None``.
    vehicle: Any = None
    #: The ``[supports]`` table (:class:`ftvib.model.supports.Supports`), or ``None`` (the paper's
    #: single span with fork supports).
    supports: Supports | None = None
    #: The ``[model]`` table (:class:`ftvib.model.terms.ModelTerms`), or ``None`` (the paper's
    #: energy functional).
    model: ModelTerms | None = None
    #: ``[report] at`` in m (:func:`ftvib.input.supports.parse_point`), or ``None``: the
    #: report's point of interest on a beam with ``[supports]``.
    report_at: float | None = None

    @property
    def sha256(self) -> str:
        """SHA-256 hex digest of :attr:`source_text` encoded as UTF-8."""
        return hashlib.sha256(self.source_text.encode("utf-8")).hexdigest()


def default_config_text() -> str:
    """Return the embedded default input file (the paper's bridge, with comments)."""
    return resources.files("ftvib").joinpath(DEFAULT_RESOURCE).read_text(encoding="utf-8")


def load_config(path: str | Path | None) -> Config:
    """Read and validate an input file.

    Parameters
    ----------
    path
        A TOML file, or ``None`` for the embedded default (the paper's bridge).

    Raises
    ------
    InputError
        With field ``config`` if the file is missing, unreadable, too large, empty, binary,
        not UTF-8 or not TOML; with the offending key otherwise.
    """
    if path is None:
        return parse_config(default_config_text(), DEFAULT_NAME)
    path = Path(path)
    name = shown_name(path)  # for messages; the Config keeps the whole path
    try:
        mode = path.stat().st_mode
    except FileNotFoundError:
        raise InputError("config", f"file not found: {name}") from None
    except OSError as exc:
        raise InputError("config", f"cannot read {name}: {exc.strerror or exc}") from None
    if stat.S_ISDIR(mode):
        raise InputError("config", f"{name} is a directory, not a TOML file")
    if not stat.S_ISREG(mode):
        raise InputError("config", f"{name} is not a regular file (a pipe, device or socket)")
    try:
        with path.open("rb") as fh:
            data = fh.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise InputError("config", f"cannot read {name}: {exc.strerror or exc}") from None
    if len(data) > MAX_FILE_BYTES:
        raise InputError("config", f"{name} is larger than {MAX_FILE_BYTES} bytes")
    if b"\x00" in data:
        raise InputError("config", f"{name} is a binary file, not TOML text")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        raise InputError(
            "config", f"{name} is not UTF-8 text (byte 0x{data[exc.start]:02x} on line {line})"
        ) from None
    return parse_config(text.removeprefix("\ufeff"), str(path))


def shown_name(path: str | Path, limit: int = 120) -> str:
    """Return a file name for messages: at most ``limit`` characters (its end, after ``...``)."""
    name = str(path)
    return name if len(name) <= limit else "..." + name[-(limit - 3) :]


def parse_config(text: str, name: str) -> Config:
    """Validate TOML text and build the :class:`Config`.

    Parameters
    ----------
    text
        The TOML document.
    name
        Where it came from (used in messages and kept as ``source_name``).

    Raises
    ------
    InputError
        Naming the offending field: ``config`` for the document as a whole, ``beam``,
        ``beam.<key>``, ``report`` or ``report.title``.
    """
    shown = shown_name(name)
    if len(text.encode("utf-8", errors="surrogatepass")) > MAX_FILE_BYTES:
        raise InputError("config", f"{shown} is larger than {MAX_FILE_BYTES} bytes")
    if "\x00" in text:
        raise InputError("config", f"{shown} is a binary file, not TOML text")
    if not text.strip():
        raise InputError("config", f"{shown} is empty (it needs a [beam] table)")
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InputError("config", f"{shown} is not valid TOML: {str(exc)[:80]}") from None
    except RecursionError:
        raise InputError("config", f"{shown}: nested too deeply") from None
    return parse_tables(doc, text, name)


def parse_tables(doc: dict[str, Any], text: str, name: str) -> Config:
    """Validate the tables of an input file (parsed TOML, or the same as Python dicts).

    Parameters
    ----------
    doc
        ``{table name: {key: value}}``, as :func:`tomllib.loads` returns it.
    text
        The source text, kept as ``source_text``.
    name
        Where it came from (used in messages and kept as ``source_name``).

    Raises
    ------
    InputError
        Naming the offending field, as :func:`parse_config` does.
    """
    shown = shown_name(name)
    if not doc:
        raise InputError("config", f"{shown} is empty (it needs a [beam] table)")
    reject_unknown("config", doc, tuple(_TABLES), "table", prefix="")
    if "beam" not in doc:
        raise InputError("beam", f"{shown} has no [beam] table")
    section = None
    computed: dict[str, float] = {}
    if "section" in doc:
        section, computed = parse_section(doc["section"])
    spans = parse_spans(doc["supports"]) if "supports" in doc else None
    beam = _parse_beam(doc["beam"], computed, spans)
    report = doc.get("report", {})
    title = _parse_report(report)
    extras: dict[str, Any] = {}
    if "damping" in doc:
        extras["damping"] = parse_damping(doc["damping"])
    if "loads" in doc:
        extras["loads"] = parse_loads(doc["loads"])
    if "vehicle" in doc:
        extras["vehicle"] = parse_vehicle(doc["vehicle"])
    if "supports" in doc:
        extras["supports"] = parse_supports(doc["supports"], beam.span)
    if "model" in doc:
        extras["model"] = parse_model(doc["model"], section)
        check_model(beam, extras["model"])
    if "at" in report:
        extras["report_at"] = parse_point(report["at"], extras.get("supports"), "report.at")
    return Config(
        beam=beam, title=title, source_text=text, source_name=name, section=section, **extras
    )


def _parse_beam(
    table: object,
    computed: dict[str, float] | None = None,
    spans: tuple[tuple[float, ...], Fraction] | None = None,
) -> Beam:
    """Parse the ``[beam]`` table; keys in ``computed`` (from ``[section]``) must not be repeated.

    With ``spans`` (the lengths and exact total of ``[supports]``'s ``spans``) the span is their
    total and ``[beam]`` must not give one.
    """
    computed = dict(computed or {})
    if not isinstance(table, dict):
        raise InputError("beam", "must be a table: write [beam] followed by key = value lines")
    exact = {}
    if spans is not None:
        if "span" in table:
            raise InputError(
                "beam.span",
                "is given by [supports] spans; remove it from [beam] (or remove spans)",
            )
        computed["span"] = float(spans[1])  # correctly rounded total
        exact["span"] = spans[1]
    twice = [k for k in table if k in computed]
    if twice:
        raise InputError(
            f"beam.{twice[0]}",
            "is computed from [section]; remove it from [beam] (or remove [section])",
        )
    own = tuple(k for k in BEAM_FIELDS if k not in computed)
    reject_unknown("beam", table, own, "key", prefix="beam.")
    missing = [k for k in own if k not in table]
    if missing:
        field = f"beam.{missing[0]}" if len(missing) == 1 else "beam"
        example = ", ".join(f'{k} = "{_example(k)}"' for k in missing[:3])
        raise InputError(
            field, f"missing key{'s' if len(missing) > 1 else ''} {names(missing)}; e.g. {example}"
        )
    values: dict[str, float] = dict(computed)
    for key in own:
        values[key] = _parse_value(table[key], key, BEAM_FIELDS[key][0])
        exact[key] = exact_quantity(table[key], BEAM_FIELDS[key][0], f"beam.{key}")
    return Beam(**values, exact=exact)


def _parse_value(value: object, key: str, kind: str) -> float:
    unit = BEAM_FIELDS[key][1]
    example = f'{key} = "{value if isinstance(value, (int, float)) else 1} {unit}"'
    return quantity(
        value, kind, f"beam.{key}", f"{example} (SI: {SI_UNITS[kind]})", f"with a unit of {kind}"
    )


def _parse_report(table: object) -> str:
    if not isinstance(table, dict):
        raise InputError("report", 'must be a table: write [report] followed by title = "..."')
    reject_unknown("report", table, _REPORT_KEYS, "key", prefix="report.")
    if "title" not in table:
        return DEFAULT_TITLE
    return check_title(table["title"])


def check_title(title: object) -> str:
    """Return ``title`` if it is a usable report title.

    Raises
    ------
    InputError
        With field ``report.title`` if it is not a non-empty one-line string of at most
        :data:`MAX_TITLE_CHARS` characters.
    """
    if not isinstance(title, str):
        raise InputError("report.title", f"must be a string (got a TOML {toml_type(title)})")
    if not title.strip():
        raise InputError("report.title", "must not be empty")
    if len(title) > MAX_TITLE_CHARS:
        raise InputError(
            "report.title", f"is {len(title)} characters long; at most {MAX_TITLE_CHARS} allowed"
        )
    bad = [c for c in title if ord(c) < 32 or 127 <= ord(c) < 160]
    if bad:
        raise InputError(
            "report.title", f"must be one line without control characters ({bad[0]!r})"
        )
    return title


def beam_to_toml(beam: Beam, title: str) -> str:
    """Write a beam as an input file that :func:`parse_config` reads back exactly.

    Values are written in SI with the shortest round-tripping ``repr``, so
    ``parse_config(beam_to_toml(b, t), ...).beam == b`` holds bit for bit; a comment on each
    line gives the value in the paper's technical unit.
    """
    title = check_title(title)
    ureg = registry()
    lines = [
        "# ftvib input file (written by ftvib.input.config.beam_to_toml).",
        "# Values in SI; the comments give the paper's technical units (1 kp = 9.80665 N).",
        f"# {' and '.join(ASSUMED_FIELDS)} are not printed by the paper; its bridge's values of",
        "# them (`ftvib config --show`) are ASSUMPTIONS.",
        "",
        "[beam]",
    ]
    for key, (kind, unit, meaning) in BEAM_FIELDS.items():
        value = getattr(beam, key)
        si = SI_UNITS[kind].replace("**", "^")
        technical = ureg.Quantity(value, SI_UNITS[kind]).to(unit).magnitude
        entry = f'{key} = "{value!r} {si}"'
        note = " (not printed by the paper)" if key in ASSUMED_FIELDS else ""
        lines.append(f"{entry:<34} # = {technical:.8g} {unit}: {meaning}{note}")
    lines += ["", "[report]", f"title = {_toml_string(title)}", ""]
    return "\n".join(lines)


def _example(key: str) -> str:
    return f"1 {BEAM_FIELDS[key][1]}"


def _toml_string(text: str) -> str:
    """Quote ``text`` as a TOML basic string (titles carry no control characters)."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'
