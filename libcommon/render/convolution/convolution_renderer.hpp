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

}  // namespace ibl::render
