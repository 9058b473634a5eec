"""Sphinx directives of ftvib's documentation: the derivation and the commands' help.

``.. ftvib-derivation::`` prints the report's section "Mathematical formulation"
(:func:`ftvib.reports.content.derivation.build`): its subheadings, paragraphs (with their
inline mathematics) and every equation printed from the SymPy objects of the derivation,
with the paper's number and the audit's status, so the page shows exactly what the report
shows and nothing is typed.  The mathematics is MathML from the report's converter
(:func:`ftvib.reports.mathml.to_mathml`), so the page needs no JavaScript and no network.  ``.. ftvib-help:: NAME`` prints
``ftvib NAME --help`` from the command's own parser.  ``.. ftvib-animation:: mode`` (or
``passage``) shows an animated GIF of :mod:`ftvib.reports.animation`, inline as a data URI.
"""

from __future__ import annotations

import argparse
import os
from typing import Any

from docutils import nodes
from docutils.parsers.rst import directives
from sphinx.application import Sphinx
from sphinx.util.docutils import SphinxDirective

from ftvib.reports.mathml import to_mathml
from ftvib.reports.texttools import plain_text, split_inline


def _math(latex: str, display: bool) -> nodes.raw:
    """Return the MathML of ``latex`` (the report's converter) as raw HTML."""
    return nodes.raw("", to_mathml(latex, display), format="html")


def _paragraph(text: Any) -> nodes.paragraph:
    """Return a paragraph of report text, its ``$...$`` segments as inline MathML."""
    para = nodes.paragraph()
    for kind, value in split_inline(plain_text(text) if not isinstance(text, str) else text):
        para += _math(value, False) if kind == "math" else nodes.Text(value)
    return para


class DerivationDirective(SphinxDirective):
    """Print the report's derivation section from the SymPy objects."""

    has_content = False

    def run(self) -> list[nodes.Node]:
        """Build the section for the paper's bridge and turn its blocks into nodes."""
        from ftvib.input.config import load_config
        from ftvib.reports.content import derivation
        from ftvib.reports.content.base import ReportData

        section = derivation.build(ReportData(load_config(None)))
        out: list[nodes.Node] = []
        for block in section.blocks:
            kind = block["kind"]
            if kind == "subheading":
                out.append(nodes.rubric(block["text"], block["text"]))
            elif kind == "paragraph":
                out.append(_paragraph(block["text"]))
            elif kind == "equation":
                label = block.get("label")
                box = nodes.container(classes=["ftvib-equation"])
                box += _math(block["latex"], True)
                out.append(box)
                status, note = block.get("status"), block.get("note")
                head = " - ".join(x for x in (f"Eq. ({label})" if label else None, status) if x)
                line = _paragraph(f"{head}: {note}" if head and note else head or note or "")
                line["classes"].append("ftvib-audit")
                out.append(line)
            else:
                raise self.error(f"ftvib-derivation: no rendering for a {kind!r} block")
        return out


def _parser(name: str) -> argparse.ArgumentParser:
    from ftvib.cli.main import build_parser

    parser = build_parser()
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return action.choices[name]
    raise KeyError(name)


class HelpDirective(SphinxDirective):
    """Print ``ftvib NAME --help`` (the command's own parser) as a literal block."""

    required_arguments = 1
    option_spec = {"width": directives.positive_int}

    def run(self) -> list[nodes.Node]:
        """Format the help of the command named by the argument."""
        os.environ["COLUMNS"] = str(self.options.get("width", 90))
        text = _parser(self.arguments[0]).format_help()
        return [nodes.literal_block(text, text, language="text")]


class CommandsDirective(SphinxDirective):
    """Print every registered command's ``--help``, each under its own heading."""

    def run(self) -> list[nodes.Node]:
        """One section per command of :func:`ftvib.cli.main.command_modules`, in help order."""
        from ftvib.cli.main import command_modules

        os.environ["COLUMNS"] = "90"
        out: list[nodes.Node] = []
        for name, _module in command_modules():
            section = nodes.section(ids=[f"command-{name}"])
            section += nodes.title(text=f"ftvib {name}")
            text = _parser(name).format_help()
            section += nodes.literal_block(text, text, language="text")
            out.append(section)
        return out


class AnimationDirective(SphinxDirective):
    """Show an animation of :mod:`ftvib.reports.animation` as an ``<img>`` with a data URI.

    The argument is ``mode`` (the coupled pair of ``n = 1``) or ``passage`` (the paper's
    Fig. 11 case, as in ``ftvib report --animations``); ``:config:`` names an input file
    relative to the repository (default the paper's bridge).  The GIF is drawn when the
    page is built, so it is the code's, not a stored picture.
    """

    required_arguments = 1
    option_spec = {"config": directives.unchanged}

    def run(self) -> list[nodes.Node]:
        """Draw the animation and return it with its caption."""
        import html
        from pathlib import Path

        from ftvib.input.config import load_config
        from ftvib.reports.content import animations

        path = self.options.get("config")
        root = Path(self.env.srcdir).parent
        config = load_config(str(root / path) if path else None)
        kind = self.arguments[0]
        if kind == "mode":
            from ftvib.reports.animation import animate_mode

            anim = animate_mode(config.beam, config.section)
        elif kind == "passage":
            anim = animations.passage(config)
        else:
            raise self.error(f"ftvib-animation: 'mode' or 'passage', not {kind!r}")
        caption = html.escape(anim.caption)
        text = (
            f'<figure class="ftvib-animation"><img src="{anim.data_uri()}" '
            f'width="{anim.width}" height="{anim.height}" alt="{caption}">'
            f"<figcaption>{caption}</figcaption></figure>"
        )
        return [nodes.raw("", text, format="html")]


def setup(app: Sphinx) -> dict[str, Any]:
    """Register the directives."""
    app.add_directive("ftvib-animation", AnimationDirective)
    app.add_directive("ftvib-derivation", DerivationDirective)
    app.add_directive("ftvib-help", HelpDirective)
    app.add_directive("ftvib-commands", CommandsDirective)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
