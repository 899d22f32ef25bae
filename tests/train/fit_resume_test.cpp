// A fit interrupted right after one of its saves and continued from the file ends with exactly
// the weights, report and metrics of the same fit run without a break.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>

#include "ndrl/core/error.hpp"
#include "ndrl/dynamics/gaussian_ensemble.hpp"
#include "ndrl/dynamics/neural_ode.hpp"
#include "ndrl/nn/checkpoint.hpp"
#include "ndrl/nn/init.hpp"
#include "ndrl/train/ensemble_fit.hpp"
#include "ndrl/train/fit.hpp"
#include "ndrl/train/fit_resume.hpp"

namespace ndrl::train {
namespace {

std::filesystem::path temp_file(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("ndrl_fit_resume_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

void expect_same_parameters(torch::nn::Module& a, torch::nn::Module& b) {
  const auto pa = a.named_parameters(), pb = b.named_parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (const auto& p : pa) EXPECT_TRUE(torch::equal(p.value(), pb[p.key()])) << p.key();
  const auto ba = a.named_buffers(), bb = b.named_buffers();
  for (const auto& x : ba) EXPECT_TRUE(torch::equal(x.value(), bb[x.key()])) << x.key();
}

void expect_same_metrics(const MetricsLog& a, const MetricsLog& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.rows()[i].step, b.rows()[i].step) << i;
    EXPECT_EQ(a.rows()[i].phase, b.rows()[i].phase) << i;
    EXPECT_EQ(a.rows()[i].metric, b.rows()[i].metric) << i;
    EXPECT_EQ(a.rows()[i].value, b.rows()[i].value) << i;  // bit-identical
  }
}

WindowSet random_windows(int n, int T, at::Generator& gen) {
  return {at::normal(0.0, 1.0, {n, T, 3}, gen), at::rand({n, T, 1}, gen) * 2 - 1};
}

struct OdeFit {
  std::shared_ptr<dynamics::NeuralOde> ode;
  std::unique_ptr<torch::optim::Adam> opt;
  nn::Checkpoint owner;
  at::Generator gen = nn::make_generator(41);
  MetricsLog metrics;
  OdeFit() {
    dynamics::NeuralOdeConfig c;
    c.width = 16;
    c.n_hidden = 1;
    ode = std::make_shared<dynamics::NeuralOde>(dynamics::ModelDims{3, 1, 0.05}, c);
    auto init = nn::make_generator(40);
    nn::init_default(*ode, init);
    opt = std::make_unique<torch::optim::Adam>(ode->parameters(), torch::optim::AdamOptions(1e-2));
    owner.add("ode", *ode);
    owner.add("opt", *opt);
    metrics.add(0, "earlier", "value", 0.125);  // rows from before the fit survive a resume
  }
  FitReport run(const WindowSet& train, const WindowSet& val, FitResume* resume) {
    FitConfig fit;
    fit.batch = 16;
    fit.max_epochs = 9;
    fit.val_every = 2;
    fit.restore_best = true;
    return fit_windows(*ode, *opt, rollout_mse_loss(*ode), train, val, fit, 3, gen, &metrics, "ode", 5, resume);
  }
};

TEST(FitResume, AWindowFitContinuedFromASaveEqualsTheUninterruptedFit) {
  auto data_gen = nn::make_generator(39);
  const auto train = random_windows(64, 5, data_gen), val = random_windows(16, 5, data_gen);
  OdeFit whole;
  const auto expected = whole.run(train, val, nullptr);

  const auto file = temp_file("ode.partial");
  std::filesystem::remove(file);
  {
    OdeFit first;
    FitResume resume(file, first.owner, /*every_s=*/0.0);
    resume.interrupt_after(4);  // killed right after the save at the start of epoch 4
    EXPECT_THROW(first.run(train, val, &resume), Error);
    EXPECT_TRUE(std::filesystem::exists(file));
  }
  OdeFit second;  // a fresh process: new objects, the same construction
  FitResume resume(file, second.owner, 0.0);
  const auto report = second.run(train, val, &resume);
  EXPECT_EQ(report.epochs, expected.epochs);
  EXPECT_EQ(report.updates, expected.updates);
  EXPECT_EQ(report.last_train, expected.last_train);
  EXPECT_EQ(report.last_val, expected.last_val);
  EXPECT_EQ(report.best_val, expected.best_val);
  expect_same_parameters(*second.ode, *whole.ode);
  expect_same_metrics(second.metrics, whole.metrics);
  // The generator continues where the uninterrupted fit's is.
  EXPECT_TRUE(torch::equal(at::rand({4}, second.gen), at::rand({4}, whole.gen)));

  // The finished fit is in the file: a third run returns its report without training.
  OdeFit third;
  FitResume again(file, third.owner, 0.0);
  const auto done = third.run(train, val, &again);
  EXPECT_EQ(done.updates, expected.updates);
  EXPECT_EQ(again.saves(), 0);
  expect_same_parameters(*third.ode, *whole.ode);
  again.finish();
  EXPECT_FALSE(std::filesystem::exists(file));
}

TEST(FitResume, ASaveOfAnotherPhaseIsIgnored) {
  auto data_gen = nn::make_generator(38);
  const auto train = random_windows(32, 4, data_gen), val = random_windows(8, 4, data_gen);
  const auto file = temp_file("other.partial");
  {
    OdeFit other;
    FitResume resume(file, other.owner, 0.0);
    FitResume::LoopState s{"lode", 3, false, {{"epochs", {1.0}}}, {}};
    resume.save(s, other.gen, &other.metrics, true);
  }
  OdeFit whole, fit;
  const auto expected = whole.run(train, val, nullptr);
  FitResume resume(file, fit.owner, 1e9);  // never due: the file is only read
  const auto report = fit.run(train, val, &resume);
  EXPECT_EQ(report.updates, expected.updates);
  expect_same_parameters(*fit.ode, *whole.ode);
  std::filesystem::remove(file);
}

// The loop's numbers come back by name, lists of any length (none included) exactly; an entry
// the save lacks, or a list read as one value, is BadInput naming the file and the entry.
TEST(FitResume, NamedValuesComeBackExactly) {
  const auto file = temp_file("named.partial");
  OdeFit fit;
  FitResume resume(file, fit.owner, 0.0);
  FitResume::LoopState s{"ode", 7, true, {}, {at::arange(3.0)}};
  s.set("epochs", 6);
  s.set("last_val", 0.1 + 0.2);  // not a short decimal: exact doubles
  s.set("holdout_mse", std::vector<double>{1.0 / 3.0, 2.5, -1e-300});
  s.set("elites", std::vector<double>{});
  resume.save(s, fit.gen, &fit.metrics, true);

  OdeFit other;
  FitResume reader(file, other.owner, 1e9);
  const auto r = reader.restore("ode", other.gen, &other.metrics);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->next_epoch, 7);
  EXPECT_TRUE(r->complete);
  EXPECT_EQ(r->scalar("epochs"), 6.0);
  EXPECT_EQ(r->scalar("last_val"), 0.1 + 0.2);
  EXPECT_EQ(r->list("holdout_mse"), (std::vector<double>{1.0 / 3.0, 2.5, -1e-300}));
  EXPECT_TRUE(r->list("elites").empty());
  ASSERT_EQ(r->tensors.size(), 1u);
  EXPECT_TRUE(torch::equal(r->tensors[0], at::arange(3.0)));
  try {
    r->scalar("stall");
    ADD_FAILURE() << "a missing entry was read";
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("no entry 'stall'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(r->scalar("holdout_mse"), BadInput);
  std::filesystem::remove(file);
}

// A save of a build before the named values (its numbers one positional "resume.scalars"
// tensor) is not read: the fit starts again and ends as the uninterrupted fit does.
TEST(FitResume, ASaveOfTheOlderPositionalLayoutIsIgnored) {
  auto data_gen = nn::make_generator(37);
  const auto train = random_windows(32, 4, data_gen), val = random_windows(8, 4, data_gen);
  const auto file = temp_file("old-layout.partial");
  {
    OdeFit old;
    at::Tensor phase = nn::bytes_tensor("ode"), header = torch::tensor({3.0, 0.0, 0.0}, torch::kDouble),
               scalars = torch::tensor({3.0, 12.0, 0.5, 0.6, 0.6, 0.0, 1.0, 0.0}, torch::kDouble),
               gen_state = old.gen.get_state();
    nn::Checkpoint c = old.owner;
    c.add("resume.phase", phase);
    c.add("resume.header", header);
    c.add("resume.scalars", scalars);
    c.add("resume.generator", gen_state);
    c.save(file);
  }
  OdeFit whole, fit;
  const auto expected = whole.run(train, val, nullptr);
  FitResume resume(file, fit.owner, 1e9);
  EXPECT_FALSE(resume.restore("ode", fit.gen, &fit.metrics).has_value());
  const auto report = fit.run(train, val, &resume);
  EXPECT_EQ(report.updates, expected.updates);
  EXPECT_EQ(report.last_val, expected.last_val);
  expect_same_parameters(*fit.ode, *whole.ode);
  expect_same_metrics(fit.metrics, whole.metrics);
  std::filesystem::remove(file);
}

struct EnsFit {
  std::unique_ptr<dynamics::GaussianEnsemble> model;
  std::unique_ptr<EnsembleTrainer> trainer;
  nn::Checkpoint owner;
  at::Generator gen = nn::make_generator(51);
  MetricsLog metrics;
  EnsFit(bool restore_best, bool manual) {
    auto init = nn::make_generator(50);
    dynamics::EnsembleConfig c;
    c.hidden = {16, 16};
    c.weight_decay.assign(3, 1e-5);
    model = std::make_unique<dynamics::GaussianEnsemble>(dynamics::ModelDims{2, 1, 0.0}, c, init);
    EnsembleFitConfig f;
    f.batch = 32;
    f.max_epochs = 12;
    f.restore_best = restore_best;
    f.manual_gradients = manual;  // the hand-written backward and the one-pass Adam
    trainer = std::make_unique<EnsembleTrainer>(*model, f);
    owner.add("ens", *model);
    owner.add("opt", trainer->optimizer());
  }
};

dynamics::EnsembleData toy(int n) {
  auto g = nn::make_generator(52);
  const auto obs = at::normal(0.0, 1.0, {n, 2}, g), act = at::rand({n, 1}, g) * 2 - 1;
  const auto next = obs + 0.1 * torch::sin(obs) + 0.2 * act + 0.05 * at::normal(0.0, 1.0, {n, 2}, g);
  return dynamics::make_ensemble_data(obs, act, obs.sum(1), next);
}

TEST(FitResume, AnEnsembleFitContinuedFromASaveEqualsTheUninterruptedFit) {
  const auto data = toy(400);
  for (const auto& [restore_best, manual] : std::vector<std::pair<bool, bool>>{{false, false}, {true, false}, {false, true}}) {
    SCOPED_TRACE(std::string("restore_best ") + (restore_best ? "1" : "0") + ", manual " + (manual ? "1" : "0"));
    EnsFit whole(restore_best, manual);
    if (manual) ASSERT_TRUE(whole.model->manual_gradients_supported());
    const auto expected = whole.trainer->fit(data, whole.gen, &whole.metrics, "ensemble");
    const auto file = temp_file("ens.partial");
    std::filesystem::remove(file);
    {
      EnsFit first(restore_best, manual);
      FitResume resume(file, first.owner, 0.0);
      resume.interrupt_after(3);
      EXPECT_THROW(first.trainer->fit(data, first.gen, &first.metrics, "ensemble", 0, &resume), Error);
    }
    EnsFit second(restore_best, manual);
    FitResume resume(file, second.owner, 0.0);
    const auto report = second.trainer->fit(data, second.gen, &second.metrics, "ensemble", 0, &resume);
    EXPECT_EQ(report.epochs, expected.epochs) << restore_best;
    EXPECT_EQ(report.updates, expected.updates);
    EXPECT_EQ(report.stop_reason, expected.stop_reason);
    EXPECT_EQ(report.holdout_mse, expected.holdout_mse);
    EXPECT_EQ(report.elites, expected.elites);
    expect_same_parameters(*second.model, *whole.model);
    expect_same_metrics(second.metrics, whole.metrics);
    std::filesystem::remove(file);
  }
}

}  // namespace
}  // namespace ndrl::train
