"""Modal table: the paper's Table 1, closed forms, damped modes, output formats."""

import json

import numpy as np
import pytest

from motocontrol import COORDINATES, MotorcycleParameters, build_model, modal_table
from motocontrol import paper as paper_module

# Reference: the paper's Table 1 ("Motorcycle model natural frequencies and mode
# shapes"), copied literally from the paper text (the paper's section
# "Motorcycle Physical Properties"): mode, value [Hz], description as printed.
# Kept here, not read from motocontrol.paper, so that the test reference does
# not come from the code under test.
TABLE_1_AS_PRINTED = (
    (1, 1.87, "Motorcycle bounce"),
    (2, 2.67, "Motorcycle pitch"),
    (3, 15.80, "Torsional rear tire and wheel (in phase)"),
    (4, 17.40, "Torsional front tire and wheel (in phase)"),
    (5, 22.85, "Vertical displacement of rear wheel"),
    (6, 23.28, "Vertical displacement of front wheel"),
    (7, 41.64, "Torsional rear tire and wheel (in opposite phase)"),
    (8, 41.70, "Torsional rear tire and wheel (in opposite phase)"),
    (9, 83.27, "Vertical displacement of rear tire"),
    (10, 98.81, "Vertical displacement of front tire"),
)
# The one correction: the paper prints the 7th and 8th modes both as the rear
# pair. Each wheel's torsional pair (phi_w, phi_t) is a 2-DOF system of its own
# (test_torsional_modes_closed_form): front 41.563 Hz, rear 41.723 Hz, so in
# ascending order the 7th is the front pair.
TABLE_1_CORRECTED = tuple(
    (i, f, "Torsional front tire and wheel (in opposite phase)" if i == 7 else d)
    for i, f, d in TABLE_1_AS_PRINTED)


@pytest.fixture(scope="module")
def paper():
    return MotorcycleParameters.paper()


@pytest.fixture(scope="module")
def table(paper):
    return modal_table(build_model(paper))


def test_library_table1_is_the_papers():
    # motocontrol.paper.TABLE_1 (used by the report and the CLI) must hold the
    # printed table exactly: frequencies as printed (exact float equality of the
    # same decimal literals), printed wording, and the corrected description.
    lib = paper_module.TABLE_1
    assert [row.index for row in lib] == [i for i, _, _ in TABLE_1_AS_PRINTED]
    assert [row.frequency_hz for row in lib] == [f for _, f, _ in TABLE_1_AS_PRINTED]
    assert [row.printed for row in lib] == [d for _, _, d in TABLE_1_AS_PRINTED]
    assert [row.description for row in lib] == [d for _, _, d in TABLE_1_CORRECTED]


def test_table1_frequencies(table):
    # Reference: the paper's Table 1 (literal copy above); the model must give every
    # frequency within 0.5 % (the printed values have 3-4 significant digits).
    want = np.array([f for _, f, _ in TABLE_1_AS_PRINTED])
    got = table.frequencies_hz
    assert np.all(np.abs(got / want - 1) < 0.005), np.round(got, 2)


def test_table1_descriptions(table):
    # Reference: the paper's Table 1 wording, with the 7th mode corrected to the
    # front pair (see TABLE_1_CORRECTED and the closed-form test below).
    assert table.descriptions == tuple(d for _, _, d in TABLE_1_CORRECTED)


def _torsional_closed_form(I_w, J_t, k_theta, k_l_R2):
    """Roots of det([[k_th - w^2 I_w, -k_th], [-k_th, k_th + k_l R^2 - w^2 J_t]]) = 0 [Hz]."""
    a = I_w * J_t
    b = k_theta * J_t + (k_theta + k_l_R2) * I_w
    c = k_theta * k_l_R2
    disc = np.sqrt(b * b - 4 * a * c)
    return np.sqrt(np.array([(b - disc), (b + disc)]) / (2 * a)) / (2 * np.pi)


def test_torsional_modes_closed_form(paper, table):
    # Reference: each wheel's torsional pair (phi_w, phi_t) is uncoupled from the
    # rest (Eqs 3-13), a 2-DOF system with disc inertia I_w, ring inertia
    # I_t + m_t R^2, springs k_theta and k_l R^2; its quadratic in w^2 is solved here.
    P = paper
    rear = _torsional_closed_form(P.I_wr, P.I_tr + P.m_tr * P.R_r**2, P.k_theta_r,
                                  P.k_lr * P.R_r**2)
    front = _torsional_closed_form(P.I_wf, P.I_tf + P.m_tf * P.R_f**2, P.k_theta_f,
                                   P.k_lf * P.R_f**2)
    by_desc = {m.description: m.frequency_hz for m in table}
    assert by_desc["Torsional rear tire and wheel (in phase)"] == pytest.approx(rear[0], rel=1e-10)
    assert by_desc["Torsional rear tire and wheel (in opposite phase)"] == pytest.approx(
        rear[1], rel=1e-10)
    assert by_desc["Torsional front tire and wheel (in phase)"] == pytest.approx(
        front[0], rel=1e-10)
    assert by_desc["Torsional front tire and wheel (in opposite phase)"] == pytest.approx(
        front[1], rel=1e-10)
    assert front[1] < rear[1]  # why the paper's 7th mode is the front pair
    # The closed forms as quoted in the correction above (printed to 3 decimals).
    assert front[1] == pytest.approx(41.563, abs=5e-4)
    assert rear[1] == pytest.approx(41.723, abs=5e-4)


