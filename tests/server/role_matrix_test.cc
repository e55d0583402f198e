// Every RPC of gyrocomp.v1 under every role, without a token and with a
// wrong one, asserted code by code against the real server over TCP
// loopback. Each request is one the admin column shows to be valid, so a
// refusal is the role's doing, not the request's.

#include <gmock/gmock.h>
#include <google/protobuf/descriptor.h>
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "gyrocomp/v1/monitoring.grpc.pb.h"
#include "tests/server/test_server.h"

namespace gyrocomp::testing {
namespace {

using grpc::StatusCode;

constexpr char kSerial[] = "GYRO-RM";
constexpr char kStation[] = "station-token-0123456789";
constexpr char kNavigation[] = "navigation-token-0123456789";
constexpr char kAdmin[] = "admin-token-0123456789abcdef";
constexpr char kWrong[] = "wrong-token-0123456789abcd";

// The callers, in column order.
struct Caller {
  const char* label;
  const char* token;
};
constexpr Caller kCallers[] = {{"no token", ""},
                               {"wrong token", kWrong},
                               {"station", kStation},
                               {"navigation", kNavigation},
                               {"admin", kAdmin}};

constexpr StatusCode kOk = StatusCode::OK;
constexpr StatusCode kUnauth = StatusCode::UNAUTHENTICATED;
constexpr StatusCode kDenied = StatusCode::PERMISSION_DENIED;

class RoleMatrixTest : public ::testing::Test {
 protected:
  void SetUp() override {
    WriteTokensFile(dir_.File("tokens"), std::string(kStation) + " station bench-3\n" +
                                             kNavigation + " navigation nav-1\n" + kAdmin +
                                             " admin calib-eng\n");
    ServerOptions options = TestOptions(dir_);
    options.tokens_path = dir_.File("tokens");
    server_ = std::make_unique<TestServer>(options);
    ASSERT_TRUE(server_->ok()) << server_->start_status();
    compensation_ = v1::Compensation::NewStub(server_->Channel());
    registry_ = v1::Registry::NewStub(server_->Channel());
    monitoring_ = v1::Monitoring::NewStub(server_->Channel());
    batches_ = RecordsToBatches(SimRecords(kSerial, 1, 2), 600);
    // Version 1, production; and its export file for ImportModel.
    ASSERT_EQ(Train(kAdmin, "production"), kOk);
    grpc::ClientContext context;
    AddToken(context, kAdmin);
    v1::ExportModelRequest request;
    request.set_serial(kSerial);
    request.mutable_selector()->set_version(1);
    v1::ExportModelResponse response;
    ASSERT_TRUE(registry_->ExportModel(&context, request, &response).ok());
    export_file_ = response.file();
  }

  StatusCode Train(const std::string& token, const std::string& alias) {
    v1::TrainSpec spec = LinearSpec(kSerial);
    spec.set_set_alias(alias);
    return testing::Train(*compensation_, spec, batches_, token).status.error_code();
  }

  // A unary Registry call as `token`.
  template <typename Request, typename Response>
  StatusCode Unary(const std::string& token,
                   grpc::Status (v1::Registry::Stub::*method)(grpc::ClientContext*, const Request&,
                                                              Response*),
                   const Request& request) {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
    AddToken(context, token);
    Response response;
    return ((*registry_).*method)(&context, request, &response).error_code();
  }

  // A version nobody aliases, made by the admin for one DeleteModel call.
  std::int64_t FreshVersion() {
    grpc::ClientContext context;
    AddToken(context, kAdmin);
    v1::ImportModelRequest request;
    request.set_serial(kSerial);
    request.set_file(export_file_);
    v1::ImportModelResponse response;
    EXPECT_TRUE(registry_->ImportModel(&context, request, &response).ok());
    return response.info().version();
  }

