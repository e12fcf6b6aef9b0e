// imgdiff: compares a test image with a reference, with idiff's exit codes.
#include <CLI/CLI.hpp>

#include <iostream>
#include <new>

#include "cli/allow_huge.hpp"
#include "cli/tool_main.hpp"
#include "core/error.hpp"
#include "core/output_guard.hpp"
#include "image/image_io.hpp"
#include "metrics/comparison_layout.hpp"
#include "metrics/diff_image.hpp"
#include "metrics/image_metrics.hpp"
#include "metrics/metrics_report.hpp"
#include "metrics/verdict.hpp"

namespace {

// Exit 1 means WARN here, so every error that is not a usage error or a size
// mismatch leaves with idiff's file-error code instead of the usual 1.
template <typename F>
auto asFileError(F&& body) {
  try {
    return body();
  } catch (const ibl::ToolError& e) {
    if (e.exitCode() == ibl::kExitUsage || e.exitCode() == ibl::kExitSizeMismatch) throw;
    throw ibl::ToolError(e.file(), e.what(), ibl::kExitUnreadable);
  } catch (const std::bad_alloc&) {
    throw ibl::ToolError(ibl::lastInputName(), ibl::outOfMemoryMessage(), ibl::kExitUnreadable);
  } catch (const std::exception& e) {
    throw ibl::ToolError("", std::string("internal error: ") + e.what(), ibl::kExitUnreadable);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string tool = "imgdiff";
  CLI::App app{
      "Compares a TEST image with a reference REF (EXR, or any format OpenImageIO reads) and prints error metrics.\n"
      "Metrics (test x, reference y, over the compared pixels and channels, in double):\n"
      "  mse = mean (x-y)^2, rmse = sqrt(mse), mae = mean |x-y|, relmse = mean (x-y)^2 / (y^2 + 0.01),\n"
      "  psnr = 10 log10(peak^2 / mse), max = max |x-y| with its pixel (x, y), y = 0 the top row, and channel;\n"
      "  overall (pixels and channels together), then per channel.\n"
      "Channels: R, G, B (by name), else the first three that are not alpha; a 1-channel image is its channel,\n"
      "  Y+A is Y; alpha and any channel beyond those three (5+ channel EXRs) are ignored. Both images must\n"
      "  have the same size and number of compared channels, matched by position.\n"
      "NaN/Inf: a pixel with a NaN or Inf in a compared channel of either image is left out of every metric\n"
      "  (and of the default peak) and counted; each image's NaN and Inf values are reported. Any NaN/Inf in\n"
      "  TEST makes the verdict FAIL, one in REF only makes it at least WARN; no pixel compared at all is a\n"
      "  FAIL. Under --mask alpha, masked-out pixels count for nothing, NaN/Inf included.\n"
      "Verdict: --warn/--fail apply to --metric, overall; beyond (above, or below for psnr) gives WARN/FAIL,\n"
      "  equal passes. Without them only the NaN/Inf rules decide.\n"
      "Exit: 0 PASS, 1 WARN, 2 FAIL, 3 size or channel mismatch (or --mask alpha without reference alpha),\n"
      "  4 unreadable file or other error, 64 bad command line.\n"
      "Output: text, one metric per line; --json one object (non-finite numbers as null); --csv a header and\n"
      "  one row, columns: test,reference,width,height,channels,pixels,masked_out,non_finite_pixels,\n"
      "  compared_pixels,peak,mse,rmse,mae,relmse,psnr,max,max_x,max_y,max_channel, then\n"
      "  {mse,rmse,mae,relmse,psnr,max}_c{0,1,2} (empty for missing channels),\n"
      "  test_nan,test_inf,ref_nan,ref_inf,metric,value,warn,fail,verdict. Numbers: %.9g, nan, inf."};
  ibl::configureApp(app, tool);
  std::string testPath, referencePath, metricName = "mse", diffPath, mask;
  std::optional<double> warn, fail, peak;
  bool json = false, csv = false;
  ibl::inputFile(app.add_option("TEST", testPath, "image under test")->required());
  ibl::inputFile(app.add_option("REF", referencePath, "reference image")->required());
  app.add_option("--metric", metricName, "metric the thresholds apply to: mse (default), rmse, mae, relmse, psnr, max")
      ->check(CLI::IsMember({"mse", "rmse", "mae", "relmse", "psnr", "max"}));
  ibl::wideNumber(app.add_option("--warn", warn, "WARN (exit 1) beyond this value of --metric"));
  ibl::wideNumber(app.add_option("--fail", fail, "FAIL (exit 2) beyond this value of --metric"));
  app.add_option("--peak", peak, "PSNR peak (default: REF's max over the compared values)")->check(ibl::positive());
  ibl::wideNumber(app.get_option("--peak"));
  auto* jsonFlag = app.add_flag("--json", json, "print one JSON object instead of text");
  app.add_flag("--csv", csv, "print a CSV header line and one value line instead of text")->excludes(jsonFlag);
  auto* diffOption =
      app.add_option("--diff-image", diffPath,
                     "write OUT.exr (signed test-ref, float) or OUT.png (false-colour log10 of max-channel |test-ref|, "
                     "4 decades below the max, scale in the PNG metadata; cyan NaN/Inf, black masked out)");
  app.add_option("--mask", mask, "alpha: compare only pixels where REF's alpha is non-zero (REF needs alpha)")
      ->check(CLI::IsMember({"alpha"}));
  ibl::outputFile(diffOption);
  ibl::addAllowHugeFlag(app);
  if (auto code = ibl::parseCommandLine(app, argc, argv)) return *code;

  return ibl::runGuarded(tool, [&] {
    const ibl::Thresholds thresholds{*ibl::parseMetric(metricName), warn, fail};
    if (const std::string problem = ibl::thresholdProblem(thresholds); !problem.empty())
      throw ibl::ToolError("", problem + " (see --help)", ibl::kExitUsage);
    if (!diffPath.empty() && !ibl::isDiffImagePath(diffPath))
      throw ibl::ToolError(diffPath, "--diff-image must end in .exr or .png (see --help)", ibl::kExitUsage);
    return asFileError([&] {
      const ibl::Image test = ibl::readImage(testPath);
      const ibl::Image reference = ibl::readImage(referencePath);
      ibl::MetricOptions options;
      options.maskByReferenceAlpha = mask == "alpha";
      options.peak = peak;
      ibl::ImageMetrics metrics;
      try {
        metrics = ibl::computeMetrics(test, reference, options);
      } catch (const ibl::ComparisonError& e) {
        throw ibl::ToolError(e.aboutReference() ? referencePath : testPath, e.what(), ibl::kExitSizeMismatch);
      }
      ibl::ReportInputs report{testPath, referencePath, thresholds, ibl::judge(metrics, thresholds),
                               options.maskByReferenceAlpha};
      if (json)
        std::cout << ibl::formatJson(metrics, report);
      else if (csv)
        std::cout << ibl::csvHeader() << ibl::csvRow(metrics, report);
      else
        std::cout << ibl::formatText(metrics, report);
      ibl::flushStandardOutput();  // a full disk under stdout fails with exit 4, not a verdict
      if (!diffPath.empty()) ibl::writeDiffImage(diffPath, test, reference, options);
      return static_cast<int>(report.judgement.verdict);
    });
  });
}
