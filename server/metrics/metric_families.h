#ifndef GYROCOMP_SERVER_METRICS_METRIC_FAMILIES_H_
#define GYROCOMP_SERVER_METRICS_METRIC_FAMILIES_H_

#include <string>
#include <utility>
#include <vector>

#include "prometheus/metric_family.h"
#include "server/metrics/histogram.h"

namespace gyrocomp {

// Metric families read at scrape time (numbers the engine, the registry or
// /proc hold anyway), in prometheus-cpp's types, so that one
// prometheus::TextSerializer writes them together with the families of a
// prometheus::Registry. Labels are written sorted by name; their values are
// escaped by the serializer.
//
// Not thread-safe; one builder per scrape.
class MetricFamilies {
 public:
  using Labels = std::vector<std::pair<std::string, std::string>>;

  // Starts a family; the samples below go to it. REQUIRES: each name once
  // per scrape, counter names end in "_total".
  MetricFamilies& Counter(const std::string& name, const std::string& help);
  MetricFamilies& Gauge(const std::string& name, const std::string& help);
  MetricFamilies& Histogram(const std::string& name, const std::string& help);

  // One counter or gauge sample of the current family.
  MetricFamilies& Sample(const Labels& labels, double value);
  // One histogram series of the current family (its +Inf bucket included).
  MetricFamilies& Series(const Labels& labels, const gyrocomp::Histogram::Snapshot& snapshot);

  // Moves the families out, appended to `out`.
  void AppendTo(std::vector<prometheus::MetricFamily>* out);

 private:
  MetricFamilies& Start(const std::string& name, const std::string& help,
                        prometheus::MetricType type);

  std::vector<prometheus::MetricFamily> families_;
};

// The Prometheus text format (prometheus::TextSerializer) of `families`.
std::string SerializeText(const std::vector<prometheus::MetricFamily>& families);

// The HTTP Content-Type of that format.
inline constexpr char kPrometheusTextContentType[] = "text/plain; version=0.0.4; charset=utf-8";

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_METRICS_METRIC_FAMILIES_H_
