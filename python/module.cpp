// The Python extension `ndrl._ndrl`: the C++ core as Python objects. Tensors cross as torch
// tensors without copies (LibTorch's own pybind11 casters; the module links the same LibTorch
// as Debian's python3-torch). The Python package python/ndrl/__init__.py builds the
// Gymnasium-style API on top of these classes.
//
// Errors: BadInput becomes ValueError with the CLI's one-line message; Interrupted (a Ctrl-C seen
// at a safe point of a long call) becomes KeyboardInterrupt; every other C++ error RuntimeError.
// Long calls release the GIL; while they run, each metric the core logs is a safe point that
// asks Python whether a signal arrived.
#include <Python.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <torch/csrc/utils/pybind.h>
#include <torch/torch.h>

#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "ndrl/agents/mpc_planner.hpp"
#include "ndrl/agents/sac.hpp"
#include "ndrl/core/build_info.hpp"
#include "ndrl/core/config.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/gemm.hpp"
#include "ndrl/core/interrupt.hpp"
#include "ndrl/core/log.hpp"
#include "ndrl/core/progress.hpp"
#include "ndrl/core/rng.hpp"
#include "ndrl/core/run_dir.hpp"
#include "ndrl/core/run_status.hpp"
#include "ndrl/core/torch_runtime.hpp"
#include "ndrl/dynamics/transition_model.hpp"
#include "ndrl/envs/env.hpp"
#include "ndrl/envs/registry.hpp"
#include "ndrl/envs/task_fns.hpp"
#include "ndrl/experiments/fit_model.hpp"
#include "ndrl/experiments/registry.hpp"
#include "ndrl/experiments/run_models.hpp"
#include "ndrl/nn/checkpoint.hpp"
#include "ndrl/nn/init.hpp"
#include "ndrl/nn/normalizer.hpp"
#include "plot.hpp"

namespace py = pybind11;
using namespace ndrl;

