#include "core/data/csv.h"

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::IsOk;
using ::gyrocomp::testing::StatusIs;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::StartsWith;

absl::StatusOr<std::vector<Record>> Parse(const std::string& text, std::size_t min_rows = 1) {
  CsvReadOptions options;
  options.min_rows = min_rows;
  return ParseCsv(text, "bench.csv", options);
}

// Every parse error is INVALID_ARGUMENT and starts with the file, line and
// (when given) column.
void ExpectError(const std::string& text, int line, const std::string& column,
                 const std::string& detail, std::size_t min_rows = 1) {
  std::string where = "file 'bench.csv', line " + std::to_string(line);
  where += column.empty() ? ":" : ", column '" + column + "':";
  EXPECT_THAT(Parse(text, min_rows),
              StatusIs(absl::StatusCode::kInvalidArgument,
                       ::testing::AllOf(StartsWith(where), HasSubstr(detail))))
      << text;
}

bool SameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

TEST(CsvReadTest, ReadsRequiredColumnsInAnyOrderIgnoringOthers) {
  GYRO_ASSERT_OK_AND_ASSIGN(std::vector<Record> records, Parse("note,intensity_v,t_s,bias_hz\n"
                                                               "start,2.5,0,0.125\n"
                                                               "x y z,2.75,1,-0.5\n"
                                                               "?,3,2.5,1e-3\n"));
  ASSERT_EQ(records.size(), 1u);
  const Record& r = records[0];
  EXPECT_EQ(r.name, "bench.csv");
  EXPECT_THAT(r.t_s, ElementsAre(0.0, 1.0, 2.5));
  EXPECT_THAT(r.bias_hz, ElementsAre(0.125, -0.5, 1e-3));
  EXPECT_THAT(r.intensity_v, ElementsAre(2.5, 2.75, 3.0));
  EXPECT_TRUE(r.temperature_c.empty());
  EXPECT_TRUE(r.current_ma.empty());
}

TEST(CsvReadTest, ReadsOptionalColumns) {
  GYRO_ASSERT_OK_AND_ASSIGN(std::vector<Record> records,
                            Parse("t_s,bias_hz,intensity_v,temperature_c,current_ma\n"
                                  "0,1,2,20.5,1.25\n"
                                  "1,1,2,21.5,1.5\n"));
  ASSERT_EQ(records.size(), 1u);
  EXPECT_THAT(records[0].temperature_c, ElementsAre(20.5, 21.5));
  EXPECT_THAT(records[0].current_ma, ElementsAre(1.25, 1.5));
}

TEST(CsvReadTest, ToleratesCrlfSpacesBomPlusSignAndTrailingBlankLines) {
  GYRO_ASSERT_OK_AND_ASSIGN(std::vector<Record> records,
                            Parse("\xEF\xBB\xBF t_s , bias_hz,intensity_v\r\n"
                                  "0, +1.5 ,2\r\n"
                                  "1,\t-1.5,2e0\r\n"
                                  "\r\n"
                                  "  \n"
                                  "\n"));
  ASSERT_EQ(records.size(), 1u);
  EXPECT_THAT(records[0].t_s, ElementsAre(0.0, 1.0));
  EXPECT_THAT(records[0].bias_hz, ElementsAre(1.5, -1.5));
  EXPECT_THAT(records[0].intensity_v, ElementsAre(2.0, 2.0));
  // No final newline at all is fine too.
  EXPECT_THAT(Parse("t_s,bias_hz,intensity_v\n0,1,2"), IsOk());
}

TEST(CsvReadTest, ParsesNumbersExactly) {
  GYRO_ASSERT_OK_AND_ASSIGN(std::vector<Record> records,
                            Parse("t_s,bias_hz,intensity_v\n"
                                  "0,0.1,2.2250738585072014e-308\n"
                                  "1,0.30000000000000004,4.9406564584124654e-324\n"));
  EXPECT_EQ(records[0].bias_hz[0], 0.1);
  EXPECT_EQ(records[0].bias_hz[1], 0.1 + 0.2);
  EXPECT_EQ(records[0].intensity_v[0], std::numeric_limits<double>::min());
  EXPECT_EQ(records[0].intensity_v[1], std::numeric_limits<double>::denorm_min());
}

