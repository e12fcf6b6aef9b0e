#pragma once
// The EXR metadata of a render (docs/brdf-render.md lists the keys), all brdfibl:*.
#include <cstdint>
#include <map>
#include <string>

#include "brdf/compiled_brdf.hpp"
#include "render/render_settings.hpp"
#include "render/renderer.hpp"

namespace ibl::render {

struct RunFacts {
  std::string environment;  // the map's path
  std::uint64_t environmentHash = 0;
  std::string reconstruction;        // the cube's brdfibl:reconstruction (a lat-long map: bilinear, as converted)
  std::string cdf;                   // "" when built in memory or unused
  bool envTableCompensated = false;  // the table is MIS-compensated (misEnvSamples' rule)
  double renderSeconds = 0;
  double totalSeconds = 0;
  std::uint64_t nanCount = 0;
  std::uint64_t overflowPixels = 0;  // Resolved::overflowPixels
  std::uint64_t sanitizedTexels = 0;
  std::string glRenderer;
  ConvolutionFacts convolution;  // convolution mode only
  MisFacts mis;                  // mis mode only
  bool misKnown = false;         // mis holds the run's facts (a checkpoint's image does not know them yet)
  // Meshes only: triangles drawn, where the normals and tangents came from.
  std::size_t meshTriangles = 0;
  bool meshNormalsComputed = false;
  bool meshTangentsFromUvs = false;
};

std::map<std::string, std::string> renderMetadata(const brdf::CompiledBrdf& brdf, const RenderSettings& settings,
                                                  const RunFacts& facts);

// 16 lower-case hex digits.
std::string hex64(std::uint64_t value);

}  // namespace ibl::render
