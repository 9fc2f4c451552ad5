"""Independent reference test: the 10-DOF equations of motion by Lagrange's equation.

Reference for every test in this module: an independent sympy derivation of the
paper's Eq 1 (Lagrange's equation with Rayleigh dissipation) from the energies of
Eqs 3-13, written here from the paper's text without reading motocontrol/model.py.
The derived equations are put in the form of Eq 14/15,

    M q'' + C q' + K q = K_w w + C_w w' + B_f f,

with q in Eq 15 order (phi_wr, phi_tr, z_wr, z_tr, phi_wf, phi_tf, z_wf, z_tf, z, mu),
w = (zg_r, zg_f, e_r, e_f) and f = (F_tr, T_tr, F_tf, T_tf, u_r, u_f), and compared
with ``build_model`` for random parameter sets and the paper's set.

Modelling choices, all taken from the paper:

* T1..T5 (Eqs 3-7) keep the spin terms 1/2 I (Omega_0i - phi_dot)^2 with a constant,
  symbolic Omega_0i. Eqs 3-4 print "1/2 m_Tr Z_Tr^2": that is a typo in the paper,
  the term is the ring's translational kinetic energy 1/2 m_Tr Z_Tr_dot^2.
* V1, V2 (Eqs 8-9) and F1, F2 (Eqs 11-12): the tread spring/damper acts between the
  ring and the road including run-out, 1/2 k_tv (Z_T - zg - e)^2 and
  1/2 c_tv (Z_T_dot - zg_dot - e_dot)^2. With zg = e = 0 this is Eqs 8-9/11-12 as
  printed; its input terms are Eqs 17-18 (road) and Eq 25 (run-out).
* V3, F3 (Eqs 10, 13): coupling "paper" uses the suspension deflection as printed,
  z - b mu - Z_Wr - Z_Tr and z + (p - b) mu - Z_Wf - Z_Tf; coupling "absolute" drops
  the Z_T term (z - b mu - Z_Wr, z + (p - b) mu - Z_Wf).
* Q (Eq 20, and the actuators): virtual work F_tr dZ_Tr + T_tr dphi_Tr + (front) +
  u_r d(defl_r) + u_f d(defl_f), defl = the Eq 10 spring's argument, so a positive
  u pushes sprung mass and wheel apart.
"""

import functools

import numpy as np
import pytest
import scipy.linalg
import sympy as sp
from numpy.testing import assert_allclose

from motocontrol import (
    COORDINATES,
    FORCE_INPUTS,
    GROUND_INPUTS,
    MotorcycleParameters,
    build_model,
)

# --------------------------------------------------------------------------- derivation

T = sp.Symbol("t", real=True)
Q_NAMES = ("phi_wr", "phi_tr", "z_wr", "z_tr", "phi_wf", "phi_tf", "z_wf", "z_tf", "z", "mu")
W_NAMES = ("zg_r", "zg_f", "e_r", "e_f")
F_NAMES = ("F_tr", "T_tr", "F_tf", "T_tf", "u_r", "u_f")

# Parameter symbols named exactly like the MotorcycleParameters fields.
PAR_NAMES = tuple(
    f"{n}{s}"
    for s in ("r", "f")
    for n in ("m_w", "I_w", "m_t", "I_t", "R_", "k_theta_", "c_theta_", "k_v", "c_v",
              "k_l", "c_l", "k_tv", "c_tv", "k_", "c_")
) + ("p", "b", "m", "I")
PAR = {name: sp.Symbol(name, positive=True) for name in PAR_NAMES}
# Constant wheel spin rates Omega_0r = U/R_r, Omega_0f = U/R_f (kept symbolic).
OMEGA = {"r": sp.Symbol("Omega_0r", positive=True), "f": sp.Symbol("Omega_0f", positive=True)}


