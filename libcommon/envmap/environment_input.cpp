#include "envmap/environment_input.hpp"

#include "core/error.hpp"
#include "envmap/cube_layout.hpp"
#include "image/image_io.hpp"
#include "image/pixel_check.hpp"

namespace ibl {

LatlongInput readLatlong(const std::filesystem::path& path, bool sanitize) {
  return checkLatlong(readImage(path), path.string(), sanitize);
}

LatlongInput checkLatlong(Image image, const std::string& file, bool sanitize) {
  if (isCubeImage(image)) throw ToolError(file, "is a cube map, not a lat-long map");
  if (image.width != 2 * image.height)
    throw ToolError(file, "is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                              "; a lat-long map must be exactly twice as wide as it is high");
  LatlongInput input{toRgb(std::move(image)), 0};
  input.sanitizedValues = enforceValidRadiance(input.rgb, file, sanitize);
  return input;
}

}  // namespace ibl