def test_absolute_coupling_frequencies(paper):
    # Reference: the absolute-coordinate form of Eq 10 (suspension on z - b mu - Z_W)
    # solved by hand from the energy terms gives about 1.91, 2.72, 22.54 and 82.75 Hz
    # (test_lagrange.py derives that model independently with sympy); quoted to 2
    # decimals, so 0.5 % is generous.
    t = modal_table(build_model(paper, coupling="absolute"))
    f = dict(zip(t.descriptions, t.frequencies_hz))
    assert f["Motorcycle bounce"] == pytest.approx(1.91, rel=5e-3)
    assert f["Motorcycle pitch"] == pytest.approx(2.72, rel=5e-3)
    assert f["Vertical displacement of rear wheel"] == pytest.approx(22.54, rel=5e-3)
    assert f["Vertical displacement of rear tire"] == pytest.approx(82.75, rel=5e-3)


def test_damped_modes_match_state_matrix(paper, table):
    # Each mode's damped frequency and ratio must be an eigenvalue of A:
    # lambda = -zeta wd/sqrt(1-zeta^2) + j wd.
    A = build_model(paper).state_space().A
    lam = np.linalg.eigvals(A)
    for m in table:
        wd = 2 * np.pi * m.damped_frequency_hz
        z = m.damping_ratio
        ev = -z * wd / np.sqrt(1 - z * z) + 1j * wd
        assert np.min(np.abs(lam - ev)) <= 1e-8 * abs(ev)
        # Light damping: the damped frequency is close to the undamped one.
        assert m.damped_frequency_hz <= m.frequency_hz * 1.05


def test_undamped_model_has_zero_damping(paper):
    # Closed form: with no damping at all, f_d = f_n and zeta = 0.
    t = modal_table(build_model(paper.replace(c_r=0.0, c_f=0.0)))
    for m in t:
        assert m.damping_ratio == pytest.approx(0.0, abs=1e-9)
        assert m.damped_frequency_hz == pytest.approx(m.frequency_hz, rel=1e-8)


def test_overdamped_mode(paper):
    # A very stiff damper on a light, soft wheel makes its hop mode overdamped:
    # two real eigenvalues, zeta >= 1, f_d = 0; the product of the two real
    # eigenvalues is wn^2 of that damped mode.
    par = paper.replace(c_vr=2.0e5)
    t = modal_table(build_model(par))
    over = [m for m in t if m.damped_frequency_hz == 0.0]
    assert over, "expected an overdamped mode"
    assert all(m.damping_ratio >= 1.0 for m in over)
    assert len(t) == 10


def test_shapes_normalised_and_dominant(table):
    for m in table:
        assert np.max(np.abs(m.shape)) == pytest.approx(1.0)
        assert m.shape[np.argmax(np.abs(m.shape))] == pytest.approx(1.0)
        assert m.energy_fraction.sum() == pytest.approx(1.0)
        assert m.dominant and set(m.dominant) <= set(COORDINATES)
    assert table[0].dominant[0] == "z" and table[1].dominant[0] == "mu"


def test_text_and_json(table):
    text = table.to_text()
    for d in table.descriptions:
        assert d in text
    assert "f_n [Hz]" in text and "zeta" in text
    doc = json.loads(table.to_json())
    assert doc["coupling"] == "paper" and len(doc["modes"]) == 10
    assert doc["modes"][0]["frequency_hz"] == pytest.approx(table[0].frequency_hz)
    assert set(doc["modes"][4]["shape"]) == set(COORDINATES)


def test_bad_model():
    with pytest.raises(TypeError, match="MotorcycleModel"):
        modal_table("bike")


def test_wide_parameter_set_gives_modes_without_warnings(paper):
    # A near-massless sprung mass (1e-9 kg) is still resolvable; the modal
    # table must come out with no RuntimeWarning (project rule: never warn and
    # carry on). Reference for the top mode: the closed form
    # w^2 = (k_r + k_f)/m of the sprung mass alone on its springs (the coupling
    # to the wheels changes it by O(m/m_w) ~ 1e-10 relative).
    import warnings

    par = paper.replace(m=1e-9)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        t = modal_table(build_model(par))
    assert len(t) == 10 and np.all(t.frequencies_hz > 0)
    f_top = np.sqrt((par.k_r + par.k_f) / par.m) / (2 * np.pi)
    assert t[9].frequency_hz == pytest.approx(f_top, rel=1e-6)
    assert t[9].description == "Motorcycle bounce"


def test_degenerate_parameter_set_has_no_model(paper):
    # The reported file value m = 1e-30 kg: refused when the model is built
    # (tests/test_model.py checks the message), so modal_table never sees it.
    with pytest.raises(ValueError, match="numerically degenerate"):
        modal_table(build_model(paper.replace(m=1e-30)))
