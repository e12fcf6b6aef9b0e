#pragma once
// Maxima that protect the machine (docs/conventions.md, Limits): every size,
// count or definition a user gives is checked here before anything is
// allocated, so a typo such as --resolution 100000 is one clear error and not
// a swapping machine or a driver reset. `--allow-huge` (the same flag on every
// tool, cli/allow_huge) lifts them for people who mean it; the driver's own
// limits (GL_MAX_TEXTURE_SIZE, GL_OUT_OF_MEMORY) still apply then.
#include <cstdint>
#include <string>

namespace ibl::limits {

struct Limit {
  const char* quantity;   // what is limited, for the message
  std::uint64_t maximum;  // inclusive
  const char* reason;     // why this maximum, for the message and the docs
};

// A rendered image's side, and its pixels: brdf-render keeps three RGBA32F
// targets on the GPU (48 B/pixel) and about 100 B/pixel of readbacks on the CPU.
inline constexpr Limit kImageSide{"image side", 16384, "GL_MAX_TEXTURE_SIZE of most GPUs"};
inline constexpr Limit kRenderPixels{"render pixels (width x height)", 8192ull * 8192,
                                     "3.2 GB of GPU and ~7 GB of CPU memory"};
// A lat-long image written (cube2latlong, envcdf pdf-image, envmap-gen): 16384 x 8192.
inline constexpr Limit kLatlongWidth{"lat-long width", 16384, "a 16384 x 8192 float RGB image is 1.6 GB"};
// Per pixel: the sample count is summed in a float32 channel, exact up to 2^24.
inline constexpr Limit kSamplesPerPixel{"samples per pixel (samples x passes)", 1ull << 24,
                                        "the per-pixel sample count is a float32 sum, exact up to 2^24"};
inline constexpr Limit kSamplesPerPass{"samples per pixel and pass", 1ull << 20,
                                       "a pass runs to its end before a checkpoint or Ctrl-C can stop it"};
// As many as samples per pixel allow: "--passes 1000000 --time-budget S" is how one renders for S seconds.
inline constexpr Limit kPasses{"passes", 1ull << 24, "each pass adds at least one sample per pixel"};
// A cube face (latlong2cube, envcdf, brdf-render's lat-long input).
inline constexpr Limit kFaceSize{"cube face size", 8192, "six 8192^2 float RGB faces are 4.8 GB"};
// An image read through OpenImageIO (HDR, PFM, PNG...), checked on its header before any pixel is allocated.
inline constexpr Limit kInputPixels{"input image pixels (width x height)", 1ull << 29,
                                    "a float RGBA image of 2^29 pixels is 8 GB"};
// Sample directions drawn by envcdf sample.
inline constexpr Limit kSampleCount{"sample count", 1ull << 26, "a CSV of 2^26 lines is ~4 GB"};
// Convolution sub-samples per texel side (K x K per texel): the work grows as K^2.
inline constexpr Limit kConvolutionDefinition{"convolution definition (sub-samples per texel side)", 64,
                                              "K^2 = 4096 evaluations per texel"};

// The flag every tool with a limit takes.
inline constexpr const char* kOverrideFlag = "--allow-huge";

// Process-wide: set by --allow-huge before any check runs.
void allowHuge(bool allowed);
bool hugeAllowed();

// ToolError (usage exit) when value is above limit.maximum and --allow-huge was not given:
// "<what> <value> is above the <quantity> limit <maximum> (<reason>); pass --allow-huge if you mean it".
// what names the option or the source of the value, e.g. "--resolution 20000x20000".
void check(const Limit& limit, std::uint64_t value, const std::string& what, const std::string& file = "");

// The text of one limit for messages and --help: "<quantity> <maximum>".
std::string describe(const Limit& limit);

}  // namespace ibl::limits