TEST(CsvReadTest, RecordColumnSplitsInOrderOfFirstAppearance) {
  GYRO_ASSERT_OK_AND_ASSIGN(std::vector<Record> records,
                            Parse("record,t_s,bias_hz,intensity_v\n"
                                  "run-b,0,1,10\n"
                                  "run-b,1,2,11\n"
                                  "run-a,0,3,12\n"  // time restarts in a new record
                                  "run-a,1,4,13\n"
                                  "run-a,2,5,14\n"
                                  "7,5,6,15\n"));
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[0].name, "bench.csv#run-b");
  EXPECT_EQ(records[1].name, "bench.csv#run-a");
  EXPECT_EQ(records[2].name, "bench.csv#7");
  EXPECT_THAT(records[0].bias_hz, ElementsAre(1.0, 2.0));
  EXPECT_THAT(records[1].t_s, ElementsAre(0.0, 1.0, 2.0));
  EXPECT_THAT(records[1].intensity_v, ElementsAre(12.0, 13.0, 14.0));
  EXPECT_THAT(records[2].bias_hz, ElementsAre(6.0));
}

TEST(CsvReadTest, ErrorEmptyFileOrNoHeader) {
  ExpectError("", 1, "", "empty file, no header row");
  ExpectError("\n0,1,2\n", 1, "", "empty header row");
  ExpectError("t_s,bias_hz,intensity_v\n", 1, "", "no data rows");
  ExpectError("t_s,bias_hz,intensity_v\n\n\n", 1, "", "no data rows");
}

TEST(CsvReadTest, ErrorMissingColumn) {
  ExpectError("t_s,intensity_v\n0,1\n", 1, "", "missing required column 'bias_hz'");
  ExpectError("t_s,bias_hz,Intensity_V\n0,1,2\n", 1, "", "missing required column 'intensity_v'");
  ExpectError("t_s,bias_hz,intensity_v,bias_hz\n0,1,2,3\n", 1, "",
              "column 'bias_hz' appears more than once");
}

TEST(CsvReadTest, ErrorNonNumericCell) {
  const std::string header = "t_s,bias_hz,intensity_v\n";
  ExpectError(header + "0,1,2\n1,abc,2\n", 3, "bias_hz", "cell 'abc' is not a number");
  ExpectError(header + "0,1,2\n1,1.5x,2\n", 3, "bias_hz", "cell '1.5x' is not a number");
  ExpectError(header + "0,1,2\n1,1,\"2\"\n", 3, "intensity_v", "not a number");
  ExpectError(header + "0,1,2\n1,+-1,2\n", 3, "bias_hz", "not a number");
  ExpectError(header + "0,1,2\n1,1, \n", 3, "intensity_v", "empty cell");
  ExpectError(header + "0,1,2\n1,1e999,2\n", 3, "bias_hz", "'1e999' is outside the double range");
}

TEST(CsvReadTest, ErrorNanOrInf) {
  const std::string header = "intensity_v,t_s,bias_hz,temperature_c\n";
  ExpectError(header + "2,0,1,20\n2,1,nan,20\n", 3, "bias_hz", "value is NaN");
  ExpectError(header + "2,0,1,20\n2,1,1,20\ninf,2,1,20\n", 4, "intensity_v", "value is +Inf");
  ExpectError(header + "2,0,1,-inf\n", 2, "temperature_c", "value is -Inf");
}

TEST(CsvReadTest, ErrorNonIncreasingTime) {
  const std::string header = "t_s,bias_hz,intensity_v\n";
  ExpectError(header + "0,1,2\n1,1,2\n1,1,2\n", 4, "t_s",
              "1 is not greater than the previous row's 1");
  ExpectError(header + "0,1,2\n1,1,2\n0.5,1,2\n", 4, "t_s",
              "0.5 is not greater than the previous row's 1");
  // Inside a split record too.
  ExpectError("record,t_s,bias_hz,intensity_v\nA,0,1,2\nB,5,1,2\nB,4,1,2\n", 4, "t_s",
              "4 is not greater");
}

