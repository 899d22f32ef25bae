"""ndrl from Python: the environments, models, planner and experiments of ndrl's C++ core.

    import ndrl
    env = ndrl.make("hopper-gauss-wind", fluid_density=1.0)
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

    model = ndrl.load_model("runs/fit-sde-stoch-cartpole-0")      # any fit-model or experiment run
    path = model.rollout(obs0, actions, horizon=20, seed=1)        # torch tensors, batch first

    run_dir = ndrl.run("configs/cartpole/transition-small.yaml", out="runs/t", seed=3)
    ndrl.plot(run_dir)

Envs follow Gymnasium's API (reset -> (obs, info), step -> (obs, reward, terminated, truncated,
info)); observations are numpy float32 arrays. Models, task functions, the planner and SAC take
and return torch tensors without copies. Bad input raises ValueError with the CLI's one-line
message; other failures raise RuntimeError. Long calls (fits, runs, plans, rollouts) release the
GIL, and a Ctrl-C raises KeyboardInterrupt at the next safe point (a run then resumes as after a
kill). Import ndrl before torch: then LibTorch's matrix products run on the same kernels as the
command line (its oneDNN `sgemm_`), and the numbers match the CLI's.
"""
import os
import pathlib
import sys

_here = pathlib.Path(__file__).resolve().parent


def _find_data_dir():
    """The shipped data (MJCF assets, configs, figure scripts): NDRL_DATA_DIR, the build tree's
    share/ndrl beside this package, or the install prefix's."""
    if os.environ.get("NDRL_DATA_DIR"):
        return os.environ["NDRL_DATA_DIR"]
    candidates = [_here.parent.parent / "share" / "ndrl"]  # <build>/python/ndrl -> <build>/share/ndrl
    candidates += [p / "share" / "ndrl" for p in _here.parents]  # <prefix>/lib/python3/dist-packages/ndrl
    for c in candidates:
        if (c / "assets").is_dir():
            return str(c)
    return None


_data = _find_data_dir()
if _data:
    os.environ["NDRL_DATA_DIR"] = _data

# The extension first, with its symbols global: LibTorch's sgemm_ calls then bind to ndrl's
# (core/gemm.hpp), as they do in the ndrl executable. Torch imported earlier keeps OpenBLAS.
_torch_was_loaded = "torch" in sys.modules
_flags = sys.getdlopenflags()
sys.setdlopenflags(_flags | os.RTLD_GLOBAL)
try:
    from . import _ndrl  # noqa: E402
finally:
    sys.setdlopenflags(_flags)
import numpy as np  # noqa: E402
import torch  # noqa: E402,F401  (initialises the tensor types the extension hands out)

from ._ndrl import EnvSpec, ModelState, TaskFunctions as _TaskFunctions  # noqa: E402,F401

__all__ = ["Box", "Env", "derive_seed", "EnvSpec", "Model", "ModelState", "MpcPlanner", "Sac", "TaskFunctions", "envs", "fit_model",
           "load_model", "make", "plot", "run", "set_log_level", "set_quiet", "set_threads", "status"]


def set_log_level(level):
    """The core's log level on stderr: trace, debug, info (the default, as the CLI's), warn,
    error or off."""
    _ndrl.set_log_level(level)


def set_quiet(quiet=True):
    """No progress lines on stderr (the CLI's --quiet). Off a terminal (Jupyter, a log) a long
    call prints a plain line at most every 30 s; a run's log.txt keeps them either way."""
    _ndrl.set_quiet(bool(quiet))


def status(run_dir):
    """Where a run stands, as `ndrl status RUN_DIR` says, from its files alone (it may be running
    in another process or on another machine): a dict with "state" (running, finished or
    stopped), "experiment", "config", "seed", "phase" with "phase_done"/"phase_total"/
    "phase_unit"/"phase_rate_per_s", "run_unit"/"run_done"/"run_total", the ETAs in seconds
    ("phase_eta_s", "run_eta_s", None when unknown or not running; "run_eta_estimate"),
    "env_steps" and "last_eval_return". ValueError when the directory holds no run."""
    return _ndrl.run_status(os.fspath(run_dir))


def derive_seed(seed, name):
    """The seed ndrl derives for the stream `name` of a run seeded `seed` (e.g. `ndrl sample`
    draws its model noise from derive_seed(seed, "sample.model"))."""
    return _ndrl.derive_seed(int(seed), str(name))


def set_threads(threads):
    """LibTorch intra-op threads for what follows (the CLI's --threads; the CLI's default is 1)."""
    _ndrl.set_threads(int(threads))


# ---- envs ------------------------------------------------------------------------------------

