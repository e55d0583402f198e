// Navigation software's side of gyrocomp: load the exported model of the
// gyro on board once, then compensate its samples one at a time as they
// arrive, with no network. The numbers are bit-identical to what
// gyrocomp-server's Compensate stream gives for the same model.
//
//   navigation MODEL.gyroexp SAMPLES.csv OUT.csv
//
// SAMPLES.csv stands in for the gyro's live output (t_s, bias_hz,
// intensity_v); OUT.csv gets t_s, compensated_bias_hz, predicted_drift_hz.
// Exit status 0 on success, 1 on any error.
//
// It needs only gyrocomp::local (no gRPC, no protobuf): build it with CMake
// (CMakeLists.txt here) or with pkg-config:
//   c++ -std=c++20 navigation.cc $(pkg-config --cflags --libs gyrocomp-local)

#include <gyrocomp/core/data/csv.h>
#include <gyrocomp/core/data/format_double.h>
#include <gyrocomp/local/local_compensator.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: navigation MODEL.gyroexp SAMPLES.csv OUT.csv\n";
    return 2;
  }
  // Load and verify the model file once at start-up (checksums, format).
  auto compensator = gyrocomp::LocalCompensator::LoadExportFile(argv[1]);
  if (!compensator.ok()) {
    std::cerr << "navigation: " << compensator.status() << '\n';
    return 1;
  }
  std::cout << "model " << compensator->info().serial << " version " << compensator->info().version
            << " (" << compensator->info().recipe << ")\n";

  auto records = gyrocomp::ReadCsvFile(argv[2]);
  if (!records.ok()) {
    std::cerr << "navigation: " << records.status() << '\n';
    return 1;
  }
  std::FILE* out = std::fopen(argv[3], "w");
  if (out == nullptr) {
    std::cerr << "navigation: cannot create " << argv[3] << '\n';
    return 1;
  }
  std::fputs("t_s,compensated_bias_hz,predicted_drift_hz\n", out);

  // The real-time loop: one Step() per sample, no allocation, no locks.
  gyrocomp::LocalCompensator::Stream stream = compensator->OpenStream();
  double sum = 0, sum2 = 0, raw_sum = 0, raw_sum2 = 0;
  long n = 0;
  for (const gyrocomp::Record& record : *records) {
    stream.StartRecord();  // a new power-on: drift starts from zero
    for (std::size_t i = 0; i < record.size(); ++i) {
      const auto o = stream.Step(record.t_s[i], record.bias_hz[i], record.intensity_v[i]);
      std::string line;
      gyrocomp::AppendDouble(record.t_s[i], &line);
      line += ',';
      gyrocomp::AppendDouble(o.compensated_bias_hz, &line);
      line += ',';
      gyrocomp::AppendDouble(o.predicted_drift_hz, &line);
      line += '\n';
      std::fputs(line.c_str(), out);
      sum += o.compensated_bias_hz;
      sum2 += o.compensated_bias_hz * o.compensated_bias_hz;
      raw_sum += record.bias_hz[i];
      raw_sum2 += record.bias_hz[i] * record.bias_hz[i];
      ++n;
    }
  }
  std::fclose(out);
  auto stddev = [n](double s, double s2) { return std::sqrt((s2 - s * s / n) / (n - 1)); };
  std::cout << "compensated " << n << " samples: bias std " << stddev(raw_sum, raw_sum2)
            << " Hz -> " << stddev(sum, sum2) << " Hz\n";
  return 0;
}
