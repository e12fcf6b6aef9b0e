#include "render/render_settings.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "core/error.hpp"

namespace ibl::render {

namespace {

template <class E>
E parseNamed(const std::string& what, const std::string& name, const std::vector<std::string>& names) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw ToolError("", "unknown " + what + " '" + name + "' (one of: " + list + ")", kExitUsage);
  }
  return static_cast<E>(it - names.begin());
}

const std::vector<std::string>& heuristicNames() {
  static const std::vector<std::string> names{"balance", "power", "optimal"};
  return names;
}
const std::vector<std::string>& misSamplingNames() {
  static const std::vector<std::string> names{"two-sample", "one-sample"};
  return names;
}
const std::vector<std::string>& backgroundNames() {
  static const std::vector<std::string> names{"env", "black", "transparent"};
  return names;
}

const std::vector<std::string>& cameraNames() {
  static const std::vector<std::string> names{"ortho", "persp"};
  return names;
}

const std::vector<std::string>& samplerNames() {
  static const std::vector<std::string> names{"random", "sobol"};
  return names;
}

bool parseAtLeast(const std::string& text, int& value, int least) {
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, value);
  return !text.empty() && r.ec == std::errc() && r.ptr == end && value >= least;
}

bool parsePositive(const std::string& text, int& value) {
  return parseAtLeast(text, value, 1);
}

const std::vector<std::string>& orderNames() {
  static const std::vector<std::string> names{"linear", "luminance"};
  return names;
}

}  // namespace

const std::vector<std::string>& modeNames() {
  static const std::vector<std::string> names{"uniform", "env-is", "brdf-is", "mis", "convolution", "directional"};
  return names;
}
std::string modeName(Mode mode) {
  return modeNames()[static_cast<int>(mode)];
}
Mode parseMode(const std::string& name) {
  return parseNamed<Mode>("mode", name, modeNames());
}
std::string heuristicName(MisHeuristic h) {
  return heuristicNames()[static_cast<int>(h)];
}
MisHeuristic parseHeuristic(const std::string& name) {
  return parseNamed<MisHeuristic>("MIS heuristic", name, heuristicNames());
}
std::string misAllocationName(MisAllocation a) {
  static const char* const names[] = {"fixed", "auto", "per-pixel"};
  return names[static_cast<int>(a)];
}
std::string misSamplingName(MisSampling s) {
  return misSamplingNames()[static_cast<int>(s)];
}
MisSampling parseMisSampling(const std::string& name) {
  return parseNamed<MisSampling>("MIS sampling", name, misSamplingNames());
}
std::string backgroundName(Background b) {
  return backgroundNames()[static_cast<int>(b)];
}
Background parseBackground(const std::string& name) {
  return parseNamed<Background>("background", name, backgroundNames());
}

Camera parseCamera(const std::string& name) {
  return parseNamed<Camera>("camera", name, cameraNames());
}

std::string samplerName(Sampler s) {
  return samplerNames()[static_cast<int>(s)];
}
Sampler parseSampler(const std::string& name) {
  return parseNamed<Sampler>("sampler", name, samplerNames());
}

std::string convolutionOrderName(ConvolutionOrder o) {
  return orderNames()[static_cast<int>(o)];
}
ConvolutionOrder parseConvolutionOrder(const std::string& name) {
  return parseNamed<ConvolutionOrder>("convolution order", name, orderNames());
}

int parseConvolutionDefinition(const std::string& text) {
  int k = 0;
  if (text == "auto") return 0;
  if (!parsePositive(text, k))
    throw ToolError("", "--convolution-definition '" + text + "': give auto or a positive integer K", kExitUsage);
  return k;
}

int parseLevel(const std::string& text) {
  int n = 0;
  if (text == "auto") return -1;
  if (!parseAtLeast(text, n, 0))
    throw ToolError("", "--level '" + text + "': give auto or a level N >= 0 (0 is the finest)", kExitUsage);
  return n;
}

void parsePasses(const std::string& text, RenderSettings& s) {
  s.passesAuto = text == "auto";
  if (s.passesAuto) return;
  if (!parseAtLeast(text, s.passes, -1000000000))
    throw ToolError("", "--passes '" + text + "': give auto (convolution) or a number of passes", kExitUsage);
}

void parseMisEnvFraction(const std::string& text, RenderSettings& s) {
  if (text == "auto" || text == "per-pixel") {
    s.misAllocation = text == "auto" ? MisAllocation::Image : MisAllocation::PerPixel;
    return;
  }
  double f = 0;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, f);
  if (text.empty() || r.ec != std::errc() || r.ptr != end || !(f >= 0 && f <= 1))
    throw ToolError("", "--mis-env-fraction must be auto, per-pixel or a number in [0, 1], got '" + text + "'",
                    kExitUsage);
  s.misEnvFraction = f;
  s.misAllocation = MisAllocation::Fixed;
}

