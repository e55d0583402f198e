#include "bench/loadgen/sim_data.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "absl/status/status.h"
#include "proto/convert/sample_batch_proto.h"
#include "sim/simulator.h"

namespace gyrocomp::loadgen {

SimData SimData::Make(const std::string& serial, int count, double duration_s, std::uint64_t seed) {
  SimData data;
  sim::SimOptions options;
  options.duration_s = duration_s;
  for (int k = 0; k < count; ++k) {
    absl::StatusOr<sim::SimulatedRecord> r = sim::Simulate(
        serial, sim::Scenario::kStartup, seed + static_cast<std::uint64_t>(k), options);
    if (!r.ok()) {
      std::fprintf(stderr, "loadgen: cannot simulate %s: %s\n", serial.c_str(),
                   r.status().ToString().c_str());
      std::exit(2);
    }
    r->record.name = serial + "-load" + std::to_string(k);
    data.records_.push_back(std::move(r->record));
  }
  const Record& first = data.records_.front();
  if (first.size() >= 2) data.sample_period_s_ = first.t_s[1] - first.t_s[0];
  return data;
}

void SimData::FillBatch(std::int64_t first, int n, v1::SampleBatch* batch) const {
  const Record& r = records_.front();
  const auto size = static_cast<std::int64_t>(r.size());
  batch->Clear();
  batch->set_record_index(0);
  batch->mutable_t_s()->Reserve(n);
  batch->mutable_bias_hz()->Reserve(n);
  batch->mutable_intensity_v()->Reserve(n);
  for (std::int64_t i = first; i < first + n; ++i) {
    const auto k = static_cast<std::size_t>(i % size);
    batch->add_t_s(static_cast<double>(i) * sample_period_s_);
    batch->add_bias_hz(r.bias_hz[k]);
    batch->add_intensity_v(r.intensity_v[k]);
  }
}

std::vector<v1::SampleBatch> SimData::Batches(int batch_samples) const {
  return RecordsToBatches(records_, batch_samples);
}

std::string StatusCodeName(grpc::StatusCode code) {
  return absl::StatusCodeToString(static_cast<absl::StatusCode>(code));
}

}  // namespace gyrocomp::loadgen
