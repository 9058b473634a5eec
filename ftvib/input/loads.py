"""The ``[loads]`` table of an input file and the named vehicle presets.

The table's syntax is documented in :mod:`ftvib.loads.axles` and ``docs/convoy.md``.  Presets
come from the package file ``ftvib/data/vehicles.toml`` (each with the code clause that
defines it) and from ``[loads.presets.<name>]`` tables of the input file, which add presets
or replace packaged ones.  Every problem raises :class:`ftvib.model.errors.InputError` naming the
key (``loads.vehicle[2].axles[1].P``; vehicles and axles are counted from 1, as they appear
in the file).

No equation of the paper is implemented here: each axle read here is the paper's moving
load of Eq. (16), a force ``P`` with eccentricity ``e`` (the torque ``e P`` of Eq. 16c),
at an offset ``d`` behind the convoy's front axle (it enters the span at ``d / c``);
:mod:`ftvib.loads.response` superposes their responses, Eqs. (17)-(19).
"""

from __future__ import annotations

import difflib
import tomllib
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from typing import Any

from ftvib.input.fields import quantity, reject_unknown, toml_type
from ftvib.loads.axles import Axle, AxleGroup, Convoy
from ftvib.model.errors import InputError

#: The package-data file of the presets.
PRESETS_RESOURCE = "data/vehicles.toml"

_LOADS_KEYS = ("speed", "vehicle", "presets")
_VEHICLE_KEYS = ("preset", "name", "axles", "e", "gap", "offset", "scale")
_AXLE_KEYS = ("P", "spacing", "e")
_PRESET_KEYS = ("description", "source", "axles")

#: Most vehicles and axles per vehicle accepted (a guard against runaway input).
MAX_VEHICLES = 100
MAX_AXLES = 50


@dataclass(frozen=True)
class Preset:
    """A named axle group.

    Attributes
    ----------
    name, description, source : str
        The name, what it is, and the clause of the code that defines it.
    axles : tuple of Axle
        Loads (N) and offsets from the front axle (m); ``e`` as given (default 0).
    """

    name: str
    description: str
    source: str
    axles: tuple[Axle, ...]


def _quantity(value: object, kind: str, field: str, example: str) -> float:
    return quantity(value, kind, field, f'"{example}"')


def _table(value: object, field: str, hint: str) -> dict[str, Any]:
    if not isinstance(value, dict):
        raise InputError(field, f"must be a table: {hint} (got a TOML {toml_type(value)})")
    return value


def _axles(value: object, field: str, e_default: float | None) -> tuple[Axle, ...]:
    """Parse an array of axle tables -> axles with offsets from the first axle."""
    if not isinstance(value, list) or not value:
        raise InputError(
            field,
            'must be a non-empty array of axles, e.g. [{P = "110 kN"}, '
            '{P = "110 kN", spacing = "1.2 m"}]',
        )
    if len(value) > MAX_AXLES:
        raise InputError(field, f"has {len(value)} axles; at most {MAX_AXLES} allowed")
    out = []
    offset = 0.0
    for i, item in enumerate(value, start=1):
        f = f"{field}[{i}]"
        t = _table(item, f, 'write {P = "110 kN", spacing = "1.2 m"}')
        reject_unknown(f, t, _AXLE_KEYS, "key", prefix=f"{f}.")
        if "P" not in t:
            raise InputError(f"{f}.P", 'missing axle load, e.g. P = "110 kN"')
        P = _quantity(t["P"], "force", f"{f}.P", "110 kN")
        if not P > 0:
            raise InputError(f"{f}.P", f"an axle load must be positive (got {P:g} N)")
        spacing = 0.0
        if "spacing" in t:
            spacing = _quantity(t["spacing"], "length", f"{f}.spacing", "1.2 m")
        elif i > 1:
            raise InputError(
                f"{f}.spacing", 'missing distance to the axle ahead, e.g. spacing = "1.2 m"'
            )
        if i == 1 and spacing != 0:
            raise InputError(f"{f}.spacing", "the front axle has no axle ahead: omit it or 0 m")
        if spacing < 0:
            raise InputError(f"{f}.spacing", f"must be >= 0 m (got {spacing:g} m)")
        offset += spacing
        e = e_default
        if "e" in t:
            e = _quantity(t["e"], "length", f"{f}.e", "1.5 m")
        out.append(Axle(P, 0.0 if e is None else e, offset))
    return tuple(out)


def _preset(name: str, value: object, field: str) -> Preset:
    t = _table(value, field, "write [loads.presets.NAME] with axles = [...]")
    reject_unknown(field, t, _PRESET_KEYS, "key", prefix=f"{field}.")
    if "axles" not in t:
        raise InputError(f"{field}.axles", "missing: a preset needs its axles")
    text = {}
    for key in ("description", "source"):
        v = t.get(key, "")
        if not isinstance(v, str):
            raise InputError(f"{field}.{key}", f"must be a string (got a TOML {toml_type(v)})")
        text[key] = v
    return Preset(
        name, text["description"], text["source"], _axles(t["axles"], f"{field}.axles", None)
    )


@lru_cache(maxsize=1)
def packaged_presets() -> dict[str, Preset]:
    """Return the presets of ``ftvib/data/vehicles.toml``, in file order."""
    text = resources.files("ftvib").joinpath(PRESETS_RESOURCE).read_text(encoding="utf-8")
    doc = tomllib.loads(text)
    return {name: _preset(name, t, f"presets.{name}") for name, t in doc.items()}