TEST(CsvReadTest, ErrorTooFewRows) {
  const std::string header = "t_s,bias_hz,intensity_v\n";
  ExpectError(header + "0,1,2\n1,1,2\n", 3, "",
              "record 'bench.csv' has 2 rows, at least 3 required", 3);
  ExpectError(
      "record,t_s,bias_hz,intensity_v\nA,0,1,2\nA,1,1,2\nA,2,1,2\n"
      "B,0,1,2\nB,1,1,2\nC,0,1,2\nC,1,1,2\nC,2,1,2\n",
      6, "", "record 'bench.csv#B' has 2 rows, at least 3 required", 3);
  // The default options ask for three rows.
  EXPECT_THAT(ParseCsv(header + "0,1,2\n1,1,2\n", "bench.csv"),
              StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(ParseCsv(header + "0,1,2\n1,1,2\n2,1,2\n", "bench.csv"), IsOk());
}

TEST(CsvReadTest, ErrorRaggedRow) {
  const std::string header = "t_s,bias_hz,intensity_v\n";
  ExpectError(header + "0,1,2\n1,1\n", 3, "",
              "2 cells but the header has 3 columns; column 'intensity_v' is missing");
  ExpectError(header + "0,1,2\n1,1,2,\n", 3, "",
              "4 cells but the header has 3 columns; extra cell after column "
              "'intensity_v'");
}

TEST(CsvReadTest, ErrorBlankLineInsideData) {
  ExpectError("t_s,bias_hz,intensity_v\n0,1,2\n\n1,1,2\n", 3, "",
              "blank line inside the data (more rows follow on line 4)");
}

TEST(CsvReadTest, ErrorRecordIds) {
  ExpectError("t_s,record,bias_hz,intensity_v\n0,A,1,2\n1,B,1,2\n2,A,1,2\n", 4, "record",
              "record 'A' reappears after record 'B'");
  ExpectError("t_s,record,bias_hz,intensity_v\n0,A,1,2\n1,,1,2\n", 3, "record", "empty record id");
}

Record MakeRandomRecord(bool optional_channels) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> noise(0.0, 1.0);
  Record r;
  r.name = "round trip";
  double t = 1234.5;
  for (int i = 0; i < 500; ++i) {
    t += 0.1 + std::abs(noise(rng)) * 1e-3;
    r.t_s.push_back(t);
    r.bias_hz.push_back(noise(rng) * 1e-4 + 0.37);
    r.intensity_v.push_back(noise(rng) * 1e8);
    if (optional_channels) {
      r.temperature_c.push_back(noise(rng) / 3.0);
      r.current_ma.push_back(i == 0 ? std::numeric_limits<double>::denorm_min()
                                    : -noise(rng) * 1e-300);
    }
  }
  return r;
}

TEST(CsvWriteTest, RoundTripIsBitExact) {
  for (bool optional_channels : {false, true}) {
    const Record original = MakeRandomRecord(optional_channels);
    std::ostringstream out;
    WriteCsv(out, original);
    std::istringstream in(out.str());
    GYRO_ASSERT_OK_AND_ASSIGN(std::vector<Record> back, ReadCsv(in, "rt.csv"));
    ASSERT_EQ(back.size(), 1u);
    EXPECT_TRUE(SameBits(back[0].t_s, original.t_s));
    EXPECT_TRUE(SameBits(back[0].bias_hz, original.bias_hz));
    EXPECT_TRUE(SameBits(back[0].intensity_v, original.intensity_v));
    EXPECT_TRUE(SameBits(back[0].temperature_c, original.temperature_c));
    EXPECT_TRUE(SameBits(back[0].current_ma, original.current_ma));
  }
}

TEST(CsvWriteTest, WritesHeaderOptionalChannelsAndExtras) {
  Record r;
  r.t_s = {0.0, 0.5};
  r.bias_hz = {0.1, -2.0};
  r.intensity_v = {3.0, 1e-20};
  r.current_ma = {1.0, 2.0};
  const std::vector<double> compensated = {0.25, 1.0 / 3.0};
  std::ostringstream out;
  WriteCsv(out, r, {{"compensated_bias_hz", &compensated}});
  EXPECT_EQ(out.str(),
            "t_s,bias_hz,intensity_v,current_ma,compensated_bias_hz\n"
            "0,0.1,3,1,0.25\n"
            "0.5,-2,1e-20,2,0.3333333333333333\n");
}