namespace {

// ---- conversions ---------------------------------------------------------------------------

// A Python value as YAML (for env options, configs and overrides): dicts, lists, bools,
// numbers, strings and None.
YAML::Node to_yaml(const py::handle& value) {
  if (value.is_none()) return YAML::Node();
  if (py::isinstance<py::bool_>(value)) return YAML::Node(value.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::int_>(value)) return YAML::Node(py::str(value).cast<std::string>());
  if (py::isinstance<py::float_>(value)) return YAML::Node(py::repr(value).cast<std::string>());
  if (py::isinstance<py::str>(value)) return YAML::Node(value.cast<std::string>());
  if (py::isinstance<py::dict>(value)) {
    YAML::Node map(YAML::NodeType::Map);
    for (const auto& [k, v] : value.cast<py::dict>()) map[py::str(k).cast<std::string>()] = to_yaml(v);
    return map;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (const auto& v : value) seq.push_back(to_yaml(v));
    return seq;
  }
  if (py::hasattr(value, "tolist")) return to_yaml(value.attr("tolist")());  // numpy scalars and arrays
  if (py::hasattr(value, "__float__")) return to_yaml(py::float_(py::reinterpret_borrow<py::object>(value)));  // other real numbers
  throw BadInput("cannot pass a Python " + py::str(value.get_type().attr("__name__")).cast<std::string>() +
                 " as a config value (give numbers, strings, booleans, lists or dicts)");
}

// Keyword overrides as the CLI's KEY=VALUE words, nested dicts flattened to dotted keys
// (planning={"population": 16} is planning.population=16), each value written as YAML flow.
void add_overrides(const std::string& prefix, const py::dict& kwargs, std::vector<std::string>& out) {
  for (const auto& [k, v] : kwargs) {
    const std::string key = prefix.empty() ? py::str(k).cast<std::string>() : prefix + "." + py::str(k).cast<std::string>();
    if (py::isinstance<py::dict>(v) && !key.empty()) {
      add_overrides(key, v.cast<py::dict>(), out);
      continue;
    }
    YAML::Emitter emitter;
    emitter << YAML::Flow << to_yaml(v);
    out.push_back(key + "=" + emitter.c_str());
  }
}
std::vector<std::string> overrides_of(const py::dict& kwargs) {
  std::vector<std::string> out;
  add_overrides("", kwargs, out);
  return out;
}

py::array_t<float> to_numpy(const envs::Obs& obs) {
  py::array_t<float> a(static_cast<py::ssize_t>(obs.size()));
  std::memcpy(a.mutable_data(), obs.data(), obs.size() * sizeof(float));
  return a;
}

envs::Action to_action(const py::handle& action, int act_dim) {
  const auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(action);
  if (!a) throw BadInput("action: must be a sequence of " + std::to_string(act_dim) + " numbers");
  if (a.size() != act_dim)
    throw BadInput("action: has " + std::to_string(a.size()) + " entries; the env takes " + std::to_string(act_dim));
  return envs::Action(a.data(), a.data() + a.size());
}

// A generator from either argument: the caller's torch.Generator (its state advances), or a
// fresh one seeded with `seed`; neither: no generator (the models' deterministic step).
c10::optional<at::Generator> generator_of(const c10::optional<at::Generator>& generator, const std::optional<std::uint64_t>& seed) {
  if (generator && seed) throw BadInput("give a generator or a seed, not both");
  if (generator) return generator;
  if (seed) return nn::make_generator(*seed);
  return c10::nullopt;
}

// ---- provenance ----------------------------------------------------------------------------

// What serves LibTorch's float products in this process: ndrl's sgemm_ (and so the CLI's
// backend) when the extension's symbols came first, else LibTorch's own OpenBLAS.
std::string gemm_in_use() {
  const auto before = gemm::interposed_calls();
  {
    torch::NoGradGuard no_grad;
    const auto a = torch::ones({64, 64});
    (void)torch::mm(a, a);
  }
  if (gemm::interposed_calls() > before) return gemm::backend().name;
  return "OpenBLAS (LibTorch's own sgemm_: torch was imported before ndrl)";
}

// Every run directory records what produced it (provenance.csv), as the CLI's do.
void set_run_provenance() {
  set_provenance({build_commit(), gemm_in_use(), torch_cpu_capability(), torch_threads()});
}

// ---- interrupts ----------------------------------------------------------------------------

// The safe-point hook of long calls: with the GIL taken back for a moment, Python runs any
// signal handler due (SIGINT's raises KeyboardInterrupt); an error there ends the C++ call.
void check_python_signals() {
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) {
    PyErr_Clear();
    throw Interrupted("interrupted from Python");
  }
}

// Runs `f` without the GIL, with Python's signals checked at each safe point.
template <class F>
auto long_call(F&& f) {
  InterruptionHook hook(&check_python_signals);
  py::gil_scoped_release release;
  return f();
}

// ---- envs ----------------------------------------------------------------------------------

class PyEnv {
 public:
  PyEnv(const std::string& name, const py::dict& options, std::uint64_t seed)
      : env_(envs::make_env(name, to_yaml(options), seed)) {}
  const envs::EnvSpec& spec() const { return env_->spec(); }
  py::array_t<float> reset(std::optional<std::uint64_t> seed) { return to_numpy(env_->reset(seed)); }
  py::tuple step(const py::handle& action) {
    auto r = env_->step(to_action(action, spec().act_dim));
    return py::make_tuple(to_numpy(r.obs), r.reward, r.terminated, r.truncated);
  }
  int elapsed_steps() const { return env_->elapsed_steps(); }

 private:
  std::unique_ptr<envs::Env> env_;
};

// ---- models --------------------------------------------------------------------------------

// The models of a run directory (experiments::load_run_models) with the one they present.
class PyModel {
 public:
  explicit PyModel(experiments::RunModels loaded) : loaded_(std::move(loaded)) {}
  dynamics::TransitionModel& model() const { return loaded_.models->model(); }
  const experiments::RunModels& loaded() const { return loaded_; }

 private:
  experiments::RunModels loaded_;
};

// ---- planner and SAC -----------------------------------------------------------------------

