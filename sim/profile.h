#ifndef GYROCOMP_SIM_PROFILE_H_
#define GYROCOMP_SIM_PROFILE_H_

#include <string_view>

#include "absl/status/statusor.h"

namespace gyrocomp::sim {

// How much of a real bench the simulator reproduces (docs/SIMULATOR.md).
//   kEasy  the original simulator, bit for bit: every existing seed gives
//          the records it always gave.
//   kHard  adds what a real bench has and the easy one leaves out: a
//          drifting and temperature-sensitive intensity monitor with
//          glitch bursts, stuck readings and gaps, flicker bias wander,
//          hop-to-hop variation of the hop size, hops between samples,
//          mode-specific curvature, records starting in a neighbour mode and
//          start-ups from -20 to +50 deg C.
enum class SimProfile { kEasy, kHard };

// "easy" or "hard" (exact, lower case); INVALID_ARGUMENT naming both
// otherwise.
absl::StatusOr<SimProfile> ParseSimProfile(std::string_view name);

// The spelling ParseSimProfile accepts.
std::string_view SimProfileName(SimProfile profile);

}  // namespace gyrocomp::sim

#endif  // GYROCOMP_SIM_PROFILE_H_
