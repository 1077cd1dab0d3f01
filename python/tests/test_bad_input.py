# Bad input raises ValueError whose one-line message names the parameter (as the keyword is
# spelled in Python) and its allowed range; wrong types raise TypeError; nothing crashes.
import math

import numpy as np
import pytest

import fog

P = fog.Params()


@pytest.mark.parametrize(
    "call, words",
    [
        (lambda: fog.Params(tau_l=-1), ["tau_l", "[0, 1e6]"]),
        (lambda: fog.Params(tau_l="-1e-400"), ["tau_l", "[0, 1e6]"]),  # decided on the exact number
        (lambda: fog.Params(theta_reset=0), ["theta_reset", "[-1, 0)"]),
        (lambda: fog.Params(g=float("nan")), ["g", "finite"]),
        (lambda: fog.Params(l=math.inf), ["l", "finite"]),
        (lambda: fog.Params(phi="abc"), ["phi", "pi"]),
        (lambda: fog.Params(phi=2000), ["phi", "[-1000, 1000]"]),
        (lambda: fog.Params(hip_rule="sideways"), ["hip_rule", "twice_step"]),
        (lambda: fog.Params(clock="wall"), ["clock", "per_step"]),
        (lambda: fog.Params(hip_rule="fixed", theta_h=2), ["theta_h", "[0, 1.5]"]),
        (lambda: P.replace(m=0), ["m", "(0, 1e6]"]),
        (lambda: fog.step(P, 0.0), ["w", "< 0"]),
        (lambda: fog.step(P, float("nan")), ["w", "finite"]),
        (lambda: fog.step(P, -0.4, t_max=0), ["t_max", "(0, 1000]"]),
        (lambda: fog.step(P, -0.4, cell=1), ["cell", "[1e-5, 0.1]"]),
        (lambda: fog.orbit(P, -0.4, 0), ["n", "[1, 10000000]"]),
        (lambda: fog.orbit(P, 1.0, 10), ["w0", "< 0"]),
        (lambda: fog.orbit_diagram(P, "speed", [1.0]), ["param", "tau_l"]),
        (lambda: fog.orbit_diagram(P, "tau_l", [1.0, -2.0]), ["values", "tau_l in [0, 1e6]"]),
        (lambda: fog.orbit_diagram(P, "phi", [np.nan]), ["values", "finite"]),
        (lambda: fog.orbit_diagram(P, "w0", [-0.4, 0.2]), ["values", "< 0"]),
        (lambda: fog.orbit_diagram(P, "phi", np.zeros((2, 2))), ["values", "1-D"]),
        (lambda: fog.orbit_diagram(P, "phi", [1.0], n=10, keep=20), ["keep", "[1, 10]"]),
        (lambda: fog.orbit_diagram(P, "phi", [1.0], threads=-1), ["threads", "[0, 4096]"]),
        (lambda: fog.orbit_diagram(P.replace(clock="global"), "phi", [1.0]), ["clock", "per_step"]),
        (lambda: fog.lyapunov(P, n=1), ["n", "[2,"]),
        (lambda: fog.simulate(P, t_end=-1), ["t_end", ""]),
        (lambda: fog.simulate(P, method="euler"), ["method", "closed_form"]),
        (lambda: fog.simulate(P, omega0=math.nan), ["omega0", "finite"]),
        (lambda: fog.simulate(P, model="quadruped"), ["model", "ip or biped"]),
        (lambda: fog.simulate(P, model="biped", method="closed_form"), ["method", "integrator"]),
        (lambda: fog.simulate(P, model="biped", x0=[0.1, -0.1]), ["x0", "3 numbers"]),
        (lambda: fog.simulate(P, model="biped", omega2_0=500), ["omega2_0", "[-100, 100]"]),
        (lambda: fog.simulate(P, model="biped", swing_angle="sideways"), ["swing_angle", "inertial"]),
        (lambda: fog.bvp(P, T=-1), ["T", ""]),
        (lambda: fog.bvp(P, theta_T="-0.5"), ["theta", "theta_reset"]),
        (lambda: fog.verified_step(P, 0.1), ["w_lo", "< 0"]),
        (lambda: fog.verified_step(P, -0.4, -0.5), ["w_hi", ">= w_lo"]),
        (lambda: fog.verified_step(P, "-0.4x"), ["w_lo", "pi"]),
        (lambda: fog.verified_step(P, -0.4, precision=8), ["precision", "[24, 100000]"]),
        (lambda: fog.verified_step(P.replace(clock="global"), -0.4), ["clock", "per_step"]),
        (lambda: fog.prove_periodic_orbit(P, 0), ["period", "[1, 64]"]),
        (lambda: fog.prove_periodic_orbit(P, 3, [-0.4, -0.41]), ["guess", "3 values"]),
        (lambda: fog.prove_periodic_orbit(P, 2, [-0.4, 0.41]), ["guess", "< 0"]),
        (lambda: fog.step(P, -0.4, model="ip-cubic"), ["model", "ip-nonlinear"]),
        (lambda: fog.simulate(P, stance_model="sin"), ["stance_model", "ip-nonlinear"]),
        (lambda: fog.simulate(P, method="closed_form", stance_model="ip-nonlinear"), ["method", "no closed form"]),
        (lambda: fog.orbit_diagram(P, "phi", [1.0], model=""), ["model", "ip-nonlinear"]),
        (lambda: fog.verified_step(P, -0.4, model="nonlinear"), ["model", "ip-nonlinear"]),
        (lambda: fog.verified_step(P, -0.4, precision=128, model="ip-nonlinear"), ["precision", "0 for model"]),
        (lambda: fog.prove_periodic_orbit(P, 3, model="biped"), ["model", "ip-nonlinear"]),
    ],
)
def test_bad_input_raises_value_error_naming_the_parameter(call, words):
    with pytest.raises(ValueError) as e:
        call()
    msg = str(e.value)
    assert "\n" not in msg
    assert msg.startswith("invalid "), msg
    for word in words:
        assert word in msg, msg


@pytest.mark.parametrize("call", [lambda: fog.Params(tau=1), lambda: fog.Params(tau_l=True),
                                  lambda: fog.Params(tau_l=[1]), lambda: fog.step(P, "x")])
def test_wrong_types_raise_type_error(call):
    with pytest.raises(TypeError):
        call()


def test_computation_failure_is_runtime_error_not_a_crash():
    with pytest.raises(RuntimeError, match="no heel strike and no freeze"):
        fog.step(P, -0.4, t_max=0.01)


def test_not_proven_is_a_status_not_an_exception():
    # a box straddling the freezing boundary: neither a step nor a freeze can be proven for all of it
    r = fog.verified_step(P, -0.5, -0.3)
    assert r["status"] == "not_verified" and r["reason"] and not r["rigorous"]
    r = fog.prove_periodic_orbit(P, 2, [-0.9, -0.5])
    assert r["status"] != "verified" and not r["proven"] and r["reason"]


def test_params_exact_text_and_floats():
    p = fog.Params(phi="-pi/2", tau_l="0.1")
    assert p.text("phi") == "-pi/2" and p.text("tau_l") == "0.1"
    assert p.phi == -math.pi / 2 and p.tau_l == 0.1
    q = fog.Params(phi=-math.pi / 2)
    assert float.fromhex(q.text("phi")) == -math.pi / 2  # a float is the exact double it is
    assert fog.Params(tau_l=np.float64(2.5)).tau_l == 2.5 and fog.Params(tau_l=np.int64(3)).text("tau_l") == "3"
