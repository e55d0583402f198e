#include "client/client.h"

#include <utility>

#include "client/call_runner.h"
#include "client/channel_set.h"
#include "client/grpc_status.h"
#include "client/proto_convert.h"

namespace gyrocomp {
namespace {

using RegistryStub = v1::Registry::Stub;

template <typename Request, typename Response>
using RegistryMethod = grpc::Status (RegistryStub::*)(grpc::ClientContext*, const Request&,
                                                      Response*);

// One unary Registry call: retried on UNAVAILABLE when idempotent, else run
// once after waiting for a reachable server.
template <typename Request, typename Response>
absl::Status CallRegistry(const CallRunner& runner, bool idempotent,
                          RegistryMethod<Request, Response> method, const Request& request,
                          Response* response) {
  const absl::Time deadline = absl::Now() + runner.options().call_deadline;
  const CallAttempt attempt = [&](Endpoint& endpoint) {
    response->Clear();
    std::unique_ptr<grpc::ClientContext> context = runner.NewContext(deadline);
    return FromGrpcStatus(((*endpoint.registry).*method)(context.get(), request, response));
  };
  return idempotent ? runner.Idempotent(deadline, attempt) : runner.Once(deadline, attempt);
}

void ToProto(const PageOptions& page, v1::PageRequest* out) {
  out->set_page_size(page.page_size);
  out->set_page_token(page.page_token);
}

}  // namespace

Client::Client(ClientOptions options, std::unique_ptr<ChannelSet> channels)
    : options_(std::move(options)),
      channels_(std::move(channels)),
      runner_(std::make_unique<CallRunner>(channels_.get(), &options_)) {}

Client::~Client() = default;

absl::StatusOr<std::unique_ptr<Client>> Client::Create(ClientOptions options) {
  absl::StatusOr<std::unique_ptr<ChannelSet>> channels = ChannelSet::Create(options);
  if (!channels.ok()) return channels.status();
  return std::unique_ptr<Client>(new Client(std::move(options), *std::move(channels)));
}

absl::StatusOr<GyroPage> Client::ListGyros(const PageOptions& page) {
  v1::ListGyrosRequest request;
  ToProto(page, request.mutable_page());
  v1::ListGyrosResponse response;
  absl::Status s = CallRegistry(*runner_, true, &RegistryStub::ListGyros, request, &response);
  if (!s.ok()) return s;
  GyroPage out;
  for (const v1::GyroSummary& g : response.gyros()) out.gyros.push_back(FromProto(g));
  out.next_page_token = response.next_page_token();
  return out;
}

absl::StatusOr<std::vector<GyroSummary>> Client::ListAllGyros() {
  std::vector<GyroSummary> all;
  PageOptions page;
  page.page_size = 1000;
  do {
    absl::StatusOr<GyroPage> p = ListGyros(page);
    if (!p.ok()) return p.status();
    all.insert(all.end(), p->gyros.begin(), p->gyros.end());
    page.page_token = p->next_page_token;
  } while (!page.page_token.empty());
  return all;
}

absl::StatusOr<ModelPage> Client::ListModels(const std::string& serial, const PageOptions& page) {
  v1::ListModelsRequest request;
  request.set_serial(serial);
  ToProto(page, request.mutable_page());
  v1::ListModelsResponse response;
  absl::Status s = CallRegistry(*runner_, true, &RegistryStub::ListModels, request, &response);
  if (!s.ok()) return s;
  ModelPage out;
  for (const v1::ModelInfo& m : response.models()) out.models.push_back(FromProto(m));
  out.next_page_token = response.next_page_token();
  return out;
}

absl::StatusOr<std::vector<ModelInfo>> Client::ListAllModels(const std::string& serial) {
  std::vector<ModelInfo> all;
  PageOptions page;
  page.page_size = 1000;
  do {
    absl::StatusOr<ModelPage> p = ListModels(serial, page);
    if (!p.ok()) return p.status();
    all.insert(all.end(), p->models.begin(), p->models.end());
    page.page_token = p->next_page_token;
  } while (!page.page_token.empty());
  return all;
}

absl::StatusOr<ModelDetails> Client::GetModel(const std::string& serial,
                                              const ModelSelector& selector, bool include_model) {
  v1::GetModelRequest request;
  request.set_serial(serial);
  ToProto(selector, request.mutable_selector());
  request.set_include_model(include_model);
  v1::GetModelResponse response;
  absl::Status s = CallRegistry(*runner_, true, &RegistryStub::GetModel, request, &response);
  if (!s.ok()) return s;
  ModelDetails out;
  out.info = FromProto(response.info());
  out.model_bytes = std::move(*response.mutable_model());
  out.aliases.assign(response.aliases().begin(), response.aliases().end());
  return out;
}

absl::StatusOr<AliasMove> Client::SetAlias(const std::string& serial, const std::string& alias,
                                           std::int64_t version,
                                           std::optional<std::int64_t> expected_version) {
  v1::SetAliasRequest request;
  request.set_serial(serial);
  request.set_alias(alias);
  request.set_version(version);
  if (expected_version.has_value())
    request.mutable_expected_version()->set_value(*expected_version);
  v1::SetAliasResponse response;
  absl::Status s = CallRegistry(*runner_, false, &RegistryStub::SetAlias, request, &response);
  if (!s.ok()) return s;
  return FromProto(response.event());
}

absl::StatusOr<std::vector<AliasBinding>> Client::ListAliases(const std::string& serial) {
  v1::ListAliasesRequest request;
  request.set_serial(serial);
  v1::ListAliasesResponse response;
  absl::Status s = CallRegistry(*runner_, true, &RegistryStub::ListAliases, request, &response);
  if (!s.ok()) return s;
  std::vector<AliasBinding> out;
  for (const v1::AliasInfo& a : response.aliases()) out.push_back(FromProto(a));
  return out;
}

absl::StatusOr<std::vector<AliasMove>> Client::AliasHistory(const std::string& serial,
                                                            const std::string& alias) {
  v1::AliasHistoryRequest request;
  request.set_serial(serial);
  request.set_alias(alias);
  v1::AliasHistoryResponse response;
  absl::Status s = CallRegistry(*runner_, true, &RegistryStub::AliasHistory, request, &response);
  if (!s.ok()) return s;
  std::vector<AliasMove> out;
  for (const v1::AliasEvent& e : response.events()) out.push_back(FromProto(e));
  return out;
}

absl::StatusOr<ScaleFactorChange> Client::SetScaleFactor(const std::string& serial,
                                                         double hz_per_deg_per_h,
                                                         double arcsec_per_pulse, bool clear) {
  v1::SetScaleFactorRequest request;
  request.set_serial(serial);
  request.set_hz_per_deg_per_h(hz_per_deg_per_h);
  request.set_arcsec_per_pulse(arcsec_per_pulse);
  request.set_clear(clear);
  v1::SetScaleFactorResponse response;
  absl::Status s = CallRegistry(*runner_, false, &RegistryStub::SetScaleFactor, request, &response);
  if (!s.ok()) return s;
  return FromProto(response.event());
}

absl::StatusOr<GyroScaleFactor> Client::GetScaleFactor(const std::string& serial) {
  v1::GetScaleFactorRequest request;
  request.set_serial(serial);
  v1::GetScaleFactorResponse response;
  absl::Status s = CallRegistry(*runner_, true, &RegistryStub::GetScaleFactor, request, &response);
  if (!s.ok()) return s;
  GyroScaleFactor out;
  out.hz_per_deg_per_h = response.hz_per_deg_per_h();
  out.arcsec_per_pulse = response.arcsec_per_pulse();
  for (const v1::ScaleFactorEvent& e : response.history()) {
    out.history.push_back(FromProto(e));
  }
  return out;
}

absl::StatusOr<std::vector<ModelComparison>> Client::CompareModels(
    const std::string& serial, const std::optional<ModelSelector>& shadow) {
  v1::CompareModelsRequest request;
  request.set_serial(serial);
  if (shadow.has_value()) ToProto(*shadow, request.mutable_shadow());
  v1::CompareModelsResponse response;
  absl::Status s = CallRegistry(*runner_, true, &RegistryStub::CompareModels, request, &response);
  if (!s.ok()) return s;
  std::vector<ModelComparison> out;
  for (const v1::ModelComparison& c : response.comparisons()) out.push_back(FromProto(c));
  return out;
}

absl::Status Client::DeleteModel(const std::string& serial, std::int64_t version) {
  v1::DeleteModelRequest request;
  request.set_serial(serial);
  request.set_version(version);
  v1::DeleteModelResponse response;
  return CallRegistry(*runner_, false, &RegistryStub::DeleteModel, request, &response);
}

absl::StatusOr<ExportedModelFile> Client::ExportModel(const std::string& serial,
                                                      const ModelSelector& selector) {
  v1::ExportModelRequest request;
  request.set_serial(serial);
  ToProto(selector, request.mutable_selector());
  v1::ExportModelResponse response;
  absl::Status s = CallRegistry(*runner_, true, &RegistryStub::ExportModel, request, &response);
  if (!s.ok()) return s;
  ExportedModelFile out;
  out.file_bytes = std::move(*response.mutable_file());
  out.file_name = response.file_name();
  out.info = FromProto(response.info());
  return out;
}

absl::StatusOr<ImportResult> Client::ImportModel(const std::string& serial,
                                                 const std::string& file_bytes,
                                                 const std::string& set_alias) {
  v1::ImportModelRequest request;
  request.set_serial(serial);
  request.set_file(file_bytes);
  request.set_set_alias(set_alias);
  v1::ImportModelResponse response;
  absl::Status s = CallRegistry(*runner_, false, &RegistryStub::ImportModel, request, &response);
  if (!s.ok()) return s;
  return ImportResult{FromProto(response.info()), response.source_version()};
}

absl::StatusOr<LocalCompensator> Client::FetchLocalCompensator(const std::string& serial,
                                                               const ModelSelector& selector) {
  absl::StatusOr<ModelDetails> details = GetModel(serial, selector, /*include_model=*/true);
  if (!details.ok()) return details.status();
  return LocalCompensator::FromModelBytes(details->model_bytes, details->info);
}

}  // namespace gyrocomp
