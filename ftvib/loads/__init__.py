"""Several moving loads: axles, axle groups and convoys, superposed on Eqs. (16)-(19).

* :mod:`~ftvib.loads.axles`: :class:`~ftvib.loads.axles.Axle`,
  :class:`~ftvib.loads.axles.AxleGroup`, :class:`~ftvib.loads.axles.Convoy`;
* :mod:`~ftvib.loads.response`: the superposed response of one passage;
* :mod:`~ftvib.loads.speed_sweep`: its extremes and amplification over speeds.

Imports the model, :mod:`ftvib.forced` and :mod:`ftvib.free`.
"""
