#include "render/session/render_metadata.hpp"

#include <charconv>
#include <cstdio>

#include "render/metadata_text.hpp"
#include "render/modes/render_mode.hpp"

namespace ibl::render {

namespace {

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
  const RenderMode& mode = renderMode(s.mode);
  const auto number = metadataNumber;
  Metadata m;
  m["brdfibl:tool"] = "brdf-render";
  m["brdfibl:mode"] = mode.name();
  m["brdfibl:spp"] = std::to_string(mode.spp(s, f));
  m["brdfibl:passes"] = std::to_string(s.passes);
  if (mode.takesSamples()) {
    m["brdfibl:samplesPerPass"] = std::to_string(s.samples);
    m["brdfibl:seed"] = std::to_string(s.seed);
  }
  m["brdfibl:renderSeconds"] = number(f.renderSeconds);
  m["brdfibl:totalSeconds"] = number(f.totalSeconds);
  m["brdfibl:brdf"] = brdf.sourcePath;
  m["brdfibl:brdfHash"] = hex64(brdf.sourceHash);
  std::string params;
  for (const auto& p : brdf.parameters) params += (params.empty() ? "" : " ") + p.name + "=" + parameterValue(p);
  m["brdfibl:parameters"] = params;
  if (mode.usesEnvironment()) {
    m["brdfibl:environment"] = f.environment;
    m["brdfibl:environmentHash"] = hex64(f.environmentHash);
    m["brdfibl:reconstruction"] = f.reconstruction;
    if (!f.cdf.empty()) m["brdfibl:cdf"] = f.cdf;
    m["brdfibl:sanitizedTexels"] = std::to_string(f.sanitizedTexels);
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
  if (mode.takesSampler()) m["brdfibl:sampler"] = samplerName(s.sampler);
  m["brdfibl:nanCount"] = std::to_string(f.nanCount);
  m["brdfibl:overflowPixels"] = std::to_string(f.overflowPixels);
  m["brdfibl:background"] = backgroundName(s.background);
  m["brdfibl:glRenderer"] = f.glRenderer;
  m["brdfibl:camera"] =
      s.camera == Camera::Ortho ? "ortho halfHeight=1.1" : "persp fov=" + number(s.fovDeg) + " halfHeight=1.1";
  mode.writeMetadata(m, s, f);
  return m;
}

}  // namespace ibl::render
