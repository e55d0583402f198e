// gyrocomp-peer-train: gyrocomp's own trainers on the peers' files
// (peer_files.h), printing the same trace as every peer:
//   trainer,seed,epoch,cpu_s,mse
// one line per epoch: the training MSE at the top of the epoch and the
// process CPU seconds spent training until then. Runs each initial network
// until --max-cpu-s, the trainer's own stop (min_grad, mu_max) or --epochs.
//
//   build/bench/peers/gyrocomp-peer-train --dir /tmp/peers --trainer lm

#include <time.h>

#include <cstdio>
#include <string>
#include <vector>

#include "CLI/CLI.hpp"
#include "bench/peers/peer_files.h"
#include "core/nn/network.h"
#include "core/train/traingdx.h"
#include "core/train/trainlm.h"

namespace gyrocomp::bench {
namespace {

double ProcessCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct TracePoint {
  int epoch;
  double cpu_s;
  double mse;
};

int Run(const std::string& dir, const std::string& trainer, double max_cpu_s, int epochs) {
  absl::StatusOr<Dataset> data = ReadTrainCsv(dir + "/train.csv");
  absl::StatusOr<std::vector<InitialParams>> inits = ReadInitCsv(dir + "/init.csv");
  if (!data.ok() || !inits.ok()) {
    std::fprintf(stderr, "%s %s\n", data.status().ToString().c_str(),
                 inits.status().ToString().c_str());
    return 1;
  }
  std::printf("trainer,seed,epoch,cpu_s,mse\n");
  for (const InitialParams& init : *inits) {
    Network net = Network::Create({3, 5, 1}).value();
    net.set_params(init.params);
    std::vector<TracePoint> trace;
    trace.reserve(static_cast<std::size_t>(epochs) + 1);
    double start = 0.0;
    TrainHooks hooks;
    hooks.on_epoch = [&](const EpochReport& r) {
      trace.push_back({r.epoch, ProcessCpuSeconds() - start, r.train_perf});
    };
    hooks.cancelled = [&] { return ProcessCpuSeconds() - start > max_cpu_s; };
    start = ProcessCpuSeconds();
    absl::Status status;
    if (trainer == "gdx") {
      GdxOptions options;
      options.epochs = epochs;
      options.min_grad = 0.0;
      status = TrainGdx(net, *data, nullptr, options, hooks).status();
    } else {
      LmOptions options;
      options.epochs = epochs;
      status = TrainLm(net, *data, nullptr, options, hooks).status();
    }
    if (!status.ok() && !absl::IsCancelled(status)) {
      std::fprintf(stderr, "seed %llu: %s\n", static_cast<unsigned long long>(init.seed),
                   status.ToString().c_str());
      return 1;
    }
    for (const TracePoint& p : trace) {
      std::printf("gyrocomp-%s,%llu,%d,%.6f,%.17g\n", trainer.c_str(),
                  static_cast<unsigned long long>(init.seed), p.epoch, p.cpu_s, p.mse);
    }
  }
  return 0;
}

}  // namespace
}  // namespace gyrocomp::bench

int main(int argc, char** argv) {
  std::string dir;
  std::string trainer = "lm";
  double max_cpu_s = 3.0;
  int epochs = 100000;
  CLI::App app{"gyrocomp-peer-train: gyrocomp's trainers on the peers' data"};
  app.add_option("--dir", dir, "directory with train.csv and init.csv")->required();
  app.add_option("--trainer", trainer, "gdx or lm")->check(CLI::IsMember({"gdx", "lm"}));
  app.add_option("--max-cpu-s", max_cpu_s, "CPU seconds per initial network");
  app.add_option("--epochs", epochs, "epoch limit per initial network");
  CLI11_PARSE(app, argc, argv);
  return gyrocomp::bench::Run(dir, trainer, max_cpu_s, epochs);
}
