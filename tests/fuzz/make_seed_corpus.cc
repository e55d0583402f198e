// Writes the seed corpora of the fuzz targets into tests/fuzz/corpus/<target>/
// from real encodings (a CSV the writer made, encoded models, an export file,
// framed Train and Compensate messages). Run once after a format change:
//   build-asan/tests/fuzz/make_seed_corpus tests/fuzz/corpus

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/data/csv.h"
#include "core/model/export_file.h"
#include "core/model/model_codec.h"
#include "gyrocomp/v1/compensation.pb.h"
#include "sim/fixtures/models.h"

namespace {

void Write(const std::filesystem::path& path, const std::string& bytes) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << bytes;
}

// One frame of request_convert_fuzz: kind byte, 2-byte length, message.
std::string Frame(int kind, const google::protobuf::MessageLite& message) {
  const std::string bytes = message.SerializeAsString();
  std::string out;
  out += static_cast<char>(kind);
  out += static_cast<char>((bytes.size() >> 8) & 0xFF);
  out += static_cast<char>(bytes.size() & 0xFF);
  return out + bytes;
}

gyrocomp::v1::SampleBatch Batch(const gyrocomp::Record& r, int record_index) {
  gyrocomp::v1::SampleBatch b;
  b.set_record_index(static_cast<std::uint32_t>(record_index));
  b.set_record_name(r.name);
  for (std::size_t i = 0; i < r.size(); ++i) {
    b.add_t_s(r.t_s[i]);
    b.add_bias_hz(r.bias_hz[i]);
    b.add_intensity_v(r.intensity_v[i]);
  }
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_seed_corpus CORPUS_DIR\n");
    return 2;
  }
  const std::filesystem::path root = argv[1];
  using gyrocomp::testing::RandomModel;
  using gyrocomp::testing::SmoothRecord;

  const gyrocomp::Record record = SmoothRecord(12);
  std::ostringstream csv;
  gyrocomp::WriteCsv(csv, record);
  Write(root / "csv_reader" / "plain.csv", csv.str());
  Write(root / "csv_reader" / "records.csv",
        "record,t_s,bias_hz,intensity_v,temperature_c,current_ma,note\n"
        "a,0,1.5,2.0,25.1,10,x\na,1,1.6,2.01,25.1,10,y\na,2,1.7,2.02,25.2,10,\n"
        "b,0,0.5,1.9,24.0,9.5,z\nb,1,0.4,1.91,24.0,9.5,\nb,2,0.3,1.92,24.1,9.5,\n");
  Write(root / "csv_reader" / "quoted.csv",
        "\"t_s\",\"bias_hz\",\"intensity_v\"\r\n0,1e-3,2\r\n0.5,-1E+2,2.5\r\n1,nan,3\r\n");

  const gyrocomp::Model small = RandomModel({5}, 1, 1);
  const gyrocomp::Model ensemble = RandomModel({3, 2}, 2, 2);
  Write(root / "model_codec" / "small.bin", gyrocomp::EncodeModel(small));
  Write(root / "model_codec" / "ensemble.bin", gyrocomp::EncodeModel(ensemble));
  // Format 2: a model with hop tracking (modes, their offsets and slopes).
  const gyrocomp::Model hops = gyrocomp::testing::HopModel({3}, 2, 3);
  Write(root / "model_codec" / "hops.bin", gyrocomp::EncodeModel(hops));

  gyrocomp::ExportedModel exported;
  exported.serial = small.serial;
  exported.version = 3;
  exported.recipe = "test";
  exported.report_json = "{\"epochs\":10}";
  exported.data_fingerprint = std::string(64, 'a');
  exported.station = "bench-1";
  exported.notes = "seed";
  exported.parent_version = 2;
  exported.model_bytes = gyrocomp::EncodeModel(small);
  Write(root / "export_file" / "small.gyroexp", gyrocomp::EncodeExportFile(exported));
  exported.model_bytes = gyrocomp::EncodeModel(ensemble);
  exported.parent_version.reset();
  Write(root / "export_file" / "ensemble.gyroexp", gyrocomp::EncodeExportFile(exported));
  exported.model_bytes = gyrocomp::EncodeModel(hops);
  Write(root / "export_file" / "hops.gyroexp", gyrocomp::EncodeExportFile(exported));

  gyrocomp::v1::TrainRequest spec;
  spec.mutable_spec()->set_serial("GYRO-1");
  spec.mutable_spec()->set_recipe("linear");
  (*spec.mutable_spec()->mutable_recipe_options())["seed"] = "3";
  gyrocomp::v1::TrainRequest batch;
  *batch.mutable_batch() = Batch(record, 0);
  gyrocomp::v1::TrainRequest second;
  *second.mutable_batch() = Batch(SmoothRecord(6, 1.0), 1);
  Write(root / "request_convert" / "train.bin",
        Frame(0, spec) + Frame(0, batch) + Frame(0, second));
  gyrocomp::v1::CompensateRequest header;
  header.mutable_header()->set_serial("GYRO-1");
  header.mutable_header()->mutable_selector()->set_alias("production");
  gyrocomp::v1::CompensateRequest samples;
  *samples.mutable_batch() = Batch(record, 0);
  Write(root / "request_convert" / "compensate.bin", Frame(1, header) + Frame(1, samples));
  return 0;
}
