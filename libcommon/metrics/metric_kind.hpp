#pragma once
// The metrics a threshold can apply to, by the names the CLI, CSV and JSON use.
#include <optional>
#include <string>
#include <string_view>

namespace ibl {

enum class Metric { Mse, Rmse, Mae, RelMse, Psnr, Max };

// "mse", "rmse", "mae", "relmse", "psnr", "max".
std::string_view metricName(Metric metric);
std::optional<Metric> parseMetric(std::string_view name);

// PSNR grows as images agree; every other metric shrinks.
inline bool lowerIsWorse(Metric metric) {
  return metric == Metric::Psnr;
}

}  // namespace ibl
