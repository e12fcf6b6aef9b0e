#include "cli/exr_write_options.hpp"

#include "cli/option_use.hpp"
#include "core/text.hpp"

namespace ibl {

void addExrWriteOptions(CLI::App& app, WriteOptions& options) {
  app.add_flag("--half", options.half, "write half floats instead of float32");
  app.add_option("--compression", options.compression, "EXR compression, lossless: none, zip, zips, piz, rle (default)")
      ->check(CLI::IsMember(losslessExrCompressions()));
}

void refuseExrOptionsUnlessExr(const CLI::App& app, const std::string& output) {
  refuseUnlessUsed(app, lowerExtension(output) == ".exr", {"--half", "--compression"}, "is for an EXR output");
}

}  // namespace ibl
