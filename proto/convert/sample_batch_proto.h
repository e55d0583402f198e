#ifndef GYROCOMP_PROTO_CONVERT_SAMPLE_BATCH_PROTO_H_
#define GYROCOMP_PROTO_CONVERT_SAMPLE_BATCH_PROTO_H_

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/data/record.h"
#include "gyrocomp/v1/samples.pb.h"
#include "local/sample_batch.h"

namespace gyrocomp {

// Records and sample batches as gyrocomp.v1.SampleBatch messages: the one
// home of the sender's side (the client library, the load generators, the
// server tests). Every sample channel a record or batch has is sent (t_s,
// bias_hz, intensity_v, and temperature_c / current_ma when present), in
// proto field order.

// `batch` as a message.
void ToProto(const SampleBatch& batch, v1::SampleBatch* out);

// Samples [begin, end) of `record` as a batch of record `record_index`; the
// name goes with the record's first batch (begin == 0). An optional channel
// shorter than `end` is sent as far as it goes (the receiver reports it).
void RecordSliceToProto(const Record& record, std::uint32_t record_index, std::size_t begin,
                        std::size_t end, v1::SampleBatch* out);

// Every record, in order, as batches of at most `batch_samples` samples
// (record k is record_index k). batch_samples must be positive.
std::vector<v1::SampleBatch> RecordsToBatches(const std::vector<Record>& records,
                                              int batch_samples);

}  // namespace gyrocomp

#endif  // GYROCOMP_PROTO_CONVERT_SAMPLE_BATCH_PROTO_H_
