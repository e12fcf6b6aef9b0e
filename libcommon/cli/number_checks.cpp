#include "cli/number_checks.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <set>

namespace ibl {

namespace {

std::set<const CLI::Option*>& wideOptions() {
  static std::set<const CLI::Option*> options;
  return options;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  return text;
}

// nullopt when text is not a number at all (CLI11's conversion then says so).
std::optional<double> parsed(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return std::nullopt;
  return v;
}

CLI::Validator finite(bool wide) {
  return CLI::Validator(
      [wide](std::string& text) -> std::string {
        const auto v = parsed(text);
        if (!v) return "";
        if (!std::isfinite(*v)) return text + " is not a finite number";
        if (!wide && std::abs(*v) > kLargestOptionValue)
          return text + " is beyond +-" + number(kLargestOptionValue) +
                 " (2^24: a float32 has no precision left there)";
        return "";
      },
      "", "finite");
}

}  // namespace

CLI::Validator between(double minimum, double maximum) {
  return CLI::Validator(
      [minimum, maximum](std::string& text) -> std::string {
        const auto v = parsed(text);
        if (!v) return "";  // not a number: CLI11's conversion reports it
        if (!std::isfinite(*v)) return text + " is not a finite number";
        if (*v < minimum) return text + " is below the minimum " + number(minimum);
        if (*v > maximum) return text + " is above the maximum " + number(maximum);
        return "";
      },
      std::isinf(maximum) ? "NUMBER >= " + number(minimum)
                          : "NUMBER in [" + number(minimum) + ", " + number(maximum) + "]",
      "between");
}

CLI::Validator positive() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const auto v = parsed(text);
        if (!v) return "";
        if (!std::isfinite(*v)) return text + " is not a finite number";
        return *v > 0 ? "" : text + " is not positive";
      },
      "NUMBER > 0", "positive");
}

CLI::Validator atLeast(double minimum) {
  return between(minimum, INFINITY);
}

CLI::Option* wideNumber(CLI::Option* option) {
  wideOptions().insert(option);
  return option;
}

void checkEveryNumber(CLI::App& app) {
  for (CLI::Option* option : app.get_options())
    if (option->get_type_name().starts_with("FLOAT")) option->check(finite(wideOptions().count(option) > 0));
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) checkEveryNumber(*sub);
}

}  // namespace ibl
