// The Train stream's progress and cancellation.

#include <gtest/gtest.h>

#include "tests/server/test_server.h"

namespace gyrocomp::testing {
namespace {

TEST(TrainStreamTest, ProgressFlowsAndCancelStoresNothing) {
  TempDir dir;
  TestServer server(TestOptions(dir));
  ASSERT_TRUE(server.ok()) << server.start_status();
  auto compensation = v1::Compensation::NewStub(server.Channel());
  auto registry = v1::Registry::NewStub(server.Channel());

  grpc::ClientContext context;
  auto stream = compensation->Train(&context);
  v1::TrainRequest request;
  *request.mutable_spec() = SlowSpec("GYRO-CANCEL");
  ASSERT_TRUE(stream->Write(request));
  for (const v1::SampleBatch& b : RecordsToBatches(SimRecords("GYRO-CANCEL", 2, 1), 300)) {
    *request.mutable_batch() = b;
    ASSERT_TRUE(stream->Write(request));
  }
  ASSERT_TRUE(stream->WritesDone());

  // Progress arrives while the network trains: epochs go up.
  v1::TrainResponse response;
  int last_epoch = -1;
  int train_reports = 0;
  double last_elapsed_s = -1.0;
  while (train_reports < 3 && stream->Read(&response)) {
    ASSERT_TRUE(response.has_progress());
    EXPECT_GE(response.progress().elapsed_s(), last_elapsed_s);
    last_elapsed_s = response.progress().elapsed_s();
    if (response.progress().phase() == "train" && response.progress().epoch() > last_epoch) {
      last_epoch = response.progress().epoch();
      ++train_reports;
    }
  }
  EXPECT_EQ(train_reports, 3);
  EXPECT_GT(last_epoch, 0);

  context.TryCancel();
  while (stream->Read(&response)) {
  }
  EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::CANCELLED);

  // Nothing was written, and the server still trains other calls.
  grpc::ClientContext list_context;
  v1::ListModelsRequest list;
  list.set_serial("GYRO-CANCEL");
  v1::ListModelsResponse models;
  EXPECT_EQ(registry->ListModels(&list_context, list, &models).error_code(),
            grpc::StatusCode::NOT_FOUND);
  TrainCall next = Train(*compensation, LinearSpec("GYRO-NEXT"),
                         RecordsToBatches(SimRecords("GYRO-NEXT", 2, 2), 600));
  EXPECT_TRUE(next.status.ok()) << next.status.error_message();
  EXPECT_EQ(next.result.version(), 1);
}

TEST(TrainStreamTest, AliasSetOnSuccess) {
  TempDir dir;
  TestServer server(TestOptions(dir));
  ASSERT_TRUE(server.ok()) << server.start_status();
  auto compensation = v1::Compensation::NewStub(server.Channel());
  v1::TrainSpec spec = LinearSpec("GYRO-ALIAS");
  spec.set_set_alias("candidate");
  TrainCall call =
      Train(*compensation, spec, RecordsToBatches(SimRecords("GYRO-ALIAS", 2, 2), 600));
  ASSERT_TRUE(call.status.ok()) << call.status.error_message();
  EXPECT_EQ(call.result.alias_set(), "candidate");
  v1::StreamHeader header = Header("GYRO-ALIAS");
  header.mutable_selector()->set_alias("candidate");
  CompensateCall comp = Compensate(*compensation, CompensateRequests(header, {}));
  ASSERT_TRUE(comp.status.ok()) << comp.status.error_message();
  EXPECT_EQ(comp.opened.version(), 1);
}

}  // namespace
}  // namespace gyrocomp::testing

