"""Sub-commands of the ``ftvib`` CLI, one module each (see :mod:`ftvib.cli`)."""
