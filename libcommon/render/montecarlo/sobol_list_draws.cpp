#include "render/montecarlo/sobol_list_draws.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace ibl::render {

std::vector<SobolListDraw> sobolListDraws(int iterations, int budget, int envPerPass, std::uint32_t pass,
                                          int listSize) {
  if (budget < 1 || listSize < 1 || envPerPass < 0)
    throw ToolError("", "sobol list draws: budget, list size and environment samples must be positive");
  const auto m = static_cast<std::uint32_t>(listSize);
  std::vector<SobolListDraw> draws;
  for (int first = 0; first < iterations;) {
    int count = std::min(budget, iterations - first);
    const int envFirst = std::min(first, envPerPass);
    // The sequence index of the draw's first environment sample (or where one would be).
    const std::uint32_t q = pass * static_cast<std::uint32_t>(envPerPass) + static_cast<std::uint32_t>(envFirst);
    const std::uint32_t toBoundary = m - q % m;
    const int envInDraw = std::max(0, std::min(first + count, envPerPass) - first);
    if (static_cast<std::uint32_t>(envInDraw) > toBoundary) count = static_cast<int>(toBoundary);
    draws.push_back({{first, count}, q - q % m});
    first += count;
  }
  return draws;
}

}  // namespace ibl::render