namespace gyrocomp::testing {
namespace {

TEST(TrainStreamTest, SweepReportsTheTableAndStoresThePickedArchitecture) {
  TempDir dir;
  TestServer server(TestOptions(dir));
  ASSERT_TRUE(server.ok()) << server.start_status();
  auto compensation = v1::Compensation::NewStub(server.Channel());
  v1::TrainSpec spec = LinearSpec("GYRO-SWEEP");
  spec.set_recipe("lm");
  spec.set_sweep(true);
  (*spec.mutable_recipe_options())["max_epochs"] = "15";
  (*spec.mutable_recipe_options())["restarts"] = "1";
  TrainCall call =
      Train(*compensation, spec, RecordsToBatches(SimRecords("GYRO-SWEEP", 2, 6), 600));
  ASSERT_TRUE(call.status.ok()) << call.status.error_message();
  ASSERT_EQ(call.result.sweep_size(), 9);  // the paper's Table 1 rows
  EXPECT_EQ(call.result.sweep(0).hidden_size(), 1);
  EXPECT_EQ(call.result.sweep(0).hidden(0), 2);
  EXPECT_EQ(call.result.sweep(4).hidden_size(), 2);  // {2, 3}
  const int picked = call.result.sweep_picked();
  ASSERT_GE(picked, 0);
  ASSERT_LT(picked, 9);
  for (const v1::SweepRow& row : call.result.sweep()) {
    EXPECT_GE(row.heldout_ratio(), call.result.sweep(picked).heldout_ratio());
  }
  // The stored network has the picked hidden layers: 3 x hidden... x 1.
  const v1::SweepRow& best = call.result.sweep(picked);
  ASSERT_EQ(call.result.layer_sizes_size(), best.hidden_size() + 2);
  for (int k = 0; k < best.hidden_size(); ++k) {
    EXPECT_EQ(call.result.layer_sizes(k + 1), best.hidden(k));
  }
}

// The default recipe (auto) over the wire: the result lists every
// candidate's held-out scores and names the one stored, and why; the
// registry's report says the same.
TEST(TrainStreamTest, TheDefaultRecipeReportsItsCandidatesAndTheWinner) {
  TempDir dir;
  TestServer server(TestOptions(dir));
  ASSERT_TRUE(server.ok()) << server.start_status();
  auto compensation = v1::Compensation::NewStub(server.Channel());
  v1::TrainSpec spec = LinearSpec("GYRO-AUTO");
  spec.clear_recipe();
  TrainCall call =
      Train(*compensation, spec, RecordsToBatches(SimRecords("GYRO-AUTO", 3, 8, 900), 600));
  ASSERT_TRUE(call.status.ok()) << call.status.error_message();
  EXPECT_EQ(call.result.recipe(), "auto");
  ASSERT_EQ(call.result.candidates_size(), 2);
  EXPECT_EQ(call.result.candidates(0).recipe(), "oe");
  EXPECT_EQ(call.result.candidates(1).recipe(), "oe:hop_tracking=0");
  int winner = -1;
  for (int k = 0; k < 2; ++k) {
    const v1::CandidateScore& c = call.result.candidates(k);
    EXPECT_GT(c.heldout_ratio(), 0.0);
    EXPECT_GT(c.selection_score(), 0.0);
    EXPECT_GE(c.worst_record_ratio(), 0.0);
    if (c.recipe() == call.result.selected()) winner = k;
  }
  ASSERT_GE(winner, 0) << call.result.selected();
  // The default (oe) stays unless the other beats it on the held-out
  // records, so a stored alternative always has the lower score.
  if (winner == 1) {
    EXPECT_LT(call.result.candidates(1).selection_score(),
              call.result.candidates(0).selection_score());
  }
  EXPECT_NE(call.result.selection_reason().find(call.result.selected()), std::string::npos);
  EXPECT_DOUBLE_EQ(call.result.heldout_ratio(), call.result.candidates(winner).heldout_ratio());

  auto registry = v1::Registry::NewStub(server.Channel());
  grpc::ClientContext context;
  v1::ListModelsRequest list;
  list.set_serial("GYRO-AUTO");
  v1::ListModelsResponse models;
  ASSERT_TRUE(registry->ListModels(&context, list, &models).ok());
  ASSERT_EQ(models.models_size(), 1);
  const std::string& report = models.models(0).report_json();
  EXPECT_NE(report.find("\"selected\":\"" + call.result.selected() + "\""), std::string::npos)
      << report;
  EXPECT_NE(report.find("\"candidates\""), std::string::npos);
}

}  // namespace
}  // namespace gyrocomp::testing
