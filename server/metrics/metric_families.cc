#include "server/metrics/metric_families.h"

#include <algorithm>
#include <limits>

#include "prometheus/text_serializer.h"

namespace gyrocomp {
namespace {

std::vector<prometheus::ClientMetric::Label> ToLabels(const MetricFamilies::Labels& labels) {
  std::vector<prometheus::ClientMetric::Label> out;
  out.reserve(labels.size());
  for (const auto& [name, value] : labels) out.push_back({name, value});
  // By name, as prometheus-cpp's own families write them.
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

MetricFamilies& MetricFamilies::Start(const std::string& name, const std::string& help,
                                      prometheus::MetricType type) {
  families_.push_back(prometheus::MetricFamily{name, help, type, {}});
  return *this;
}

MetricFamilies& MetricFamilies::Counter(const std::string& name, const std::string& help) {
  return Start(name, help, prometheus::MetricType::Counter);
}

MetricFamilies& MetricFamilies::Gauge(const std::string& name, const std::string& help) {
  return Start(name, help, prometheus::MetricType::Gauge);
}

MetricFamilies& MetricFamilies::Histogram(const std::string& name, const std::string& help) {
  return Start(name, help, prometheus::MetricType::Histogram);
}

MetricFamilies& MetricFamilies::Sample(const Labels& labels, double value) {
  prometheus::MetricFamily& family = families_.back();
  prometheus::ClientMetric metric;
  metric.label = ToLabels(labels);
  if (family.type == prometheus::MetricType::Counter) {
    metric.counter.value = value;
  } else {
    metric.gauge.value = value;
  }
  family.metric.push_back(std::move(metric));
  return *this;
}

MetricFamilies& MetricFamilies::Series(const Labels& labels,
                                       const gyrocomp::Histogram::Snapshot& snapshot) {
  prometheus::ClientMetric metric;
  metric.label = ToLabels(labels);
  metric.histogram.sample_count = snapshot.count;
  metric.histogram.sample_sum = snapshot.sum;
  for (std::size_t i = 0; i < snapshot.cumulative.size(); ++i) {
    const double bound = i < snapshot.upper_bounds.size() ? snapshot.upper_bounds[i]
                                                          : std::numeric_limits<double>::infinity();
    metric.histogram.bucket.push_back({snapshot.cumulative[i], bound});
  }
  families_.back().metric.push_back(std::move(metric));
  return *this;
}

void MetricFamilies::AppendTo(std::vector<prometheus::MetricFamily>* out) {
  for (prometheus::MetricFamily& family : families_) out->push_back(std::move(family));
  families_.clear();
}

std::string SerializeText(const std::vector<prometheus::MetricFamily>& families) {
  return prometheus::TextSerializer().Serialize(families);
}

}  // namespace gyrocomp
