#include "envmap/synthetic_maps.hpp"

#include <cmath>
#include <functional>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "envmap/latlong.hpp"

namespace ibl {

namespace {

using Radiance = std::function<glm::dvec3(const glm::dvec3& d)>;
constexpr double kPi = latlong::kPi;
constexpr int kSubsamples = 8;

// Sun: 30 degrees above the horizon, toward +X rotated 30 degrees toward -Z;
// angular radius 1 degree; 1e5 times the sky at the zenith.
const glm::dvec3 kSunDirection = glm::normalize(
    glm::dvec3(std::cos(kPi / 6) * std::cos(kPi / 6), std::sin(kPi / 6), -std::cos(kPi / 6) * std::sin(kPi / 6)));
constexpr double kSunCosRadius = 0.99984769515639127;  // cos(1 degree)

glm::dvec3 skyRadiance(const glm::dvec3& d) {
  if (d.y < 0.0) return {0.20, 0.18, 0.15};  // ground
  const glm::dvec3 zenith(0.25, 0.45, 1.0), horizon(1.0, 1.0, 1.0);
  const double t = std::pow(1.0 - d.y, 3.0);
  return zenith * (1.0 - t) + horizon * t;
}

glm::dvec3 skySun(const glm::dvec3& d) {
  if (glm::dot(d, kSunDirection) >= kSunCosRadius) return glm::dvec3(1.0e5, 0.95e5, 0.85e5) * 0.45;
  return skyRadiance(d);
}

// A stiff case: the sky gradient with a 0.5-degree sun 1e8 times the zenith sky
// (the dynamic range of a real clear sky with its sun), same direction as sky-sun's.
constexpr double kStiffSunCosRadius = 0.99996192306417131;  // cos(0.5 degree)
glm::dvec3 skySun1e8(const glm::dvec3& d) {
  if (glm::dot(d, kSunDirection) >= kStiffSunCosRadius) return glm::dvec3(1.0e8);
  return skyRadiance(d);
}

// Studio: three rectangular area lights on black, each a rectangle in (phi, theta) degrees.
glm::dvec3 studio(const glm::dvec3& d) {
  const glm::dvec2 uv = latlong::uvOf(d);
  const double phi = uv.x * 360.0, theta = uv.y * 180.0;
  struct Light {
    double phi0, phi1, theta0, theta1;
    glm::dvec3 radiance;
  };
  static const Light lights[] = {
      {120.0, 160.0, 40.0, 70.0, {40.0, 36.0, 30.0}},  // key, warm, upper right behind the object
      {230.0, 250.0, 60.0, 100.0, {6.0, 8.0, 10.0}},   // fill, cool, left
      {350.0, 360.0, 20.0, 35.0, {20.0, 20.0, 20.0}},  // rim, behind the camera, high
      {0.0, 10.0, 20.0, 35.0, {20.0, 20.0, 20.0}},     // (the rim crosses the phi seam)
  };
  for (const Light& l : lights)
    if (phi >= l.phi0 && phi < l.phi1 && theta >= l.theta0 && theta < l.theta1) return l.radiance;
  return {0.0, 0.0, 0.0};
}

// Orientation: each direction gets the colour of its major axis (the cube face it
// falls on): +X red, -X cyan, +Y green, -Y magenta, +Z blue, -Z yellow.
glm::dvec3 orientation(const glm::dvec3& d) {
  const double ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
  if (ax >= ay && ax >= az) return d.x >= 0 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 1);
  if (ay >= az) return d.y >= 0 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 1);
  return d.z >= 0 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 1, 0);
}

Image sample(const Radiance& radiance, int width) {
  const int W = width, H = width / 2;
  Image image(W, H, 3);
  parallelFor(static_cast<std::size_t>(H), 0, [&](std::size_t begin, std::size_t end) {
    for (std::size_t j = begin; j < end; ++j)
      for (int i = 0; i < W; ++i) {
        glm::dvec3 sum(0.0);
        double wsum = 0.0;
        for (int q = 0; q < kSubsamples; ++q)
          for (int p = 0; p < kSubsamples; ++p) {
            const double u = (i + (p + 0.5) / kSubsamples) / W, v = (j + (q + 0.5) / kSubsamples) / H;
            const double w = std::sin(kPi * v);
            sum += w * radiance(latlong::direction(u, v));
            wsum += w;
          }
        for (int c = 0; c < 3; ++c) image.at(i, static_cast<int>(j), c) = static_cast<float>(sum[c] / wsum);
      }
  });
  return image;
}

}  // namespace

const std::vector<SyntheticMapInfo>& syntheticMaps() {
  static const std::vector<SyntheticMapInfo> maps{
      {"furnace", "constant radiance 1 in every direction (white furnace test)"},
      {"sky-sun", "sky gradient over a dark ground, with a 1-degree sun 1e5 times the zenith sky"},
      {"studio", "three rectangular area lights (key, fill, rim) on black"},
      {"orientation",
       "each direction coloured by its major axis: +X red, -X cyan, +Y green, -Y magenta, "
       "+Z blue, -Z yellow"},
      {"single-texel", "black, with one texel of radiance 1000 (row H/3, column 5W/8)"},
      {"sun-1e8", "sky-sun's sky with a 0.5-degree sun 1e8 times the zenith sky (a stiff case)"},
      {"black", "zero radiance everywhere (a degenerate case)"},
  };
  return maps;
}

Image makeSyntheticMap(const std::string& name, int width) {
  if (width < 2 || width % 2 != 0)
    throw ToolError("", "--width must be even and at least 2 (the height is width / 2)", kExitUsage);
  Image image;
  if (name == "furnace") {
    image = Image(width, width / 2, 3);
    std::fill(image.pixels.begin(), image.pixels.end(), 1.0f);
  } else if (name == "sky-sun") {
    image = sample(skySun, width);
  } else if (name == "studio") {
    image = sample(studio, width);
  } else if (name == "orientation") {
    image = sample(orientation, width);
  } else if (name == "sun-1e8") {
    image = sample(skySun1e8, width);
  } else if (name == "black") {
    image = Image(width, width / 2, 3);
  } else if (name == "single-texel") {
    image = Image(width, width / 2, 3);
    for (int c = 0; c < 3; ++c) image.at(5 * width / 8, width / 2 / 3, c) = 1000.0f;
  } else {
    throw ToolError("", "unknown synthetic map '" + name + "' (see --help)", kExitUsage);
  }
  image.metadata["brdfibl:projection"] = "latlong";
  image.metadata["brdfibl:synthetic"] = name;
  return image;
}

}  // namespace ibl
