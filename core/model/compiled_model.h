#ifndef GYROCOMP_CORE_MODEL_COMPILED_MODEL_H_
#define GYROCOMP_CORE_MODEL_COMPILED_MODEL_H_

#include <memory>

#include "core/model/model.h"
#include "core/nn/compiled_ensemble.h"

namespace gyrocomp {

// The compiled form (core/nn/compiled_ensemble.h) a StreamingCompensator
// runs for `model`, or null when none applies (the model is not anchored,
// or a member is not {3, H, 1}): then the members run through
// BlockEvaluator / Network::Forward as before.
//
// Built from the model's parameters when first asked for (about 0.2 ms of
// CPU for the default recipe's 12 members), and shared: while any caller
// holds the result, a model with the same members (bit for bit) gets the
// same object, so the streams of one model share one table; the last 8 built
// are also kept alive without a caller (at most 8 x 150 KB), so a model whose
// streams open one after the other is compiled once. The key is the
// parameters themselves, not the Model's address, so a model changed after a
// call (or another one at a freed address) never gets a stale table. Costs
// one comparison of the parameters per call.
//
// Thread safety: may be called concurrently (a mutex guards the cache; it
// is not on the per-sample path).
std::shared_ptr<const CompiledEnsemble> CompiledEnsembleOf(const Model& model);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_MODEL_COMPILED_MODEL_H_
