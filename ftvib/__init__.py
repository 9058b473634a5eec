"""ftvib: flexural-torsional vibration of thin-walled monosymmetric beams under moving loads.

Reproduces, audits and extends Michaltsos, Sarantithou & Sophianopoulos, *Flexural-torsional
vibration of simply supported open cross-section steel beams under moving loads*,
J. Sound Vib. 280 (2005) 479-494 ("the paper").

The package is a four-stage pipeline; data and imports flow one way only::

    ftvib.derivation   SymPy objects only: energy functionals -> equations of motion (5), (16)
         |             -> elimination (8) -> eighth-order equation (9)-(10) -> characteristic
         |             polynomial (11) -> boundary conditions (12)-(13) -> modal/Duhamel (17)-(19).
         v             Nothing numeric; imports no other stage.
    ftvib.codegen      Numeric kernels generated from those expressions (numpy and mpmath
         |             backends), written as readable ``.py`` files to an on-disk cache keyed by
         v             hash.  Imports only ``ftvib.derivation``.
    ftvib (solvers)    Model input and units, frequencies, determinant roots, moving-load
         |             response, finite-element check, audit, sweeps, CLI.  Imports the two
         v             stages above (codegen at run time, derivation only to build kernels).
    ftvib.reports      Tables, figures and Jinja templates for the HTML and LaTeX/PDF report.

A module never imports from a stage after its own.  Importing :mod:`ftvib` is cheap: SymPy
is loaded only when a kernel or derived equation is missing from the cache.
"""

import os as _os
from typing import Any


def _add_checkout_stages() -> None:
    """Let ``ftvib.derivation`` etc. resolve when ``ftvib`` is imported from a source checkout.

    Installed, the stage folders ``derivation/``, ``codegen/``, ``reports/`` and
    ``templates/`` sit inside ``ftvib/`` (setuptools ``package-dir``).  In a checkout they
    sit next to it, and ``python -m pytest`` or ``python -m ftvib`` run from the checkout
    import this ``ftvib/`` folder (the current directory comes first on ``sys.path``), so
    the checkout's root is added to ``__path__`` to find them.  Only done when this folder
    has no ``derivation/`` and its parent is an ftvib checkout.
    """
    here = _os.path.dirname(_os.path.abspath(__file__))
    root = _os.path.dirname(here)
    if _os.path.isdir(_os.path.join(here, "derivation")):
        return
    if _os.path.isfile(_os.path.join(root, "derivation", "energy.py")) and _os.path.isfile(
        _os.path.join(root, "pyproject.toml")
    ):
        __path__.append(root)


_add_checkout_stages()

__version__ = "0.1.0"

#: Names imported on first use, and the module each comes from.
_LAZY = {
    **dict.fromkeys(("Beam", "MovingLoad", "paper_beam"), "ftvib.model.beam"),
    **dict.fromkeys(("InputError",), "ftvib.model.errors"),
    **dict.fromkeys(
        (
            "Config",
            "beam",
            "config",
            "load_beam",
            "load_config",
            "frequencies",
            "response",
            "speed_sweep",
            "equations",
            "paper_audit",
            "boundary_terms",
            "FrequencyResult",
            "ResponseResult",
            "SpeedSweepResult",
            "Equation",
            "Equations",
            "AuditResult",
            "BoundaryTerms",
            "ConjugateForce",
            "animate_mode",
            "animate_passage",
            "Animation",
        ),
        "ftvib.api",
    ),
}


def __getattr__(name: str) -> Any:
    """Import a public name on first use: the beam types and the notebook API (:mod:`ftvib.api`).

    Lazy so that importing an earlier stage (``ftvib.derivation``, ``ftvib.codegen``) does
    not load the solver stage (and pint) through this package's ``__init__``, and
    ``import ftvib`` loads neither numpy nor pint.
    """
    if name not in _LAZY:
        raise AttributeError(f"module 'ftvib' has no attribute {name!r}")
    if _LAZY[name] == "ftvib.model.beam":
        from ftvib.model import beam

        return getattr(beam, name)
    if _LAZY[name] == "ftvib.model.errors":
        from ftvib.model import errors

        return getattr(errors, name)
    from ftvib import api

    return getattr(api, name)


__all__ = [*_LAZY, "__version__"]
