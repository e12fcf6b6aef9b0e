#pragma once
// The convolution mode on the GPU: plans the run (definition K from the lobe
// probe, cube level from a probe render, the texel list and its order),
// uploads the texel table and sums it in passes of draws, each draw under the
// loop limit and, with a draw-time target, under --max-draw-ms
// (docs/brdf-render.md, "Convolution"). Needs a current GL context.
#include "brdf/compiled_brdf.hpp"
#include "envmap/cube.hpp"
#include "image/image.hpp"
#include "render/convolution/convolution_texels.hpp"
#include "render/mesh_gbuffer.hpp"
#include "render/render_run.hpp"

namespace ibl::render {

struct ConvolutionContext {
  const CubeMap& cube;          // the map's own level
  const Image& background;      // the background pass's image
  bool llvmpipe = false;        // no draw-time target by default there
  MeshGBuffer* mesh = nullptr;  // the object when it is a mesh (rasterised at each pass set's size)
  NormalCone meshCone;          // its visible normals (meshNormalCone)
};

RenderRun renderConvolution(const ConvolutionContext& context, const brdf::CompiledBrdf& brdf,
                            const RenderSettings& settings, const PassObserver& observer);

// Size of the --level auto probe render (its longer side, pixels): kProbeSamplesPerLobe pixels'
// mirror directions per lobe width (a narrow lobe's error varies between the pixels of a coarser
// probe), kLevelProbeSize at least; past kMaxLevelProbeSize the render stays at level 0.
inline constexpr int kLevelProbeSize = 8;
inline constexpr double kProbeSamplesPerLobe = 2.4;
inline constexpr double kPerspProbeFactor = 2;  // a perspective camera's probe: this many times the pixels a side
inline constexpr int kMaxLevelProbeSize = 64;
// A cut is kept when its probe relMSE is at most --level-tolerance / kLevelProbeMargin: margin
// for what the probe's pixels do not sample (the image's relMSE measured up to 3.6x the probe's).
inline constexpr double kLevelProbeMargin = 4;
// --level auto's check of the cut it kept: level 0 and the cut rendered at this many times the
// probe's pixels a side (at most the image's size), relMSE in brdfibl:levelCheck; over
// --level-tolerance a warning, or under --strict a failure (render/convolution/level_check).
inline constexpr int kLevelCheckFactor = 2;

}  // namespace ibl::render
