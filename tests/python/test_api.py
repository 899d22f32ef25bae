"""The Python API against the command line and the C++ core: the same seeds give the same bytes.

Run by CTest (python.api) as
    NDRL_BIN=<build>/bin/ndrl NDRL_PLAN_REFERENCE=<build>/bin/ndrl_plan_reference \
    PYTHONPATH=<build>/python /usr/bin/python3 -m pytest tests/python
"""
import csv
import os
import pathlib
import signal
import subprocess
import sys
import textwrap

import ndrl  # before torch: LibTorch's products then run on the CLI's kernels
import numpy as np
import pytest
import torch

NDRL = os.environ.get("NDRL_BIN", "ndrl")
PLAN_REFERENCE = os.environ.get("NDRL_PLAN_REFERENCE", "")
ROOT = pathlib.Path(__file__).resolve().parents[2]

TINY_FIT = {"max_updates": 20, "data": {"train_windows": 60, "val_windows": 20, "gan_windows": 60}}


def cli(*args, **kwargs):
    return subprocess.run([NDRL, "--threads", "1", *map(str, args)], check=True, capture_output=True, text=True, **kwargs)


def read_rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module", autouse=True)
def one_thread():
    ndrl.set_threads(1)  # the CLI's default, so that every comparison runs the same kernels


@pytest.fixture(scope="module")
def sde_run(tmp_path_factory):
    """A tiny N-SDE fitted on the stochastic CartPole through the Python API."""
    out = tmp_path_factory.mktemp("fit") / "sde"
    return ndrl.fit_model(env="stoch-cartpole", model="sde", out=out, seed=3, **TINY_FIT)


# ---- envs --------------------------------------------------------------------------------------

def test_the_registry_lists_every_env_with_its_sizes():
    envs = {e["name"]: e for e in ndrl.envs()}
    assert {"stoch-cartpole", "det-cartpole", "hopper-gauss-wind", "walker2d-gauss-wind-no-vel", "swimmer-stiff"} <= set(envs)
    assert (envs["hopper-gauss-wind"]["obs_dim"], envs["hopper-gauss-wind"]["act_dim"]) == (12, 3)
    assert envs["hopper-gauss-wind-no-vel"]["obs_dim"] == 11
    assert envs["hopper-gauss-wind"]["dt"] == pytest.approx(0.008)


def test_reset_and_step_follow_gymnasiums_signatures():
    env = ndrl.make("hopper-gauss-wind", fluid_density=1.0)
    obs, info = env.reset(seed=0)
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float32 and obs.shape == env.observation_space.shape == (12,)
    assert info == {}
    assert env.action_space.shape == (3,) and env.action_space.dtype == np.float32
    np.testing.assert_array_equal(env.action_space.low, -1.0)
    np.testing.assert_array_equal(env.action_space.high, 1.0)
    out = env.step(env.action_space.sample())
    assert len(out) == 5
    obs, reward, terminated, truncated, info = out
    assert obs.dtype == np.float32 and obs.shape == (12,)
    assert isinstance(reward, float) and isinstance(terminated, bool) and isinstance(truncated, bool) and info == {}


def test_an_action_outside_the_bounds_acts_as_the_bound():
    # The env clips (CartPole) or clamps (MuJoCo) to its control range, as Gymnasium's do.
    for name in ("det-cartpole", "hopper-gauss-wind"):
        a, b = ndrl.make(name), ndrl.make(name)
        a.reset(seed=4)
        b.reset(seed=4)
        big = np.full(a.action_space.shape, 7.0, dtype=np.float32)
        obs_a = a.step(big)[0]
        obs_b = b.step(a.action_space.high)[0]
        np.testing.assert_array_equal(obs_a, obs_b, err_msg=name)


def test_an_action_of_the_wrong_size_is_a_value_error():
    env = ndrl.make("hopper-gauss-wind")
    env.reset(seed=0)
    with pytest.raises(ValueError, match="action: has 2 entries; the env takes 3"):
        env.step([0.0, 0.0])


def test_truncation_comes_at_max_episode_steps():
    env = ndrl.make("swimmer-stiff")  # a swimmer never terminates
    env.reset(seed=1)
    zero = np.zeros(env.action_space.shape, dtype=np.float32)
    for t in range(1, env.max_episode_steps + 1):
        _, _, terminated, truncated, _ = env.step(zero)
        assert not terminated
        assert truncated == (t == env.max_episode_steps), t


def test_the_same_seed_gives_the_clis_trajectory_bit_for_bit(tmp_path):
    name, seed, steps = "hopper-gauss-wind", 11, 40
    actions = np.random.default_rng(0).uniform(-1, 1, (steps, 3)).astype(np.float32)
    with open(tmp_path / "actions.csv", "w") as f:
        f.write("t,action_0,action_1,action_2\n")
        for t, a in enumerate(actions):
            f.write(f"{t}," + ",".join(repr(float(x)) for x in a) + "\n")
    cli("rollout", "--env", name, "--episodes", 1, "--seed", seed, "--actions", tmp_path / "actions.csv",
        "--trajectory", tmp_path / "cli.csv", "fluid_density=1")
    rows = read_rows(tmp_path / "cli.csv")
    env = ndrl.make(name, seed=seed, fluid_density=1)
    obs, _ = env.reset(seed=seed)
    for t, row in enumerate(rows):
        cli_obs = np.array([float(row[f"obs_{j}"]) for j in range(12)], dtype=np.float32)
        np.testing.assert_array_equal(obs, cli_obs, err_msg=f"t={t}")
        obs, reward, terminated, truncated, _ = env.step(actions[t])
        assert reward == float(row["reward"]), t
        assert terminated == (row["terminated"] == "1") and truncated == (row["truncated"] == "1"), t


