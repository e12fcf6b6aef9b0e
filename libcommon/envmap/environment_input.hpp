#pragma once
// Reading an environment map given by the user as a lat-long file, checked
// against the project's rules (2:1 aspect, no NaN/Inf/negative unless sanitised).
#include <cstddef>
#include <filesystem>
#include <string>

#include "image/image.hpp"

namespace ibl {

struct LatlongInput {
  Image rgb;                        // 3 channels, width == 2 * height
  std::size_t sanitizedValues = 0;  // values zeroed by sanitize
};

// Throws ToolError naming the file for a missing/unreadable file, a cube file,
// a wrong aspect ratio, or invalid values (unless sanitize).
LatlongInput readLatlong(const std::filesystem::path& path, bool sanitize);
// The same checks on an image already read from `file` (no second read).
LatlongInput checkLatlong(Image image, const std::string& file, bool sanitize);

}  // namespace ibl
