#ifndef GYROCOMP_SERVER_METRICS_TEXT_EXPOSITION_H_
#define GYROCOMP_SERVER_METRICS_TEXT_EXPOSITION_H_

#include <string>
#include <utility>
#include <vector>

#include "server/metrics/histogram.h"

namespace gyrocomp {

// Writes the Prometheus text exposition format (version 0.0.4): per family
// a "# HELP" and a "# TYPE" line, then its samples, one per line.
//
//   # HELP gyrocomp_rpc_requests_total Finished calls by method and code.
//   # TYPE gyrocomp_rpc_requests_total counter
//   gyrocomp_rpc_requests_total{method="Compensate",code="OK"} 64
//
// Label values are escaped (\\, \", \n); values print as integers when they
// are whole, otherwise with 17 significant digits; NaN and infinities as
// NaN, +Inf, -Inf.
//
// Not thread-safe; one writer per scrape.
class TextExposition {
 public:
  using Labels = std::vector<std::pair<std::string, std::string>>;

  enum class Type { kCounter, kGauge, kHistogram };

  // Starts a family. REQUIRES: each name once per exposition; counter names
  // end in "_total"; samples of this family follow before the next Family.
  void Family(const std::string& name, Type type, const std::string& help);

  // One sample of the current counter or gauge family.
  void Sample(const std::string& name, const Labels& labels, double value);

  // The _bucket, _sum and _count samples of one histogram series.
  void HistogramSeries(const std::string& name, const Labels& labels,
                       const Histogram::Snapshot& snapshot);

  const std::string& text() const { return text_; }

  // The HTTP Content-Type of this format.
  static const char* ContentType();

 private:
  void Line(const std::string& name, const Labels& labels, const std::string& value);

  std::string text_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_METRICS_TEXT_EXPOSITION_H_
