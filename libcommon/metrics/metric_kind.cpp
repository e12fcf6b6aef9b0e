#include "metrics/metric_kind.hpp"

#include <array>
#include <utility>

namespace ibl {

namespace {
constexpr std::array<std::pair<Metric, std::string_view>, 6> kNames{{{Metric::Mse, "mse"},
                                                                     {Metric::Rmse, "rmse"},
                                                                     {Metric::Mae, "mae"},
                                                                     {Metric::RelMse, "relmse"},
                                                                     {Metric::Psnr, "psnr"},
                                                                     {Metric::Max, "max"}}};
}  // namespace

std::string_view metricName(Metric metric) {
  for (const auto& [m, name] : kNames)
    if (m == metric) return name;
  return "?";
}

std::optional<Metric> parseMetric(std::string_view name) {
  for (const auto& [m, n] : kNames)
    if (n == name) return m;
  return std::nullopt;
}

}  // namespace ibl