// A stream buffer that hands out `good` and then fails like a broken device.
class FailingBuffer : public std::streambuf {
 public:
  explicit FailingBuffer(std::string good) : good_(std::move(good)) {
    setg(good_.data(), good_.data(), good_.data() + good_.size());
  }

 protected:
  int_type underflow() override { throw std::ios_base::failure("device error"); }

 private:
  std::string good_;
};

TEST(CsvReadTest, StreamFailures) {
  FailingBuffer buffer("t_s,bias_hz,intensity_v\n0,1,2\n");
  std::istream broken(&buffer);
  EXPECT_THAT(ReadCsv(broken, "dev.csv"),
              StatusIs(absl::StatusCode::kDataLoss, HasSubstr("dev.csv")));
  std::ifstream unopened("/nonexistent/dir/x.csv");
  EXPECT_THAT(ReadCsv(unopened, "x.csv"), StatusIs(absl::StatusCode::kFailedPrecondition));
}

class CsvFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("gyrocomp_csv_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  std::filesystem::path dir_;
};

TEST_F(CsvFileTest, WriteThenReadFile) {
  const Record original = MakeRandomRecord(true);
  const std::vector<double> extra(original.size(), 0.5);
  const std::string path = Path("out.csv");
  ASSERT_THAT(WriteCsvFile(path, original, {{"extra", &extra}}), IsOk());
  GYRO_ASSERT_OK_AND_ASSIGN(std::vector<Record> back, ReadCsvFile(path));
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].name, path);
  EXPECT_TRUE(SameBits(back[0].bias_hz, original.bias_hz));
  EXPECT_TRUE(SameBits(back[0].current_ma, original.current_ma));
}

TEST_F(CsvFileTest, ReadMissingFileIsNotFound) {
  EXPECT_THAT(ReadCsvFile(Path("absent.csv")),
              StatusIs(absl::StatusCode::kNotFound, HasSubstr("absent.csv")));
}

TEST_F(CsvFileTest, ReadDirectoryFails) {
  EXPECT_THAT(ReadCsvFile(dir_.string()),
              StatusIs(absl::StatusCode::kFailedPrecondition, HasSubstr("cannot read file")));
}

TEST_F(CsvFileTest, ParseErrorsNameThePath) {
  const std::string path = Path("bad.csv");
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::fputs("t_s,bias_hz,intensity_v\n0,1,2\n1,x,2\n2,1,2\n", f);
  std::fclose(f);
  EXPECT_THAT(ReadCsvFile(path),
              StatusIs(absl::StatusCode::kInvalidArgument,
                       StartsWith("file '" + path + "', line 3, column 'bias_hz'")));
}

TEST_F(CsvFileTest, WriteRejectsUnreadableContent) {
  Record r = MakeRandomRecord(false);
  const std::string path = Path("never.csv");
  const std::vector<double> short_extra(3, 1.0);
  EXPECT_THAT(
      WriteCsvFile(path, r, {{"extra", &short_extra}}),
      StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("extra column 'extra' has 3 values")));
  EXPECT_THAT(WriteCsvFile(path, r, {{"extra", nullptr}}),
              StatusIs(absl::StatusCode::kInvalidArgument));
  std::vector<double> nan_extra(r.size(), 1.0);
  nan_extra[7] = std::nan("");
  EXPECT_THAT(WriteCsvFile(path, r, {{"extra", &nan_extra}}),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("sample 7")));
  r.bias_hz[3] = std::numeric_limits<double>::infinity();
  EXPECT_THAT(WriteCsvFile(path, r),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("sample 3: bias_hz")));
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST_F(CsvFileTest, WriteToMissingDirectoryIsNotFound) {
  EXPECT_THAT(WriteCsvFile(Path("no/such/dir.csv"), MakeRandomRecord(false)),
              StatusIs(absl::StatusCode::kNotFound));
}

}  // namespace
}  // namespace gyrocomp
