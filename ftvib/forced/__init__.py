"""Forced vibration under one moving load: the modal solution of Eqs. (16)-(19).

* :mod:`~ftvib.forced.series`: the modal series at a section, Eqs. (17)-(19);
* :mod:`~ftvib.forced.response`: histories and extremes under one passage;
* :mod:`~ftvib.forced.static`: the static response (the reference of the amplification);
* :mod:`~ftvib.forced.extremes`: extremes of sampled analytic time functions;
* :mod:`~ftvib.forced.error_bound`: the a-priori rounding-error bound of the modal sums;
* :mod:`~ftvib.forced.influence`: dynamic influence lines (Figs. 4-12);
* :mod:`~ftvib.forced.speed_sweep`: extremes against the speed, critical speeds;
* :mod:`~ftvib.forced.damping`: modal damping ratios (beyond the paper).

Imports the model, :mod:`ftvib.free` and the generated kernels.
"""