def test_task_functions_give_the_envs_reward_and_termination():
    env = ndrl.make("hopper-gauss-wind", fluid_density=0.0)
    fns = ndrl.TaskFunctions(env, reward_feature="corrected")
    obs, _ = env.reset(seed=2)
    a = np.array([0.3, -0.2, 0.5], dtype=np.float32)
    nxt, reward, terminated, _, _ = env.step(a)
    r = fns.reward(torch.from_numpy(obs)[None], torch.from_numpy(a)[None], torch.from_numpy(nxt)[None])
    assert r.shape == (1,)
    # x is observed: the batched forward term is the env's own (x' - x) / dt, on float32 observations
    assert r.item() == pytest.approx(reward, rel=1e-4)
    assert fns.terminated(torch.from_numpy(nxt)[None]).item() == terminated
    fallen = torch.from_numpy(nxt).clone()[None]
    fallen[0, 1] = 0.1  # the height z (after x) far below the healthy range
    assert fns.terminated(fallen).item()


# ---- models --------------------------------------------------------------------------------------

def test_a_fitted_model_loads_with_its_kind_sizes_and_standardizer(sde_run):
    m = ndrl.load_model(sde_run)
    assert (m.kind, m.stochastic, m.latent) == ("sde", True, False)
    assert m.dims == {"obs_dim": 4, "act_dim": 1, "dt": pytest.approx(0.02)}
    obs = torch.randn(5, 4)
    torch.testing.assert_close(m.obs_from_model(m.obs_to_model(obs)), obs)
    st = m.standardizer
    torch.testing.assert_close(m.obs_to_model(obs), (obs - st["obs_mean"]) / st["obs_std"])


def test_a_models_rollout_is_ndrl_samples_bit_for_bit(sde_run, tmp_path):
    seed, horizon = 9, 12
    actions = np.random.default_rng(1).uniform(-1, 1, (horizon - 1, 1)).astype(np.float32)
    with open(tmp_path / "actions.csv", "w") as f:
        f.write("t,action_0\n" + "".join(f"{t},{repr(float(a[0]))}\n" for t, a in enumerate(actions)))
    cli("sample", "--model", sde_run, "--episodes", 1, "--horizon", horizon, "--seed", seed, "--actions", tmp_path / "actions.csv",
        "--out", tmp_path / "samples.csv")
    model_rows = [r for r in read_rows(tmp_path / "samples.csv") if r["source"] == "model"]
    cli_path = np.array([[float(r[f"obs_{j}"]) for j in range(4)] for r in model_rows], dtype=np.float32)

    m = ndrl.load_model(sde_run)
    env = ndrl.make("stoch-cartpole", seed=seed)
    obs0, _ = env.reset(seed=seed)
    obs0 = torch.from_numpy(obs0)[None]
    acts = torch.from_numpy(actions)[None]
    noise_seed = ndrl.derive_seed(seed, "sample.model")  # the stream `ndrl sample` draws the noise from
    path = m.obs_from_model(m.rollout(m.obs_to_model(obs0), m.act_to_model(acts), horizon, seed=noise_seed))[0]
    path[0] = obs0[0]  # as `ndrl sample` writes t = 0: the real state itself
    np.testing.assert_array_equal(path.numpy(), cli_path)
    # Steps through the state give the same path; without noise the model is deterministic.
    gen = torch.Generator().manual_seed(noise_seed)
    state = m.init(m.obs_to_model(obs0))
    for t in range(horizon - 1):
        state = m.step(state, m.act_to_model(acts[:, t]), generator=gen)
        np.testing.assert_array_equal(m.obs_from_model(state.obs)[0].numpy(), cli_path[t + 1])
    a = m.rollout(m.obs_to_model(obs0), m.act_to_model(acts), horizon)
    torch.testing.assert_close(a, m.rollout(m.obs_to_model(obs0), m.act_to_model(acts), horizon), rtol=0, atol=0)


def test_tensors_cross_without_copies(sde_run):
    obs = torch.zeros(2, 4)
    state = ndrl.ModelState(obs)
    assert state.obs.data_ptr() == obs.data_ptr()
    obs.add_(1.5)  # modified in place on this side: the C++ state sees it
    torch.testing.assert_close(state.obs, torch.full((2, 4), 1.5))
    m = ndrl.load_model(sde_run)
    x = torch.randn(3, 4)
    before = m.obs_to_model(x)
    m.standardizer["obs_mean"].add_(1.0)  # the model's own buffer, not a copy
    torch.testing.assert_close(m.obs_to_model(x), before - 1.0 / m.standardizer["obs_std"])
    m.standardizer["obs_mean"].sub_(1.0)


