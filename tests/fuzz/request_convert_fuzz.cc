// libFuzzer target: the proto-to-domain conversion of Train and Compensate
// messages (server/rpc/proto_convert.h) and the stream checks behind it.
// The input is a sequence of messages, each a 1-byte kind (even: a
// TrainRequest, odd: a CompensateRequest), a 2-byte length and that many
// bytes of the serialized message; they pass through FromProto and the
// batches through a RecordAssembler and a StreamCursor, as the reactors
// do.

#include <cstddef>
#include <cstdint>

#include "google/protobuf/stubs/logging.h"
#include "gyrocomp/v1/compensation.pb.h"
#include "server/engine/record_assembler.h"
#include "server/engine/stream_cursor.h"
#include "server/rpc/proto_convert.h"

namespace {

gyrocomp::StreamLimits SmallLimits() {
  gyrocomp::StreamLimits limits;
  limits.max_batch_samples = 4096;
  limits.max_records = 16;
  limits.max_samples = 65536;
  return limits;
}

}  // namespace

// Protobuf logs every string field with invalid UTF-8 it parses; a null
// handler drops those lines, which would otherwise fill the log and slow
// the target several times.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  google::protobuf::SetLogHandler(nullptr);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const gyrocomp::StreamLimits limits = SmallLimits();
  gyrocomp::RecordAssembler assembler(limits);
  gyrocomp::StreamCursor cursor(limits, false);
  std::size_t at = 0;
  while (at + 3 <= size) {
    const std::uint8_t kind = data[at];
    const std::size_t length = static_cast<std::size_t>(data[at + 1]) << 8 | data[at + 2];
    at += 3;
    if (length > size - at) break;
    const void* message = data + at;
    at += length;
    if (kind % 2 == 0) {
      gyrocomp::v1::TrainRequest request;
      if (!request.ParseFromArray(message, static_cast<int>(length))) continue;
      if (request.has_spec()) (void)gyrocomp::FromProto(request.spec(), "fuzz");
      if (request.has_batch()) (void)assembler.Add(gyrocomp::ViewBatch(request.batch()));
    } else {
      gyrocomp::v1::CompensateRequest request;
      if (!request.ParseFromArray(message, static_cast<int>(length))) continue;
      if (request.has_header()) {
        (void)gyrocomp::FromProto(request.header().selector(), request.header().has_selector());
      }
      if (request.has_batch()) {
        gyrocomp::StreamCursor::Step step;
        (void)cursor.Accept(gyrocomp::ViewBatch(request.batch()), &step);
      }
    }
  }
  (void)std::move(assembler).Finish(3);
  return 0;
}
