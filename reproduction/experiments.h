#ifndef GYROCOMP_REPRODUCTION_EXPERIMENTS_H_
#define GYROCOMP_REPRODUCTION_EXPERIMENTS_H_

#include <string>
#include <vector>

#include "sim/profile.h"
#include "sim/scenario.h"
#include "sim/simulator.h"

namespace gyrocomp {

// One row group of the reproduction: which scenario its test records are
// and which training set its model was fitted on.
//   easy: startup, modehop, current, all from training set 0;
//   hard: the same, plus "startup-disjoint": a model fitted on training set
//         1, whose start-ups began between 5 and 35 deg C, scored on
//         start-ups from -20 to 5 deg C (even test seeds) and 35 to 50 deg C
//         (odd ones): the temperatures of training and test do not overlap.
struct Experiment {
  std::string name;
  sim::Scenario scenario;
  int training_set = 0;
};
std::vector<Experiment> Experiments(sim::SimProfile profile);

// How many training sets the profile's experiments use (1 easy, 2 hard).
int TrainingSets(sim::SimProfile profile);

// Simulator options of the training records of `scenario` in training set
// `training_set`, and of test record number k (0-based) of `experiment`.
sim::SimOptions TrainingOptions(sim::SimProfile profile, sim::Scenario scenario, int training_set);
sim::SimOptions TestOptions(sim::SimProfile profile, const Experiment& experiment, int k);

// The serials of the hard bench: DILAG-2001 .. DILAG-(2000 + count).
std::vector<std::string> HardSerials(int count = 30);

}  // namespace gyrocomp

#endif  // GYROCOMP_REPRODUCTION_EXPERIMENTS_H_
