"""Input files: the TOML config and each of its tables, read into the model's types.

* :mod:`~ftvib.input.config`: the file, its ``[beam]`` and ``[report]`` tables, and the
  dispatch to the optional tables (:class:`~ftvib.input.config.Config`);
* :mod:`~ftvib.input.fields`: the checks every table shares (unknown keys, TOML types,
  quantities with units);
* :mod:`~ftvib.input.section`, :mod:`~ftvib.input.damping`, :mod:`~ftvib.input.loads`,
  :mod:`~ftvib.input.vehicle`, :mod:`~ftvib.input.supports`: the ``[section]``,
  ``[damping]``, ``[loads]`` (and the vehicle presets), ``[vehicle]`` and ``[supports]``
  tables.

Imports the model and the types of the rooms it builds (cross-section, damping, axle
groups, the sprung vehicle); no solver imports it.
"""
