// Verdicts from thresholds and non-finite values, and the report formats.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "metrics/image_metrics.hpp"
#include "metrics/metrics_report.hpp"
#include "metrics/verdict.hpp"

using namespace ibl;

namespace {

// MSE 0.0625 / 2: one pixel differs by 0.25 out of two.
ImageMetrics twoPixelMetrics(float testValue = 0.75f, float secondValue = 0.5f) {
  Image test(2, 1, 1), reference(2, 1, 1);
  test.pixels = {testValue, secondValue};
  reference.pixels = {0.5f, 0.5f};
  return computeMetrics(test, reference);
}

std::size_t countOf(const std::string& s, char c) {
  return std::count(s.begin(), s.end(), c);
}

}  // namespace

TEST(Verdict, ThresholdsOnMse) {
  const ImageMetrics m = twoPixelMetrics();  // mse 0.03125
  EXPECT_EQ(judge(m, {Metric::Mse, {}, {}}).verdict, Verdict::Pass);
  EXPECT_EQ(judge(m, {Metric::Mse, 0.01, 0.1}).verdict, Verdict::Warn);
  EXPECT_EQ(judge(m, {Metric::Mse, 0.01, 0.02}).verdict, Verdict::Fail);
  EXPECT_EQ(judge(m, {Metric::Mse, 0.03125, 0.03125}).verdict, Verdict::Pass);  // equal passes
  EXPECT_EQ(judge(m, {Metric::Max, {}, 0.2}).verdict, Verdict::Fail);           // max 0.25
  EXPECT_DOUBLE_EQ(judge(m, {Metric::Mae, {}, {}}).value, 0.125);
}

TEST(Verdict, PsnrLowerIsWorse) {
  const ImageMetrics m = twoPixelMetrics();  // peak 0.5: psnr = 10 log10(0.25 / 0.03125) = 9.03
  EXPECT_EQ(judge(m, {Metric::Psnr, 8.0, 5.0}).verdict, Verdict::Pass);
  EXPECT_EQ(judge(m, {Metric::Psnr, 10.0, 5.0}).verdict, Verdict::Warn);
  EXPECT_EQ(judge(m, {Metric::Psnr, 20.0, 10.0}).verdict, Verdict::Fail);
  EXPECT_TRUE(thresholdProblem({Metric::Psnr, 20.0, 10.0}).empty());
  EXPECT_FALSE(thresholdProblem({Metric::Psnr, 10.0, 20.0}).empty());
  EXPECT_FALSE(thresholdProblem({Metric::Mse, 0.2, 0.1}).empty());
  EXPECT_TRUE(thresholdProblem({Metric::Mse, 0.1, 0.2}).empty());
}

TEST(Verdict, NonFiniteValues) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // A NaN in the test fails even with no threshold.
  const Judgement testNaN = judge(twoPixelMetrics(0.5f, nan), {Metric::Mse, {}, {}});
  EXPECT_EQ(testNaN.verdict, Verdict::Fail);
  EXPECT_NE(testNaN.reason.find("NaN"), std::string::npos);
  // An Inf in the reference alone warns.
  Image test(2, 1, 1), reference(2, 1, 1);
  reference.pixels = {0.0f, std::numeric_limits<float>::infinity()};
  const ImageMetrics m = computeMetrics(test, reference);
  EXPECT_EQ(judge(m, {Metric::Mse, {}, {}}).verdict, Verdict::Warn);
  EXPECT_EQ(judge(m, {Metric::Mse, {}, -1.0}).verdict, Verdict::Fail);  // a threshold can still fail it
  // Nothing compared fails.
  EXPECT_EQ(judge(twoPixelMetrics(nan, nan), {Metric::Mse, {}, {}}).verdict, Verdict::Fail);
}

TEST(Report, NumbersAndNonFinite) {
  EXPECT_EQ(formatNumber(0.1), "0.1");
  EXPECT_EQ(formatNumber(1.0 / 3.0), "0.333333333");
  EXPECT_EQ(formatNumber(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(formatNumber(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(formatNumber(std::nan("")), "nan");
}

TEST(Report, CsvRowMatchesHeader) {
  const ImageMetrics m = twoPixelMetrics();
  ReportInputs in{"a, \"b\".exr", "ref.exr", {Metric::Mse, {}, 0.5}, {}, false};
  in.judgement = judge(m, in.thresholds);
  const std::string header = csvHeader(), row = csvRow(m, in);
  EXPECT_EQ(header.rfind("test,reference,width,height,channels,", 0), 0u);
  EXPECT_EQ(row.rfind("\"a, \"\"b\"\".exr\",ref.exr,2,1,Y,2,0,0,2,0.5,0.03125,", 0), 0u);
  // Commas outside the quoted name: as many as in the header, whatever the channel count.
  EXPECT_EQ(countOf(row, ',') - 1, countOf(header, ','));
  EXPECT_NE(row.find(",mse,0.03125,,0.5,PASS\n"), std::string::npos);
}

TEST(Report, JsonUsesNullForNonFinite) {
  Image same(1, 1, 3);
  same.pixels = {0.5f, 0.5f, 0.5f};
  const ImageMetrics m = computeMetrics(same, same);  // psnr +inf
  ReportInputs in{"t.exr", "r.exr", {Metric::Psnr, {}, {}}, {}, false};
  in.judgement = judge(m, in.thresholds);
  const std::string json = formatJson(m, in);
  EXPECT_NE(json.find("\"psnr\": null"), std::string::npos);
  EXPECT_EQ(json.find(": inf"), std::string::npos);
  EXPECT_EQ(json.find(": nan"), std::string::npos);
  EXPECT_NE(json.find("\"verdict\": \"PASS\""), std::string::npos);
  EXPECT_EQ(countOf(json, '{'), countOf(json, '}'));
}

TEST(Report, TextHasOneLinePerMetric) {
  const ImageMetrics m = twoPixelMetrics();
  ReportInputs in{"t.exr", "r.exr", {Metric::Mse, {}, 0.01}, {}, false};
  in.judgement = judge(m, in.thresholds);
  const std::string text = formatText(m, in);
  for (const char* key : {"\nmse ", "\nrmse ", "\nmae ", "\nrelmse ", "\npsnr ", "\nmax ", "\nnan ", "\ninf "})
    EXPECT_NE(text.find(key), std::string::npos) << key;
  EXPECT_NE(text.find("\nverdict    FAIL (mse 0.03125 > fail 0.01)\n"), std::string::npos) << text;
}