def _derive(coupling):
    """Lagrange's equation (Eq 1) for the energies of Eqs 3-13; returns a dict.

    The coordinates, their rates and accelerations and the inputs and their
    rates are plain symbols; the total time derivative of a momentum is the
    chain rule over them (d/dt g = sum dg/dq q' + dg/dq' q'' + dg/dw w'),
    which is exact for energies that do not depend on time explicitly.
    """
    P = PAR
    q = {n: sp.Symbol(n) for n in Q_NAMES}
    qd = {n: sp.Symbol(f"{n}_dot") for n in Q_NAMES}
    qdd = {n: sp.Symbol(f"{n}_ddot") for n in Q_NAMES}
    w = {n: sp.Symbol(n) for n in W_NAMES}
    wd = {n: sp.Symbol(f"{n}_dot") for n in W_NAMES}
    f = {n: sp.Symbol(n) for n in F_NAMES}
    half = sp.Rational(1, 2)

    def rates(x):  # the rate of a linear combination of coordinates and inputs
        return x.subs({**{q[n]: qd[n] for n in Q_NAMES}, **{w[n]: wd[n] for n in W_NAMES}},
                      simultaneous=True)

    # Suspension deflections: the arguments of the Eq 10 springs (Eq 13 dampers).
    if coupling == "paper":
        defl_r = q["z"] - P["b"] * q["mu"] - q["z_wr"] - q["z_tr"]
        defl_f = q["z"] + (P["p"] - P["b"]) * q["mu"] - q["z_wf"] - q["z_tf"]
    elif coupling == "absolute":
        defl_r = q["z"] - P["b"] * q["mu"] - q["z_wr"]
        defl_f = q["z"] + (P["p"] - P["b"]) * q["mu"] - q["z_wf"]
    else:  # pragma: no cover
        raise ValueError(coupling)

    T_kin = 0
    V = 0
    F = 0
    for s in ("r", "f"):
        Om = OMEGA[s]
        phiW, phiT, ZW, ZT = (f"phi_w{s}", f"phi_t{s}", f"z_w{s}", f"z_t{s}")
        R = P[f"R_{s}"]
        # Eqs 3-4 (ring). The paper prints 1/2 m_T Z_T^2: typo for 1/2 m_T Z_T_dot^2.
        T_kin += (half * P[f"I_t{s}"] * (Om - qd[phiT]) ** 2
                  + half * P[f"m_t{s}"] * qd[ZT] ** 2
                  + half * P[f"m_t{s}"] * (qd[phiT] * R) ** 2)
        # Eqs 5-6 (disc).
        T_kin += half * P[f"I_w{s}"] * (Om - qd[phiW]) ** 2 + half * P[f"m_w{s}"] * qd[ZW] ** 2
        # Eqs 8-9, tread spring measured from the road including run-out.
        tread = q[ZT] - w[f"zg_{s}"] - w[f"e_{s}"]
        V += (half * P[f"k_tv{s}"] * tread ** 2
              + half * P[f"k_v{s}"] * (q[ZW] - q[ZT]) ** 2
              + half * P[f"k_l{s}"] * (q[phiT] * R) ** 2
              + half * P[f"k_theta_{s}"] * (q[phiW] - q[phiT]) ** 2)
        # Eqs 11-12, same with rates.
        F += (half * P[f"c_tv{s}"] * rates(tread) ** 2
              + half * P[f"c_v{s}"] * (qd[ZW] - qd[ZT]) ** 2
              + half * P[f"c_l{s}"] * (qd[phiT] * R) ** 2
              + half * P[f"c_theta_{s}"] * (qd[phiW] - qd[phiT]) ** 2)
    # Eq 7 (sprung mass).
    T_kin += half * P["I"] * qd["mu"] ** 2 + half * P["m"] * qd["z"] ** 2
    # Eq 10 and Eq 13 (suspensions).
    V += half * P["k_r"] * defl_r ** 2 + half * P["k_f"] * defl_f ** 2
    F += half * P["c_r"] * rates(defl_r) ** 2 + half * P["c_f"] * rates(defl_f) ** 2
    # Virtual work of the force inputs (Eq 20 and the suspension actuators).
    dW = (f["F_tr"] * q["z_tr"] + f["T_tr"] * q["phi_tr"]
          + f["F_tf"] * q["z_tf"] + f["T_tf"] * q["phi_tf"]
          + f["u_r"] * defl_r + f["u_f"] * defl_f)

    L = T_kin - V

    def time_derivative(g):
        return (sum(sp.diff(g, q[n]) * qd[n] + sp.diff(g, qd[n]) * qdd[n] for n in Q_NAMES)
                + sum(sp.diff(g, w[n]) * wd[n] for n in W_NAMES))

    momenta = [sp.diff(L, qd[n]) for n in Q_NAMES]
    eoms = [sp.expand(time_derivative(pn) - sp.diff(L, q[n]) + sp.diff(F, qd[n])
                      - sp.diff(dW, q[n]))
            for pn, n in zip(momenta, Q_NAMES)]
    E = sp.Matrix(eoms)
    qdd_v, qd_v, q_v = ([v[n] for n in Q_NAMES] for v in (qdd, qd, q))
    w_v, wd_v, ff = [w[n] for n in W_NAMES], [wd[n] for n in W_NAMES], [f[n] for n in F_NAMES]

    M = E.jacobian(qdd_v)
    C = E.jacobian(qd_v)
    K = E.jacobian(q_v)
    K_w = -E.jacobian(w_v)
    C_w = -E.jacobian(wd_v)
    B_f = -E.jacobian(ff)
    residual = sp.expand(E - (M * sp.Matrix(qdd_v) + C * sp.Matrix(qd_v) + K * sp.Matrix(q_v)
                              - K_w * sp.Matrix(w_v) - C_w * sp.Matrix(wd_v)
                              - B_f * sp.Matrix(ff)))
    mats = {"M": M, "C": C, "K": K, "K_w": K_w, "C_w": C_w, "B_f": B_f}
    args = [PAR[n] for n in PAR_NAMES]
    # The parameter names are plain identifiers: lambdify uses them as they are (no
    # dummies, whose unique naming searched every matrix once per argument).
    numeric = {k: sp.lambdify(args, v, modules="numpy") for k, v in mats.items()}
    return {"eoms": eoms, "E": E, "momenta": momenta, "residual": residual,
            "mats": mats, "numeric": numeric}


