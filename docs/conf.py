"""Sphinx configuration of ftvib's documentation site (``sphinx-build -W docs docs/_build/html``).

The user guide and theory pages are the Markdown files of ``docs/`` (MyST), the derivation
page is printed from the SymPy objects by the ``ftvib-derivation`` directive
(``docs/_ext/ftvib_docs.py``, the report's own section builder), the API reference is
autodoc with numpydoc (its docstring validation on), the gallery is sphinx-gallery run
on ``examples/``, and the teaching notebooks (``notebooks/*.py``, Jupytext) are converted to
``docs/teaching/*.ipynb`` here and executed by myst-nb (the ``Teaching`` page lists them).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "_ext"))

import jupytext  # noqa: E402

import ftvib  # noqa: E402

project = "ftvib"
author = "the ftvib authors"
copyright = "2026, the ftvib authors"  # noqa: A001
release = version = ftvib.__version__

extensions = [
    "myst_nb",  # MyST Markdown (myst-parser) and notebooks
    "sphinx.ext.autodoc",
    "sphinx.ext.mathjax",
    "numpydoc",
    "sphinx_gallery.gen_gallery",
    "ftvib_docs",
]

source_suffix = {".rst": "restructuredtext", ".md": "myst-nb", ".ipynb": "myst-nb"}
root_doc = "index"
exclude_patterns = ["_build", "auto_examples/*.ipynb", "auto_examples/*.py", "**.zip"]
myst_enable_extensions = ["dollarmath"]
myst_heading_anchors = 3
suppress_warnings = ["myst.xref_missing"]

html_theme = "furo"
html_title = f"ftvib {release}"
html_static_path: list[str] = []

# -- API reference ------------------------------------------------------------------------
autodoc_member_order = "bysource"
autodoc_typehints = "none"  # the numpydoc sections state the types
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False
# Validation of every documented public name: a docstring with a one-line summary ending
# in a period, no unknown section, the parameters of functions documented.
numpydoc_validation_checks = {"GL06", "GL07", "GL08", "SS01", "SS03", "PR01", "PR02", "RT01"}
# A record documents its fields under Attributes (a dataclass's __init__ takes them all).
numpydoc_validation_exclude = {r"\.__init__$"}
numpydoc_validation_overrides = {"PR01": [r"(?m)^\s*Attributes\n\s*-+$"]}

# -- Gallery ------------------------------------------------------------------------------
sphinx_gallery_conf = {
    "examples_dirs": str(HERE.parent / "examples"),
    "gallery_dirs": "auto_examples",
    "filename_pattern": r"\.py$",  # run every example (each draws its figures)
    "ignore_pattern": r"__init__\.py",
    "download_all_examples": False,
    "remove_config_comments": True,
    "matplotlib_animations": False,
    "within_subsection_order": "FileNameSortKey",
    "show_memory": False,
}

# -- Teaching notebooks -------------------------------------------------------------------
# notebooks/*.py (Jupytext percent scripts, the files students open) become
# docs/teaching/*.ipynb (generated, not in git) and myst-nb executes each from a fresh kernel;
# an error in a cell fails the build.  The hidden checking cells (tag remove-cell) are
# executed but not shown.
TEACHING = HERE / "teaching"
TEACHING.mkdir(exist_ok=True)
for _script in sorted((HERE.parent / "notebooks").glob("*.py")):
    jupytext.write(jupytext.read(_script), TEACHING / f"{_script.stem}.ipynb")
# The kernels inherit this process's environment: figures inline (as PNG) even when the
# build runs with MPLBACKEND=agg (sphinx-gallery sets its own backend).
os.environ["MPLBACKEND"] = "module://matplotlib_inline.backend_inline"
nb_execution_mode = "force"
nb_execution_timeout = 120  # per cell; the notebooks stage of .ci/run checks 60 s
nb_execution_raise_on_error = True
nb_execution_show_tb = True