agents::SacConfig sac_config_for(const envs::EnvSpec& spec, const py::dict& overrides) {
  agents::SacConfig c = envs::is_mujoco(spec.family) ? agents::SacConfig::mujoco(spec.family) : agents::SacConfig::cartpole();
  ConfigReader::read(to_yaml(overrides), "sac", c);
  c.validate("sac");
  return c;
}

}  // namespace

PYBIND11_MODULE(_ndrl, m) {
  m.doc() = "The C++ core of ndrl (use the `ndrl` package, which wraps it).";
  init_logging("info");  // as the CLI: runs and fits say what they do on stderr (set_log_level)

  // BadInput -> ValueError, Interrupted -> KeyboardInterrupt, every other ndrl::Error ->
  // RuntimeError (pybind11 maps other std::exceptions itself).
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Interrupted&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    } catch (const BadInput& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const Error& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });

  m.def("set_log_level", &init_logging, py::arg("level"),
        "Log level of the core's messages on stderr: trace, debug, info, warn (the default), error, off.");
  m.def("set_quiet", &progress::set_quiet, py::arg("quiet"),
        "No progress lines on stderr (the CLI's --quiet); a run's log.txt keeps them.");
  m.def(
      "run_status",
      [](const std::filesystem::path& dir) {
        const RunReport r = read_run_report(dir);
        const std::time_t now = std::time(nullptr);
        py::dict d;
        d["state"] = run_state_name(r.state);
        d["experiment"] = r.experiment;
        d["config"] = r.config;
        d["seed"] = r.seed;
        d["pid"] = r.pid ? py::cast(*r.pid) : py::none();
        d["host"] = r.host;
        d["last_write_unix"] = static_cast<long long>(r.last_write_unix);
        d["phase"] = r.phase;
        d["phase_done"] = r.phase_done;
        d["phase_total"] = r.phase_total;
        d["phase_unit"] = r.phase_unit;
        d["phase_rate_per_s"] = r.phase_rate;
        d["run_unit"] = r.run_unit;
        d["run_done"] = r.run_done;
        d["run_total"] = r.run_total;
        auto optional = [](const std::optional<double>& v) { return v ? py::cast(*v) : py::none(); };
        d["phase_eta_s"] = optional(r.phase_eta_at(now));
        d["run_eta_s"] = optional(r.run_eta_at(now));
        d["run_eta_estimate"] = r.run_eta_estimate;
        d["env_steps"] = optional(r.env_steps);
        d["last_eval_return"] = optional(r.last_eval_return);
        d["last_eval_env_steps"] = optional(r.last_eval_env_steps);
        return d;
      },
      py::arg("run_dir"));
  m.def(
      "set_threads", [](int threads) { configure_runtime(threads); }, py::arg("threads"),
      "LibTorch intra-op threads for the calls that follow (the CLI's --threads).");

  // Envs.
  py::class_<envs::EnvSpec>(m, "EnvSpec", "An env's sizes, bounds, labels and time step.")
      .def_readonly("name", &envs::EnvSpec::name)
      .def_property_readonly("family", [](const envs::EnvSpec& s) { return std::string(envs::family_name(s.family)); })
      .def_readonly("obs_dim", &envs::EnvSpec::obs_dim)
      .def_readonly("act_dim", &envs::EnvSpec::act_dim)
      .def_readonly("dt", &envs::EnvSpec::dt_s)
      .def_readonly("max_episode_steps", &envs::EnvSpec::max_episode_steps)
      .def_readonly("obs_labels", &envs::EnvSpec::obs_labels)
      .def_readonly("act_low", &envs::EnvSpec::act_low)
      .def_readonly("act_high", &envs::EnvSpec::act_high)
      .def_readonly("full_obs_dim", &envs::EnvSpec::full_obs_dim)
      .def_readonly("masked_dims", &envs::EnvSpec::masked_dims)
      .def_readonly("can_terminate", &envs::EnvSpec::can_terminate);

  m.def(
      "env_entries",
      [] {
        std::vector<std::pair<std::string, std::string>> out;
        for (const auto& e : envs::env_entries()) out.emplace_back(e.name, e.description);
        return out;
      },
      "(name, description) of every registered env.");

  py::class_<PyEnv>(m, "Env", "One env of the registry (see ndrl.make).")
      .def(py::init<const std::string&, const py::dict&, std::uint64_t>(), py::arg("name"), py::arg("options"),
           py::arg("seed"))
      .def_property_readonly("spec", &PyEnv::spec, py::return_value_policy::reference_internal)
      .def("reset", &PyEnv::reset, py::arg("seed") = py::none())
      .def("step", &PyEnv::step, py::arg("action"))
      .def_property_readonly("elapsed_steps", &PyEnv::elapsed_steps);

  py::class_<envs::TaskFns>(m, "TaskFunctions", "The batched reward and termination of an env, on tensors.")
      .def(py::init([](const envs::EnvSpec& spec, const py::dict& options) {
             envs::TaskOptions o;
             ConfigReader::read(to_yaml(options), "task", o);
             return envs::TaskFns(spec, o);
           }),
           py::arg("spec"), py::arg("options"))
      .def("reward", &envs::TaskFns::reward, py::arg("obs"), py::arg("action"), py::arg("next_obs"),
           "Reward of each transition: obs, action, next_obs [..., S], [..., A], [..., S] in raw units -> [...].")
      .def("terminated", &envs::TaskFns::terminated, py::arg("next_obs"),
           "Whether each next observation [..., S] ends its episode -> bool [...].");

  // Models.
  py::class_<dynamics::ModelState>(m, "ModelState", "A model's state: obs [B, S] in model coordinates, latent, reward.")
      .def(py::init([](const at::Tensor& obs, const c10::optional<at::Tensor>& latent) {
             return dynamics::ModelState(obs, latent ? *latent : at::Tensor());
           }),
           py::arg("obs"), py::arg("latent") = py::none())
      .def_property_readonly("obs", [](const dynamics::ModelState& s) { return s.obs; })
      .def_property_readonly("latent",
                             [](const dynamics::ModelState& s) -> c10::optional<at::Tensor> {
                               return s.latent.defined() ? c10::optional<at::Tensor>(s.latent) : c10::nullopt;
                             })
      .def_property_readonly("reward", [](const dynamics::ModelState& s) -> c10::optional<at::Tensor> {
        return s.reward.defined() ? c10::optional<at::Tensor>(s.reward) : c10::nullopt;
      });

  py::class_<PyModel>(m, "Model", "A trained transition model (see ndrl.load_model).")
      .def_property_readonly("kind", [](const PyModel& p) { return p.model().kind(); })
      .def_property_readonly("latent", [](const PyModel& p) { return p.model().latent(); })
      .def_property_readonly("stochastic", [](const PyModel& p) { return p.model().stochastic(); })
      .def_property_readonly("obs_dim", [](const PyModel& p) { return p.model().dims().obs_dim; })
      .def_property_readonly("act_dim", [](const PyModel& p) { return p.model().dims().act_dim; })
      .def_property_readonly("dt", [](const PyModel& p) { return p.model().dims().dt_s; })
      .def_property_readonly("env", [](const PyModel& p) { return p.loaded().env; })
      .def_property_readonly("env_options", [](const PyModel& p) { return yaml_text(p.loaded().env_options); })
      .def_property_readonly("file", [](const PyModel& p) { return p.loaded().file; })
      .def(
          "init",
          [](PyModel& p, const at::Tensor& obs, c10::optional<at::Generator> generator, std::optional<std::uint64_t> seed) {
            torch::NoGradGuard no_grad;
            return p.model().init(obs, generator_of(generator, seed));
          },
          py::arg("obs"), py::arg("generator") = py::none(), py::arg("seed") = py::none())
      .def(
          "step",
          [](PyModel& p, const dynamics::ModelState& state, const at::Tensor& action, c10::optional<at::Generator> generator,
             std::optional<std::uint64_t> seed) {
            torch::NoGradGuard no_grad;
            return p.model().step(state, action, generator_of(generator, seed));
          },
          py::arg("state"), py::arg("action"), py::arg("generator") = py::none(), py::arg("seed") = py::none())
      .def(
          "filter",
          [](PyModel& p, const dynamics::ModelState& state, const at::Tensor& real_obs, const at::Tensor& action) {
            torch::NoGradGuard no_grad;
            return p.model().filter(state, real_obs, action);
          },
          py::arg("state"), py::arg("real_obs"), py::arg("action"))
      .def(
          "rollout",
          [](PyModel& p, const at::Tensor& obs0, const at::Tensor& actions, int horizon, c10::optional<at::Generator> generator,
             std::optional<std::uint64_t> seed) {
            const auto gen = generator_of(generator, seed);
            return long_call([&] {
              torch::NoGradGuard no_grad;
              return p.model().rollout(obs0, actions, horizon, gen);
            });
          },
          py::arg("obs0"), py::arg("actions"), py::arg("horizon"), py::arg("generator") = py::none(), py::arg("seed") = py::none())
      .def("obs_to_model", [](const PyModel& p, const at::Tensor& x) { return p.model().standardizer().obs_to_model(x); })
      .def("obs_from_model", [](const PyModel& p, const at::Tensor& x) { return p.model().standardizer().obs_from_model(x); })
      .def("act_to_model", [](const PyModel& p, const at::Tensor& x) { return p.model().standardizer().act_to_model(x); })
      .def_property_readonly("standardizer", [](const PyModel& p) {
        const auto s = p.model().standardizer();
        py::dict d;
        d["obs_mean"] = s.obs_mean;
        d["obs_std"] = s.obs_std;
        d["act_mean"] = s.act_mean;
        d["act_std"] = s.act_std;
        return d;
      });

  m.def(
      "load_model",
      [](const std::filesystem::path& run_dir, const std::string& which) {
        return std::make_unique<PyModel>(experiments::load_run_models(run_dir, which));
      },
      py::arg("run_dir"), py::arg("which") = "");

  m.def(
      "fit_model",
      [](const std::string& env, const std::string& model, const std::string& out, std::uint64_t seed, const py::dict& overrides) {
        Config config;
        config.apply_override("env=" + env);
        config.apply_override("model=" + model);
        config.apply_override("seed=" + std::to_string(seed));
        config.apply_overrides(overrides_of(overrides));
        const auto resolved = experiments::resolve_fit_model_config(config.root());
        const std::filesystem::path dir = out.empty() ? experiments::default_fit_model_dir(resolved) : std::filesystem::path(out);
        set_run_provenance();
        long_call([&] {
          experiments::run_fit_model(resolved, dir);
          return 0;
        });
        return dir;
      },
      py::arg("env"), py::arg("model"), py::arg("out"), py::arg("seed"), py::arg("overrides"));

  // Agents.
  py::class_<agents::Sac>(m, "Sac", "A SAC agent (see ndrl.Sac).")
      .def(py::init([](const envs::EnvSpec& spec, const py::dict& config, std::uint64_t seed) {
             return std::make_unique<agents::Sac>(agents::SacDims::from_env(spec), sac_config_for(spec, config), seed);
           }),
           py::arg("spec"), py::arg("config"), py::arg("seed"))
      .def("load", &agents::Sac::load, py::arg("path"))
      .def("save", &agents::Sac::save, py::arg("path"))
      .def(
          "act",
          [](agents::Sac& a, const at::Tensor& obs, bool deterministic, c10::optional<at::Generator> generator,
             std::optional<std::uint64_t> seed) {
            torch::NoGradGuard no_grad;
            const auto gen = generator_of(generator, seed);
            if (!deterministic && !gen) throw BadInput("act: a stochastic action needs a generator or a seed");
            return a.act(obs, deterministic ? agents::ActMode::deterministic : agents::ActMode::stochastic, gen);
          },
          py::arg("obs"), py::arg("deterministic") = true, py::arg("generator") = py::none(), py::arg("seed") = py::none())
      .def(
          "sample",
          [](agents::Sac& a, const at::Tensor& obs, c10::optional<at::Generator> generator, std::optional<std::uint64_t> seed) {
            torch::NoGradGuard no_grad;
            const auto s = a.sample(obs, generator_of(generator, seed));
            return py::make_tuple(s.action, s.log_prob, s.mean_action);
          },
          py::arg("obs"), py::arg("generator") = py::none(), py::arg("seed") = py::none())
      .def(
          "q_min",
          [](agents::Sac& a, const at::Tensor& obs, const at::Tensor& action) {
            torch::NoGradGuard no_grad;
            return a.q_min(obs, action);
          },
          py::arg("obs"), py::arg("action"));

  // A MuJoCo run's agent acts on observations standardised by the run's running statistics,
  // which its state-<epoch>.pt holds beside the agent: (obs_mean, obs_std) as the loop computes
  // them, or None for a file without them (a CartPole policy).
  m.def(
      "run_obs_standardizer",
      [](const std::filesystem::path& file, int act_dim) -> py::object {
        at::Tensor mean, m2, count, counters;
        nn::Checkpoint c;
        c.add_optional("stats.mean", mean);
        c.add_optional("stats.m2", m2);
        c.add_optional("stats.count", count);  // format 2: a named counter
        c.add_optional("counters", counters);  // format 1: the 5th positional counter
        c.load(file);
        if (!mean.defined() || !m2.defined()) return py::none();
        const std::int64_t n = count.defined()      ? count.item<std::int64_t>()
                               : counters.defined() ? counters.contiguous().data_ptr<std::int64_t>()[4]
                                                    : 0;
        const auto vec = [](const at::Tensor& t) {
          const auto d = t.to(at::kDouble).contiguous();
          return std::vector<double>(d.data_ptr<double>(), d.data_ptr<double>() + d.numel());
        };
        nn::RunningNormalizer stats(static_cast<int>(mean.numel()));
        stats.restore(n, vec(mean), vec(m2));
        const auto st = stats.snapshot(act_dim);
        return py::make_tuple(st.obs_mean, st.obs_std);
      },
      py::arg("file"), py::arg("act_dim"));

  py::class_<agents::MpcPlanner>(m, "MpcPlanner", "MPC with actor samples and a critic terminal value (see ndrl.MpcPlanner).")
      .def(py::init([](const py::dict& config, const envs::EnvSpec& spec) {
             agents::MpcConfig c;
             ConfigReader::read(to_yaml(config), "planning", c);
             c.validate("planning");
             return std::make_unique<agents::MpcPlanner>(c, spec);
           }),
           py::arg("config"), py::arg("spec"))
      .def(
          "plan",
          [](agents::MpcPlanner& planner, PyModel& model, const dynamics::ModelState& state, agents::Sac& agent,
             c10::optional<at::Generator> generator, std::optional<std::uint64_t> seed) {
            auto gen = generator_of(generator, seed);
            if (!gen) throw BadInput("plan: give a generator or a seed (the actor samples its candidates)");
            const auto stats = model.model().standardizer();
            const auto r = long_call([&] { return planner.plan(model.model(), state, agent, stats, *gen); });
            py::dict info;
            info["best_value"] = r.best_value;
            info["mean_value"] = r.mean_value;
            info["best"] = r.best;
            return py::make_tuple(r.action, info);
          },
          py::arg("model"), py::arg("state"), py::arg("agent"), py::arg("generator") = py::none(), py::arg("seed") = py::none());

  // Experiments and figures: the CLI's code paths.
  m.def(
      "run",
      [](const std::filesystem::path& config_path, const std::string& out, const py::dict& overrides) {
        Config config = Config::from_file(config_path.string());
        config.apply_overrides(overrides_of(overrides));
        set_run_provenance();
        progress::set_config_name(config_path.string());
        return long_call([&] { return experiments::run_experiment(config, out); });
      },
      py::arg("config_path"), py::arg("out"), py::arg("overrides"));
  m.def(
      "plot",
      [](const std::vector<std::string>& run_dirs, const std::string& out) {
        return long_call([&] { return apps::plot(run_dirs, out); });
      },
      py::arg("run_dirs"), py::arg("out"));
  m.def("experiment_names", &experiments::experiment_names);
  m.def("gemm_backend", &gemm_in_use, "What serves LibTorch's float matrix products in this process.");
  m.def(
      "derive_seed", [](std::uint64_t seed, const std::string& name) { return Rng::derive_seed(seed, name); },
      py::arg("seed"), py::arg("name"));
}