@functools.lru_cache(maxsize=None)
def derivation(coupling):
    return _derive(coupling)


def reference_matrices(par, coupling):
    """Evaluate the symbolic matrices of the derivation for a parameter set."""
    vals = [getattr(par, n) for n in PAR_NAMES]
    return {k: np.array(fn(*vals), dtype=float) for k, fn in derivation(coupling)["numeric"].items()}


# ----------------------------------------------------------------- parameter sets

def random_parameter_sets(n, seed=20240611):
    """Random, physically sensible parameter sets around the paper's motorcycle.

    Every nominal value is scaled by a log-uniform factor in [1/2, 2]; tire damping,
    zero in the paper, is drawn explicitly (nonzero everywhere); b is uniform in
    (0.15 p, 0.85 p), strictly inside the wheelbase.
    """
    rng = np.random.default_rng(seed)
    nominal = MotorcycleParameters.paper().as_dict()
    damping_ranges = {  # tire damping, not given by the paper
        "c_theta_": (0.5, 20.0), "c_v": (20.0, 400.0), "c_l": (20.0, 400.0),
        "c_tv": (20.0, 400.0)}
    sets = []
    for _ in range(n):
        v = {}
        for name in PAR_NAMES:
            if name == "b":
                continue
            for prefix, (lo, hi) in damping_ranges.items():
                if name in (prefix + "r", prefix + "f"):
                    v[name] = float(np.exp(rng.uniform(np.log(lo), np.log(hi))))
                    break
            else:
                v[name] = nominal[name] * float(np.exp(rng.uniform(np.log(0.5), np.log(2.0))))
        v["b"] = v["p"] * float(rng.uniform(0.15, 0.85))
        sets.append(MotorcycleParameters(**v))
    return sets


RANDOM_SETS = random_parameter_sets(5)
COUPLINGS = ("paper", "absolute")
CASES = [(c, i) for c in COUPLINGS for i in range(len(RANDOM_SETS))]
CASE_IDS = [f"{c}-set{i}" for c, i in CASES]


@pytest.fixture(scope="module", autouse=True)
def _derivations():
    """Both couplings' derivations, made once for this file before its tests.

    A module fixture: under xdist the file's tests then run on one worker
    (tests/conftest.py), which derives each coupling once, not once per worker.
    """
    return {coupling: derivation(coupling) for coupling in COUPLINGS}


def _compare(actual, desired, name):
    # Reference: independent sympy Lagrange derivation of Eqs 3-13. Both sides are
    # the same sums/products of the parameters (rational arithmetic), so they agree
    # up to float rounding: rtol 1e-12. The absolute floor 1e-13 * max|entry| covers
    # entries formed with cancellation, e.g. K[z, mu] = k_f (p - b) - k_r b.
    scale = max(np.max(np.abs(desired)), 1.0)
    assert actual.shape == desired.shape, name
    assert_allclose(actual, desired, rtol=1e-12, atol=1e-13 * scale, err_msg=name)


# ------------------------------------------------------------------ derivation sanity

@pytest.mark.parametrize("coupling", COUPLINGS)
def test_derivation_is_linear_and_speed_independent(coupling):
    # Reference: independent sympy Lagrange derivation of Eqs 3-13 (self-check).
    der = derivation(coupling)
    # The Lagrange expressions are exactly M q'' + C q' + K q - K_w w - C_w w' - B_f f.
    assert all(r == 0 for r in der["residual"])
    # The spin terms were really kept: the spin momenta dL/dphi_dot contain Omega_0.
    for i, s in ((0, "r"), (1, "r"), (4, "f"), (5, "f")):
        assert der["momenta"][i].has(OMEGA[s])
    # ... but after d/dt (Omega_0 constant) the equations do not depend on Omega_0
    # (not even through terms that would cancel: the expanded equations do not
    # contain it): no speed-dependent matrix entries, the LTI model is speed-independent.
    for e in der["eoms"]:
        for Om in OMEGA.values():
            assert not e.has(Om)
    for mat in der["mats"].values():
        assert not mat.has(*OMEGA.values())


