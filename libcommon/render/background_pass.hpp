#pragma once
// The background pass of every mode: the environment seen past the object
// (shaders/render/lib/background.frag), drawn once per render into an image
// that resolve() puts where no sample was taken. Needs a current GL context,
// the cube bound to kCubeUnit and a mesh already rasterised.
#include "image/image.hpp"
#include "render/mesh_gbuffer.hpp"
#include "render/render_settings.hpp"

namespace ibl::render {

// mesh: null for the analytic sphere; rasterises it at the settings' size first.
Image drawBackground(const RenderSettings& settings, MeshGBuffer* mesh);

}  // namespace ibl::render
