"""The model: the beam and the moving load in SI units, units, errors, shared validators.

* :mod:`~ftvib.model.beam`: :class:`~ftvib.model.beam.Beam` (the paper's Sec. 2 properties),
  :class:`~ftvib.model.beam.MovingLoad` (Eq. 16), the paper's bridge;
* :mod:`~ftvib.model.supports`: :class:`~ftvib.model.supports.Supports`, the end supports and
  spans (the paper's forks, Eq. 12, and the other kinds);
* :mod:`~ftvib.model.units`: the pint registry with the paper's technical units (kp);
* :mod:`~ftvib.model.errors`: :class:`~ftvib.model.errors.InputError`, naming the field at fault;
* :mod:`~ftvib.model.validate`: validation of integer options (counts, digits, steps).

The lowest room of the solver stage: imports nothing of ftvib but these modules.
"""
