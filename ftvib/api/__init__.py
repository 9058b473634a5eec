"""The notebook API: beams, results with tables and figures, the derived equations.

A thin layer over the solver stage and the commands, for Jupyter and scripts::

    import ftvib

    beam = ftvib.paper_beam()                      # or ftvib.load_config("my.toml")
    ftvib.frequencies(beam, count=5)               # a table in Jupyter; .plot() draws it
    r = ftvib.response(beam, load="50000 kp", eccentricity="2 m", speed="25 m/s")
    r.to_dict()["theta"]["max"]                    # the same content as `ftvib response --json`

Beams come from the paper (:func:`~ftvib.model.beam.paper_beam`), an input file
(:func:`load_config`, :func:`load_beam`) or keyword arguments with unit strings
(:func:`beam`, :func:`config`), validated by the input file's own parser.  Each result
(:class:`FrequencyResult`, :class:`ResponseResult`, :class:`SpeedSweepResult`,
:class:`Equations`, :class:`AuditResult`) is a frozen record whose ``to_dict()`` is the content of the command's
``--json`` (built by the command's own function), whose ``_repr_html_()`` is an HTML table
and, where a picture fits, whose ``plot()`` returns a matplotlib figure.  The computations
are the commands' (:mod:`ftvib.cli.frequencies`, :mod:`ftvib.cli.response`,
:mod:`ftvib.cli.speed_sweep`, :mod:`ftvib.cli.derive`, :mod:`ftvib.cli.audit`), so a bad value raises the same
:class:`~ftvib.model.errors.InputError`, naming the command's option (``--speed``).
:func:`animate_mode` and :func:`animate_passage` draw the cross-section moving with the
coupled mode pair of ``n = 1`` or as the load crosses, as a looping GIF (:class:`Animation`).
"""

from ftvib.api.animations import animate_mode, animate_passage
from ftvib.api.audit_result import AuditResult
from ftvib.api.beams import beam, config, load_beam, load_config
from ftvib.api.boundary_result import BoundaryTerms, ConjugateForce
from ftvib.api.compute import (
    boundary_terms,
    equations,
    frequencies,
    paper_audit,
    response,
    speed_sweep,
)
from ftvib.api.results import (
    Equation,
    Equations,
    FrequencyResult,
    ResponseResult,
    SpeedSweepResult,
)
from ftvib.input.config import Config
from ftvib.reports.gif import Animation

__all__ = [
    "AuditResult",
    "BoundaryTerms",
    "Animation",
    "Config",
    "ConjugateForce",
    "Equation",
    "Equations",
    "FrequencyResult",
    "ResponseResult",
    "SpeedSweepResult",
    "animate_mode",
    "animate_passage",
    "beam",
    "boundary_terms",
    "config",
    "equations",
    "frequencies",
    "load_beam",
    "load_config",
    "paper_audit",
    "response",
    "speed_sweep",
]
