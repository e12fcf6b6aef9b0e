#include "metrics/verdict.hpp"

#include <cmath>
#include <cstdio>

namespace ibl {

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// True when value is beyond the threshold in the metric's bad direction.
bool beyond(double value, double threshold, Metric metric) {
  return lowerIsWorse(metric) ? value < threshold : value > threshold;
}

void raise(Judgement& j, Verdict v, const std::string& why) {
  if (static_cast<int>(v) > static_cast<int>(j.verdict)) j.verdict = v;
  j.reason += (j.reason.empty() ? "" : "; ") + why;
}

std::string counts(const NonFiniteCounts& c) {
  return std::to_string(c.nan) + " NaN and " + std::to_string(c.inf) + " Inf values";
}

}  // namespace

std::string_view verdictName(Verdict verdict) {
  switch (verdict) {
    case Verdict::Pass:
      return "PASS";
    case Verdict::Warn:
      return "WARN";
    case Verdict::Fail:
      return "FAIL";
  }
  return "?";
}

std::string thresholdProblem(const Thresholds& t) {
  if (t.warn && std::isnan(*t.warn)) return "--warn is NaN";
  if (t.fail && std::isnan(*t.fail)) return "--fail is NaN";
  if (t.warn && t.fail && beyond(*t.warn, *t.fail, t.metric))
    return std::string("--warn ") + number(*t.warn) + " is beyond --fail " + number(*t.fail) + " for " +
           std::string(metricName(t.metric)) + (lowerIsWorse(t.metric) ? " (lower is worse)" : "");
  return "";
}

Judgement judge(const ImageMetrics& m, const Thresholds& t) {
  Judgement j;
  j.value = metricValue(m.overall, t.metric);
  const std::string name(metricName(t.metric));
  if (m.comparedPixels == 0) {
    raise(j, Verdict::Fail, "no pixel compared");
  } else if (t.fail && beyond(j.value, *t.fail, t.metric)) {
    raise(j, Verdict::Fail,
          name + " " + number(j.value) + (lowerIsWorse(t.metric) ? " < " : " > ") + "fail " + number(*t.fail));
  } else if (t.warn && beyond(j.value, *t.warn, t.metric)) {
    raise(j, Verdict::Warn,
          name + " " + number(j.value) + (lowerIsWorse(t.metric) ? " < " : " > ") + "warn " + number(*t.warn));
  }
  if (m.testNonFinite.total() > 0) raise(j, Verdict::Fail, "test has " + counts(m.testNonFinite));
  if (m.referenceNonFinite.total() > 0) raise(j, Verdict::Warn, "reference has " + counts(m.referenceNonFinite));
  return j;
}

}  // namespace ibl
