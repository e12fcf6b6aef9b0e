#pragma once
// --check's GPU passes (shaders/brdf/check/): the programs, their targets and the
// one place that binds a case (parameters, frame, view, seed, the BRDF's own
// textures) to a program. Needs a current GL context.
#include <cstdint>
#include <optional>
#include <vector>

#include "brdf/compiled_brdf.hpp"
#include "brdf/pdf_integral.hpp"
#include "gl/fullscreen.hpp"
#include "gl/program.hpp"
#include "gl/render_target.hpp"

namespace ibl::brdf {

// The shading frame of every pass (N = +z, X = +x, Y = +y) and the view in double.
struct CheckFrame {
  float n[3] = {0, 0, 1}, x[3] = {1, 0, 0}, y[3] = {0, 1, 0};
  double v[3] = {0, 0, 1};
};
// The view at `angleDegrees` from N and `phi` radians from X.
CheckFrame viewFrame(double angleDegrees, double phi);

// What one draw needs besides its program.
struct CaseBinding {
  const std::vector<Parameter>& values;
  CheckFrame frame;
  std::uint32_t seed;
};

struct CheckPassSizes {
  int evalSide, pilotSide, sampleWidth, sampleHeight;
  int scanWidth, scanHeight;  // the value scan: view strata in theta x phi
};

// The value scan's flags per pixel (bits of the red channel).
enum ScanFlag : int { kScanBadF = 1, kScanBadPdf = 2, kScanBadSample = 4, kScanBadAtSample = 8 };

class CheckPasses {
 public:
  CheckPasses(const CompiledBrdf& brdf, const CheckPassSizes& sizes);

  // f(L, V) (rgb) and the reciprocity error (alpha) at random L over the hemisphere.
  std::vector<float> evaluate(const CaseBinding& c) const;
  // sampleBRDF's (L, pdf) on the pilot target.
  std::vector<float> pilot(const CaseBinding& c) const;
  // sampleBRDF's (L, pdf) on the sample target (the mass test's extra draws).
  std::vector<float> sampledDirections(const CaseBinding& c) const;
  // sampleBRDF's (L, pdf), then (pdfBRDF(L), f cos / pdf) at the same L.
  struct Samples {
    std::vector<float> directions, evaluated;
  };
  Samples samples(const CaseBinding& c) const;
  // pdfBRDF at the given directions (frame coordinates).
  std::vector<float> pdfAt(const CaseBinding& c, const std::vector<FloatDirection>& dirs) const;
  // The value scan: per pixel a jittered view over theta in [0, maxThetaDegrees] and
  // phi in [0, 2 pi), a random L over the sphere and a sampled L: ScanFlag bits
  // (red) and |f - f'| / max(f, f') (green), f' with the frame turned by
  // `rotation` about N (an isotropic BRDF gives f' = f up to rounding).
  std::vector<float> scan(const CaseBinding& c, double maxThetaDegrees, double rotation) const;

 private:
  void bind(const gl::ShaderProgram& program, const CaseBinding& c, int width) const;
  std::vector<float> draw(const gl::FloatRenderTarget& target) const;

  CheckPassSizes sizes_;
  gl::ShaderProgram evalProgram_, sampleProgram_, integrateProgram_, scanProgram_;
  gl::FloatRenderTarget evalTarget_, pilotTarget_, sampleTarget_, scanTarget_;
  gl::FullscreenTriangle triangle_;
  UploadedBrdfTextures textures_;
  // pdfAt's direction texture, target and staging buffers, kept between calls (hundreds per
  // case) and grown to the most rows asked for: allocating them each call cost more CPU than the
  // pdf's evaluation. A call draws and reads only its own rows.
  mutable std::optional<gl::Texture> directionTexture_;
  mutable std::optional<gl::FloatRenderTarget> pdfTarget_;
  mutable int pdfRows_ = 0;
  mutable std::vector<float> directionTexels_, pdfTexels_;
};

}  // namespace ibl::brdf