def test_derivation_reproduces_printed_input_matrices():
    # Reference: independent sympy Lagrange derivation of Eqs 3-13, checked against the
    # paper's Eqs 17-18 (road input matrices) and Eqs 24-25 (run-out on Z_T only).
    for coupling in COUPLINGS:
        mats = derivation(coupling)["mats"]
        P = PAR
        Kp = sp.zeros(10, 2)
        Cp = sp.zeros(10, 2)
        Kp[3, 0], Kp[7, 1] = P["k_tvr"], P["k_tvf"]
        Cp[3, 0], Cp[7, 1] = P["c_tvr"], P["c_tvf"]
        assert mats["K_w"][:, :2] == Kp and mats["C_w"][:, :2] == Cp  # Eqs 17-18
        assert mats["K_w"][:, 2:] == Kp and mats["C_w"][:, 2:] == Cp  # Eq 25
        # Eq 20: F on Z_T, T on phi_T.
        for col, row in enumerate((3, 1, 7, 5)):
            expected = sp.zeros(10, 1)
            expected[row] = 1
            assert mats["B_f"][:, col] == expected


# ---------------------------------------------------------------- library comparison

@pytest.mark.parametrize("coupling,index", CASES, ids=CASE_IDS)
def test_matrices_match_lagrange_derivation(coupling, index):
    # Reference: independent sympy Lagrange derivation of Eqs 3-13 (module docstring).
    par = RANDOM_SETS[index]
    ref = reference_matrices(par, coupling)
    model = build_model(par, coupling=coupling)
    assert tuple(COORDINATES) == Q_NAMES
    assert tuple(GROUND_INPUTS) == W_NAMES
    assert tuple(FORCE_INPUTS) == F_NAMES
    for name in ("M", "C", "K", "K_w", "C_w", "B_f"):
        _compare(np.asarray(getattr(model, name), dtype=float), ref[name], name)


@pytest.mark.parametrize("coupling", COUPLINGS)
def test_paper_set_matches_lagrange_derivation(coupling):
    # Reference: independent sympy Lagrange derivation of Eqs 3-13, paper's data set.
    par = MotorcycleParameters.paper()
    ref = reference_matrices(par, coupling)
    model = build_model(par, coupling=coupling)
    for name in ("M", "C", "K", "K_w", "C_w", "B_f"):
        _compare(np.asarray(getattr(model, name), dtype=float), ref[name], name)


# ------------------------------------------------------------------- properties

ALL_SETS = [(c, par) for c in COUPLINGS for par in RANDOM_SETS + [MotorcycleParameters.paper()]]
ALL_IDS = [f"{c}-{'paper' if i == len(RANDOM_SETS) else f'set{i}'}"
           for c in COUPLINGS for i in range(len(RANDOM_SETS) + 1)]


@pytest.mark.parametrize("coupling,par", ALL_SETS, ids=ALL_IDS)
def test_matrix_symmetry_and_definiteness(coupling, par):
    # Reference: Lagrange's equation with quadratic T, V, F (Eqs 3-13; independent sympy
    # derivation) gives symmetric M, C, K and a positive definite M (every coordinate
    # carries kinetic energy). Symmetry is checked to rounding of the entries.
    model = build_model(par, coupling=coupling)
    for name in ("M", "C", "K"):
        A = np.asarray(getattr(model, name), dtype=float)
        assert_allclose(A, A.T, rtol=0, atol=1e-14 * np.max(np.abs(A)), err_msg=name)
    np.linalg.cholesky(np.asarray(model.M, dtype=float))  # raises if not SPD
    assert np.all(np.linalg.eigvalsh(model.M) > 0)
    # The derivation itself has these properties too.
    ref = reference_matrices(par, coupling)
    for name in ("M", "C", "K"):
        assert np.array_equal(ref[name], ref[name].T)


def _sorted_eigs(lam):
    lam = np.asarray(lam, dtype=complex)
    # Clean the rounding-level imaginary part of real eigenvalues so that sorting by
    # (imag, real) pairs the two spectra reliably.
    im = np.where(np.abs(lam.imag) < 1e-9 * np.abs(lam), 0.0, lam.imag)
    lam = lam.real + 1j * im
    return lam[np.lexsort((lam.real, lam.imag))]


