#include "envmap/env_pdf_image.hpp"

#include "core/parallel.hpp"
#include "envmap/latlong.hpp"

namespace ibl {

Image envPdfLatlong(const EnvDistribution& dist, int width, int threads) {
  const int height = width / 2;
  Image img(width, height, 1);
  img.channelNames = {"Y"};
  img.metadata["brdfibl:content"] = "envcdf pdf (solid angle, 1/sr)";
  parallelFor(static_cast<std::size_t>(height), threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t y = begin; y < end; ++y)
      for (int x = 0; x < width; ++x) {
        const glm::dvec3 d = latlong::texelCenterDirection(x, static_cast<int>(y), width, height);
        img.at(x, static_cast<int>(y), 0) = pdfEnv(dist, glm::vec3(d));
      }
  });
  return img;
}

}  // namespace ibl
