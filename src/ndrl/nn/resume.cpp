#include "ndrl/nn/resume.hpp"

namespace ndrl::nn {

namespace {
constexpr const char* kMetricsPrefix = "metrics.";
}

bool ResumeDir::done(const std::string& step) const { return std::filesystem::exists(file(step)); }

void ResumeDir::save(const std::string& step, Checkpoint entries, const MetricsLog& metrics,
                     const std::filesystem::path& metrics_file) const {
  if (!metrics_file.empty()) metrics.write(metrics_file);
  MetricsTensors log(metrics);
  log.add_to(entries, kMetricsPrefix);
  save(step, entries);
}

void ResumeDir::save(const std::string& step, const Checkpoint& entries) const {
  const auto path = file(step);
  std::filesystem::create_directories(path.parent_path());
  entries.save(path);
}

void ResumeDir::restore(const std::string& step, Checkpoint& entries, MetricsLog* metrics,
                        const std::filesystem::path& older_metrics_file) const {
  const auto path = file(step);
  if (!metrics) {
    entries.load(path);
    return;
  }
  Checkpoint all = entries;
  MetricsTensors log;
  log.add_to(all, kMetricsPrefix, /*optional=*/true);
  all.load(path);
  if (log.present())
    *metrics = log.log(path.string());
  else if (!older_metrics_file.empty() && std::filesystem::exists(older_metrics_file))
    *metrics = MetricsLog::read(older_metrics_file);
}

void ResumeDir::remove(const std::string& step) const {
  std::error_code ec;
  std::filesystem::remove(file(step), ec);
}

}  // namespace ndrl::nn
