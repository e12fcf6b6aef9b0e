#pragma once
// What one brdf-render run renders: mode, image size, sample counts, the
// environment's rotation, the seed and the MIS variant (docs/brdf-render.md).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "render/montecarlo/mis_cost_model.hpp"

namespace ibl::render {

enum class Mode { Uniform, EnvIs, BrdfIs, Mis, Convolution, Directional };
enum class ConvolutionOrder { Linear, Luminance };
enum class MisHeuristic { Balance, Power, Optimal };
// How mis splits a pass's samples: one fixed F, the image probe's F (auto), or each pixel's own.
enum class MisAllocation { Fixed, Image, PerPixel };
enum class MisSampling { TwoSample, OneSample };
enum class Background { Env, Black, Transparent };
enum class Camera { Ortho, Persp };
// Where the Monte Carlo modes' random numbers come from (docs/brdf-render.md, "Samplers").
enum class Sampler { Random, Sobol };

struct RenderSettings {
  Mode mode = Mode::Mis;
  int width = 512;
  int height = 512;
  int samples = 64;  // per pixel and pass
  int passes = 1;
  double thetaDeg = 0;  // environment rotation about world +X
  double phiDeg = 0;    // about world +Y
  std::uint32_t seed = 0;
  // random: independent numbers per (pixel, pass, sample, seed); sobol: each pixel's
  // Owen-scrambled Sobol sequence, pass p sample s at index p x samples + s.
  Sampler sampler = Sampler::Random;
  MisHeuristic heuristic = MisHeuristic::Balance;
  MisSampling misSampling = MisSampling::TwoSample;
  // mis: the share of the samples drawn from the environment (the rest from the BRDF);
  // misAllocation Image: chosen per BRDF by a short probe (render/montecarlo/mis_allocation),
  // PerPixel: each pixel's own (render/montecarlo/mis_pixel_allocation).
  double misEnvFraction = 0.5;
  MisAllocation misAllocation = MisAllocation::Fixed;
  // mis auto and per-pixel: --mis-cost's model; unset, the one stored for the GL driver
  // (render/montecarlo/mis_cost_model, calibrated by bench/mis_cost.sh).
  std::optional<MisSampleCost> misCost;
  // env-is and mis: entries M of each draw's environment sample list (render/montecarlo/env_sample_list);
  // 16384 (512 KB, cache-resident; draws of at most 256 samples) by default, bench/render_ceiling.sh.
  int envListSize = 16384;
  Background background = Background::Env;
  Camera camera = Camera::Ortho;
  double fovDeg = 30;  // persp: vertical field of view
  // Convolution only (docs/brdf-render.md, "Convolution").
  bool passesAuto = false;        // --passes auto: one timed draw per pass
  int convolutionDefinition = 0;  // K x K sub-samples per texel; 0 = auto
  ConvolutionOrder convolutionOrder = ConvolutionOrder::Luminance;
  int level = 0;                 // cube level (0 = finest); -1 = auto
  double levelTolerance = 1e-5;  // relMSE bound for --level auto
  bool levelStrict = false;      // --strict: a level check over the tolerance fails (render/convolution/level_check)
  double maxDrawMs = -1;         // target draw duration; -1 = default (100 on a GPU, none on llvmpipe)
  // Draws sized per llvmpipe lane block (render/convolution/convolution_draw_plan) where some K > 1;
  // false (--convolution-draw-plan bound): the worst-case bound over every texel of a draw.
  bool convolutionBlockPlan = true;
  int convolutionLoopBudget = 32768;  // the block plan's loop iterations per block per draw
  bool verbose = false;               // --verbose: print the load and planning steps' times to stderr
  // directional: toward the light, world frame (normalised when used; not rotated by theta/phi),
  // and the irradiance it gives a surface facing it (pi: a white lambert shows its cosine).
  std::array<double, 3> lightDirection{1, 1, 1};
  // The object: "sphere" (analytic), "plane" (built in) or an OBJ file, and the
  // mesh's rotation Rx(meshTiltDeg) about world +X (meshes only).
  std::string mesh = "sphere";
  double meshTiltDeg = 0;
  double lightIrradiance = 3.14159265358979323846;
};

// The names used on command lines, in files and in metadata.
const std::vector<std::string>& modeNames();
std::string modeName(Mode mode);
Mode parseMode(const std::string& name);  // ToolError listing the modes when unknown
std::string heuristicName(MisHeuristic h);
MisHeuristic parseHeuristic(const std::string& name);
std::string misSamplingName(MisSampling s);
MisSampling parseMisSampling(const std::string& name);
std::string misAllocationName(MisAllocation a);  // fixed | auto | per-pixel
std::string backgroundName(Background b);
Background parseBackground(const std::string& name);
std::string convolutionOrderName(ConvolutionOrder o);
ConvolutionOrder parseConvolutionOrder(const std::string& name);
// "auto" (0) or a positive integer K; ToolError otherwise.
int parseConvolutionDefinition(const std::string& text);
// "auto" (-1) or a level N >= 0; ToolError otherwise.
int parseLevel(const std::string& text);
// "auto" or N >= 1 into settings.passes / passesAuto; ToolError otherwise.
void parsePasses(const std::string& text, RenderSettings& settings);
Camera parseCamera(const std::string& name);
std::string samplerName(Sampler s);
Sampler parseSampler(const std::string& name);

// "auto", "per-pixel" or a fraction in [0, 1] into settings.misEnvFraction / misAllocation; ToolError otherwise.
void parseMisEnvFraction(const std::string& text, RenderSettings& settings);
// Two-sample mis: environment samples of a pass of N, ceil(F N) (F = 1/2: ceil(N/2)).
// compensatedTable: the environment table is MIS-compensated (envcdf build --mis-compensation),
// so texels under the map's mean have probability 0 and only BRDF samples reach them; every
// pass then keeps at least one BRDF sample: ceil(F N) is lowered to N - 1 for 0 < F < 1.
int misEnvSamples(const RenderSettings& settings, bool compensatedTable);
// c_env the weights use: n_env / N from the actual counts (two-sample), or F (one-sample).
double misEnvShare(const RenderSettings& settings, bool compensatedTable);
// ToolError (kExitUsage) for a mis allocation that would leave a compensated table's texels
// under the mean unreachable in some pass: two-sample with F = 1 or with one sample per pass
// (F > 0 or auto), one-sample with F = 1. Nothing for other modes or uncompensated tables.
void checkMisAllocation(const RenderSettings& settings, bool compensatedTable);

// "N" (square) or "WxH"; ToolError for anything else or sizes below 1.
void parseResolution(const std::string& text, int& width, int& height);

// Whether the object is a mesh (drawn through a G-buffer) rather than the analytic sphere.
bool usesMesh(const RenderSettings& settings);

// The shader file under shaders/ of a mode: render/<name>.frag.
std::string modeShaderFile(Mode mode);

// "x,y,z": three finite numbers, not all zero (ToolError otherwise).
std::array<double, 3> parseDirection(const std::string& option, const std::string& text);

// ToolError when samples or passes are below 1, the image is empty or the fov is outside (0, 180),
// or the directional light has a zero direction or a negative or non-finite irradiance. What
// one mode refuses besides is its unit's (render/modes, RenderMode::validate).
void validate(const RenderSettings& settings);

}  // namespace ibl::render
