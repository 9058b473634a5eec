"""Cross-section properties from geometry: textbook closed forms, finite elements, limits.

Sources:

(Section, appendix, volume and page numbers below were not checked against the originals;
see :mod:`ftvib.crosssection.closed_form` for what was checked.)

* [T] Trahair, *Flexural-Torsional Buckling of Structures*, 1993, Sec. 5.2, and
  Kitipornchai & Trahair, J. Struct. Div. ASCE 106 (1980) 941-957: monosymmetric I,
  shear centre ``h I2 / (I1 + I2)`` below the top flange, ``CM = h^2 I1 I2 / (I1 + I2)``;
* [A] Seaburg & Carter, AISC Steel Design Guide 9, 1997: channel
  ``e0 = 3 b^2 tf / (6 b tf + h tw)``, ``CM = tf b^3 h^2 / 12 (3 b tf + 2 h tw) /
  (6 b tf + h tw)``; tee ``CM = (bf^3 tf^3 / 4 + h^3 tw^3) / 36``;
* [TG] Timoshenko & Gere, *Theory of Elastic Stability*, 1961, Sec. 5.2: ``Jd = sum b t^3 / 3``;
* sectionproperties 3.10 (finite elements of the solid section, Pilkey 2002, Ch. 6, 10).

Coverage:

* the general plate computation reproduces [T], [A], [TG] to rounding for the I, the
  channel (both openings) and the tee;
* every shape against sectionproperties within 2 %, the difference falling in proportion
  to ``t / b`` (thin-plate case below 1 %);
* limits back to the paper's model: a doubly symmetric I has ``zM = 0`` exactly; a
  ``[section]`` table gives exactly the frequencies of the same numbers typed in ``[beam]``;
  mirrored or translated input gives the same properties.
"""

from __future__ import annotations

import math

import pytest
from sections import BEAM_TOML, GIRDER_TOML

from ftvib.crosssection import closed_form, section_input, shapes, thin_walled_properties
from ftvib.crosssection.plates import SectionProperties
from ftvib.free.frequencies import coupled_frequencies
from ftvib.input.config import parse_config

#: Rounding only: the plate sums and the closed forms are the same algebra in another order.
ROUNDING = 1e-12


def _check(props: SectionProperties, ref: dict[str, float], primary_cm: bool = True) -> None:
    for key, expected in ref.items():
        got = getattr(props, key)
        if key == "CM" and primary_cm:
            got = props.CM - props.CM_secondary  # the textbooks give the primary warping
        assert got == pytest.approx(expected, rel=ROUNDING, abs=ROUNDING * 1e-6), key


@pytest.mark.parametrize(
    "dims",
    [(0.4, 0.025, 0.7, 0.035, 1.80, 0.014), (0.9, 0.04, 0.3, 0.02, 1.2, 0.01)],
    ids=["bigger-bottom", "bigger-top"],
)
def test_monosymmetric_i_matches_trahair(dims: tuple[float, ...]) -> None:
    b1, t1, b2, t2, h, tw = dims
    props = thin_walled_properties(shapes.i_girder(h + (t1 + t2) / 2, b1, t1, b2, t2, tw))
    _check(props, closed_form.monosymmetric_i(b1, t1, b2, t2, h, tw))
    # [T]: M is nearer to the bigger flange, i.e. below S when the bottom flange is bigger.
    assert (props.zM < 0) == (b2**3 * t2 > b1**3 * t1)


@pytest.mark.parametrize("opening", ["down", "up"])
def test_channel_matches_aisc(opening: str) -> None:
    b, tf, h, tw = 0.5, 0.016, 1.2, 0.02  # legs b x tf, web h x tw (centre lines)
    props = thin_walled_properties(shapes.channel(b + tw / 2, h + tf, tw, tf, opening))
    _check(props, closed_form.channel(b, tf, h, tw, opening))
    # [A]: M lies behind the web, away from the legs: above the web when they point down.
    web_z = props.plates[1].a[1]
    assert (props.zM_coord > web_z) == (opening == "down")


def test_tee_matches_aisc() -> None:
    b, tf, h, tw = 0.3, 0.02, 0.49, 0.012
    props = thin_walled_properties(shapes.tee(h + tf / 2, b, tf, tw))
    _check(props, closed_form.tee(b, tf, h, tw), primary_cm=False)
    assert props.CM == props.CM_secondary  # all plates meet at M: no primary warping
    assert props.zM_coord == pytest.approx(h, rel=ROUNDING)  # M at the junction


# ------------------------------------------------------------------ finite elements

