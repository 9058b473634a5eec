"""The ``ftvib`` command line: the dispatcher, the shared options and one module per command.

* :mod:`~ftvib.cli.main`: the dispatcher (:func:`~ftvib.cli.main.main`, exit statuses);
* :mod:`~ftvib.cli.options`: ``--config`` and ``--json``;
* :mod:`~ftvib.cli.moving_options`: the moving-load options (``--load``, ``--speed``, ...);
* one module per sub-command (``derive``, ``frequencies``, ...), each with
  ``register(subparsers)`` and ``run(args) -> int``.

The top room of the solver stage: it may import every other room.  A command imports its
solvers inside ``run`` (a documented lazy edge), so that building the parser stays cheap.
"""
