#ifndef GYROCOMP_BENCH_PEERS_PEER_FILES_H_
#define GYROCOMP_BENCH_PEERS_PEER_FILES_H_

// The files every peer trainer reads (bench/peers/README.md):
//   train.csv  header "x0,x1,x2,y", one sample per line;
//   init.csv   header "seed,p0,...,p25", the initial 3x5x1 parameters per
//              seed in gyrocomp's flat layout (core/nn/network.h): W1 (5x3,
//              column-major: p[c*5+r] = W1[r][c]), b1 (5), W2 (1x5), b2.
// Numbers are written with 17 significant digits, so they read back exactly.

#include <cstdint>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "core/train/dataset.h"

namespace gyrocomp::bench {

struct InitialParams {
  std::uint64_t seed = 0;
  Eigen::VectorXd params;
};

absl::Status WriteTrainCsv(const std::string& path, const Dataset& data);
absl::Status WriteInitCsv(const std::string& path, const std::vector<InitialParams>& inits);

// NOT_FOUND when the file cannot be opened; INVALID_ARGUMENT naming the line
// for a malformed one.
absl::StatusOr<Dataset> ReadTrainCsv(const std::string& path);
absl::StatusOr<std::vector<InitialParams>> ReadInitCsv(const std::string& path);

}  // namespace gyrocomp::bench

#endif  // GYROCOMP_BENCH_PEERS_PEER_FILES_H_
