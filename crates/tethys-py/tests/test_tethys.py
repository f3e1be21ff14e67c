"""Tests of the Python package: the same numbers as the command line, errors instead of
crashes, the components, and a Python loop over them equal to the simulator's, bit for bit."""

import json
import math
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import tethys

EXAMPLES = pathlib.Path(__file__).resolve().parents[1] / "python" / "examples"


def test_metrics_equal_the_command_lines(root: pathlib.Path, cli: pathlib.Path, tmp_path: pathlib.Path) -> None:
    out = tmp_path / "out"
    subprocess.run(
        [str(cli), "run", "scenarios/paper.toml", "--controller", "cnft-asta", "--no-plots", "--out", str(out)],
        cwd=root,
        check=True,
        capture_output=True,
    )
    expected = json.loads((out / "metrics.json").read_text())["metrics"]
    result = tethys.Scenario.from_file(root / "scenarios" / "paper.toml").run("cnft-asta")
    got = result.metrics
    assert set(got) == set(expected)
    for key, value in expected.items():
        if value is None:
            assert got[key] is None, key
        elif isinstance(value, list):
            assert got[key] == pytest.approx(value, rel=0, abs=0), key
        else:
            assert got[key] == value, key
    assert result.stop_reason == "completed"
    assert result.q.shape == (2000, 2) and result.t.shape == (2000,)
    assert set(result.states) == {"alpha", "beta"}


def test_compare_runs_every_controller() -> None:
    runs = tethys.Scenario.paper().with_overrides({"timing.t_end": 1}).compare()
    assert list(runs) == ["smc", "nsm", "nftsm", "cnft-asta"]
    assert all(r.completed and r.tau.shape == (100, 2) for r in runs.values())
    # The paper's ordering of Table 2 on the full run is checked by the repro; here, the
    # arrays belong to their runs.
    assert runs["smc"].states == {}
    assert not np.array_equal(runs["smc"].tau, runs["cnft-asta"].tau)


def test_gain_report_equals_the_command_lines(cli: pathlib.Path) -> None:
    args = {"k1": 2.0, "k2": 30.0, "alpha": 1.5, "beta": 20.0, "lambda_m": 1.0, "lambda_M": 1.5}
    flags = []
    for key, value in args.items():
        flags += ["--" + key.replace("_", "-"), repr(value)]
    expected = json.loads(subprocess.run([str(cli), "gains", "--json", *flags], check=True, capture_output=True, text=True).stdout)
    assert tethys.check_gains(**args) == expected
    assert tethys.check_gains()["all_hold"] is False  # Table 1 fails (10), NOTES 16


def test_python_loop_is_bit_identical_to_the_simulator() -> None:
    sys.path.insert(0, str(EXAMPLES))
    try:
        from own_loop import own_loop
    finally:
        sys.path.pop(0)
    q, tau = own_loop(t_end=2.0)
    reference = tethys.Scenario.paper().with_overrides({"timing.t_end": 2}).run("cnft-asta")
    assert np.array_equal(q, reference.q)
    assert np.array_equal(tau, reference.tau)


def test_plant_terms() -> None:
    arm = tethys.UnderwaterTwoLink.paper()
    q, dq = np.array([0.3, -0.7]), np.array([0.8, -1.1])
    # The worked example of the project's notes (NOTES 6b).
    assert arm.gravity(q) == pytest.approx([94.0758660262, 30.5994883428], abs=1e-9)
    qdd = arm.forward_dynamics(q, dq, np.zeros(2))
    assert qdd == pytest.approx([-6.1793598796, 5.3255095390], abs=1e-9)
    assert np.abs(arm.inverse_dynamics(q, dq, qdd)).max() < 1e-12
    m = arm.mass_matrix(q)
    assert m.shape == (2, 2) and np.allclose(m, m.T) and np.all(np.linalg.eigvalsh(m) > 0)
    assert arm.coriolis_matrix(q, dq).shape == (2, 2)
    air = tethys.TwoLinkArm.paper()
    assert np.array_equal(air.hydrodynamics(q, dq), np.zeros(2))
    lighter = tethys.UnderwaterTwoLink(m2=2.0)
    assert lighter.mass_matrix(q)[1, 1] < m[1, 1]
    # One RK4 step of a short h moves as q̈ says.
    q1, dq1 = arm.step(0.0, q, dq, np.zeros(2), 1e-6)
    assert (dq1 - dq) / 1e-6 == pytest.approx(qdd, rel=1e-4)
    # Lists and integer arrays are accepted; the result is float64.
    assert arm.gravity([0, 0]).dtype == np.float64
    # A strided view of a float64 array is read as it stands.
    strided = np.array([0.3, 9.0, -0.7, 9.0])[::2]
    assert np.array_equal(arm.gravity(strided), arm.gravity(q))


