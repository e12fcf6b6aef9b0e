#pragma once
// `envcdf pdf-image`: the distribution's solid-angle pdf (pdfEnv, 1/sr) at the
// centre of every pixel of a lat-long image, for looking at.
#include "envmap/env_distribution.hpp"
#include "image/image.hpp"

namespace ibl {

// width even; height = width / 2; one channel "Y".
Image envPdfLatlong(const EnvDistribution& dist, int width, int threads);

}  // namespace ibl
