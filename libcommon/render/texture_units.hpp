#pragma once
// The texture units of every render pass, in one table: each mode binds only
// what it reads, and no two inputs of one program share a unit. GL 4.1 gives
// a fragment shader at least 16.
#include "brdf/brdf_textures.hpp"

namespace ibl::render {

inline constexpr int kCubeUnit = 0;                       // the environment (samplerCube, NEAREST)
inline constexpr int kEnvTableUnit = 1;                   // envcdf's alias table (env-is, mis)
inline constexpr int kGBufferUnit = 2;                    // 2, 3, 4: a mesh's position, normal, tangent
inline constexpr int kEnvListUnit = 5;                    // 5, 6: the draw's environment sample list
inline constexpr int kConvolutionTableUnit = 7;           // the convolution's texel table
inline constexpr int kBrdfUnit = brdf::kBrdfTextureUnit;  // 8, 9, 10: a measured BRDF's tables
inline constexpr int kConvolutionCursorUnit = 11;         // the block plan's per-block cursors
inline constexpr int kEnvWalkUnit = 12;                   // sobol's environment lists: the table's walk
inline constexpr int kShiftUnit = 13;                     // 13, 14: the Monte Carlo squares' per-pixel shifts
// mis per-pixel's n_env (render) and c_env (control probe): unit 12 too, as per-pixel refuses
// sobol and its probes draw random numbers, so no program reads both.
inline constexpr int kMisAllocationUnit = kEnvWalkUnit;
// mis optimal's a_env and a_brdf: the convolution's units, as no Monte Carlo program reads those.
inline constexpr int kMisAlphaEnvUnit = kConvolutionTableUnit;
inline constexpr int kMisAlphaBrdfUnit = kConvolutionCursorUnit;
inline constexpr int kPreviewUnit = 15;                   // --preview's image

static_assert(kBrdfUnit > kConvolutionTableUnit && kBrdfUnit + 3 <= kConvolutionCursorUnit);

}  // namespace ibl::render
