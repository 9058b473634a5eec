"""The sprung-mass vehicle against the paper's moving force (Eqs. 17-19) of the same weight.

The moving-force closed form (:func:`ftvib.forced.response.moving_load_response`) with
``P = (Mv + mw) g``, the same eccentricity, speed, section, modes and modal damping of the
beam (the damped closed form when the beam is damped) is the limit of the vehicle model for
a light vehicle (``Mv / (m l) -> 0``); the ratio of the extremes measures the
vehicle-bridge interaction.
"""

from __future__ import annotations

from dataclasses import dataclass

from ftvib.forced.response import Response, moving_load_response, peak
from ftvib.model.beam import MovingLoad
from ftvib.vehicle.integrate import VehicleResponse

#: The bridge quantities compared.
BRIDGE = ("w", "v", "theta")
#: Extremes of the moving force smaller than this fraction of the quantity's peak get no
#: ratio (e.g. the min of theta, about -1e-5 of its max for the paper's bridge).
RATIO_FLOOR = 0.01


@dataclass(frozen=True)
class Comparison:
    """Extremes of the vehicle and of the moving force of the same weight.

    Attributes
    ----------
    vehicle : VehicleResponse
        The integrated response.
    force : Response
        The moving-force closed form (``P = (Mv + mw) g``, the vehicle run's damping).
    """

    vehicle: VehicleResponse
    force: Response

    def table(self) -> dict[str, dict[str, dict[str, float | None]]]:
        """``{q: {kind: {"vehicle", "moving_force", "ratio"}}}`` for ``q`` in w, v, theta.

        ``ratio`` is vehicle over moving force, ``None`` where the moving-force extreme is
        below :data:`RATIO_FLOOR` of that quantity's peak (a ratio of two near-zeros).
        """
        out: dict[str, dict[str, dict[str, float | None]]] = {}
        for q in BRIDGE:
            out[q] = {}
            ext = self.force.extremes[q]
            scale = peak(ext)
            for kind, ex in ext.items():
                a = self.vehicle.extremes[q].of(kind).value
                b = ex.value
                out[q][kind] = {
                    "vehicle": a,
                    "moving_force": b,
                    "ratio": a / b if abs(b) > RATIO_FLOOR * scale and b != 0 else None,
                }
        return out

    def peak_ratio(self, q: str) -> float:
        """Largest ``|q|`` of the vehicle over that of the moving force (nan if the latter is 0)."""
        a, b = peak(self.vehicle.extremes[q]), peak(self.force.extremes[q])
        return a / b if b else float("nan")


def moving_force(resp: VehicleResponse) -> Response:
    """Return the moving-force closed form matching ``resp``.

    Same weight, eccentricity, speed, section, modes, free time and modal damping of the
    beam (``resp.damping``: the damped closed form of Eqs. 17-19 if the beam is damped).
    """
    veh = resp.vehicle
    return moving_load_response(
        resp.beam,
        MovingLoad(P=veh.weight, e=veh.e, speed=veh.speed),
        x=resp.x,
        modes=resp.modes,
        n_times=int((resp.phase == "passage").sum()),
        t_after_exit=resp.t_after_exit,
        damping=resp.damping,
    )


def compare(resp: VehicleResponse) -> Comparison:
    """:class:`Comparison` of ``resp`` with its moving-force closed form."""
    return Comparison(vehicle=resp, force=moving_force(resp))
