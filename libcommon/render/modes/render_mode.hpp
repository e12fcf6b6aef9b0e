#pragma once
// One unit per render mode (docs/adding-a-mode.md): each says which inputs it
// reads, how many samples a pass draws and how its spp is counted, which
// options it owns (a CLI11 group it registers, parses, validates and writes
// into the metadata) and which combinations it refuses, and renders. The
// renderer and the session ask the mode's unit; nothing else names a mode.
#include <map>
#include <string>
#include <vector>

#include "brdf/compiled_brdf.hpp"
#include "envmap/cube.hpp"
#include "gl/env_sampling.hpp"
#include "render/convolution/convolution_texels.hpp"
#include "render/mesh_gbuffer.hpp"
#include "render/montecarlo/env_sample_list.hpp"
#include "render/render_run.hpp"
#include "render/render_settings.hpp"

namespace CLI {
class App;
}

namespace ibl::render {

// What a mode's render reads besides the BRDF and the settings: the GL inputs the renderer holds.
struct ModeInputs {
  const CubeMap& cube;                      // the map's own level (the convolution reads it on the CPU)
  const gl::EnvSamplingTextures* envTable;  // envcdf's table: set when the mode uses it
  bool envTableCompensated;                 // that table is MIS-compensated (misEnvSamples' rule)
  EnvSampleListCache& envList;
  MeshGBuffer* mesh;  // null for the analytic sphere
  NormalCone meshCone;
  bool llvmpipe;  // GL_RENDERER is llvmpipe (no draw-time target by default there)
};

// The text of the options a mode parses itself (names to values), filled by CLI11.
using ModeOptionText = std::map<std::string, std::string>;
using Metadata = std::map<std::string, std::string>;

class RenderMode {
 public:
  virtual ~RenderMode() = default;
  virtual Mode id() const = 0;
  std::string name() const { return modeName(id()); }

  // Inputs: the environment's distribution (a table and the sample list); the map at all
  // (directional: a light instead).
  virtual bool usesEnvDistribution() const { return false; }
  virtual bool usesEnvironment() const { return true; }

  // Samples per pixel one pass adds (the Monte Carlo loop's iterations) and the run's spp.
  virtual int samplesPerPass(const RenderSettings& settings) const { return settings.samples; }
  virtual long long spp(const RenderSettings& settings, const RunFacts& facts) const;
  // Whether --samples and --seed are the run's (the Monte Carlo pass loop; the convolution's
  // exact sum has neither, and its metadata leaves them out).
  virtual bool takesSamples() const { return true; }
  // Whether --sampler is the run's: its random numbers come from the sampler (directional's
  // one light direction and the convolution's sum draw none).
  virtual bool takesSampler() const { return takesSamples(); }
  // --passes when not given.
  virtual std::string defaultPasses() const { return "1"; }

  // Registers the mode's options (a group named after it) on app: values bound into settings,
  // or as text into text for readOptions.
  virtual void addOptions(CLI::App& app, RenderSettings& settings, ModeOptionText& text) const;
  // After parsing: the text into settings, and a usage error for an option of this mode given to
  // another (settings.mode is set) where it refuses that.
  virtual void readOptions(const CLI::App& app, const ModeOptionText& text, RenderSettings& settings) const;
  // ToolError for settings this mode cannot render (settings.mode is this mode).
  virtual void validate(const RenderSettings& settings) const;
  // Whether the estimator itself may give a pixel below 0 (mis optimal's control variates where
  // the integral is near 0), so a negative pixel does not mean a negative BRDF.
  virtual bool mayGoNegative(const RenderSettings&) const { return false; }
  // Suffixes of the images the mode writes beside PATH.variance.exr with --variance (the run's
  // RenderRun::companions).
  virtual std::vector<std::string> varianceCompanions(const RenderSettings&) const { return {}; }
  // The mode's own brdfibl:* keys over the common ones (render_metadata).
  virtual void writeMetadata(Metadata& metadata, const RenderSettings& settings, const RunFacts& facts) const;

  // The passes, after the renderer bound the cube to kCubeUnit (needs a current GL context).
  virtual RenderRun render(const ModeInputs& inputs, const brdf::CompiledBrdf& brdf, const RenderSettings& settings,
                           const PassObserver& observer) const = 0;
};

// The unit of a mode.
const RenderMode& renderMode(Mode mode);

// Every mode's options on app, and their reading after the parse (settings.mode set).
void addModeOptions(CLI::App& app, RenderSettings& settings, ModeOptionText& text);
void readModeOptions(const CLI::App& app, const ModeOptionText& text, RenderSettings& settings);

// A usage error "OPTION is for the WHO mode(s)" for the first of options given on app.
void refuseOptions(const CLI::App& app, std::initializer_list<const char*> options, const std::string& who);

}  // namespace ibl::render
