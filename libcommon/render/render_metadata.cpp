#include "render/render_metadata.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "render/mis_allocation.hpp"

namespace ibl::render {

namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

// The shortest text that reads back as the same float.
std::string shortest(float v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string parameterValue(const brdf::Parameter& p) {
  if (p.type != brdf::ParamType::Color) return shortest(p.value[0]);
  return shortest(p.value[0]) + "," + shortest(p.value[1]) + "," + shortest(p.value[2]);
}

}  // namespace

std::string hex64(std::uint64_t value) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(value));
  return buf;
}

std::map<std::string, std::string> renderMetadata(const brdf::CompiledBrdf& brdf, const RenderSettings& s,
                                                  const RunFacts& f) {
  std::map<std::string, std::string> m;
  m["brdfibl:tool"] = "brdf-render";
  m["brdfibl:mode"] = modeName(s.mode);
  m["brdfibl:spp"] = std::to_string(static_cast<long long>(s.mode == Mode::Directional ? 1 : s.samples) * s.passes);
  m["brdfibl:samplesPerPass"] = std::to_string(s.samples);
  m["brdfibl:passes"] = std::to_string(s.passes);
  m["brdfibl:renderSeconds"] = number(f.renderSeconds);
  m["brdfibl:totalSeconds"] = number(f.totalSeconds);
  m["brdfibl:brdf"] = brdf.sourcePath;
  m["brdfibl:brdfHash"] = hex64(brdf.sourceHash);
  std::string params;
  for (const auto& p : brdf.parameters) params += (params.empty() ? "" : " ") + p.name + "=" + parameterValue(p);
  m["brdfibl:parameters"] = params;
  if (s.mode != Mode::Directional) {
    m["brdfibl:environment"] = f.environment;
    m["brdfibl:environmentHash"] = hex64(f.environmentHash);
    m["brdfibl:reconstruction"] = f.reconstruction;
    if (!f.cdf.empty()) m["brdfibl:cdf"] = f.cdf;
    m["brdfibl:sanitizedTexels"] = std::to_string(f.sanitizedTexels);
  }
  if (s.mode == Mode::Directional) {
    const auto& d = s.lightDirection;
    m["brdfibl:lightDirection"] = number(d[0]) + "," + number(d[1]) + "," + number(d[2]);
    m["brdfibl:lightIrradiance"] = number(s.lightIrradiance);
  }
  m["brdfibl:mesh"] = s.mesh;
  if (usesMesh(s)) {
    m["brdfibl:meshTilt"] = number(s.meshTiltDeg);
    m["brdfibl:meshTriangles"] = std::to_string(f.meshTriangles);
    m["brdfibl:meshNormals"] = f.meshNormalsComputed ? "computed (area-weighted)" : "file";
    m["brdfibl:meshTangents"] = f.meshTangentsFromUvs ? "uv" : "rule cross(+Y, N)";
  }
  m["brdfibl:theta"] = number(s.thetaDeg);
  m["brdfibl:phi"] = number(s.phiDeg);
  m["brdfibl:seed"] = std::to_string(s.seed);
  if (s.mode != Mode::Directional && s.mode != Mode::Convolution) m["brdfibl:sampler"] = samplerName(s.sampler);
  if (usesEnvDistribution(s.mode)) {
    // Environment samples come from a fresh list of M per draw (docs/brdf-render.md).
    m["brdfibl:envSampling"] = "list";
    m["brdfibl:envListSize"] = std::to_string(s.envListSize);
  }
  if (s.mode == Mode::Mis) {
    m["brdfibl:misHeuristic"] = heuristicName(s.heuristic);
    m["brdfibl:misSampling"] = misSamplingName(s.misSampling);
    m["brdfibl:misAllocation"] = s.misEnvFractionAuto ? "auto" : "fixed";
    // Fixed: the settings say F. Auto: the probe's choice, known to the finished run only.
    const bool fractionKnown = !s.misEnvFractionAuto || f.misKnown;
    RenderSettings used = s;
    if (f.misKnown) used.misEnvFraction = f.mis.envFraction;
    m["brdfibl:misEnvFraction"] = fractionKnown ? number(used.misEnvFraction) : "auto";
    if (s.misSampling == MisSampling::TwoSample && fractionKnown)
      m["brdfibl:misEnvSamplesPerPass"] = std::to_string(misEnvSamples(used, f.envTableCompensated));
    if (f.misKnown && !f.mis.probe.empty()) {
      m["brdfibl:misProbe"] = f.mis.probe;
      m["brdfibl:misCostModel"] = kMisSampleCost.report();
      m["brdfibl:misProbeSeconds"] = number(f.mis.probeSeconds);
    }
  }
  m["brdfibl:nanCount"] = std::to_string(f.nanCount);
  m["brdfibl:overflowPixels"] = std::to_string(f.overflowPixels);
  m["brdfibl:background"] = backgroundName(s.background);
  m["brdfibl:glRenderer"] = f.glRenderer;
  if (s.mode == Mode::Convolution) {
    // Deterministic: spp counts the integrand evaluations per pixel (texels visited x K^2).
    const ConvolutionFacts& c = f.convolution;
    const auto k2 = static_cast<unsigned long long>(c.definition) * c.definition;
    m["brdfibl:spp"] = std::to_string(c.texelsVisited * k2);
    m.erase("brdfibl:samplesPerPass");
    m.erase("brdfibl:seed");
    m["brdfibl:convolutionDefinition"] = std::to_string(c.definition);
    m["brdfibl:convolutionDefinitionByView"] = c.definitionByView;
    if (c.definitionCapped) m["brdfibl:convolutionDefinitionCapped"] = "1";
    m["brdfibl:convolutionLobeRadius"] = c.lobeRadius >= M_PI ? "all" : number(c.lobeRadius);
    m["brdfibl:convolutionOrder"] = convolutionOrderName(s.convolutionOrder);
    m["brdfibl:convolutionLevel"] = number(c.level);
    if (!c.cut.empty()) m["brdfibl:convolutionCut"] = c.cut;
    m["brdfibl:convolutionLevelRequest"] = s.level < 0 ? "auto" : std::to_string(s.level);
    m["brdfibl:convolutionFaceSize"] = std::to_string(c.faceSize);
    m["brdfibl:convolutionTexels"] = std::to_string(c.texels);
    m["brdfibl:texelsVisited"] = std::to_string(c.texelsVisited);
    m["brdfibl:texelsSkippedZero"] = std::to_string(c.skippedZero);
    m["brdfibl:texelsSkippedHorizon"] = std::to_string(c.skippedHorizon);
    m["brdfibl:convolutionComplete"] = c.texelsVisited == c.texels ? "1" : "0";
    m["brdfibl:texelsPerDraw"] = std::to_string(c.texelsPerDraw);
    m["brdfibl:convolutionSegments"] = std::to_string(c.segments);
    m["brdfibl:convolutionDrawPlan"] = c.drawPlan;
    m["brdfibl:convolutionDraws"] = std::to_string(c.draws);
    if (c.drawPlan == "blocks") m["brdfibl:convolutionNearTexels"] = std::to_string(c.nearTexels);
    m["brdfibl:convolutionSubdividedTexels"] = std::to_string(c.subdividedTexels);
    m["brdfibl:convolutionSubCells"] = std::to_string(c.subCells);
    m["brdfibl:convolutionFlatTexels"] = std::to_string(c.flatTexels);
    m["brdfibl:maxDrawMs"] = number(c.maxDrawMs);
    m["brdfibl:planSeconds"] = number(c.planSeconds);
    if (c.lobeWidth > 0) m["brdfibl:lobeWidth"] = number(c.lobeWidth);
    if (s.level < 0) {
      m["brdfibl:levelTolerance"] = number(s.levelTolerance);
      m["brdfibl:levelProbe"] = c.levelProbe;
      if (c.levelCheck >= 0) m["brdfibl:levelCheck"] = number(c.levelCheck);
      if (!c.levelCheckSize.empty()) m["brdfibl:levelCheckSize"] = c.levelCheckSize;
    }
  }
  m["brdfibl:camera"] =
      s.camera == Camera::Ortho ? "ortho halfHeight=1.1" : "persp fov=" + number(s.fovDeg) + " halfHeight=1.1";
  return m;
}

}  // namespace ibl::render
