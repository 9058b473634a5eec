"""A sprung-mass vehicle riding over the modal beam (vehicle-bridge interaction).

The paper (Sec. 2.2, end) notes that a mass-spring vehicle has no analytical solution; here
the coupled equations of the modal beam (Eqs. 17-18 with the contact force instead of ``P``)
and the vehicle are integrated numerically (:mod:`ftvib.vehicle.equations`,
:mod:`ftvib.vehicle.integrate`), and compared with the moving-force closed form
(:mod:`ftvib.vehicle.compare`).

Input table (all quantities ``"<number> <unit>"`` strings, any unit of the right kind)::

    [vehicle]
    mass = "5750 kg"            # sprung (body) mass Mv, > 0            (required)
    stiffness = "1595 kN/m"     # suspension stiffness kv, > 0          (required)
    speed = "100 km/h"          # constant speed c, > 0                 (required)
    damping = "0 N*s/m"         # suspension damping cv, >= 0           (default 0)
    unsprung_mass = "0 kg"      # wheel/axle mass mw on the deck, >= 0  (default 0)
    e = "1 m"                   # eccentricity, the paper's e           (default 0)
    x = "25 m"                  # section of the reported w, v, theta   (default midspan)
    modes = 16                  # half-wave numbers n = 1..modes        (default 16)

Every problem raises :class:`ftvib.model.errors.InputError` naming the key
(``vehicle.stiffness: must be positive``); unknown keys get a did-you-mean hint.
"""

from __future__ import annotations

from ftvib.vehicle.model import G_ACC, SprungVehicle, VehicleInput

__all__ = ["G_ACC", "SprungVehicle", "VehicleInput"]