def test_controller_and_observer_components() -> None:
    arm = tethys.UnderwaterTwoLink.paper()
    c = tethys.Controller.cnft_asta(arm)
    assert c.kind == "cnft-asta"
    z = np.zeros(2)
    tau = c.step(0.0, 0.01, [0.15, 0.15], z, z, z, z)
    assert tau.shape == (2,) and np.all(np.isfinite(tau))
    tel = c.telemetry()
    assert set(tel["states"]) == {"alpha", "beta"} and tel["s"].shape == (2,)
    assert tel["states"]["alpha"].shape == (2,)
    c.reset()
    assert np.array_equal(c.step(0.0, 0.01, [0.15, 0.15], z, z, z, z), tau)
    assert tethys.Controller.smc(arm).telemetry()["states"] == {}
    obs = tethys.Hostdo(arm)
    obs.reset(z, z)
    obs.update(z, z, tau, 0.01)
    assert obs.disturbance().shape == (2,)
    q_hat, dq_hat = obs.estimate()
    assert q_hat.shape == dq_hat.shape == (2,)


def test_errors_are_value_errors_with_the_rule() -> None:
    arm = tethys.UnderwaterTwoLink.paper()
    with pytest.raises(ValueError, match=r"shape \(2,\)"):
        arm.mass_matrix(np.zeros(3))
    with pytest.raises(ValueError, match="one-dimensional"):
        arm.mass_matrix(np.zeros((2, 2)))
    with pytest.raises(ValueError, match="array of numbers"):
        arm.gravity(["a", "b"])
    with pytest.raises(ValueError, match="not finite"):
        arm.gravity([math.nan, 0.0])
    with pytest.raises(ValueError, match="positive"):
        arm.step(0.0, [0, 0], [0, 0], [0, 0], -1e-3)
    with pytest.raises(ValueError, match="must be non-negative"):
        tethys.Controller.smc(arm, k=-1.0)
    with pytest.raises(ValueError, match="unknown gain"):
        tethys.Controller.nftsm(arm, kk=1.0)
    with pytest.raises(ValueError, match="l/p"):
        tethys.Controller.nftsm(arm, lp=0.7)
    with pytest.raises(ValueError):
        tethys.Hostdo(arm, zeta=(8.0, -22.0, 8.0, 2.0))
    with pytest.raises(ValueError, match="unknown parameter"):
        tethys.UnderwaterTwoLink(mass=3.0)
    with pytest.raises(ValueError, match="m1"):
        tethys.UnderwaterTwoLink(m1=-3.0)
    with pytest.raises(TypeError):
        tethys.Controller.smc("not a model")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="boom"):

        def bad(t: float) -> np.ndarray:
            raise ValueError("boom")

        arm.step(0.0, [0, 0], [0, 0], [0, 0], 1e-3, bad)
    with pytest.raises(ValueError, match="k1"):
        tethys.check_gains(k1=math.inf)


def test_scenario_errors_carry_the_key_path(root: pathlib.Path, tmp_path: pathlib.Path) -> None:
    with pytest.raises(tethys.ScenarioError) as e:
        tethys.Scenario.from_dict(
            {
                "timing": {"t_end": 1, "ts": 0.01},
                "reference": {"kind": "paper"},
                "controllers": [{"kind": "nftsm", "surface": {"lp": 0.7}}],
            }
        )
    assert e.value.key == "controllers[0].surface.lp"
    assert isinstance(e.value, ValueError)
    with pytest.raises(tethys.ScenarioError) as e:
        tethys.Scenario.paper().with_overrides({"timing.t_endd": 5})
    assert "t_endd" in str(e.value)
    bad = tmp_path / "bad.toml"
    bad.write_text("[[contrllers]]\nkind = \"smc\"\n")
    with pytest.raises(tethys.ScenarioError, match="did you mean `controllers`"):
        tethys.Scenario.from_file(bad)
    with pytest.raises(tethys.ScenarioError):
        tethys.Scenario.from_file(tmp_path / "missing.toml")
    with pytest.raises(KeyError):
        tethys.Scenario.paper().run("pid")


