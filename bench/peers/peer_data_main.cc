// gyrocomp-peer-data: writes the peers' shared inputs (peer_files.h) into a
// directory: train.csv (bench/synthetic_dataset.h, 10,000 samples) and
// init.csv (Network::CreateRandom({3, 5, 1}, seed) for seeds 1..--seeds,
// the initial networks train_bench uses).
//
//   build/bench/peers/gyrocomp-peer-data --out /tmp/peers --seeds 5

#include <cstdio>
#include <string>
#include <vector>

#include "CLI/CLI.hpp"
#include "bench/peers/peer_files.h"
#include "bench/synthetic_dataset.h"
#include "core/nn/network.h"

int main(int argc, char** argv) {
  std::string out;
  int seeds = 5;
  CLI::App app{"gyrocomp-peer-data: data and initial weights for the peer trainers"};
  app.add_option("--out", out, "directory to write train.csv and init.csv to")->required();
  app.add_option("--seeds", seeds, "initial networks (seeds 1..N)")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  namespace gb = gyrocomp::bench;
  std::vector<gb::InitialParams> inits;
  for (int s = 1; s <= seeds; ++s) {
    const auto seed = static_cast<std::uint64_t>(s);
    inits.push_back({seed, gyrocomp::Network::CreateRandom({3, 5, 1}, seed)->params()});
  }
  for (const absl::Status& s : {gb::WriteTrainCsv(out + "/train.csv", gb::SyntheticDataset()),
                                gb::WriteInitCsv(out + "/init.csv", inits)}) {
    if (!s.ok()) {
      std::fprintf(stderr, "%s\n", s.ToString().c_str());
      return 1;
    }
  }
  std::printf("noise_variance=%.17g\n", gb::kSyntheticNoiseVariance);
  return 0;
}
