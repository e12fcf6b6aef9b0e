#include "metrics/metrics_report.hpp"

#include <array>
#include <cmath>
#include <cstdio>

#include "core/json.hpp"

namespace ibl {

namespace {

constexpr int kCsvChannels = 3;  // compared channels never exceed three (comparison_layout.hpp)
constexpr std::array<Metric, 6> kAllMetrics{Metric::Mse,    Metric::Rmse, Metric::Mae,
                                            Metric::RelMse, Metric::Psnr, Metric::Max};

std::string jsonNumber(double v) {
  return std::isfinite(v) ? formatNumber(v) : "null";
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

std::string optionalNumber(const std::optional<double>& v) {
  return v ? formatNumber(*v) : "";
}

std::string channelName(const ImageMetrics& m, int c) {
  return c >= 0 ? m.channelNames[c] : "";
}

std::string joinedNames(const ImageMetrics& m) {
  std::string s;
  for (const auto& n : m.channelNames) s += (s.empty() ? "" : " ") + n;
  return s;
}

std::string location(const ErrorLocation& l) {
  return "(" + std::to_string(l.x) + ", " + std::to_string(l.y) + ")";
}

std::string jsonStats(const ImageMetrics& m, const ErrorStats& s) {
  std::string out;
  for (Metric k : {Metric::Mse, Metric::Rmse, Metric::Mae, Metric::RelMse, Metric::Psnr})
    out += "\"" + std::string(metricName(k)) + "\": " + jsonNumber(metricValue(s, k)) + ", ";
  out += "\"max\": {\"error\": " + jsonNumber(s.max.error) + ", \"x\": " + std::to_string(s.max.x) +
         ", \"y\": " + std::to_string(s.max.y) +
         ", \"channel\": " + (s.max.channel >= 0 ? jsonString(channelName(m, s.max.channel)) : "null") + "}";
  return out;
}

}  // namespace

std::string formatNumber(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string formatText(const ImageMetrics& m, const ReportInputs& in) {
  auto line = [](const std::string& key, const std::string& rest) {
    std::string k = key;
    k.resize(11, ' ');
    return k + rest + "\n";
  };
  std::string out;
  out += line("test", in.testPath);
  out += line("reference", in.referencePath);
  out += line("size", std::to_string(m.width) + " x " + std::to_string(m.height) + ", channels " + joinedNames(m));
  out +=
      line("pixels", std::to_string(m.comparedPixels) + " compared of " + std::to_string(m.totalPixels) + " (" +
                         std::to_string(m.maskedOutPixels) + " masked out" + (in.masked ? " by reference alpha" : "") +
                         ", " + std::to_string(m.nonFinitePixels) + " left out for NaN/Inf)");
  out += line("peak", formatNumber(m.peak) + (m.peakGiven ? " (--peak)" : " (reference max)"));
  for (Metric k : {Metric::Mse, Metric::Rmse, Metric::Mae, Metric::RelMse, Metric::Psnr}) {
    std::string rest = formatNumber(metricValue(m.overall, k));
    for (std::size_t c = 0; c < m.perChannel.size(); ++c)
      rest += "  " + m.channelNames[c] + " " + formatNumber(metricValue(m.perChannel[c], k));
    out += line(std::string(metricName(k)), rest);
  }
  std::string rest = formatNumber(m.overall.max.error);
  if (m.overall.max.x >= 0) rest += " at " + location(m.overall.max) + " " + channelName(m, m.overall.max.channel);
  for (std::size_t c = 0; c < m.perChannel.size(); ++c) {
    const ErrorLocation& l = m.perChannel[c].max;
    rest += "  " + m.channelNames[c] + " " + formatNumber(l.error) + (l.x >= 0 ? " at " + location(l) : "");
  }
  out += line("max", rest);
  out += line(
      "nan", "test " + std::to_string(m.testNonFinite.nan) + "  reference " + std::to_string(m.referenceNonFinite.nan));
  out += line(
      "inf", "test " + std::to_string(m.testNonFinite.inf) + "  reference " + std::to_string(m.referenceNonFinite.inf));
  const Judgement& j = in.judgement;
  out += line("verdict", std::string(verdictName(j.verdict)) + (j.reason.empty() ? "" : " (" + j.reason + ")"));
  return out;
}

std::string formatJson(const ImageMetrics& m, const ReportInputs& in) {
  std::string out = "{\n";
  out += "  \"test\": " + jsonString(in.testPath) + ",\n";
  out += "  \"reference\": " + jsonString(in.referencePath) + ",\n";
  out += "  \"width\": " + std::to_string(m.width) + ", \"height\": " + std::to_string(m.height) + ",\n";
  out += "  \"channels\": [";
  for (std::size_t c = 0; c < m.channelNames.size(); ++c) out += (c ? ", " : "") + jsonString(m.channelNames[c]);
  out += "],\n";
  out += "  \"mask\": " + std::string(in.masked ? "\"alpha\"" : "null") + ",\n";
  out += "  \"pixels\": {\"total\": " + std::to_string(m.totalPixels) +
         ", \"masked_out\": " + std::to_string(m.maskedOutPixels) +
         ", \"non_finite\": " + std::to_string(m.nonFinitePixels) +
         ", \"compared\": " + std::to_string(m.comparedPixels) + "},\n";
  out += "  \"peak\": " + jsonNumber(m.peak) +
         ", \"peak_source\": " + (m.peakGiven ? "\"--peak\"" : "\"reference max\"") + ",\n";
  out += "  \"overall\": {" + jsonStats(m, m.overall) + "},\n";
  out += "  \"per_channel\": [";
  for (std::size_t c = 0; c < m.perChannel.size(); ++c)
    out += std::string(c ? ",\n    " : "\n    ") + "{\"channel\": " + jsonString(m.channelNames[c]) + ", " +
           jsonStats(m, m.perChannel[c]) + "}";
  out += "\n  ],\n";
  out += "  \"nan\": {\"test\": " + std::to_string(m.testNonFinite.nan) +
         ", \"reference\": " + std::to_string(m.referenceNonFinite.nan) + "},\n";
  out += "  \"inf\": {\"test\": " + std::to_string(m.testNonFinite.inf) +
         ", \"reference\": " + std::to_string(m.referenceNonFinite.inf) + "},\n";
  const Thresholds& t = in.thresholds;
  out += "  \"metric\": " + jsonString(std::string(metricName(t.metric))) +
         ", \"value\": " + jsonNumber(in.judgement.value) + ",\n";
  out += "  \"warn\": " + (t.warn ? jsonNumber(*t.warn) : "null") +
         ", \"fail\": " + (t.fail ? jsonNumber(*t.fail) : "null") + ",\n";
  out += "  \"verdict\": " + jsonString(std::string(verdictName(in.judgement.verdict))) +
         ", \"reason\": " + jsonString(in.judgement.reason) + "\n";
  return out + "}\n";
}

std::string csvHeader() {
  std::string h =
      "test,reference,width,height,channels,pixels,masked_out,non_finite_pixels,compared_pixels,peak,"
      "mse,rmse,mae,relmse,psnr,max,max_x,max_y,max_channel";
  for (Metric k : kAllMetrics)
    for (int c = 0; c < kCsvChannels; ++c) h += "," + std::string(metricName(k)) + "_c" + std::to_string(c);
  return h + ",test_nan,test_inf,ref_nan,ref_inf,metric,value,warn,fail,verdict\n";
}

std::string csvRow(const ImageMetrics& m, const ReportInputs& in) {
  std::vector<std::string> f{in.testPath,
                             in.referencePath,
                             std::to_string(m.width),
                             std::to_string(m.height),
                             joinedNames(m),
                             std::to_string(m.totalPixels),
                             std::to_string(m.maskedOutPixels),
                             std::to_string(m.nonFinitePixels),
                             std::to_string(m.comparedPixels),
                             formatNumber(m.peak)};
  for (Metric k : kAllMetrics) f.push_back(formatNumber(metricValue(m.overall, k)));
  f.push_back(std::to_string(m.overall.max.x));
  f.push_back(std::to_string(m.overall.max.y));
  f.push_back(channelName(m, m.overall.max.channel));
  for (Metric k : kAllMetrics)
    for (int c = 0; c < kCsvChannels; ++c)
      f.push_back(c < static_cast<int>(m.perChannel.size()) ? formatNumber(metricValue(m.perChannel[c], k)) : "");
  f.push_back(std::to_string(m.testNonFinite.nan));
  f.push_back(std::to_string(m.testNonFinite.inf));
  f.push_back(std::to_string(m.referenceNonFinite.nan));
  f.push_back(std::to_string(m.referenceNonFinite.inf));
  f.push_back(std::string(metricName(in.thresholds.metric)));
  f.push_back(formatNumber(in.judgement.value));
  f.push_back(optionalNumber(in.thresholds.warn));
  f.push_back(optionalNumber(in.thresholds.fail));
  f.push_back(std::string(verdictName(in.judgement.verdict)));
  std::string row;
  for (std::size_t i = 0; i < f.size(); ++i) row += (i ? "," : "") + csvField(f[i]);
  return row + "\n";
}

}  // namespace ibl
