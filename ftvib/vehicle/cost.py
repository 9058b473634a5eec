r"""Cost guard and choice of the integrator for :func:`ftvib.vehicle.integrate.vehicle_response`.

An explicit integrator (DOP853) needs steps of ``h <~ 3.4 / omega`` of the fastest
component (the stability limit; measured on the paper's bridge, N = 16), so its work is
proportional to the number of radians of the fastest oscillation over the run,

.. math::

    W_{explicit} = (t_e + t_{after}) \max(\omega_b, \omega_v),

with ``omega_b`` the highest kept beam mode and ``omega_v = sqrt(kv / Mv)``.  An implicit
integrator (BDF with the analytic Jacobian) is not limited by ``omega_v`` but by the accuracy
of the beam's modes, at a higher cost per step: ``W_implicit = IMPLICIT_COST (t_e + t_after)
omega_b``.  The rule (``method="auto"``, the default):

1. DOP853 if ``W_explicit <= WORK_BUDGET``;
2. otherwise, if the suspension is stiff (``omega_v > STIFF_RATIO omega_b``), BDF if
   ``W_implicit <= WORK_BUDGET``;
3. otherwise :class:`ftvib.model.errors.InputError` naming the input that makes the run too
   expensive (``vehicle.stiffness``, ``vehicle.speed``, ``t_after_exit``).

An explicitly requested method is checked against its own estimate.  Calibration (2-core
machine, rtol 1e-8, the paper's bridge at 20 m/s): DOP853 with N = 16 takes 2.2 s for
``W = 2.1e4`` rad (0.1-0.2 ms per radian, varying with the machine's load and the number
of modes), so the budget of 1.5e5 rad is 15-30 s; BDF with a 20 t body on ``kv = 1e15 N/m``
(``omega_v = 2.2e5 rad/s``, e = 1 m) takes 1.5 s with N = 4 and 20 s with N = 16, about
1 ms per radian of ``omega_b`` (hence ``IMPLICIT_COST = 10``).  The number of output samples
is bounded by :data:`MAX_SAMPLES`.
"""

from __future__ import annotations

from ftvib.model.errors import InputError

#: Largest estimated work, radians of the fastest integrated oscillation (15-30 s).
WORK_BUDGET = 1.5e5
#: Cost of a radian of the highest beam mode with BDF relative to DOP853 (calibrated above).
IMPLICIT_COST = 10.0
#: ``omega_v / omega_b`` above which the suspension counts as stiff (implicit method chosen).
STIFF_RATIO = 10.0
#: Largest number of output samples (passage and free vibration).
MAX_SAMPLES = 200_001
#: Integration methods accepted.
METHODS = ("auto", "DOP853", "Radau", "BDF")


def choose_method(
    method: str, omega_b: float, omega_v: float, t_e: float, t_after: float, n_modes: int
) -> str:
    """Return the integrator to use (rule in the module docstring), or raise InputError.

    Parameters
    ----------
    method : {"auto", "DOP853", "Radau", "BDF"}
        Requested method.
    omega_b : float
        Highest kept beam frequency, rad/s.
    omega_v : float
        Body frequency ``sqrt(kv / Mv)``, rad/s.
    t_e, t_after : float
        Passage time ``l / c`` and free vibration after the exit, s.
    n_modes : int
        Half-wave numbers kept (for the message).
    """
    T = t_e + t_after
    explicit = T * max(omega_b, omega_v)
    implicit = IMPLICIT_COST * T * omega_b
    stiff = omega_v > STIFF_RATIO * omega_b
    if method == "auto":
        if explicit <= WORK_BUDGET:
            return "DOP853"
        if stiff and implicit <= WORK_BUDGET:
            return "BDF"
    elif method == "DOP853" and explicit <= WORK_BUDGET:
        return method
    elif method != "DOP853" and implicit <= WORK_BUDGET:
        return method
    # Too expensive: name the input responsible.
    budget = f"the budget is {WORK_BUDGET:.3g} rad (ftvib.vehicle.cost.WORK_BUDGET)"
    use_implicit = method in ("Radau", "BDF") or (method == "auto" and stiff)
    if not use_implicit and omega_v > omega_b and T * omega_b <= WORK_BUDGET:
        hint = (
            "use method='auto' (an implicit method for a stiff suspension) or"
            if (method == "DOP853" and stiff)
            else "use"
        )
        raise InputError(
            "vehicle.stiffness",
            f"the suspension frequency sqrt(kv/Mv) = {omega_v:.3g} rad/s is "
            f"{omega_v / omega_b:.3g} times the beam's highest kept mode ({omega_b:.3g} rad/s, "
            f"n = {n_modes}): an explicit integration over {T:.4g} s would take "
            f"{explicit:.3g} rad of it and {budget}; {hint} a softer suspension",
        )
    work = implicit if use_implicit else explicit
    what = f"{work:.3g} rad of work ({'implicit' if use_implicit else 'explicit'} integration)"
    if t_after > 0 and t_e * (work / T) <= WORK_BUDGET:
        raise InputError(
            "t_after_exit",
            f"{t_after:.4g} s of free vibration after the exit makes {what} and {budget}; "
            "shorten it (--after-exit in the CLI)",
        )
    raise InputError(
        "vehicle.speed",
        f"the passage of {t_e:.4g} s (span / speed) with the beam's highest kept mode at "
        f"{omega_b:.3g} rad/s (n = {n_modes}) makes {what} and {budget}; raise the speed "
        "or keep fewer modes",
    )


def check_samples(n_samples: int) -> None:
    """Raise InputError if the output would have more than :data:`MAX_SAMPLES` samples."""
    if n_samples > MAX_SAMPLES:
        raise InputError(
            "t_after_exit",
            f"the histories would have {n_samples} samples (more than {MAX_SAMPLES}); "
            "shorten the free vibration after the exit (--after-exit in the CLI)",
        )