def test_the_planner_from_python_is_the_c_plus_plus_planner(sde_run):
    if not PLAN_REFERENCE:
        pytest.skip("NDRL_PLAN_REFERENCE not set")
    ref = subprocess.run([PLAN_REFERENCE, str(sde_run), "5", "17"], check=True, capture_output=True, text=True).stdout.split()
    m = ndrl.load_model(sde_run)
    env = ndrl.make("stoch-cartpole", seed=5)
    obs0, _ = env.reset(seed=5)
    agent = ndrl.Sac(env, seed=17)
    planner = ndrl.MpcPlanner({"population": 64, "horizon": 5}, env)
    state = m.init(m.obs_to_model(torch.from_numpy(obs0)[None]))
    action, info = planner.plan(m, state, agent, seed=17)
    assert float.fromhex(ref[0]) == action[0, 0].item()
    assert float.fromhex(ref[1]) == info["best_value"]


# ---- errors, experiments, interrupts -------------------------------------------------------------

def test_bad_input_raises_value_error_with_the_clis_message(tmp_path):
    with pytest.raises(ValueError, match=r"unknown env 'stoch-cartpol' \(did you mean 'stoch-cartpole'\?\); known: "):
        ndrl.make("stoch-cartpol")
    with pytest.raises(ValueError, match=r"field 'env_options.noise_std' = -1"):
        ndrl.make("stoch-cartpole", noise_std=-1)
    with pytest.raises(ValueError, match=r"field 'model' = lsd: must be one of ode, sde, lode, lsde, ens"):
        ndrl.fit_model(model="lsd", out=tmp_path / "bad")
    with pytest.raises(ValueError, match=r"field 'planning.reward' = fast: must be one of faithful, corrected"):
        ndrl.run(ROOT / "configs/mujoco/hopper/sde.yaml", out=tmp_path / "bad2", **{"planning.reward": "fast"})
    with pytest.raises(ValueError, match="is not a run directory"):
        ndrl.load_model(tmp_path)
    assert not (tmp_path / "bad").exists() and not (tmp_path / "bad2").exists()


def test_run_and_plot_are_the_clis(tmp_path):
    cfg = ROOT / "configs/cartpole/transition-small.yaml"
    small = {"data": {"train_windows": 60, "val_windows": 20, "gan_windows": 60, "ensemble_transitions": 300},
             "ode_fit": {"max_epochs": 2, "val_every": 1}, "wgan": {"iterations": 3}, "ens_fit": {"max_epochs": 2},
             "eval_windows": 10, "bootstrap_resamples": 10, "sample_paths": 3}
    out = ndrl.run(cfg, out=tmp_path / "py", **small)
    assert out == tmp_path / "py"
    overrides = ["data.train_windows=60", "data.val_windows=20", "data.gan_windows=60", "data.ensemble_transitions=300",
                 "ode_fit.max_epochs=2", "ode_fit.val_every=1", "wgan.iterations=3", "ens_fit.max_epochs=2",
                 "eval_windows=10", "bootstrap_resamples=10", "sample_paths=3"]
    cli("run", cfg, "--out", tmp_path / "cli", *overrides)
    for f in ("distribution_match.csv", "paths.csv"):
        assert (out / f).read_bytes() == (tmp_path / "cli" / f).read_bytes(), f
    ndrl.plot(out)
    assert (out / "figures").is_dir() and any((out / "figures").iterdir())
    s = ndrl.status(out)  # as `ndrl status`: finished, named by the config it ran
    assert (s["state"], s["experiment"], s["config"], s["seed"]) == ("finished", "cartpole-transition", str(cfg), "0")
    assert s["run_unit"] == "stage" and s["run_eta_s"] is None
    with pytest.raises(ValueError, match="holds no run"):
        ndrl.status(tmp_path)


def test_ctrl_c_in_a_long_call_raises_keyboard_interrupt(tmp_path):
    child = textwrap.dedent(f"""
        import ndrl, pathlib, sys
        pathlib.Path({str(tmp_path / 'started')!r}).touch()
        try:
            ndrl.fit_model(env="stoch-cartpole", model="ode", out={str(tmp_path / 'fit')!r}, seed=1,
                           data={{"train_windows": 20000, "val_windows": 2000}})
        except KeyboardInterrupt:
            print("KeyboardInterrupt")
            sys.exit(0)
        print("finished")
    """)
    p = subprocess.Popen([sys.executable, "-c", child], stdout=subprocess.PIPE, text=True, env=os.environ.copy())
    try:
        # The fit is long (minutes): signal it once its data collection has begun.
        for _ in range(600):
            if (tmp_path / "fit" / "log.txt").exists():
                break
            try:
                p.wait(timeout=0.1)
                break
            except subprocess.TimeoutExpired:
                pass
        p.send_signal(signal.SIGINT)
        out, _ = p.communicate(timeout=120)
    finally:
        p.kill()
    assert out.strip() == "KeyboardInterrupt"
    assert p.returncode == 0
