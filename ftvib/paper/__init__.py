"""The paper's own data: its printed Table 1 (one reader) and its recomputation.

* :mod:`~ftvib.paper.printed_table1`: Table 1 as printed, with the rounding of its digits;
* :mod:`~ftvib.paper.table1`: the 18 load cases recomputed by :mod:`ftvib.forced`.

The paper's bridge is :func:`ftvib.model.beam.paper_beam` (``ftvib/data/paper_bridge.toml``).
"""