#: The shapes at a typical bridge plate slenderness (t/b 1/20 to 1/130), scaled by k on t.
FE_CASES = {
    "I": lambda k: shapes.i_girder(1.86, 0.4, 0.025 * k, 0.7, 0.035 * k, 0.014 * k),
    "T": lambda k: shapes.tee(0.5, 0.3, 0.02 * k, 0.012 * k),
    "T-inverted": lambda k: shapes.tee(0.5, 0.3, 0.02 * k, 0.012 * k, "bottom"),
    "channel-down": lambda k: shapes.channel(0.52, 1.22, 0.02 * k, 0.016 * k, "down"),
    "channel-up": lambda k: shapes.channel(0.52, 1.22, 0.02 * k, 0.016 * k, "up"),
    "U": lambda k: shapes.u_trough(1.5, 3.0, 0.03 * k, 0.015 * k, 0.4, 0.03 * k),
}


@pytest.mark.parametrize("name", sorted(FE_CASES))
def test_every_shape_against_sectionproperties(name: str) -> None:
    """On the true solid, with the mesh refined to convergence, every difference is of the
    order t/b that thin-walled theory neglects.  Measured at k = 1 (sectionproperties 3.10):
    |difference| / (t/b) at most 0.39 (the I's Jd), 0.17 for everything but Jd; the bound
    0.5 t/b is the theory's order with a constant below one."""
    pytest.importorskip("sectionproperties")
    from ftvib.checks.section_fe import compare

    check = compare(thin_walled_properties(FE_CASES[name](1.0)))
    assert check.converged and check.refinements >= 1
    for c in check:
        assert abs(c.rel) < 0.5 * check.t_over_b, c


@pytest.mark.parametrize("name", ["I", "T"])
def test_thin_walled_errors_have_the_sign_of_their_cause(name: str) -> None:
    """At T-junctions the centre-line model counts the overlap of web and flange twice, so
    its A and Jy exceed the solid's; its Jd = sum b t^3 / 3 ignores the plates' short ends,
    which carry less (Timoshenko & Goodier's rectangle factor 1 - 0.63 t/b), so it exceeds
    the solid's too.  Measured: A +0.11/+0.15, Jy +0.17/+0.08, Jd +0.39/+0.36 (in t/b)."""
    pytest.importorskip("sectionproperties")
    from ftvib.checks.section_fe import compare

    check = compare(thin_walled_properties(FE_CASES[name](1.0)))
    rel = {c.name: c.rel for c in check}
    for key in ("A", "Jy", "Jd"):
        assert rel[key] > 0.05 * check.t_over_b, (key, rel[key])


@pytest.mark.parametrize("name", ["T", "channel-down"])
def test_difference_is_first_order_in_t_over_b(name: str) -> None:
    """Four times thinner plates: each difference divided by t/b stays the same (first
    order in t/b).  Measured: the ratios change by at most 0.08 (the tee's CM, which is all
    secondary warping and so of higher order) between k = 1 and k = 0.25; 0.1 bounds it."""
    pytest.importorskip("sectionproperties")
    from ftvib.checks.section_fe import compare

    thick = compare(thin_walled_properties(FE_CASES[name](1.0)))
    thin = compare(thin_walled_properties(FE_CASES[name](0.25)))
    # t/b is about a quarter (the centre-line lengths move with the thickness a little)
    assert thin.t_over_b == pytest.approx(thick.t_over_b / 4, rel=0.05)
    for a, b in zip(thick, thin, strict=True):
        assert abs(a.rel / thick.t_over_b - b.rel / thin.t_over_b) < 0.1, (a, b)


def test_true_solid_has_the_fabricated_area() -> None:
    """The solid is the section as cut: a channel of web width W x tw and legs D x tf has
    area W tw + 2 (D - tw) tf (its outer corners filled), and an I of depth d has flanges
    b1 t1 + b2 t2 and a web (d - t1 - t2) tw between them.  For the channel this equals the
    centre-line area exactly: the corner blocks make up for the legs' overlap."""
    from ftvib.checks.section_fe import solid_polygon

    D, W, tw, tf = 0.52, 1.22, 0.02, 0.016
    props = thin_walled_properties(shapes.channel(D, W, tw, tf, "down"))
    assert solid_polygon(props).area == pytest.approx(W * tw + 2 * (D - tw) * tf, rel=1e-12)
    assert props.A == pytest.approx(W * tw + 2 * (D - tw) * tf, rel=1e-12)
    d, b1, t1, b2, t2, tw = 1.86, 0.4, 0.025, 0.7, 0.035, 0.014
    props = thin_walled_properties(shapes.i_girder(d, b1, t1, b2, t2, tw))
    expected = b1 * t1 + b2 * t2 + (d - t1 - t2) * tw
    assert solid_polygon(props).area == pytest.approx(expected, rel=1e-12)


