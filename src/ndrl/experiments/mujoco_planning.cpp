#include "ndrl/experiments/mujoco_planning.hpp"

#include "ndrl/core/config.hpp"
#include "ndrl/core/interrupt.hpp"
#include "ndrl/core/log.hpp"
#include "ndrl/core/run_dir.hpp"
#include "ndrl/core/torch_runtime.hpp"
#include "ndrl/envs/registry.hpp"
#include "ndrl/experiments/fit_model.hpp"
#include "ndrl/experiments/registry.hpp"
#include "ndrl/loop/drivers.hpp"

namespace ndrl::experiments {

namespace {

// The method, read before the rest: MBPO's SAC temperature default differs.
struct MethodKey {
  loop::Method method = loop::Method::lsde;

  template <class V>
  void fields(V& v) {
    v("method", method);
  }
};

}  // namespace

MujocoPlanningConfig resolve_mujoco_planning_config(const YAML::Node& yaml_in) {
  refuse_renamed_keys(yaml_in, "mujoco-planning");
  const YAML::Node yaml = expand_env_maps(yaml_in);
  const auto keys = read_env_keys(yaml, "hopper-gauss-wind");
  MethodKey head;
  ConfigReader::read_some(yaml, "", head);
  MujocoPlanningConfig c;
  c.fit = train::fit_model_defaults(keys.env, keys.env_options);
  const auto family = envs::make_env(keys.env, keys.env_options, 0)->spec().family;
  if (family != envs::Family::cartpole) {
    c.sac = agents::SacConfig::mujoco(family);
    c.planning.population = family == envs::Family::swimmer ? 1000 : 1700;
  }
  if (head.method == loop::Method::mbpo) c.sac.alpha = 0.2;
  ConfigReader::read(yaml, "", c);
  c.fit.model = loop::model_of(c.method);
  c.validate();
  return c;
}

void run_mujoco_planning(const MujocoPlanningConfig& c, const std::filesystem::path& out) {
  c.validate();
  const RunDir dir = RunDir::open(out, resolved_yaml_text(c), config_reresolver("mujoco-planning"), loop::holds_manifest);
  const Activity in_run(out.string());  // for the message of an interrupt
  log_to_file(dir.file("log.txt"));
  if (c.threads != "auto") configure_runtime(resolve_threads(c.threads));
  logger()->info("mujoco-planning: {} on {} (seed {}, {} epochs of {} steps) into {}", enum_name(c.method), c.fit.env, c.fit.seed,
                 c.epochs, c.epoch_length, out.string());
  loop::RunState state(c);
  loop::run(state, dir);
  logger()->info("wrote {} and {}", dir.file("eval.csv").string(), dir.file("metrics.csv").string());
}

}  // namespace ndrl::experiments
