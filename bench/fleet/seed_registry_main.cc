// gyrocomp-seed-registry: fills a SQLite registry with benchmark gyros.
//
//   build/bench/fleet/gyrocomp-seed-registry --registry /tmp/fleet.db
//       --gyros 10000 --versions 10 --shape paper
//
// Gyro k (0-based) is serial BENCH-<k, 5 digits>; every version holds a
// random-weight model of the chosen shape (the weights do not change the
// cost of anything measured), and alias "production" points at the newest
// version. Shapes: "paper" = one 3x5x1 network (the paper and lm recipes),
// "oe" = 30 anchored 3x20x1 members (the oe recipe's shape when the fleet
// numbers in docs/PERFORMANCE.md were measured; it has 12 members now). Writes through
// the ModelRegistry interface, one transaction per version, as the server
// would. Refuses a registry that already has gyros.

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "CLI/CLI.hpp"
#include "absl/strings/str_format.h"
#include "core/model/model.h"
#include "core/model/model_codec.h"
#include "registry/sqlite_registry.h"

namespace gyrocomp {
namespace {

Model BenchModel(const std::string& serial, const std::string& shape, std::uint64_t seed) {
  Model m;
  m.serial = serial;
  m.recipe = shape == "oe" ? "oe" : "paper";
  m.normaliser = {-0.3, 0.7, 1.9, 2.1};
  const bool oe = shape == "oe";
  m.anchored = oe;
  const int members = oe ? 30 : 1;
  const int hidden = oe ? 20 : 5;
  for (int k = 0; k < members; ++k) {
    m.ensemble.push_back(*Network::CreateRandom({3, hidden, 1}, seed * 100 + k));
  }
  return m;
}

int Run(const std::string& path, int gyros, int versions, const std::string& shape) {
  absl::StatusOr<std::unique_ptr<ModelRegistry>> registry = OpenSqliteRegistry(path);
  if (!registry.ok()) {
    std::fprintf(stderr, "%s\n", registry.status().ToString().c_str());
    return 1;
  }
  absl::StatusOr<Page<GyroInfo>> existing = (*registry)->ListGyros({1, ""});
  if (!existing.ok() || !existing->items.empty()) {
    std::fprintf(stderr, "%s: not an empty registry\n", path.c_str());
    return 1;
  }
  const auto start = std::chrono::steady_clock::now();
  std::int64_t bytes = 0;
  for (int g = 0; g < gyros; ++g) {
    const std::string serial = absl::StrFormat("BENCH-%05d", g);
    for (int v = 1; v <= versions; ++v) {
      NewModelVersion nv;
      nv.serial = serial;
      nv.model_bytes = EncodeModel(BenchModel(serial, shape, g * 1000 + v));
      nv.recipe = shape;
      nv.report_json = "{}";
      nv.data_fingerprint = std::string(64, '0');
      nv.station = "seed";
      if (v == versions) nv.set_alias = "production";
      nv.actor = "seed";
      bytes += static_cast<std::int64_t>(nv.model_bytes.size());
      absl::StatusOr<ModelVersionInfo> put = (*registry)->PutVersion(nv);
      if (!put.ok()) {
        std::fprintf(stderr, "%s v%d: %s\n", serial.c_str(), v, put.status().ToString().c_str());
        return 1;
      }
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "seeded %d gyros x %d versions (%s, %lld model bytes) in %.1f s (%.0f "
      "puts/s)\n",
      gyros, versions, shape.c_str(), static_cast<long long>(bytes), s, gyros * versions / s);
  return 0;
}

}  // namespace
}  // namespace gyrocomp

int main(int argc, char** argv) {
  std::string path;
  int gyros = 1;
  int versions = 1;
  std::string shape = "paper";
  CLI::App app{"gyrocomp-seed-registry: benchmark gyros in a SQLite registry"};
  app.add_option("--registry", path, "SQLite registry file")->required();
  app.add_option("--gyros", gyros, "number of gyros")->check(CLI::PositiveNumber);
  app.add_option("--versions", versions, "versions per gyro")->check(CLI::PositiveNumber);
  app.add_option("--shape", shape, "paper (3x5x1) or oe (30 anchored 3x20x1 members)")
      ->check(CLI::IsMember({"paper", "oe"}));
  CLI11_PARSE(app, argc, argv);
  return gyrocomp::Run(path, gyros, versions, shape);
}
