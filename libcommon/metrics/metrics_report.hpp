#pragma once
// imgdiff's three report formats, reusable by any tool that logs a comparison.
// Numbers are printed with %.9g; a NaN prints as "nan" and an infinite value
// as "inf" or "-inf" (text, CSV), and as null in JSON, which has no such numbers.
//
// CSV: one header line (csvHeader) and one value line per comparison (csvRow).
// The columns never change with the images: per-channel columns are by
// position among the compared channels (c0, c1, c2) and left empty when an
// image has fewer. Columns, in order:
//   test, reference, width, height, channels (names, space-separated),
//   pixels, masked_out, non_finite_pixels, compared_pixels, peak,
//   mse, rmse, mae, relmse, psnr, max, max_x, max_y, max_channel,
//   {mse,rmse,mae,relmse,psnr,max}_c{0,1,2},
//   test_nan, test_inf, ref_nan, ref_inf, metric, value, warn, fail, verdict
// (warn and fail are empty when not given).
#include <string>

#include "metrics/image_metrics.hpp"
#include "metrics/verdict.hpp"

namespace ibl {

struct ReportInputs {
  std::string testPath, referencePath;
  Thresholds thresholds;
  Judgement judgement;
  bool masked = false;  // --mask alpha
};

std::string formatNumber(double value);  // %.9g, "nan", "inf", "-inf"

std::string formatText(const ImageMetrics& metrics, const ReportInputs& inputs);
std::string formatJson(const ImageMetrics& metrics, const ReportInputs& inputs);
std::string csvHeader();
std::string csvRow(const ImageMetrics& metrics, const ReportInputs& inputs);

}  // namespace ibl