class Box:
    """A box of float32 values, as gymnasium.spaces.Box: shape, low, high, dtype, sample(),
    contains()."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        self.dtype = np.dtype(dtype)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), shape or np.shape(low)).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), shape or np.shape(high)).copy()
        self.shape = self.low.shape
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def sample(self):
        """A uniform draw inside finite bounds (standard normal where a bound is infinite)."""
        finite = np.isfinite(self.low) & np.isfinite(self.high)
        x = self._rng.standard_normal(self.shape)
        u = self._rng.uniform(np.where(finite, self.low, 0), np.where(finite, self.high, 1))
        return np.where(finite, u, x).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x, dtype=self.dtype)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class Env:
    """An env of ndrl's registry with Gymnasium's API. Make it with ndrl.make(name, **options)."""

    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, name, seed=0, **options):
        self._env = _ndrl.Env(name, dict(options), int(seed))
        s = self._env.spec
        self.spec = s
        self.name = s.name
        self.dt = s.dt
        self.max_episode_steps = s.max_episode_steps
        self.action_space = Box(np.asarray(s.act_low), np.asarray(s.act_high), (s.act_dim,))
        self.observation_space = Box(-np.inf, np.inf, (s.obs_dim,))

    def reset(self, seed=None, options=None):
        """Starts an episode: (obs, info). With a seed, the env's streams are re-derived from it
        first (the CLI's --seed gives the same episodes)."""
        if options:
            raise ValueError(f"reset: options {sorted(options)} are not supported (set env options in ndrl.make)")
        return self._env.reset(None if seed is None else int(seed)), {}

    def step(self, action):
        """One step under `action` (act_dim numbers): (obs, reward, terminated, truncated, info).
        Truncated comes at max_episode_steps."""
        obs, reward, terminated, truncated = self._env.step(action)
        return obs, reward, terminated, truncated, {}

    @property
    def unwrapped(self):
        return self

    @property
    def elapsed_steps(self):
        return self._env.elapsed_steps

    def close(self):
        pass

    def __repr__(self):
        return f"<ndrl.Env {self.name}: obs {self.spec.obs_dim}, act {self.spec.act_dim}, dt {self.dt}>"


def make(name, seed=0, **options):
    """The env `name` of the registry (see ndrl.envs()) with its options as keywords, e.g.
    make("hopper-gauss-wind", fluid_density=1.0) or make("stoch-cartpole", noise_std=2.0)."""
    return Env(name, seed, **options)


def envs():
    """Every registered env: a list of dicts with name, description, obs_dim, act_dim, dt,
    max_episode_steps and masked_dims (full-observation indices hidden by a POMDP mask)."""
    out = []
    for name, description in _ndrl.env_entries():
        s = _ndrl.Env(name, {}, 0).spec
        out.append({"name": name, "description": description, "obs_dim": s.obs_dim, "act_dim": s.act_dim, "dt": s.dt,
                    "max_episode_steps": s.max_episode_steps, "masked_dims": list(s.masked_dims)})
    return out


def _spec_of(env):
    if isinstance(env, Env):
        return env.spec
    if isinstance(env, EnvSpec):
        return env
    if isinstance(env, str):
        return make(env).spec
    raise ValueError(f"env: give an ndrl.Env, an EnvSpec or an env name, not {type(env).__name__}")


def TaskFunctions(env, **options):  # noqa: N802 (a class to its users)
    """The batched reward and termination of `env` (an Env, EnvSpec or name) on torch tensors:
    reward(obs, action, next_obs) and terminated(next_obs), in raw units, any leading batch dims.
    Options: reward_feature (faithful | corrected), pomdp_termination (never | observable)."""
    return _TaskFunctions(_spec_of(env), dict(options))


# ---- models ----------------------------------------------------------------------------------

class Model:
    """A trained transition model. Tensors are batch first and in model coordinates (see
    obs_to_model / obs_from_model); stochastic models sample when given a generator or a seed,
    and take their deterministic step (drift, means) without."""

    def __init__(self, core):
        self._m = core

    kind = property(lambda self: self._m.kind, doc="ode, sde, lode, lsde or ens")
    latent = property(lambda self: self._m.latent, doc="whether the state carries a latent (lode, lsde)")
    stochastic = property(lambda self: self._m.stochastic, doc="whether step() samples when given noise")
    dims = property(lambda self: {"obs_dim": self._m.obs_dim, "act_dim": self._m.act_dim, "dt": self._m.dt},
                    doc="observation and action sizes and the time step")
    env = property(lambda self: self._m.env, doc="the env the model was fitted on")
    file = property(lambda self: self._m.file, doc="the checkpoint it was loaded from")
    standardizer = property(lambda self: self._m.standardizer,
                            doc="obs_mean, obs_std, act_mean, act_std: model = (raw - mean) / std")

    def init(self, obs, generator=None, seed=None):
        """Start states for observations [B, S] (model coordinates) -> ModelState."""
        return self._m.init(obs, generator, seed)

    def step(self, state, action, generator=None, seed=None):
        """One env step from `state` (ModelState) under `action` [B, A] -> ModelState."""
        return self._m.step(state, action, generator, seed)

    def filter(self, state, real_obs, action):
        """After a real step: the state that holds the real observation (latent models also
        advance their latent)."""
        return self._m.filter(state, real_obs, action)

    def rollout(self, obs0, actions, horizon, generator=None, seed=None):
        """Open loop from obs0 [B, S] under actions [B, >= horizon-1, A] -> [B, horizon, S]."""
        return self._m.rollout(obs0, actions, int(horizon), generator, seed)

    def obs_to_model(self, obs):
        return self._m.obs_to_model(obs)

    def obs_from_model(self, obs):
        return self._m.obs_from_model(obs)

    def act_to_model(self, action):
        return self._m.act_to_model(action)

    def __repr__(self):
        return f"<ndrl.Model {self.kind} on {self.env} from {self.file}>"


def load_model(run_dir, which=""):
    """The trained model of a run directory: a fit-model run, a CartPole experiment (its N-SDE
    with the N-ODE drift, or which="ensemble"), the adaptation's source models, or a MuJoCo run
    after its last saved epoch."""
    return Model(_ndrl.load_model(os.fspath(run_dir), which))


def fit_model(env="stoch-cartpole", model="ode", out=None, seed=0, **overrides):
    """Fits a model as `ndrl fit-model` does and returns its run directory (a pathlib.Path).
    Overrides are the CLI's keys, e.g. fit_model(model="sde", max_updates=50,
    data={"train_windows": 200}) or **{"data.train_windows": 200}."""
    return pathlib.Path(_ndrl.fit_model(env, model, os.fspath(out) if out else "", int(seed), dict(overrides)))


# ---- planner and agent -----------------------------------------------------------------------

class Sac:
    """A SAC agent for an env (its sizes and the paper's preset for the env's family, with
    keyword overrides of the `sac:` keys). Sac.load(path, env) reads a saved agent: a CartPole
    policy (checkpoints/sac-<policy>.pt) or a MuJoCo run's state (checkpoints/state-<epoch>.pt).
    A MuJoCo run's agent was trained on observations standardised by the run's running
    statistics; loaded from its state file, it applies them itself (obs_mean, obs_std), so act,
    sample and q_min take raw env observations in every case."""

    def __init__(self, env, seed=0, **config):
        self._spec = _spec_of(env)
        self._a = _ndrl.Sac(self._spec, dict(config), int(seed))
        self.obs_mean = self.obs_std = None

    @classmethod
    def load(cls, path, env, **config):
        agent = cls(env, 0, **config)
        agent._a.load(os.fspath(path))
        stats = _ndrl.run_obs_standardizer(os.fspath(path), agent._spec.act_dim)
        if stats is not None:
            agent.obs_mean, agent.obs_std = stats
        return agent

    def _obs(self, obs):
        return obs if self.obs_mean is None else (obs - self.obs_mean) / self.obs_std

    def save(self, path):
        self._a.save(os.fspath(path))

    def act(self, obs, deterministic=True, generator=None, seed=None):
        """Actions [B, A] for raw observations [B, S]: the policy's mean, or a sample."""
        return self._a.act(self._obs(obs), deterministic, generator, seed)

    def sample(self, obs, generator=None, seed=None):
        """(action, log_prob, mean_action) of a reparameterised sample."""
        return self._a.sample(self._obs(obs), generator, seed)

    def q_min(self, obs, action):
        return self._a.q_min(self._obs(obs), action)


class MpcPlanner:
    """MPC with actor samples and a critic terminal value (the paper's Algorithm 1 planner).
    `config`: the `planning:` keys (population, horizon, gamma, reward, terminal_action,
    precision); `env`: the env whose reward the plans score."""

    def __init__(self, config=None, env=None, **keys):
        self._p = _ndrl.MpcPlanner({**(config or {}), **keys}, _spec_of(env))

    def plan(self, model, state, agent, generator=None, seed=None):
        """The first action [1, A] (raw units) of the best candidate from `state` (a ModelState of
        batch 1), and a dict with best_value, mean_value and best."""
        return self._p.plan(model._m, state, agent._a, generator, seed)


# ---- experiments -----------------------------------------------------------------------------

def run(config_path, out=None, **overrides):
    """Runs an experiment config as `ndrl run` does (same code, same files, same resume) and
    returns its run directory. Overrides are the CLI's KEY=VALUE keys as keywords."""
    return pathlib.Path(_ndrl.run(os.fspath(config_path), os.fspath(out) if out else "", dict(overrides)))


def plot(*run_dirs, out=None):
    """Draws the figures and claims of run directories (or one sweep directory) as `ndrl plot`
    does, into <dir>/figures unless `out` is given."""
    if not run_dirs:
        raise ValueError("plot: give at least one run directory")
    rc = _ndrl.plot([os.fspath(d) for d in run_dirs], os.fspath(out) if out else "")
    if rc != 0:
        raise ValueError("plot: the figure script refused the input (its message is above)")