  TempDir dir_;
  std::unique_ptr<TestServer> server_;
  std::unique_ptr<v1::Compensation::Stub> compensation_;
  std::unique_ptr<v1::Registry::Stub> registry_;
  std::unique_ptr<v1::Monitoring::Stub> monitoring_;
  std::vector<v1::SampleBatch> batches_;
  std::string export_file_;
};

TEST_F(RoleMatrixTest, EveryRpcUnderEveryRoleCodeByCode) {
  using Call = std::function<StatusCode(const std::string& token)>;
  v1::ListModelsRequest list_models;
  list_models.set_serial(kSerial);
  v1::GetModelRequest get_model;
  get_model.set_serial(kSerial);
  get_model.mutable_selector()->set_version(1);
  get_model.set_include_model(true);
  v1::SetAliasRequest set_alias;
  set_alias.set_serial(kSerial);
  set_alias.set_alias("candidate");
  set_alias.set_version(1);
  v1::ListAliasesRequest list_aliases;
  list_aliases.set_serial(kSerial);
  v1::AliasHistoryRequest history;
  history.set_serial(kSerial);
  v1::ExportModelRequest export_model;
  export_model.set_serial(kSerial);
  export_model.mutable_selector()->set_version(1);
  v1::ImportModelRequest import_model;
  import_model.set_serial(kSerial);
  import_model.set_file(export_file_);
  v1::SetScaleFactorRequest set_scale;
  set_scale.set_serial(kSerial);
  set_scale.set_arcsec_per_pulse(0.5);
  v1::GetScaleFactorRequest get_scale;
  get_scale.set_serial(kSerial);
  v1::CompareModelsRequest compare;
  compare.set_serial(kSerial);

  struct Row {
    const char* rpc;
    Call call;
    // no token, wrong token, station, navigation, admin
    std::vector<StatusCode> expected;
  };
  const std::vector<Row> rows = {
      {"Train",
       [&](const std::string& t) { return Train(t, ""); },
       {kUnauth, kUnauth, kOk, kDenied, kOk}},
      {"Train setting production",
       [&](const std::string& t) { return Train(t, "production"); },
       {kUnauth, kUnauth, kDenied, kDenied, kOk}},
      {"Train setting candidate",
       [&](const std::string& t) { return Train(t, "candidate"); },
       {kUnauth, kUnauth, kOk, kDenied, kOk}},
      {"Compensate",
       [&](const std::string& t) {
         return Compensate(*compensation_, CompensateRequests(Header(kSerial, 1), batches_), t)
             .status.error_code();
       },
       {kUnauth, kUnauth, kOk, kOk, kOk}},
      {"Evaluate",
       [&](const std::string& t) {
         return Evaluate(*compensation_, EvaluateRequests(Header(kSerial, 1), batches_), t)
             .status.error_code();
       },
       {kUnauth, kUnauth, kOk, kDenied, kOk}},
      {"ListGyros",
       [&](const std::string& t) {
         return Unary(t, &v1::Registry::Stub::ListGyros, v1::ListGyrosRequest());
       },
       {kUnauth, kUnauth, kOk, kOk, kOk}},
      {"ListModels",
       [&](const std::string& t) { return Unary(t, &v1::Registry::Stub::ListModels, list_models); },
       {kUnauth, kUnauth, kOk, kOk, kOk}},
      {"GetModel",
       [&](const std::string& t) { return Unary(t, &v1::Registry::Stub::GetModel, get_model); },
       {kUnauth, kUnauth, kOk, kOk, kOk}},
      {"SetAlias",
       [&](const std::string& t) { return Unary(t, &v1::Registry::Stub::SetAlias, set_alias); },
       {kUnauth, kUnauth, kDenied, kDenied, kOk}},
      {"ListAliases",
       [&](const std::string& t) {
         return Unary(t, &v1::Registry::Stub::ListAliases, list_aliases);
       },
       {kUnauth, kUnauth, kOk, kOk, kOk}},
      {"AliasHistory",
       [&](const std::string& t) { return Unary(t, &v1::Registry::Stub::AliasHistory, history); },
       {kUnauth, kUnauth, kOk, kOk, kOk}},
      {"DeleteModel",
       [&](const std::string& t) {
         v1::DeleteModelRequest request;
         request.set_serial(kSerial);
         request.set_version(FreshVersion());
         return Unary(t, &v1::Registry::Stub::DeleteModel, request);
       },
       {kUnauth, kUnauth, kDenied, kDenied, kOk}},
      {"ExportModel",
       [&](const std::string& t) {
         return Unary(t, &v1::Registry::Stub::ExportModel, export_model);
       },
       {kUnauth, kUnauth, kDenied, kOk, kOk}},
      {"ImportModel",
       [&](const std::string& t) {
         return Unary(t, &v1::Registry::Stub::ImportModel, import_model);
       },
       {kUnauth, kUnauth, kDenied, kDenied, kOk}},
      {"SetScaleFactor",
       [&](const std::string& t) {
         return Unary(t, &v1::Registry::Stub::SetScaleFactor, set_scale);
       },
       {kUnauth, kUnauth, kOk, kDenied, kOk}},
      {"GetScaleFactor",
       [&](const std::string& t) {
         return Unary(t, &v1::Registry::Stub::GetScaleFactor, get_scale);
       },
       {kUnauth, kUnauth, kOk, kOk, kOk}},
      {"ListAlarms",
       [&](const std::string& t) {
         grpc::ClientContext context;
         AddToken(context, t);
         v1::ListAlarmsResponse response;
         return monitoring_->ListAlarms(&context, v1::ListAlarmsRequest(), &response).error_code();
       },
       {kUnauth, kUnauth, kOk, kDenied, kOk}},
      {"WatchAlarms",
       [&](const std::string& t) {
         // Admitted watches stay open: they end at the deadline.
         grpc::ClientContext context;
         context.set_deadline(std::chrono::system_clock::now() + std::chrono::milliseconds(300));
         AddToken(context, t);
         auto reader = monitoring_->WatchAlarms(&context, v1::WatchAlarmsRequest());
         v1::DriftAlarm alarm;
         while (reader->Read(&alarm)) {
         }
         return reader->Finish().error_code();
       },
       {kUnauth, kUnauth, StatusCode::DEADLINE_EXCEEDED, kDenied, StatusCode::DEADLINE_EXCEEDED}},
      {"CompareModels",
       [&](const std::string& t) { return Unary(t, &v1::Registry::Stub::CompareModels, compare); },
       {kUnauth, kUnauth, kOk, kOk, kOk}},
  };

  int cells = 0;
  for (const Row& row : rows) {
    ASSERT_EQ(row.expected.size(), std::size(kCallers)) << row.rpc;
    for (std::size_t c = 0; c < std::size(kCallers); ++c) {
      EXPECT_EQ(row.call(kCallers[c].token), row.expected[c])
          << row.rpc << " as " << kCallers[c].label;
      ++cells;
    }
  }
  // Every method the three services declare has a row (Train three times).
  const google::protobuf::DescriptorPool* pool = google::protobuf::DescriptorPool::generated_pool();
  int methods = 0;
  for (const char* service :
       {"gyrocomp.v1.Compensation", "gyrocomp.v1.Registry", "gyrocomp.v1.Monitoring"}) {
    const google::protobuf::ServiceDescriptor* descriptor = pool->FindServiceByName(service);
    ASSERT_NE(descriptor, nullptr) << service;
    methods += descriptor->method_count();
  }
  EXPECT_EQ(static_cast<int>(rows.size()), methods + 2);
  EXPECT_EQ(cells, static_cast<int>(rows.size() * std::size(kCallers)));
}

TEST_F(RoleMatrixTest, MalformedAndPartialTokensAreUnauthenticated) {
  const v1::ListGyrosRequest request;
  // A prefix of a real token is not that token.
  EXPECT_EQ(Unary(std::string(kAdmin).substr(0, 20), &v1::Registry::Stub::ListGyros, request),
            kUnauth);
  EXPECT_EQ(Unary(std::string(kAdmin) + "x", &v1::Registry::Stub::ListGyros, request), kUnauth);
  // Metadata that is not "Bearer <token>".
  for (const std::string& value : {std::string("Basic ") + kAdmin, std::string(kAdmin),
                                   std::string("bearer ") + kAdmin, std::string("Bearer")}) {
    grpc::ClientContext context;
    context.AddMetadata("authorization", value);
    v1::ListGyrosResponse response;
    EXPECT_EQ(registry_->ListGyros(&context, request, &response).error_code(), kUnauth) << value;
  }
}

TEST_F(RoleMatrixTest, DeletingAnAliasedVersionIsRefusedEvenForTheAdmin) {
  v1::DeleteModelRequest request;
  request.set_serial(kSerial);
  request.set_version(1);  // production
  EXPECT_EQ(Unary(kAdmin, &v1::Registry::Stub::DeleteModel, request),
            StatusCode::FAILED_PRECONDITION);
}

TEST_F(RoleMatrixTest, AliasHistoryNamesTheToken) {
  grpc::ClientContext context;
  AddToken(context, kStation);
  v1::AliasHistoryRequest request;
  request.set_serial(kSerial);
  v1::AliasHistoryResponse response;
  ASSERT_TRUE(registry_->AliasHistory(&context, request, &response).ok());
  ASSERT_EQ(response.events_size(), 1);
  EXPECT_EQ(response.events(0).actor(), "calib-eng");
}

}  // namespace
}  // namespace gyrocomp::testing