def test_from_dict_equals_the_file(root: pathlib.Path) -> None:
    s = tethys.Scenario.from_dict(
        {"timing": {"t_end": 0.5, "ts": 0.01}, "reference": {"kind": "paper"}, "disturbance": {"kind": "paper"},
         "initial": {"q0": [0.15, 0.15]}, "controllers": [{"kind": "smc"}]}
    )
    a = s.run()
    b = tethys.Scenario.paper().with_overrides({"timing.t_end": 0.5}).run("smc")
    assert np.array_equal(a.q, b.q)


def test_to_pandas() -> None:
    pandas = pytest.importorskip("pandas")
    df = tethys.Scenario.paper().with_overrides({"timing.t_end": 0.2}).run("cnft-asta").to_pandas()
    assert isinstance(df, pandas.DataFrame)
    assert list(df.columns[:5]) == ["t", "q1", "q2", "dq1", "dq2"]
    assert "al1" in df.columns and len(df) == 20


def test_urdf_chains(root: pathlib.Path) -> None:
    arms = root / "scenarios" / "arms"
    alpha = tethys.SerialChain.from_urdf(
        arms / "alpha5.urdf",
        "link_ee",
        root_link="base_link",
        hydro=arms / "alpha5.hydro.toml",
        locked_joints={"alpha_axis_a": 0.0},
        rho_fluid=1025.0,
        current=(0.3, 0.0, 0.0),
    )
    assert alpha.n == 4
    assert alpha.joint_names == ["alpha_axis_e", "alpha_axis_d", "alpha_axis_c", "alpha_axis_b"]
    q, dq = np.array([0.4, 1.2, 0.9, 0.3]), np.array([0.5, -0.4, 0.3, 1.0])
    m = alpha.mass_matrix(q)
    assert m.shape == (4, 4) and np.all(np.linalg.eigvalsh(m) > 0)
    qdd = alpha.forward_dynamics(q, dq, np.zeros(4))
    assert np.abs(alpha.inverse_dynamics(q, dq, qdd)).max() < 1e-10
    assert np.allclose(alpha.hydrodynamics(q, dq), alpha.buoyancy(q) + alpha.drag(q, dq))
    with pytest.raises(ValueError, match=r"shape \(4,\)"):
        alpha.gravity(np.zeros(2))
    with pytest.raises(ValueError, match="alpha_axis_a"):
        tethys.SerialChain.from_urdf(arms / "alpha5.urdf", "link_ee")
    # The paper's arm as a URDF equals the two-link model.
    paper = tethys.SerialChain.from_urdf(
        arms / "paper-2link.urdf", "tool0", hydro=arms / "paper-2link.hydro.toml", gravity=(0.0, -9.8, 0.0)
    )
    arm = tethys.UnderwaterTwoLink.paper()
    q2, dq2 = np.array([0.3, -0.7]), np.array([0.8, -1.1])
    assert np.allclose(paper.forward_dynamics(q2, dq2, np.zeros(2)), arm.forward_dynamics(q2, dq2, np.zeros(2)), rtol=1e-12, atol=1e-12)


def test_scenario_signals_and_urdf_scenarios(root: pathlib.Path) -> None:
    paper = tethys.Scenario.paper()
    assert paper.n == 2 and paper.joint_names == ["joint_1", "joint_2"]
    for t in (0.0, 0.37, 5.0):
        for a, b in zip(paper.reference(t), tethys.paper_reference(t)):
            assert np.array_equal(a, b)
        assert np.array_equal(paper.disturbance(t), tethys.paper_disturbance(t))
    alpha = tethys.Scenario.from_file(root / "scenarios" / "alpha5-tracking.toml").with_overrides({"timing.t_end": 0.5})
    assert alpha.n == 4
    r = alpha.run("cnft-asta")
    assert r.n == 4 and r.q.shape == (50, 4) and r.completed
    assert len(r.metrics["IAE"]) == 4
    assert r.disturbance_true.shape == (50, 4)
    assert alpha.reference(0.0)[0].shape == (4,)
    runs = alpha.compare()
    assert len(runs) == 4 and all(x.tau.shape == (50, 4) for x in runs.values())
