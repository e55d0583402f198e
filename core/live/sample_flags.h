#ifndef GYROCOMP_CORE_LIVE_SAMPLE_FLAGS_H_
#define GYROCOMP_CORE_LIVE_SAMPLE_FLAGS_H_

#include <cstdint>

namespace gyrocomp {

// What the live path (core/live/live_compensator.h) did at one sample, as
// bits of a per-sample word. Every bit is decided when the sample is
// answered, so the flags, like the numbers, do not depend on how a record is
// split into batches.
namespace sample_flags {
// One of the record's first samples: no feature vector yet, or the
// intensity guard is still learning the monitor's noise (no deglitching).
inline constexpr std::uint32_t kWarmUp = 1u << 0;
// The sample's intensity was under test when it was answered (a suspected
// glitch or a stuck run): its output carries the drift of the last decided
// sample and is corrected by the samples after it.
inline constexpr std::uint32_t kIntensityHeld = 1u << 1;
// At this sample a held run of intensity samples was judged a glitch and
// replaced by the straight line from the last good sample to this one.
inline constexpr std::uint32_t kGlitchBridged = 1u << 2;
// At this sample a held run was judged a real change of the intensity and
// replayed as measured.
inline constexpr std::uint32_t kEventAccepted = 1u << 3;
// The intensity repeats the previous value exactly (a stuck or saturated
// monitor).
inline constexpr std::uint32_t kStuck = 1u << 4;
// At this sample a stuck run ended and was replaced by the straight line
// from its first value to this one.
inline constexpr std::uint32_t kStuckBridged = 1u << 5;
// Samples were missing before this one (a gap in t_s) and were bridged.
inline constexpr std::uint32_t kGapBridged = 1u << 6;
// A gap longer than the bridging limit preceded this sample: the record's
// feature and guard state restarted here (the drift carries on).
inline constexpr std::uint32_t kGapReset = 1u << 7;
// The sample's measured intensity lies outside the range the model was
// trained on, widened by LiveOptions::intensity_range_margin of its span on
// each side: the model extrapolates.
inline constexpr std::uint32_t kIntensityOutOfRange = 1u << 8;
// The gyro is in a laser mode no training record reached (a model with hop
// tracking only): the drift carries the start mode's level there.
inline constexpr std::uint32_t kModeUntracked = 1u << 9;
// Every bit above; a client can reject or mask words with others.
inline constexpr std::uint32_t kAll = (1u << 10) - 1;
}  // namespace sample_flags

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_LIVE_SAMPLE_FLAGS_H_
