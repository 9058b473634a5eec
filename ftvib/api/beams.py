"""Beams and input files for the notebook API, through the input file's own parser.

:func:`config` and :func:`beam` take the tables of an input file as Python dicts and
keyword arguments (``beam(span="50 m", E="2.1e10 kp/m^2", ...)``) and hand them to
:func:`ftvib.input.config.parse_tables`, the parser of ``--config`` files, so that every
value is validated exactly as in a file and every error is the file's
:class:`~ftvib.model.errors.InputError` (``beam.Jz: ...``).  A beam with end supports
(``supports={...}``, the ``[supports]`` table) is a :class:`Config` holding ``[beam]`` and
``[supports]`` only: :class:`Beam` itself has no supports.  No equation is implemented here.
"""

from __future__ import annotations

import tomllib
from collections.abc import Mapping
from pathlib import Path
from typing import Any, overload

from ftvib.input.config import DEFAULT_TITLE, Config, parse_tables
from ftvib.input.config import load_config as _load_config
from ftvib.model.beam import Beam

#: ``source_name`` of a configuration built from Python objects.
PYTHON_NAME = "<python>"


def load_config(path: str | Path | None = None) -> Config:
    """Read and validate an input file, as ``--config FILE`` does.

    Parameters
    ----------
    path : str or Path, optional
        A TOML input file; ``None`` for the embedded default (the paper's bridge).

    Returns
    -------
    Config
        The validated file: its beam and optional tables (``[section]``, ``[damping]``, ...).

    Raises
    ------
    InputError
        Naming the field, as the command line reports it.
    """
    return _load_config(path)


def load_beam(
    path: str | Path | None = None, *, supports: Mapping[str, Any] | None = None
) -> Beam | Config:
    """Return the beam of an input file (:func:`load_config` without its other tables).

    Parameters
    ----------
    path : str or Path, optional
        A TOML input file; ``None`` for the paper's bridge.
    supports : dict, optional
        The keys of a ``[supports]`` table (``{"left": "clamped", "spans": ["20 m", "30 m"]}``),
        in place of the file's own ``[supports]``.

    Returns
    -------
    Beam or Config
        The beam in SI units; with supports (given, or the file's ``[supports]``) a
        :class:`Config` holding the beam and its supports only.

    Raises
    ------
    InputError
        Naming the field, as the command line reports it (for ``supports``: the error of the
        file with this ``[supports]`` table).
    """
    whole = load_config(path)
    if supports is None:
        return whole.beam if whole.supports is None else _with_supports(whole, whole.supports)
    doc = tomllib.loads(whole.source_text)
    tables: dict[str, Any] = {name: doc[name] for name in ("beam", "section") if name in doc}
    parsed = parse_tables({**tables, "supports": dict(supports)}, "", whole.source_name)
    return _with_supports(whole, parsed.supports, parsed.beam)


def _with_supports(whole: Config, supports: Any, beam: Beam | None = None) -> Config:
    """Return the configuration of ``whole``'s beam (or ``beam``) and ``supports`` only."""
    return Config(
        beam=whole.beam if beam is None else beam,
        title=whole.title,
        source_text=whole.source_text,
        source_name=whole.source_name,
        supports=supports,
    )


def config(**tables: Any) -> Config:
    """Build a configuration from the tables of an input file given as dicts.

    Parameters
    ----------
    **tables : dict
        ``beam={...}`` (required) and any optional table of the input file
        (``section``, ``damping``, ``loads``, ``vehicle``, ``report``), each a dict of the
        keys and values the TOML table would hold (quantities as unit strings).

    Returns
    -------
    Config
        The validated configuration (``source_name`` is ``"<python>"``, no source text).

    Raises
    ------
    InputError
        The error the same tables in a file would give.

    Examples
    --------
    >>> c = config(beam={"span": "50 m", "E": "2.1e10 kp/m^2", "G": "8.1e9 kp/m^2",
    ...                  "Jy": "0.277 m^4", "Jz": "1.654 m^4", "Jd": "6e-5 m^4",
    ...                  "CM": "0.88 m^6", "zM": "1.376 m", "m": "2512 kp*s^2/m^2",
    ...                  "ThetaM": "1476.6 kp*s^2"}, damping={"ratio": 0.02})
    >>> c.beam.span
    50.0
    """
    return parse_tables(dict(tables), "", PYTHON_NAME)


@overload
def beam(*, supports: None = None, **keys: Any) -> Beam: ...


@overload
def beam(*, supports: Mapping[str, Any], **keys: Any) -> Config: ...


def beam(*, supports: Mapping[str, Any] | None = None, **keys: Any) -> Beam | Config:
    """Build a beam from the keys of the ``[beam]`` table, given as unit strings.

    Parameters
    ----------
    supports : dict, optional
        The keys of a ``[supports]`` table: ``left``, ``right`` (``"fork"``, ``"clamped"``,
        ``"free"``, ``"fork-warping-fixed"``) and ``spans`` (a list of lengths; then no
        ``span`` key).
    **keys : str
        The ten keys ``span, E, G, Jy, Jz, Jd, CM, zM, m, ThetaM``, each
        ``"<number> <unit>"`` (any unit of the right dimension, e.g. ``"206 GPa"``).

    Returns
    -------
    Beam or Config
        The beam in SI units, equal to the one an input file with these keys gives; with
        ``supports`` a :class:`Config` of the beam and its supports.

    Raises
    ------
    InputError
        The error the same ``[beam]`` (and ``[supports]``) table in a file would give (a
        missing or unknown key, a value without a unit, a unit of the wrong dimension, ...).

    Examples
    --------
    >>> keys = dict(E="2.1e10 kp/m^2", G="8.1e9 kp/m^2", Jy="0.277 m^4", Jz="1.654 m^4",
    ...             Jd="6e-5 m^4", CM="0.88 m^6", zM="1.376 m", m="2512 kp*s^2/m^2",
    ...             ThetaM="1476.6 kp*s^2")
    >>> two = beam(supports={"spans": ["20 m", "30 m"]}, **keys)
    >>> two.beam.span, two.supports.spans
    (50.0, (20.0, 30.0))
    """
    if supports is None:
        return config(beam=keys).beam
    return config(beam=keys, supports=dict(supports))


def as_config(source: Beam | Config | None) -> Config:
    """Return ``source`` as a :class:`Config` (a beam alone gets no optional table).

    ``None`` is the paper's bridge (the embedded default input file).
    """
    if source is None:
        return load_config(None)
    if isinstance(source, Config):
        return source
    if isinstance(source, Beam):
        return Config(beam=source, title=DEFAULT_TITLE, source_text="", source_name=PYTHON_NAME)
    raise TypeError(f"expected a Beam or a Config, got {type(source).__name__}")
