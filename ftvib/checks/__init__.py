"""Independent checks of the results by finite elements.

* :mod:`~ftvib.checks.fe_assembly`: Hermite-cubic elements of the thin-walled beam;
* :mod:`~ftvib.checks.beam_fe`: the moving-load response by finite elements (Eqs. 5, 16);
* :mod:`~ftvib.checks.section_fe`: cross-section properties by the finite-element package
  sectionproperties (optional).

Imports the model and :mod:`ftvib.crosssection`; shares no code with the modal solution
it checks.
"""
