"""A truck-like sprung mass on the paper's bridge, compared with the paper's moving force
======================================================================================

The paper's worst case (Table 1: the heavy load of 50 000 kp at 25 m/s with eccentricity
2 m) replaced by a vehicle of the same weight: a 45 t body on a suspension with a bounce
frequency of 2 Hz and 10 % damping over a 5 t unsprung mass (:mod:`ftvib.vehicle`).

Result shown (modes n = 1..8): the vehicle-bridge interaction raises the peak midspan
responses by a few per cent over the moving force of the same weight -- ``w`` by 2.2 %
(29.66 mm against 29.02 mm), ``v`` by 1.1 % and ``theta`` by 3.2 % -- although the vehicle
is only 4 % of the bridge's mass; the contact force varies between 0.94 and 1.08 times the
weight (no loss of contact) and the body's acceleration peaks at 0.84 m/s^2.
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
from matplotlib.figure import Figure

from ftvib import paper_beam
from ftvib.model.units import KP
from ftvib.vehicle import SprungVehicle
from ftvib.vehicle.compare import compare
from ftvib.vehicle.integrate import vehicle_response

#: The paper's heavy load and its worst speed and eccentricity (Table 1).
WEIGHT_KP, SPEED, ECC = 50_000.0, 25.0, 2.0
#: Body and unsprung mass (kg), bounce frequency (Hz), damping ratio of the suspension.
BODY, WHEELS, BOUNCE_HZ, ZETA = 45_000.0, 5_000.0, 2.0, 0.10
MODES = 8


def truck() -> SprungVehicle:
    """The truck-like vehicle, its weight equal to the paper's 50 000 kp."""
    assert math.isclose((BODY + WHEELS) * KP, WEIGHT_KP * KP)
    kv = BODY * (2 * math.pi * BOUNCE_HZ) ** 2
    return SprungVehicle(
        Mv=BODY, kv=kv, cv=2 * ZETA * math.sqrt(kv * BODY), mw=WHEELS, e=ECC, speed=SPEED
    )


def main() -> dict[str, float]:
    """Integrate the passage; return the peak ratios, the vehicle's extremes, the mass ratio
    ``(Mv + mw) / (m l)`` and ``contact_loss`` (1.0 if the contact force became negative)."""
    resp = vehicle_response(paper_beam(), truck(), modes=MODES)
    cmp = compare(resp)
    F, acc = resp.extremes["F"], resp.extremes["acc"]
    return {
        "ratio_w": cmp.peak_ratio("w"),
        "ratio_v": cmp.peak_ratio("v"),
        "ratio_theta": cmp.peak_ratio("theta"),
        "max_w_mm": 1e3 * resp.extremes["w"].max.value,
        "moving_force_max_w_mm": 1e3 * cmp.force.extremes["w"].max.value,
        "F_min_over_weight": F.min.value / resp.vehicle.weight,
        "F_max_over_weight": F.max.value / resp.vehicle.weight,
        "max_abs_acc": max(abs(acc.max.value), abs(acc.min.value)),
        "mass_ratio": (resp.vehicle.Mv + resp.vehicle.mw) / (resp.beam.m * resp.beam.span),
        "contact_loss": float(resp.contact_loss),
    }


def figure() -> Figure:
    """Draw the midspan ``w`` under the truck and the force, and the truck's contact force."""
    resp = vehicle_response(paper_beam(), truck(), modes=MODES)
    force = compare(resp).force
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, layout="constrained")
    top.plot(resp.t, resp.w, label="sprung truck")
    top.plot(force.t, force.w, "--", label="moving force of the same weight")
    top.set_ylabel("w at midspan [m]")
    top.legend()
    bottom.plot(resp.t, resp.F / resp.vehicle.weight)
    bottom.set_ylabel("contact force / weight")
    bottom.set_xlabel("t [s]")
    return fig


if __name__ == "__main__":
    for key, value in main().items():
        print(f"{key:>24} = {value:.6g}")
    figure()
    plt.show()
