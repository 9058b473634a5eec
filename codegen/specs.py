"""Which kernels exist: each is a list of derived expressions and an explicit argument order.

Every kernel takes a few packed arguments; ``beam`` is always the sequence
``(l, E, G, Jy, Jz, Jd, CM, zM, m, ThetaM)`` (SI floats, or arrays that broadcast),
in that order (:data:`ftvib.derivation.symbols.BEAM_SYMBOLS`).

======================  ====================================  ====================================
kernel                  arguments                             returns (paper equation)
======================  ====================================  ====================================
``omega_k2``            ``n, beam``                           omega_kn^2, Eq. (7)
``omega2_coupled``      ``n, beam``                           (lower, upper) omega_sigma_n^2, Eq. (11) at rho = i n pi/l
``ratio_r``             ``n, omega2, beam``                   Z_n / Psi_n (m/rad), Eq. (5b)
``modal_KM``            ``n, beam``                           K11, K12, K22, M11, M22 of mode n (energies)
``torque_flex``         ``n, beam``                           (v, theta) of mode n per unit modal torque, K^-1 (0, 1)
``torsion_S``           ``n, beam``                           K22 - K12^2/K11 = (l/2) k^2 (E CM k^2 + G Jd), mode n
``charpoly``            ``omega, beam``                       alpha, beta, gamma, delta, epsilon, Eq. (10)
``bc_column``           ``rho, omega, beam``                  the 8 entries of a column of the Eq. (12)-(13) matrix,
                                                              basis exp(rho x) then basis exp(rho (x - l))
``charpoly_<P>``        ``omega, beam``                       degenerate section, reduced problem ``P`` (``CM0``,
                                                              ``zM0_lateral``, ``zM0_torsion``, ``zM0_CM0_torsion``):
                                                              its characteristic polynomial in s = rho^2
``bc_column_<P>``       ``rho, omega, beam``                  its 2N boundary rows in the basis exp(rho x), then in
                                                              exp(rho (x - l)), then (thetabar, vbar) per exp(rho x)
``duhamel``             ``Omega, omega, t``                   I(Omega, omega, t), Eq. (19), stable form
``duhamel_rate``        ``Omega, omega, t``                   dI/dt, stable form
``duhamel_free``        ``Omega, omega, t, t_e``              I after the load left at t_e (free vibration)
``duhamel_free_rate``   ``Omega, omega, t, t_e``              dI/dt after the load left (d/dt of ``duhamel_free``)
``duhamel_damped``      ``Omega, omega, zeta, t``             I_zeta: Duhamel integral with modal damping ratio zeta
``duhamel_damped_rate`` ``Omega, omega, zeta, t``             dI_zeta/dt
``duhamel_damped_free`` ``Omega, omega, zeta, t, t_e``        I_zeta after the load left at t_e (damped free vibration)
``duhamel_damped_free_rate`` ``Omega, omega, zeta, t, t_e``   dI_zeta/dt after the load left
``duhamel_heavy``       ``Omega, omega, zeta, t``             I_zeta for any zeta > 0 (critical, overdamped); used for zeta >= 1/2
``duhamel_heavy_rate``  ``Omega, omega, zeta, t``             dI_zeta/dt, any zeta > 0
``duhamel_heavy_free``  ``Omega, omega, zeta, t, t_e``        I_zeta after the load left, any zeta > 0
``duhamel_heavy_free_rate`` ``Omega, omega, zeta, t, t_e``    dI_zeta/dt after the load left, any zeta > 0
``amp_vertical``        ``omega, P, beam``                    2 P / (m l omega), Eq. (19a)
``amp_coupled``         ``omega, r, P, e, beam``              e P / (omega M_n), Eq. (19b)
``member_state``        ``omega, beam``                       the 144 entries (row-major) of the state matrix A(omega)
                                                              of a member, y' = A y (derivation.member)
``member_ends``         ``beam``                              the 72 + 72 entries (row-major) of the end displacements D
                                                              and conjugate end forces F over the state (boundary terms)
``member_energy``       ``beam``                              the 144 + 144 entries (row-major) of the mass and stiffness
                                                              operators over the state (derivation.member_energy)
======================  ====================================  ====================================
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # the hand-off type only: importing SymPy stays behind the cache
    from ftvib.derivation.results import DerivedEquations


@dataclass(frozen=True)
class KernelSpec:
    """What one kernel computes.

    Attributes
    ----------
    name : str
        Kernel name.
    args : tuple of str
        Argument names in order; ``beam`` stands for the packed beam parameters.
    doc : str
        One line saying what it returns (and the paper's equation).
    build : callable
        ``build(equations) -> (scalar_args, outputs)``: from the derivation's
        :class:`~ftvib.derivation.results.DerivedEquations`, the SymPy symbols for the
        non-beam arguments, in order, and the list of output expressions.
    """

    name: str
    args: tuple[str, ...]
    doc: str
    build: Callable[[DerivedEquations], tuple[tuple[Any, ...], list[Any]]]


def _k_of_n(expr: Any) -> Any:
    import sympy as sp

    from ftvib.derivation.symbols import k, l, n

    return expr.subs(k, n * sp.pi / l)


def _omega_k2(d: DerivedEquations) -> tuple:
    from ftvib.derivation.symbols import n

    return (n,), [d.omega_k2]


def _omega2_coupled(d: DerivedEquations) -> tuple:
    from ftvib.derivation.symbols import n

    return (n,), [_k_of_n(d.omega2_lower), _k_of_n(d.omega2_upper)]


def _ratio_r(d: DerivedEquations) -> tuple:
    import sympy as sp

    from ftvib.derivation.symbols import n, omega

    W2 = sp.Symbol("omega2", positive=True)
    return (n, W2), [_k_of_n(d.ratio_r).subs(omega, sp.sqrt(W2))]


def _modal_KM(d: DerivedEquations) -> tuple:
    from ftvib.derivation.symbols import n

    K, M = d.K_n, d.M_n
    return (n,), [_k_of_n(K[0, 0]), _k_of_n(K[0, 1]), _k_of_n(K[1, 1]), M[0, 0], M[1, 1]]


def _torque_flex(d: DerivedEquations) -> tuple:
    from ftvib.derivation.symbols import n

    return (n,), [_k_of_n(e) for e in d.torque_flex]


def _torsion_S(d: DerivedEquations) -> tuple:
    from ftvib.derivation.symbols import n

    return (n,), [_k_of_n(d.torsion_S)]


def _charpoly(d: DerivedEquations) -> tuple:
    from ftvib.derivation.symbols import omega

    return (omega,), list(d.coeffs10)


def _bc_column(d: DerivedEquations) -> tuple:
    from ftvib.derivation.symbols import omega, rho

    left, right = d.bc_col_left, d.bc_col_right
    return (rho, omega), [*left, *right]


def _reduced(
    name: str,
    charpoly: Callable[[DerivedEquations], Any],
    column: Callable[[DerivedEquations], Any],
) -> tuple[KernelSpec, KernelSpec]:
    """Return the specs ``charpoly_<name>``, ``bc_column_<name>`` of a degenerate section's problem."""

    def build_charpoly(d: DerivedEquations) -> tuple:
        from ftvib.derivation.symbols import omega

        return (omega,), list(charpoly(d))

    def build_column(d: DerivedEquations) -> tuple:
        from ftvib.derivation.symbols import omega, rho

        return (rho, omega), list(column(d))

    return (
        KernelSpec(
            f"charpoly_{name}",
            ("omega", "beam"),
            f"coefficients in s = rho^2 (highest first) of the reduced problem {name} "
            "(derivation/degenerate.py)",
            build_charpoly,
        ),
        KernelSpec(
            f"bc_column_{name}",
            ("rho", "omega", "beam"),
            f"column of the reduced problem {name} for root rho: the boundary rows in the basis "
            "exp(rho x), then in exp(rho (x - l)), then (thetabar, vbar) per exp(rho x)",
            build_column,
        ),
    )


def _free_rate(d: DerivedEquations) -> Any:
    from ftvib.derivation.symbols import t

    return d.duhamel_free.diff(t)


def _integral(
    name: str,
    doc: str,
    output: Callable[[DerivedEquations], Any],
    damped: bool = False,
    free: bool = False,
) -> KernelSpec:
    """Return the spec of a Duhamel-integral kernel: ``(Omega, omega[, zeta], t[, t_e]) -> output``."""
    args = ("Omega", "omega", *(("zeta",) if damped else ()), "t", *(("t_e",) if free else ()))

    def build(d: DerivedEquations) -> tuple:
        from ftvib.derivation.damped import zeta
        from ftvib.derivation.forced import t_e
        from ftvib.derivation.symbols import Omega, omega, t

        symbols = {"Omega": Omega, "omega": omega, "zeta": zeta, "t": t, "t_e": t_e}
        return tuple(symbols[a] for a in args), [output(d)]

    return KernelSpec(name, args, doc, build)


def _amp_vertical(d: DerivedEquations) -> tuple:
    from ftvib.derivation.symbols import P, omega

    return (omega, P), [d.amp_vertical]


def _amp_coupled(d: DerivedEquations) -> tuple:
    from ftvib.derivation.forced import r
    from ftvib.derivation.symbols import P, e, omega

    return (omega, r, P, e), [d.amp_coupled]


def _member_state(d: DerivedEquations) -> tuple:
    from ftvib.derivation.symbols import omega

    return (omega,), list(d.member_A)


def _member_ends(d: DerivedEquations) -> tuple:
    return (), [*d.member_D, *d.member_F]


def _member_energy(d: DerivedEquations) -> tuple:
    return (), [*d.member_mass, *d.member_strain]


SPECS: dict[str, KernelSpec] = {
    s.name: s
    for s in (
        KernelSpec("omega_k2", ("n", "beam"), "omega_kn^2 (rad/s)^2, Eq. (7)", _omega_k2),
        KernelSpec(
            "omega2_coupled",
            ("n", "beam"),
            "(lower, upper) omega_sigma_n^2 (rad/s)^2, Eq. (11) at rho = i n pi / l",
            _omega2_coupled,
        ),
        KernelSpec("ratio_r", ("n", "omega2", "beam"), "Z_n / Psi_n (m/rad), Eq. (5b)", _ratio_r),
        KernelSpec(
            "modal_KM",
            ("n", "beam"),
            "K11, K12, K22, M11, M22 of mode n (Sec. 2 energies)",
            _modal_KM,
        ),
        KernelSpec(
            "torque_flex",
            ("n", "beam"),
            "(v, theta) amplitudes of mode n per unit modal torque, K_n^-1 (0, 1), without "
            "the cancellation of det K_n",
            _torque_flex,
        ),
        KernelSpec(
            "torsion_S",
            ("n", "beam"),
            "K22 - K12^2 / K11 = (l/2) k^2 (E CM k^2 + G Jd): shear-centre torsional stiffness of "
            "mode n",
            _torsion_S,
        ),
        KernelSpec(
            "charpoly", ("omega", "beam"), "alpha, beta, gamma, delta, epsilon, Eq. (10)", _charpoly
        ),
        KernelSpec(
            "bc_column",
            ("rho", "omega", "beam"),
            "column of the Eq. (12)-(13) matrix for root rho: 8 entries for the basis exp(rho x), "
            "then 8 for exp(rho (x - l))",
            _bc_column,
        ),
        *_reduced("CM0", lambda d: d.charpoly_CM0, lambda d: d.bc_col_CM0),
        *_reduced("zM0_lateral", lambda d: d.charpoly_zM0_lateral, lambda d: d.bc_col_zM0_lateral),
        *_reduced("zM0_torsion", lambda d: d.charpoly_zM0_torsion, lambda d: d.bc_col_zM0_torsion),
        *_reduced(
            "zM0_CM0_torsion",
            lambda d: d.charpoly_zM0_CM0_torsion,
            lambda d: d.bc_col_zM0_CM0_torsion,
        ),
        _integral(
            "duhamel",
            "I(Omega, omega, t), Duhamel integral of Eq. (19), stable at resonance",
            lambda d: d.duhamel_stable,
        ),
        _integral(
            "duhamel_rate",
            "dI/dt, stable form",
            lambda d: d.duhamel_rate_stable,
        ),
        _integral(
            "duhamel_free",
            "I for t > t_e (free vibration after the load left)",
            lambda d: d.duhamel_free,
            free=True,
        ),
        KernelSpec(
            "amp_vertical", ("omega", "P", "beam"), "2 P / (m l omega), Eq. (19a)", _amp_vertical
        ),
        KernelSpec(
            "amp_coupled",
            ("omega", "r", "P", "e", "beam"),
            "e P / (omega M_n), Eq. (19b)",
            _amp_coupled,
        ),
        _integral(
            "duhamel_free_rate",
            "dI/dt for t > t_e (time derivative of duhamel_free)",
            _free_rate,
            free=True,
        ),
        _integral(
            "duhamel_damped",
            "I_zeta(Omega, omega, zeta, t), Duhamel integral with modal damping ratio zeta "
            "(0 < zeta < 1), stable form",
            lambda d: d.duhamel_damped,
            damped=True,
        ),
        _integral(
            "duhamel_damped_rate",
            "dI_zeta/dt, stable form",
            lambda d: d.duhamel_damped_rate,
            damped=True,
        ),
        _integral(
            "duhamel_damped_free",
            "I_zeta for t > t_e (damped free vibration after the load left)",
            lambda d: d.duhamel_damped_free,
            damped=True,
            free=True,
        ),
        _integral(
            "duhamel_damped_free_rate",
            "dI_zeta/dt for t > t_e",
            lambda d: d.duhamel_damped_free_rate,
            damped=True,
            free=True,
        ),
        _integral(
            "duhamel_heavy",
            "I_zeta for any zeta > 0 (under-, critically and overdamped), stable for zeta >= 1/2",
            lambda d: d.duhamel_heavy,
            damped=True,
        ),
        _integral(
            "duhamel_heavy_rate",
            "dI_zeta/dt for any zeta > 0, stable for zeta >= 1/2",
            lambda d: d.duhamel_heavy_rate,
            damped=True,
        ),
        _integral(
            "duhamel_heavy_free",
            "I_zeta for t > t_e, any zeta > 0, stable for zeta >= 1/2",
            lambda d: d.duhamel_heavy_free,
            damped=True,
            free=True,
        ),
        _integral(
            "duhamel_heavy_free_rate",
            "dI_zeta/dt for t > t_e, any zeta > 0, stable for zeta >= 1/2",
            lambda d: d.duhamel_heavy_free_rate,
            damped=True,
            free=True,
        ),
        # -- any supports and spans: the member's state-space form and end relations --
        KernelSpec(
            "member_state",
            ("omega", "beam"),
            "the 144 entries (row-major) of the state matrix A(omega) of y' = A y, "
            "y = (w, dw, d2w, d3w, v, ..., d3theta) (derivation.member)",
            _member_state,
        ),
        KernelSpec(
            "member_ends",
            ("beam",),
            "the 72 entries of D (end displacements w, w', v, v', theta, theta') then the 72 of F "
            "(their conjugate end forces) over the state, row-major (boundary terms of the energy)",
            _member_ends,
        ),
        KernelSpec(
            "member_energy",
            ("beam",),
            "the 144 entries of the mass operator M_y then the 144 of the stiffness operator K_y "
            "over the state, row-major (Hessians of the energy densities)",
            _member_energy,
        ),
    )
}
