#ifndef GYROCOMP_SERVER_ENGINE_SAMPLE_BATCH_H_
#define GYROCOMP_SERVER_ENGINE_SAMPLE_BATCH_H_

#include "core/live/batch_view.h"

namespace gyrocomp {

// A borrowed view of one wire sample batch (gyrocomp.v1.SampleBatch): the
// live path's BatchView, so the engine checks and uses it without copying
// and without gRPC types.
using SampleBatchView = BatchView;

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_SAMPLE_BATCH_H_
