// FittedModels::get<M>(): the configured model, or the drift it holds, by class; a class the fit
// does not hold is an error naming the configured kind.
#include "ndrl/train/fitted_models.hpp"

#include <gtest/gtest.h>

#include "ndrl/core/error.hpp"
#include "ndrl/envs/registry.hpp"

namespace ndrl::train {
namespace {

FittedModels fit_of(ModelKind kind) {
  FitModelConfig c = fit_model_defaults("stoch-cartpole", YAML::Node());
  c.model = kind;
  return FittedModels(c, envs::make_env("stoch-cartpole", 0)->spec());
}

TEST(FittedModels, GetFindsTheConfiguredModelAndTheDriftItHolds) {
  const auto sde_fit = fit_of(ModelKind::sde);
  const auto sde = sde_fit.get<dynamics::NeuralSde>();
  ASSERT_TRUE(sde);
  EXPECT_EQ(static_cast<dynamics::TransitionModel*>(sde.get()), &sde_fit.model());
  const auto drift = sde_fit.get<dynamics::NeuralOde>();
  ASSERT_TRUE(drift);
  EXPECT_EQ(drift, sde->drift_model()) << "the N-ODE of an N-SDE fit is its drift, not another model";
  EXPECT_EQ(sde_fit.get<dynamics::TransitionModel>().get(), &sde_fit.model()) << "the configured model first";
  try {
    sde_fit.get<dynamics::GaussianEnsemble>();
    ADD_FAILURE() << "an N-SDE fit gave an ensemble";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("a fit of model sde holds no model of the class asked for"), std::string::npos)
        << e.what();
  }

  const auto ode_fit = fit_of(ModelKind::ode);
  EXPECT_EQ(static_cast<dynamics::TransitionModel*>(ode_fit.get<dynamics::NeuralOde>().get()), &ode_fit.model());
  EXPECT_THROW(ode_fit.get<dynamics::NeuralSde>(), Error);
  const auto lsde_fit = fit_of(ModelKind::lsde);
  EXPECT_TRUE(lsde_fit.get<dynamics::LatentOde>());
  EXPECT_THROW(lsde_fit.get<dynamics::NeuralOde>(), Error);
}

}  // namespace
}  // namespace ndrl::train