def presets(table: object = None) -> dict[str, Preset]:
    """Return the packaged presets updated with a ``[loads.presets]`` table (if given)."""
    out = dict(packaged_presets())
    if table is None:
        return out
    t = _table(table, "loads.presets", "write [loads.presets.NAME] tables")
    for name, value in t.items():
        out[name] = _preset(name, value, f"loads.presets.{name}")
    return out


def lookup_preset(name: object, known: dict[str, Preset], field: str) -> Preset:
    """Return the preset ``name``, or raise an :class:`InputError` suggesting the closest name."""
    if not isinstance(name, str):
        raise InputError(field, f"must be a preset name (got a TOML {toml_type(name)})")
    if name in known:
        return known[name]
    close = difflib.get_close_matches(name, list(known), n=1)
    hint = f"; did you mean {close[0]!r}?" if close else ""
    raise InputError(field, f"unknown preset {name[:40]!r}{hint} (known: {', '.join(known)})")


def _vehicle(item: object, i: int, known: dict[str, Preset], ahead_end: float | None) -> AxleGroup:
    f = f"loads.vehicle[{i}]"
    t = _table(item, f, 'write [[loads.vehicle]] followed by preset = "tandem" or axles = [...]')
    reject_unknown(f, t, _VEHICLE_KEYS, "key", prefix=f"{f}.")
    e = _quantity(t["e"], "length", f"{f}.e", "1.5 m") if "e" in t else None
    if ("preset" in t) == ("axles" in t):
        raise InputError(f, 'give either preset = "NAME" or axles = [...] (exactly one)')
    if "preset" in t:
        p = lookup_preset(t["preset"], known, f"{f}.preset")
        axles = tuple(Axle(a.P, a.e if e is None else e, a.offset) for a in p.axles)
        name = p.name
    else:
        axles = _axles(t["axles"], f"{f}.axles", e)
        name = f"vehicle {i}"
    if "name" in t:
        if not isinstance(t["name"], str) or not t["name"].strip() or len(t["name"]) > 60:
            raise InputError(f"{f}.name", "must be a non-empty string of at most 60 characters")
        name = t["name"]
    scale = t.get("scale", 1.0)
    if isinstance(scale, bool) or not isinstance(scale, (int, float)) or not scale > 0:
        raise InputError(f"{f}.scale", f"must be a number > 0 (got {scale!r})")
    if scale != 1.0:
        axles = tuple(Axle(a.P * scale, a.e, a.offset) for a in axles)
    if "gap" in t and "offset" in t:
        raise InputError(f, "give gap (to the vehicle ahead) or offset (from the front), not both")
    if ahead_end is None:  # the front vehicle defines the front of the convoy
        for key in ("gap", "offset"):
            if key in t:
                raise InputError(
                    f"{f}.{key}", "the first vehicle is the front of the convoy: remove it"
                )
        return AxleGroup(name, axles, 0.0)
    if "offset" in t:
        offset = _quantity(t["offset"], "length", f"{f}.offset", "0 m")
        if offset < 0:
            raise InputError(f"{f}.offset", f"must be >= 0 m (got {offset:g} m)")
        return AxleGroup(name, axles, offset)
    if "gap" not in t:
        raise InputError(
            f"{f}.gap",
            'missing: distance from the last axle ahead, e.g. gap = "10 m" '
            '(or offset = "0 m" for a vehicle beside the first)',
        )
    gap = _quantity(t["gap"], "length", f"{f}.gap", "10 m")
    if gap < 0:
        raise InputError(f"{f}.gap", f"must be >= 0 m (got {gap:g} m)")
    return AxleGroup(name, axles, ahead_end + gap)


def parse_loads(table: object) -> Convoy:
    """Parse the ``[loads]`` table -> :class:`ftvib.loads.axles.Convoy` (see :mod:`ftvib.loads.axles`)."""
    t = _table(table, "loads", 'write [loads] with speed = "20 m/s" and [[loads.vehicle]]')
    reject_unknown("loads", t, _LOADS_KEYS, "key", prefix="loads.")
    known = presets(t.get("presets"))
    speed = None
    if "speed" in t:
        speed = _quantity(t["speed"], "speed", "loads.speed", "20 m/s")
        if not speed > 0:
            raise InputError("loads.speed", f"must be positive (got {speed:g} m/s)")
    items = t.get("vehicle")
    if items is None:
        raise InputError(
            "loads.vehicle", 'missing: add [[loads.vehicle]] with preset = "tandem" or axles'
        )
    if isinstance(items, dict):
        items = [items]
    if not isinstance(items, list) or not items:
        raise InputError("loads.vehicle", "must be an array of tables: write [[loads.vehicle]]")
    if len(items) > MAX_VEHICLES:
        raise InputError("loads.vehicle", f"has {len(items)} vehicles; at most {MAX_VEHICLES}")
    vehicles: list[AxleGroup] = []
    for i, item in enumerate(items, start=1):
        ahead = None if not vehicles else vehicles[-1].offset + vehicles[-1].length
        vehicles.append(_vehicle(item, i, known, ahead))
    return Convoy(tuple(vehicles), speed, known)


def preset_convoy(name: str, known: dict[str, Preset], e: float, speed: float | None) -> Convoy:
    """Return a convoy of one preset vehicle with every axle at eccentricity ``e``."""
    p = lookup_preset(name, known, "--preset")
    axles = tuple(Axle(a.P, e, a.offset) for a in p.axles)
    return Convoy((AxleGroup(p.name, axles, 0.0),), speed, known)
