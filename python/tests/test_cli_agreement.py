# The bindings against the `fog` program: the same library call must give the same numbers
# (bit for bit: both print / return the double itself, the CLI with 17 significant digits).
import csv
import io
import json
import math
import subprocess

import numpy as np
import pytest

import fog

FIG9 = dict(tau_l=5, tau_r=35)


def run(bin_dir, *args):
    r = subprocess.run([str(bin_dir / "fog"), *map(str, args)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    return r.stdout


@pytest.mark.parametrize(
    "kw, flags, w",
    [
        (dict(tau_l=5, tau_r=35, phi="-pi/2"), ["--tau-l", 5, "--tau-r", 35, "--phi", "-pi/2"], -0.42),
        (dict(tau_l=5, tau_r=35, phi=-math.pi / 2), ["--phi", repr(-math.pi / 2)], -0.433),
        (dict(tau_l="2.5", tau_r=40, phi="-1.37", theta_reset="-0.12"),
         ["--tau-l", "2.5", "--tau-r", 40, "--phi", "-1.37", "--theta-reset", "-0.12"], -0.6),
        (dict(hip_rule="fixed", theta_h="0.3", m=60), ["--hip-rule", "fixed", "--theta-h", "0.3", "--m", 60], -1.1),
        # a freeze: slow start, strong brake
        (dict(tau_l=20, tau_r=0), ["--tau-l", 20, "--tau-r", 0], -0.3),
    ],
)
def test_step_matches_fog_step_json(bin_dir, kw, flags, w):
    cli = json.loads(run(bin_dir, "step", "--json", "--w", repr(w), *flags))
    py = fog.step(fog.Params(**kw), w)
    params = cli.pop("params")
    assert set(py) == set(cli)
    for k, v in cli.items():
        assert py[k] == v, k
    params.pop("model")
    assert fog.Params(**kw).as_dict() == params or kw.get("phi") == -math.pi / 2


def test_step_freeze_case_is_a_freeze():
    r = fog.step(fog.Params(tau_l=20, tau_r=0), -0.3)
    assert r["status"] == "freeze" and r["theta_freeze"] > -0.1 and r["t_freeze"] > 0


def test_orbit_matches_fog_orbit_json(bin_dir):
    cli = json.loads(run(bin_dir, "orbit", "--json", "--w0", -0.433, "--steps", 40, "--tau-l", 5, "--tau-r", 35))
    py = fog.orbit(fog.Params(**FIG9), -0.433, 40)
    assert py["end"] == cli["end"] and py["steps"] == cli["steps"]
    assert np.array_equal(py["w"], np.array(cli["w"]))
    assert np.array_equal(py["T"], np.array(cli["T"]))
    assert py["walking_time"] == cli["walking_time"]


def test_orbit_freeze_matches(bin_dir):
    cli = json.loads(run(bin_dir, "orbit", "--json", "--w0", -0.5, "--steps", 50, "--tau-l", 12, "--tau-r", 20))
    py = fog.orbit(fog.Params(tau_l=12, tau_r=20), -0.5, 50)
    assert py["end"] == cli["end"]
    assert np.array_equal(py["w"], np.array(cli["w"]))
    if cli["end"] == "freeze":
        assert py["t_freeze"] == cli["t_freeze"]


def parse_bifurcation(text):
    rows = [r for r in csv.DictReader(io.StringIO("".join(l for l in text.splitlines(True) if not l.startswith("#"))))]
    return rows


@pytest.mark.parametrize("axis, lo, hi", [("phi", -2 * math.pi, 0.0), ("tau_l", 0.0, 8.0)])
def test_orbit_diagram_matches_fog_bifurcation(bin_dir, axis, lo, hi):
    out = run(bin_dir, "bifurcation", "--param", axis, "--from", repr(lo), "--to", repr(hi), "--steps", 41,
              "--iterations", 300, "--keep", 30, "--max-period", 15, "--lyap-steps", 200, "-q")
    rows = parse_bifurcation(out)
    values = []
    for r in rows:  # the axis values as the CLI computed them (shortest round-trip decimals)
        if int(r["index"]) == len(values):
            values.append(float(r[axis]))
    assert len(values) == 41
    d = fog.orbit_diagram(fog.Params(**FIG9), axis, values, n=300, keep=30, max_period=15, lyap_steps=200)
    assert len(d["w"]) == len(rows)
    assert np.array_equal(d["index"], [int(r["index"]) for r in rows])
    assert np.array_equal(d["k"], [int(r["k"]) for r in rows])
    assert np.array_equal(d["w"], [float(r["w"]) for r in rows])
    assert np.array_equal(d["x"], [float(r[axis]) for r in rows])
    first = {int(r["index"]): r for r in reversed(rows)}
    for i in range(41):
        r = first[i]
        assert d["period"][i] == int(r["period"])
        assert d["regime"][i] == r["regime"]
        assert d["freeze_step"][i] == int(r["freeze_step"])
        if r["lyapunov"]:
            assert d["lyapunov"][i] == float(r["lyapunov"])
        else:
            assert math.isnan(d["lyapunov"][i])
    # the diagram over phi has periodic, chaotic and freezing values (Fig. 9), so the comparison covers them
    if axis == "phi":
        assert {"periodic", "freezing"} <= set(d["regime"])


def test_orbit_diagram_same_on_any_thread_count():
    v = np.linspace(-2.0, -0.8, 24)
    a = fog.orbit_diagram(fog.Params(**FIG9), "phi", v, threads=1, n=200, keep=20)
    b = fog.orbit_diagram(fog.Params(**FIG9), "phi", v, threads=0, n=200, keep=20)
    for k in ("w", "k", "index", "period"):
        assert np.array_equal(a[k], b[k])


def test_orbit_diagram_takes_any_array_layout():
    # a strided column view, float32 and a list: the values are read as given, not as raw memory
    grid = np.stack([np.arange(12.0), np.linspace(-6.28, -0.5, 12)], axis=1)[:, 1]
    assert not grid.flags["C_CONTIGUOUS"]
    ref = fog.orbit_diagram(fog.Params(**FIG9), "phi", np.ascontiguousarray(grid), n=100, keep=10)
    for v in (grid, list(grid)):
        d = fog.orbit_diagram(fog.Params(**FIG9), "phi", v, n=100, keep=10)
        assert np.array_equal(d["values"], ref["values"]) and np.array_equal(d["w"], ref["w"])
    one = [fog.orbit_diagram(fog.Params(**FIG9), "phi", [x], n=100, keep=10)["period"][0] for x in grid]
    assert np.array_equal(one, ref["period"])
    f32 = fog.orbit_diagram(fog.Params(**FIG9), "phi", grid.astype(np.float32), n=100, keep=10)
    assert np.array_equal(f32["values"], grid.astype(np.float32).astype(float))


def test_lyapunov_is_the_diagram_column():
    p = fog.Params(**FIG9, phi="-1.37")
    d = fog.orbit_diagram(p, "phi", [p.phi])
    assert fog.lyapunov(p) == d["lyapunov"][0]
    assert fog.lyapunov(fog.Params(tau_l=20, tau_r=0), w0=-0.3) is None  # freezes


def test_bvp_matches_fog_bvp_json(bin_dir):
    cli = json.loads(run(bin_dir, "bvp", "--model", "ip", "--json", "--verified", "--tau-l", 3, "--tau-r", 20))
    py = fog.bvp(fog.Params(tau_l=3, tau_r=20), verified=True)
    for k in ("status", "omega0", "omegaT", "speed_diff", "residual", "iterations", "monotone", "rigorous"):
        assert py[k] == cli[k], k
    assert py["verified"]["status"] == cli["verified"]["status"]


@pytest.mark.parametrize("method", [None, "closed_form"])
def test_simulate_matches_fog_simulate_json(bin_dir, method):
    flags = ["--method", "closed-form"] if method else []  # default: the integrator, in both
    cli = json.loads(run(bin_dir, "simulate", "--model", "ip", "--json", *flags, "--t-end", 3,
                         "--tau-l", 2, "--tau-r", 11, "--clock", "global"))
    py = fog.simulate(fog.Params(tau_l=2, tau_r=11, clock="global"), theta0=0.1, omega0=-1.0, t_end=3, method=method)
    assert py["method"] == (method or "integrator")
    assert py["end"] == cli["end"] and py["heel_strikes"] == cli["heel_strikes"] >= 2
    assert np.array_equal(py["t"], np.array(cli["t"]))
    assert np.array_equal(py["x"], np.array(cli["x"]))
    assert [e["t"] for e in py["events"]] == [e["t"] for e in cli["events"]]
    assert [list(e["after"]) for e in py["events"]] == [e["after"] for e in cli["events"]]


def test_simulate_biped_matches_fog_simulate_json(bin_dir):
    cli = json.loads(run(bin_dir, "simulate", "--model", "biped", "--json", "--t-end", 3, "--tau-l", "2.3",
                         "--tau-r", "15.74", "--omega2-0", 2, "--swing-angle", "relative"))
    py = fog.simulate(fog.Params(tau_l="2.3", tau_r="15.74"), model="biped", omega2_0=2, swing_angle="relative",
                      t_end=3)
    assert py["x"].shape[1] == 4 and py["end"] == cli["end"] and py["heel_strikes"] == cli["heel_strikes"]
    assert np.array_equal(py["t"], np.array(cli["t"]))
    assert np.array_equal(py["x"], np.array(cli["x"]))
    assert [list(e["before"]) for e in py["events"]] == [e["before"] for e in cli["events"]]


@pytest.mark.parametrize("model, flags, kw", [
    ("ip", ["--tau-l", 2, "--tau-r", 11, "--theta0", "0.1"], dict(theta0=0.1)),
    ("biped", ["--tau-l", "2.3", "--tau-r", "15.74", "--omega2-0", 2], dict(omega2_0=2)),
])
def test_simulate_nonlinear_stance_matches_fog_simulate_json(bin_dir, model, flags, kw):
    cli = json.loads(run(bin_dir, "simulate", "--model", model, "--json", "--t-end", 3, "--stance-model", "ip-nonlinear",
                         *flags))
    p = fog.Params(**{k: v for k, v in zip(["tau_l", "tau_r"], flags[1:4:2])})
    py = fog.simulate(p, model=model, t_end=3, stance_model="ip-nonlinear", **kw)
    small = fog.simulate(p, model=model, t_end=3, **kw)
    assert py["stance_model"] == "ip-nonlinear" and cli["params"]["stance_model"] == "ip-nonlinear"
    assert np.array_equal(py["t"], np.array(cli["t"])) and np.array_equal(py["x"], np.array(cli["x"]))
    assert not np.array_equal(py["x"][-1], small["x"][-1])  # a different equation


def test_verified_step_matches_prove_step(bin_dir, tmp_path):
    cert = tmp_path / "step.json"
    r = subprocess.run([str(bin_dir / "prove-step"), "--w", "-0.42", "--w-hi", "-0.419", "--certificate", str(cert)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    c = json.loads(cert.read_text())
    py = fog.verified_step(fog.Params(), "-0.42", "-0.419")
    assert py["status"] == c["verdict"] == "verified"
    for k in ("T", "f", "df_dw", "dT_dw"):
        assert py[k] == tuple(float.fromhex(x) for x in c["enclosures"][k]), k


def test_prove_periodic_orbit_certificate_is_accepted_by_check_certificate(bin_dir, tmp_path):
    r = fog.prove_periodic_orbit(fog.Params(**FIG9, phi="-pi/2"), 3)
    assert r["proven"] and r["minimal_period"] == 3 and r["stability"] == "attracting"
    path = tmp_path / "p3.json"
    path.write_text(r["certificate"])
    c = json.loads(r["certificate"])
    assert c["kind"] == "periodic_orbit" and c["verdict"] == "proven"
    assert [tuple(float.fromhex(x) for x in e) for e in c["boxes"]["enclosure"]] == r["enclosure"]
    chk = subprocess.run([str(bin_dir / "check-certificate"), str(path)], capture_output=True, text=True, timeout=300)
    assert chk.returncode == 0, chk.stdout + chk.stderr
    # the same proof by the executable gives the same enclosures
    out = tmp_path / "cli.json"
    g = ",".join(repr(x) for x in r["guess"])
    e = subprocess.run([str(bin_dir / "prove-periodic-orbit"), "--period", "3", "--guess", g, "--certificate", str(out)],
                       capture_output=True, text=True, timeout=300)
    assert e.returncode == 0, e.stdout + e.stderr
    assert json.loads(out.read_text())["boxes"] == c["boxes"]


def test_orbit_diagram_releases_the_gil():
    # while the diagram runs in another thread, this thread keeps executing Python code; with the
    # GIL held through the C++ call it could not run at all until the call returned
    import threading
    out = {}
    t = threading.Thread(target=lambda: out.update(d=fog.orbit_diagram(fog.Params(**FIG9), "phi",
                                                                      np.linspace(-2 * math.pi, 0, 1500))))
    count = 0
    t.start()
    while "d" not in out and t.is_alive():
        count += 1
    t.join()
    assert len(out["d"]["values"]) == 1500
    assert count > 1000, count


# ---- the nonlinear stance equation (model='ip-nonlinear', the CLI's --model ip-nonlinear) -------

NL = ["--model", "ip-nonlinear"]


@pytest.mark.parametrize("w", [-0.42, -0.6, -0.3])
def test_nonlinear_step_matches_fog_step_json(bin_dir, w):
    cli = json.loads(run(bin_dir, "step", "--json", "--w", repr(w), "--tau-l", 5, "--tau-r", 35, *NL))
    py = fog.step(fog.Params(**FIG9), w, model="ip-nonlinear")
    cli.pop("params")
    assert set(py) == set(cli) and py["model"] == "ip-nonlinear"
    for k, v in cli.items():
        assert py[k] == v, k
    small = fog.step(fog.Params(**FIG9), w)  # a different equation: not the small-angle numbers
    if py["status"] == "step":
        assert py["w_next"] != small["w_next"]


def test_nonlinear_orbit_and_diagram_match_the_cli(bin_dir):
    cli = json.loads(run(bin_dir, "orbit", "--json", "--w0", -0.433, "--steps", 12, "--tau-l", 5, "--tau-r", 35, *NL))
    py = fog.orbit(fog.Params(**FIG9), -0.433, 12, model="ip-nonlinear")
    assert py["end"] == cli["end"] and np.array_equal(py["w"], np.array(cli["w"]))
    out = run(bin_dir, "bifurcation", "--param", "phi", "--from", "-2", "--to", "-1", "--steps", 5,
              "--iterations", 60, "--keep", 10, "--max-period", 5, "--lyap-steps", 40, "-q", *NL)
    rows = parse_bifurcation(out)
    values = sorted({float(r["phi"]) for r in rows})
    d = fog.orbit_diagram(fog.Params(**FIG9), "phi", values, n=60, keep=10, max_period=5, lyap_steps=40,
                          model="ip-nonlinear")
    assert np.array_equal(d["w"], np.array([float(r["w"]) for r in rows]))


def test_nonlinear_verified_step_and_orbit_proof_match_the_provers(bin_dir, tmp_path):
    p = fog.Params(**FIG9, phi="-pi/2")
    v = fog.verified_step(p, -0.42, model="ip-nonlinear")
    assert v["status"] == "verified" and v["model"] == "ip-nonlinear"
    # the non-rigorous nonlinear step lies in the proven enclosure; the small-angle one does not
    w_next = fog.step(p, -0.42, model="ip-nonlinear")["w_next"]
    assert v["f"][0] <= w_next <= v["f"][1]
    assert not (v["f"][0] <= fog.step(p, -0.42)["w_next"] <= v["f"][1])
    r = fog.prove_periodic_orbit(p, 3, model="ip-nonlinear")
    assert r["proven"] and r["minimal_period"] == 3 and r["stability"] == "attracting"
    assert json.loads(r["certificate"])["inputs"]["model"] == "ip-nonlinear"
    # the prover, given the same guess, proves the same enclosures
    g = ",".join(repr(x) for x in r["guess"])
    out = tmp_path / "nl.json"
    e = subprocess.run([str(bin_dir / "prove-periodic-orbit"), "--period", "3", "--guess", g, "--certificate", str(out),
                        "--tau-l", "5", "--tau-r", "35", *NL], capture_output=True, text=True, timeout=300)
    assert e.returncode == 0, e.stdout + e.stderr
    c = json.loads(out.read_text())
    py_c = json.loads(r["certificate"])
    assert c["results"] == py_c["results"]
    # and the same-code re-check accepts the module's certificate
    mine = tmp_path / "py_nl.json"
    mine.write_text(r["certificate"])
    k = subprocess.run([str(bin_dir / "check-certificate"), str(mine)], capture_output=True, text=True, timeout=300)
    assert k.returncode == 0, k.stdout + k.stderr
