"""``ftvib report``: the paper-style report (HTML, LaTeX and PDF) for a beam.

No equation of the paper is implemented here.  The command reads the input
(``--config``, default the paper's bridge), builds the report context
(:func:`ftvib.reports.content.build_context`) and writes it with
:func:`ftvib.reports.write_report` into ``--out`` (default ``report/``), atomically; an
unusable ``--out`` is refused before anything is computed.

Progress goes to stderr, one line per step with the elapsed time: as it happens when stderr
is a terminal, else all at the end of a successful run, so that a failing run prints only
its one error line.  ``--quiet`` drops them.

Formats: ``--format`` takes a comma-separated subset of ``html,tex,pdf``; the default is
``html,tex`` plus ``pdf`` when latexmk and pdflatex are installed.  An explicit ``pdf``
without them still writes the other formats asked for, then exits with status 2 and one
line naming what is missing.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import time
from collections.abc import Callable

#: Default output directory.
DEFAULT_OUT = "report"
#: Programs the PDF needs.
LATEX_PROGRAMS = ("latexmk", "pdflatex")


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``report`` parser."""
    from ftvib.cli.options import add_config_argument

    p = sub.add_parser(
        "report",
        help="write the paper-style report (HTML, LaTeX, PDF) to report/",
        description="Write the paper-style report for a beam: report.html (self-contained), "
        "report.tex with its figure PDFs, and report.pdf.",
    )
    add_config_argument(p)
    p.add_argument(
        "--out",
        metavar="DIR",
        default=DEFAULT_OUT,
        help=f"report directory (default: {DEFAULT_OUT}/); replaced as a whole when complete",
    )
    p.add_argument("--quiet", action="store_true", help="print no progress lines (errors only)")
    p.add_argument(
        "--animations",
        action="store_true",
        help="add animated GIFs to the HTML: the coupled mode pair of n = 1 and the "
        "section during a passage (the LaTeX and PDF get none)",
    )
    p.add_argument(
        "--format",
        metavar="LIST",
        default=None,
        help="comma-separated formats from html, tex, pdf (default: html,tex, plus pdf "
        "when latexmk and pdflatex are installed)",
    )
    p.set_defaults(func=run)


def missing_latex() -> list[str]:
    """Return the programs of :data:`LATEX_PROGRAMS` that are not on ``PATH``."""
    return [p for p in LATEX_PROGRAMS if shutil.which(p) is None]


def parse_formats(text: str | None) -> tuple[list[str], bool]:
    """Parse ``(formats, explicit)`` from ``--format`` (validated by the writer)."""
    if text is None:
        fmts = ["html", "tex"] + ([] if missing_latex() else ["pdf"])
        return fmts, False
    fmts = []
    for part in text.split(","):
        name = part.strip().lower()
        if name and name not in fmts:
            fmts.append(name)
    if not fmts:
        from ftvib.model.errors import InputError

        raise InputError("--format", f"no format in {text!r}; give some of html, tex, pdf")
    return fmts, True


class Progress:
    """Writes ``ftvib report: [  12.3 s] <step>`` lines to a stream.

    Parameters
    ----------
    stream
        Where the lines go (default ``sys.stderr``).
    live
        Write each line at once; otherwise keep them until :meth:`flush` (default: live
        when ``stream`` is a terminal).
    quiet
        Drop every line.
    """

    def __init__(self, stream=None, live: bool | None = None, quiet: bool = False) -> None:  # type: ignore[no-untyped-def]
        self.stream = stream if stream is not None else sys.stderr
        self.live = _is_tty(self.stream) if live is None else live
        self.quiet = quiet
        self.kept: list[str] = []
        self.t0 = time.perf_counter()

    def __call__(self, message: str) -> None:
        """Keep one progress line with the elapsed time (written now when live; none when quiet)."""
        if self.quiet:
            return
        elapsed = time.perf_counter() - self.t0
        self.kept.append(f"ftvib report: [{elapsed:6.1f} s] {message}\n")
        if self.live:
            self.flush()

    def flush(self) -> None:
        """Write the lines kept so far."""
        if self.kept:
            self.stream.write("".join(self.kept))
            self.stream.flush()
            self.kept.clear()


def _is_tty(stream) -> bool:  # type: ignore[no-untyped-def]
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):
        return False


def build_report(
    config_path: str | None,
    out: str,
    formats: list[str],
    progress: Callable[[str], None] | None = None,
    failures: list[str] | None = None,
    animations: bool = False,
) -> dict:
    """Build the report of the input ``config_path`` into ``out``; return ``{format: path}``.

    Sections that could not be computed are listed in ``failures`` (if given) and said so
    in the report.  ``animations`` adds :mod:`ftvib.reports.content.animations` to the HTML.
    """
    from ftvib.audit.freqstudy import check_varied
    from ftvib.input.config import load_config
    from ftvib.reports.content import build_context, supports
    from ftvib.reports.output import check_formats, check_out_dir, write_report

    say = progress or (lambda _m: None)
    check_formats(formats)  # fail on a bad --format or --out before the computation
    check_out_dir(out)
    config = load_config(config_path)
    if not supports.applies(config):
        check_varied(config.beam)  # before the computation: Fig. 3 and the audit vary Jd, CM
    built = build_context(config, say, formats=formats)
    for failure in built.failures:
        say(f"warning: section {failure}")
    if failures is not None:
        failures.extend(built.failures)
    if animations:
        from ftvib.reports.content import animations as anim

        say("animations")
        built.context["animations"] = anim.build(config)
        built.context["appendix"]["command"] += f" {anim.OPTION}"
    return write_report(out, built.context, formats, progress=say)


def run(args: argparse.Namespace) -> int:
    """Write the report; return the exit status."""
    from ftvib.model.errors import InputError

    formats, explicit = parse_formats(args.format)
    progress = Progress(quiet=args.quiet)
    lacking = missing_latex() if "pdf" in formats else []
    if lacking and explicit:
        formats = [f for f in formats if f != "pdf"]
    failures: list[str] = []
    if formats:
        paths = build_report(args.config, args.out, formats, progress, failures, args.animations)
        progress(f"done: {', '.join(str(p) for p in paths.values())}")
    if lacking and explicit:
        raise InputError(
            "--format",
            f"pdf needs {' and '.join(lacking)}, which {'is' if len(lacking) == 1 else 'are'} not installed"
            + (f" (wrote {', '.join(formats)})" if formats else ""),
        )
    if failures:
        names = sorted({f.split(":", 1)[0] for f in failures})
        progress.kept.clear()
        sys.stderr.write(
            f"ftvib: error: report: written, but section(s) {', '.join(names)} failed "
            "(the report says why)\n"
        )
        return 1
    progress.flush()
    return 0
