#ifndef GYROCOMP_SIM_MONITOR_FAULTS_H_
#define GYROCOMP_SIM_MONITOR_FAULTS_H_

#include "core/data/record.h"
#include "sim/gyro_params.h"
#include "sim/rng.h"

namespace gyrocomp::sim {

struct GroundTruth;

// The hard profile's faults of the intensity channel and of the acquisition
// (docs/SIMULATOR.md "The hard profile"):
//   glitch bursts  each sample starts one with probability 1/1500: 1 to 3
//                  adjacent samples offset by one sign × U(0.3 %, 2 %) of I0
//                  (a connector or ground-loop transient, longer than the
//                  easy profile's single-sample spikes);
//   stuck samples  each sample starts a run with probability 1/3000: for
//                  2 to 20 samples the monitor repeats the last value it
//                  converted (a missed ADC conversion or a stalled bus);
// Draws for every sample whatever happens, so the stream does not depend
// on earlier faults. Indices go to truth (intensity_glitch_indices merged
// in order, intensity_stuck_indices).
void AddMonitorFaults(const GyroParams& params, Rng& rng, Record& record, GroundTruth& truth);

// Gaps in the acquisition: each sample starts one with probability
// sample_period_s / 1800 s (two an hour on average), 2 to 30 samples lost, never within 60 samples
// of either end. The lost samples are removed from the record and from every per-sample truth
// vector; event and glitch indices are remapped to the compacted record (an
// event inside a gap moves to the first sample after it; a glitch inside
// one is dropped).
void AddGaps(double sample_period_s, Rng& rng, Record& record, GroundTruth& truth);

}  // namespace gyrocomp::sim

#endif  // GYROCOMP_SIM_MONITOR_FAULTS_H_