@pytest.mark.parametrize("coupling,par", ALL_SETS, ids=ALL_IDS)
def test_state_space_poles_are_roots_of_lagrange_pencil(coupling, par):
    # Reference: roots of det(M s^2 + C s + K) = 0 with M, C, K from the independent
    # sympy Lagrange derivation of Eqs 3-13, computed as the generalized eigenvalues of
    # the linearized pencil [[0, I], [-K, -C]] - s [[I, 0], [0, M]] (scipy QZ).
    ref = reference_matrices(par, coupling)
    n = 10
    A_pen = np.block([[np.zeros((n, n)), np.eye(n)], [-ref["K"], -ref["C"]]])
    B_pen = np.block([[np.eye(n), np.zeros((n, n))], [np.zeros((n, n)), ref["M"]]])
    lam_ref = _sorted_eigs(scipy.linalg.eig(A_pen, B_pen, right=False))
    model = build_model(par, coupling=coupling)
    sys = model.state_space(model.proper_outputs)
    assert sys.nstates == 20
    lam_lib = _sorted_eigs(np.linalg.eigvals(sys.A))
    # Tolerance: both are backward stable eigen-solvers, so each eigenvalue has an
    # error ~ eps * ||A|| * kappa(lambda); ||A|| ~ k_tv/m_t ~ 1e6 s^-2, the slowest pole
    # ~ 10 s^-1, so eps * ||A|| / |lambda| ~ 1e-11 for the slowest pole; the modes are
    # lightly damped and well separated (eigenvalue condition numbers ~ 1-10). Observed
    # differences are <= 2e-11; rtol 1e-9 leaves a margin of ~50.
    assert_allclose(lam_lib, lam_ref, rtol=1e-9)


FRF_CASES = CASES + [(c, "paper") for c in COUPLINGS]
FRF_IDS = CASE_IDS + [f"{c}-paper" for c in COUPLINGS]


@pytest.mark.parametrize("coupling,index", FRF_CASES, ids=FRF_IDS)
def test_state_space_frequency_response_matches_lagrange(coupling, index):
    # Reference: the frequency response of the independent sympy Lagrange derivation
    # of Eqs 3-13, X(jw) = (K - w^2 M + jw C)^-1 [K_w + jw C_w, B_f], for the coordinate
    # outputs q, their rates jw X and accelerations -w^2 X (checks the input
    # realization, incl. the c_tv w' term that the library realizes by a state shift).
    par = MotorcycleParameters.paper() if index == "paper" else RANDOM_SETS[index]
    ref = reference_matrices(par, coupling)
    model = build_model(par, coupling=coupling)
    sys = model.state_space(model.proper_outputs)
    labels = list(sys.output_labels)
    # With tread damping c_tv != 0 the ring accelerations z_tr'', z_tf'' have a
    # direct term in w'' (improper): only those two may be missing from the outputs.
    proper_ddot = [n for n in Q_NAMES
                   if not (n in ("z_tr", "z_tf") and np.any(ref["C_w"] != 0))]
    ddot = [n for n in Q_NAMES if n + "_ddot" in labels]
    assert set(proper_ddot) <= set(ddot)
    cols = [sys.input_labels.index(n) for n in W_NAMES + F_NAMES]
    A, B, Cm, D = (np.asarray(x, dtype=float) for x in (sys.A, sys.B, sys.C, sys.D))
    for omega in (3.0, 40.0, 150.0, 600.0):
        s = 1j * omega
        X = np.linalg.solve(ref["K"] + s * ref["C"] + s ** 2 * ref["M"],
                            np.hstack([ref["K_w"] + s * ref["C_w"], ref["B_f"]]))
        G = (Cm @ np.linalg.solve(s * np.eye(A.shape[0]) - A, B) + D)[:, cols]
        checks = (
            ([labels.index(n) for n in Q_NAMES], X),
            ([labels.index(n + "_dot") for n in Q_NAMES], s * X),
            ([labels.index(n + "_ddot") for n in ddot],
             s ** 2 * X[[Q_NAMES.index(n) for n in ddot]]),
        )
        # Relative to the largest response of each column; both sides are solves of
        # well-conditioned systems at these frequencies (observed <= 1e-11): 1e-9.
        for rows, Xref in checks:
            scale = np.max(np.abs(Xref), axis=0)
            assert_allclose(G[rows] / scale, Xref / scale, rtol=0, atol=1e-9,
                            err_msg=f"omega={omega}")