# ------------------------------------------------------------------ limits


def test_doubly_symmetric_i_has_zM_exactly_zero() -> None:
    props = thin_walled_properties(shapes.i_girder(1.23, 0.37, 0.021, 0.37, 0.021, 0.011))
    assert props.zM == 0.0
    assert props.zM_coord == props.zS
    h = 1.23 - 0.021
    If = 0.021 * 0.37**3 / 12
    assert props.CM - props.CM_secondary == pytest.approx(h**2 * If / 2, rel=ROUNDING)  # [T]


def test_section_gives_the_same_frequencies_as_the_numbers_in_beam() -> None:
    """A [section] table and [beam] with its computed numbers (repr, exact) are one beam."""
    section = BEAM_TOML + GIRDER_TOML
    from_section = parse_config(section, "section.toml")
    fields = from_section.section.fields()
    si = {"Jy": "m^4", "Jz": "m^4", "Jd": "m^4", "CM": "m^6", "zM": "m", "m": "kg/m"}
    lines = [f'{k} = "{v!r} {si.get(k, "kg*m")}"' for k, v in fields.items()]
    typed = section.split("[section]")[0] + "\n".join(lines) + "\n"
    from_beam = parse_config(typed, "beam.toml")
    assert from_beam.beam == from_section.beam
    a = [f.omega for f in coupled_frequencies(from_section.beam, 6)]
    b = [f.omega for f in coupled_frequencies(from_beam.beam, 6)]
    assert a == b


def test_mirrored_and_translated_input_gives_the_same_section() -> None:
    plates = shapes.u_trough(1.5, 3.0, 0.03, 0.015, 0.4, 0.03)
    base = thin_walled_properties(plates)
    dy, dz = 0.37, -2.5
    moved = [type(p)((p.a[0] + dy, p.a[1] + dz), (p.b[0] + dy, p.b[1] + dz), p.t) for p in plates]
    other = thin_walled_properties(list(reversed(moved)))
    for key in ("A", "Jy", "Jz", "Jd", "CM", "zM"):
        assert getattr(other, key) == pytest.approx(getattr(base, key), rel=1e-11), key
    assert other.yS == pytest.approx(dy, rel=1e-12)
    assert other.zS == pytest.approx(base.zS + dz, rel=1e-12)


def test_steel_mass_is_density_times_area() -> None:
    s = section_input("I", shapes.i_girder(1.0, 0.3, 0.02, 0.5, 0.03, 0.01))
    assert s.mass.m == pytest.approx(7850.0 * s.props.A, rel=ROUNDING)
    assert s.mass.ThetaM == pytest.approx(7850.0 * (s.props.Jy + s.props.Jz), rel=ROUNDING)
    assert s.mass.offset == 0.0 and not s.warnings
    assert math.isfinite(s.coupling)


def test_mass_centre_at_the_shear_centre_uncouples_the_motion() -> None:
    """Coupled bending-torsion of open sections (Gere, J. Appl. Mech. 21 (1954) 381-387;
    Timoshenko, Young & Weaver, *Vibration Problems in Engineering*, 1974, Sec. 5.13): when
    the mass centre G lies at the shear centre M the lateral and torsional motions uncouple,
    ``omega^2 = E Jz k^4 / m`` and ``(E CM k^4 + G Jd k^2) / Theta_G``.  In the coordinates
    of S this needs the cross term ``m d`` with ``d = zM`` (same sign convention), so it
    checks the sign of the term ``mass_centre`` (:func:`~ftvib.free.mass_centre.mass_centre_shift`)."""
    from ftvib.free.mass_centre import mass_centre_shift
    from ftvib.model.beam import paper_beam

    beam = paper_beam()
    theta_G = 0.3 * beam.ThetaM
    decked = beam.with_(ThetaM=theta_G + beam.m * beam.zM**2)
    for n, _, _, lo_d, hi_d in mass_centre_shift(decked, beam.zM, 3):
        k = n * math.pi / beam.span
        lateral = math.sqrt(beam.E * beam.Jz * k**4 / beam.m)
        torsional = math.sqrt((beam.E * beam.CM * k**4 + beam.G * beam.Jd * k**2) / theta_G)
        # Rounding of a 2x2 quadratic (relative 1e-15 per operation): 1e-10 is generous.
        assert sorted((lo_d, hi_d)) == pytest.approx(sorted((lateral, torsional)), rel=1e-10)
