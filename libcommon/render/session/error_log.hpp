#pragma once
// --reference REF.exr --error-log FILE.csv: after each pass, the error of the
// image so far against the reference (CONVENTIONS' metrics over RGB, every
// pixel), one CSV row per pass: pass,spp,seconds,mse,relmse,nan_count,sampler (the Monte
// Carlo sampler, or none for the deterministic modes), so logs of both samplers concatenate.
#include <filesystem>
#include <string>

#include "image/image.hpp"

namespace ibl::render {

class ErrorLog {
 public:
  // ToolError when the reference cannot be read; its size is checked on each record.
  ErrorLog(const std::filesystem::path& reference, std::string sampler);
  void record(int pass, long long spp, double seconds, const Image& colour, unsigned long long nanCount);
  const std::string& csv() const { return csv_; }
  // Written atomically.
  void write(const std::filesystem::path& path) const;

 private:
  std::filesystem::path referencePath_;
  Image reference_;
  std::string sampler_;
  std::string csv_ = "pass,spp,seconds,mse,relmse,nan_count,sampler\n";
};

}  // namespace ibl::render
