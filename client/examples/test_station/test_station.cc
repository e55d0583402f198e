// A test station's side of gyrocomp: upload bench records, train a new
// model version for one gyro, score it on a held-out record, promote it to
// production when it beats the current production model, and export it
// for the navigation computer.
//
//   test_station SERVER SERIAL OUT.gyroexp TEST.csv TRAIN.csv [TRAIN.csv...]
//
// Environment: GYROCOMP_TOKEN (bearer token, optional).
// Exit status 0 on success, 1 on any error (the message says which call).

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "client/client.h"
#include "core/data/csv.h"

namespace {

int Fail(const std::string& what, const absl::Status& status) {
  std::cerr << "test_station: " << what << ": " << status << '\n';
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 6) {
    std::cerr << "usage: test_station SERVER SERIAL OUT.gyroexp TEST.csv "
                 "TRAIN.csv...\n";
    return 2;
  }
  const std::string serial = argv[2];
  const std::string export_path = argv[3];

  gyrocomp::ClientOptions options;
  options.addresses = {argv[1]};
  if (const char* token = std::getenv("GYROCOMP_TOKEN")) options.token = token;
  auto client = gyrocomp::Client::Create(options);
  if (!client.ok()) return Fail("connect", client.status());

  std::vector<gyrocomp::Record> train;
  for (int i = 5; i < argc; ++i) {
    auto records = gyrocomp::ReadCsvFile(argv[i]);
    if (!records.ok()) return Fail("read", records.status());
    train.insert(train.end(), records->begin(), records->end());
  }
  auto test = gyrocomp::ReadCsvFile(argv[4]);
  if (!test.ok()) return Fail("read", test.status());

  // 1. Train. The server reports progress at least once a second.
  gyrocomp::TrainSpec spec;
  spec.serial = serial;
  spec.recipe = "linear";
  spec.station_id = "example-station";
  spec.set_alias = "candidate";
  gyrocomp::TrainCallbacks callbacks;
  callbacks.on_upload = [](const gyrocomp::UploadProgress& p) {
    if (p.done) std::cout << "uploaded " << p.total_samples << " samples\n";
    return true;
  };
  callbacks.on_progress = [](const gyrocomp::TrainProgress& p) {
    std::cout << "server: " << p.phase << " epoch " << p.epoch << '\n';
    return true;
  };
  auto trained = (*client)->Train(spec, train, callbacks);
  if (!trained.ok()) return Fail("train", trained.status());
  std::cout << "trained " << serial << " version " << trained->version << " ("
            << trained->architecture << ")\n";

  // 2. Evaluate the candidate, and production if there is one.
  auto candidate =
      (*client)->Evaluate(serial, gyrocomp::ModelSelector::Version(trained->version), *test);
  if (!candidate.ok()) return Fail("evaluate", candidate.status());
  std::cout << "candidate std ratio " << candidate->overall.ratio << '\n';
  auto production = (*client)->GetModel(serial, gyrocomp::ModelSelector::Production());
  std::optional<std::int64_t> current;  // where production points now
  bool promote = true;
  if (production.ok()) {
    current = production->info.version;
    auto scored = (*client)->Evaluate(serial, gyrocomp::ModelSelector::Version(*current), *test);
    if (!scored.ok()) return Fail("evaluate production", scored.status());
    promote = candidate->overall.ratio < scored->overall.ratio;
  } else if (production.status().code() == absl::StatusCode::kNotFound) {
    current = 0;  // compare-and-set: production must not exist yet
  } else {
    return Fail("get production", production.status());
  }

  // 3. Promote with compare-and-set, so two stations cannot race.
  if (promote) {
    auto moved = (*client)->SetAlias(serial, "production", trained->version, current);
    if (!moved.ok()) return Fail("promote", moved.status());
    std::cout << "production -> version " << moved->to_version << '\n';
  }

  // 4. Export production for the navigation computer.
  auto exported = (*client)->ExportModel(serial, gyrocomp::ModelSelector::Production());
  if (!exported.ok()) return Fail("export", exported.status());
  std::ofstream out(export_path, std::ios::binary);
  out.write(exported->file_bytes.data(), static_cast<std::streamsize>(exported->file_bytes.size()));
  if (!out.flush()) return Fail("export", absl::UnavailableError("cannot write " + export_path));
  std::cout << "exported version " << exported->info.version << " to " << export_path << '\n';
  return 0;
}