int misEnvSamples(const RenderSettings& s, bool compensatedTable) {
  // The small slack keeps F N that is an integer in floating point (0.25 x 4) from rounding up.
  const double n = std::ceil(s.misEnvFraction * s.samples - 1e-9);
  const int env = static_cast<int>(std::clamp(n, 0.0, static_cast<double>(s.samples)));
  if (compensatedTable && env == s.samples && s.samples > 1 && s.misEnvFraction < 1) return s.samples - 1;
  return env;
}

double misEnvShare(const RenderSettings& s, bool compensatedTable) {
  if (s.misSampling == MisSampling::OneSample) return s.misEnvFraction;
  return static_cast<double>(misEnvSamples(s, compensatedTable)) / s.samples;
}

void checkMisAllocation(const RenderSettings& s, bool compensatedTable) {
  if (s.mode != Mode::Mis || !compensatedTable) return;
  const std::string why =
      "mis with a MIS-compensated environment table (envcdf build --mis-compensation) needs BRDF samples in every "
      "pass, since only they reach the texels under the map's mean: ";
  const bool allEnv = s.misAllocation == MisAllocation::Fixed && s.misEnvFraction >= 1;
  if (allEnv)
    throw ToolError("", why + "--mis-env-fraction 1 draws none; give F < 1 or an uncompensated table", kExitUsage);
  if (s.misSampling == MisSampling::TwoSample && s.samples == 1 &&
      (s.misAllocation != MisAllocation::Fixed || s.misEnvFraction > 0))
    throw ToolError("",
                    why +
                        "two-sample mis with --samples 1 draws none; give --samples 2 or more, or --mis-sampling "
                        "one-sample",
                    kExitUsage);
}

void parseResolution(const std::string& text, int& width, int& height) {
  const auto x = text.find_first_of("xX");
  bool ok = false;
  if (x == std::string::npos) {
    ok = parsePositive(text, width);
    height = width;
  } else {
    ok = parsePositive(text.substr(0, x), width) && parsePositive(text.substr(x + 1), height);
  }
  if (!ok) throw ToolError("", "--resolution '" + text + "': give N or WxH with positive integers", kExitUsage);
}

bool usesMesh(const RenderSettings& settings) {
  return settings.mesh != "sphere";
}

std::string modeShaderFile(Mode mode) {
  return "render/" + modeName(mode) + ".frag";
}

std::array<double, 3> parseDirection(const std::string& option, const std::string& text) {
  std::array<double, 3> d{};
  std::size_t at = 0;
  for (int k = 0; k < 3; ++k) {
    const std::size_t comma = k < 2 ? text.find(',', at) : text.size();
    const std::string part = comma == std::string::npos ? "" : text.substr(at, comma - at);
    char* end = nullptr;
    d[k] = part.empty() ? NAN : std::strtod(part.c_str(), &end);
    if (part.empty() || end != part.c_str() + part.size() || !std::isfinite(d[k]))
      throw ToolError("", option + " '" + text + "': give x,y,z (three finite numbers)", kExitUsage);
    at = comma + 1;
  }
  if (d[0] == 0 && d[1] == 0 && d[2] == 0) throw ToolError("", option + " must not be the zero vector", kExitUsage);
  return d;
}

void validate(const RenderSettings& s) {
  if (s.samples < 1) throw ToolError("", "--samples must be at least 1, got " + std::to_string(s.samples), kExitUsage);
  if (s.passes < 1) throw ToolError("", "--passes must be at least 1, got " + std::to_string(s.passes), kExitUsage);
  if (s.width < 1 || s.height < 1) throw ToolError("", "the image must be at least 1x1", kExitUsage);
  if (!(s.fovDeg > 0 && s.fovDeg < 180))
    throw ToolError("", "--fov must be between 0 and 180 degrees, got " + std::to_string(s.fovDeg), kExitUsage);
  const auto& d = s.lightDirection;
  if (!(std::isfinite(d[0]) && std::isfinite(d[1]) && std::isfinite(d[2])) || (d[0] == 0 && d[1] == 0 && d[2] == 0))
    throw ToolError("", "--light-dir must be a finite non-zero vector", kExitUsage);
  if (!std::isfinite(s.meshTiltDeg)) throw ToolError("", "--mesh-tilt must be finite", kExitUsage);
  if (s.meshTiltDeg != 0 && !usesMesh(s))
    throw ToolError("", "--mesh-tilt turns a mesh: give --mesh plane or an OBJ file (the analytic sphere has none)",
                    kExitUsage);
  if (!(std::isfinite(s.lightIrradiance) && s.lightIrradiance >= 0))
    throw ToolError("", "--light-irradiance must be finite and not negative", kExitUsage);
}

}  // namespace ibl::render
