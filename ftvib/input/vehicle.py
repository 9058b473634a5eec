"""The ``[vehicle]`` table of an input file, read into a :class:`~ftvib.vehicle.model.VehicleInput`.

The keys, their units and defaults are :data:`ftvib.vehicle.model.VEHICLE_KEYS`; the syntax
is in :mod:`ftvib.vehicle`.
"""

from __future__ import annotations

from ftvib.input.fields import quantity, reject_unknown
from ftvib.model.errors import InputError
from ftvib.vehicle.model import (
    MAX_MODES,
    OPTION_KEYS,
    REQUIRED_KEYS,
    VEHICLE_KEYS,
    SprungVehicle,
    VehicleInput,
)


def parse_vehicle(table: object) -> VehicleInput:
    """Parse the ``[vehicle]`` table of an input file (syntax: :mod:`ftvib.vehicle`).

    Raises
    ------
    InputError
        Naming the key: ``vehicle.stiffness: must be positive``, unknown keys with a
        did-you-mean hint, missing keys, bare numbers without a unit.
    """
    if not isinstance(table, dict):
        raise InputError(
            "vehicle", "must be a table: write [vehicle] followed by key = value lines"
        )
    reject_unknown("vehicle", table, (*VEHICLE_KEYS, *OPTION_KEYS), "key", prefix="vehicle.")
    missing = [k for k in REQUIRED_KEYS if k not in table]
    if missing:
        example = ", ".join(f'{k} = "{VEHICLE_KEYS[k][2]}"' for k in missing)
        field = f"vehicle.{missing[0]}" if len(missing) == 1 else "vehicle"
        raise InputError(field, f"missing key{'s' if len(missing) > 1 else ''}; e.g. {example}")
    values: dict[str, float] = {}
    for key, (attr, kind, example, _meaning) in VEHICLE_KEYS.items():
        if key in table:
            values[attr] = _quantity(table[key], key, kind, example)
    vehicle = SprungVehicle(**values)
    x = None
    if "x" in table:
        x = _quantity(table["x"], "x", "length", "25 m")
        if x < 0:
            raise InputError("vehicle.x", "must be a section in [0, span] m")
    modes = None
    if "modes" in table:
        modes = table["modes"]
        if isinstance(modes, bool) or not isinstance(modes, int) or not 1 <= modes <= MAX_MODES:
            raise InputError(
                "vehicle.modes", f"must be an integer from 1 to {MAX_MODES} (got {modes!r})"
            )
    return VehicleInput(vehicle=vehicle, x=x, modes=modes)


def _quantity(value: object, key: str, kind: str, example: str) -> float:
    return quantity(value, kind, f"vehicle.{key}", f'{key} = "{example}"')
