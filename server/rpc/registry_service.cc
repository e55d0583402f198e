#include "server/rpc/registry_service.h"

#include "absl/strings/str_cat.h"
#include "core/model/export_file.h"
#include "server/rpc/event_log.h"
#include "server/rpc/proto_convert.h"
#include "server/rpc/status_mapping.h"
#include "spdlog/spdlog.h"

namespace gyrocomp {
namespace {

// Runs `body` if the caller has `permission` and finishes the call with
// its status.
template <typename Body>
grpc::ServerUnaryReactor* Handle(grpc::CallbackServerContext* context,
                                 const ServiceContext& services, Permission permission, Body body) {
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  absl::StatusOr<Caller> caller = services.authorizer->Check(*context, permission);
  absl::Status status = caller.ok() ? body(*caller) : caller.status();
  reactor->Finish(ToGrpcStatus(status));
  return reactor;
}

absl::Status CheckSerial(const std::string& serial) { return ValidateSerial(serial); }

}  // namespace

grpc::ServerUnaryReactor* RegistryService::ListGyros(grpc::CallbackServerContext* context,
                                                     const v1::ListGyrosRequest* request,
                                                     v1::ListGyrosResponse* response) {
  return Handle(context, services_, Permission::kReadRegistry, [&](const Caller&) {
    absl::StatusOr<Page<GyroInfo>> page =
        services_.engine->models().ListGyros(FromProto(request->page()));
    if (!page.ok()) return page.status();
    for (const GyroInfo& g : page->items) ToProto(g, response->add_gyros());
    response->set_next_page_token(page->next_page_token);
    return absl::OkStatus();
  });
}

grpc::ServerUnaryReactor* RegistryService::ListModels(grpc::CallbackServerContext* context,
                                                      const v1::ListModelsRequest* request,
                                                      v1::ListModelsResponse* response) {
  return Handle(context, services_, Permission::kReadRegistry, [&](const Caller&) {
    if (absl::Status s = CheckSerial(request->serial()); !s.ok()) return s;
    absl::StatusOr<Page<ModelVersionInfo>> page =
        services_.engine->models().ListModels(request->serial(), FromProto(request->page()));
    if (!page.ok()) return page.status();
    for (const ModelVersionInfo& m : page->items) ToProto(m, response->add_models());
    response->set_next_page_token(page->next_page_token);
    return absl::OkStatus();
  });
}

grpc::ServerUnaryReactor* RegistryService::GetModel(grpc::CallbackServerContext* context,
                                                    const v1::GetModelRequest* request,
                                                    v1::GetModelResponse* response) {
  return Handle(context, services_, Permission::kReadRegistry, [&](const Caller&) {
    absl::StatusOr<VersionSelection> selection =
        FromProto(request->selector(), request->has_selector());
    if (!selection.ok()) return selection.status();
    ModelStore& models = services_.engine->models();
    std::string resolved_from;
    absl::StatusOr<std::int64_t> version =
        models.ResolveVersion(request->serial(), *selection, &resolved_from);
    if (!version.ok()) return version.status();
    // Through the model cache: versions are immutable, so only the
    // resolution and the aliases are read from the registry each time.
    absl::StatusOr<std::shared_ptr<const StoredModel>> stored =
        models.StoredVersion(request->serial(), *version);
    if (!stored.ok()) return stored.status();
    absl::StatusOr<std::vector<AliasInfo>> aliases = models.ListAliases(request->serial());
    if (!aliases.ok()) return aliases.status();
    ToProto((*stored)->info, response->mutable_info());
    if (request->include_model()) response->set_model((*stored)->model_bytes);
    for (const AliasInfo& a : *aliases) {
      if (a.version == *version) response->add_aliases(a.alias);
    }
    return absl::OkStatus();
  });
}

grpc::ServerUnaryReactor* RegistryService::SetAlias(grpc::CallbackServerContext* context,
                                                    const v1::SetAliasRequest* request,
                                                    v1::SetAliasResponse* response) {
  return Handle(context, services_, Permission::kSetAlias, [&](const Caller& caller) {
    if (absl::Status s = CheckSerial(request->serial()); !s.ok()) return s;
    if (absl::Status s = ValidateAlias(request->alias()); !s.ok()) return s;
    std::optional<std::int64_t> expected;
    if (request->has_expected_version()) expected = request->expected_version().value();
    absl::StatusOr<AliasEvent> event = services_.engine->models().SetAlias(
        request->serial(), request->alias(), request->version(), expected, caller.name);
    if (!event.ok()) return event.status();
    spdlog::info("{}", LogEvent("alias.set")
                           .With("serial", request->serial())
                           .With("alias", request->alias())
                           .With("version", request->version())
                           .With("caller", caller.name)
                           .With("peer", context->peer())
                           .line());
    ToProto(*event, response->mutable_event());
    return absl::OkStatus();
  });
}

grpc::ServerUnaryReactor* RegistryService::ListAliases(grpc::CallbackServerContext* context,
                                                       const v1::ListAliasesRequest* request,
                                                       v1::ListAliasesResponse* response) {
  return Handle(context, services_, Permission::kReadRegistry, [&](const Caller&) {
    if (absl::Status s = CheckSerial(request->serial()); !s.ok()) return s;
    absl::StatusOr<std::vector<AliasInfo>> aliases =
        services_.engine->models().ListAliases(request->serial());
    if (!aliases.ok()) return aliases.status();
    for (const AliasInfo& a : *aliases) ToProto(a, response->add_aliases());
    return absl::OkStatus();
  });
}

grpc::ServerUnaryReactor* RegistryService::AliasHistory(grpc::CallbackServerContext* context,
                                                        const v1::AliasHistoryRequest* request,
                                                        v1::AliasHistoryResponse* response) {
  return Handle(context, services_, Permission::kReadRegistry, [&](const Caller&) {
    if (absl::Status s = CheckSerial(request->serial()); !s.ok()) return s;
    if (!request->alias().empty()) {
      if (absl::Status s = ValidateAlias(request->alias()); !s.ok()) return s;
    }
    absl::StatusOr<std::vector<AliasEvent>> events =
        services_.engine->models().AliasHistory(request->serial(), request->alias());
    if (!events.ok()) return events.status();
    for (const AliasEvent& e : *events) ToProto(e, response->add_events());
    return absl::OkStatus();
  });
}

grpc::ServerUnaryReactor* RegistryService::DeleteModel(grpc::CallbackServerContext* context,
                                                       const v1::DeleteModelRequest* request,
                                                       v1::DeleteModelResponse* /*response*/) {
  return Handle(context, services_, Permission::kDelete, [&](const Caller& caller) {
    absl::Status s =
        services_.engine->models().DeleteVersion(request->serial(), request->version());
    if (s.ok()) {
      spdlog::info("{}", LogEvent("model.deleted")
                             .With("serial", request->serial())
                             .With("version", request->version())
                             .With("caller", caller.name)
                             .With("peer", context->peer())
                             .line());
    }
    return s;
  });
}

grpc::ServerUnaryReactor* RegistryService::ExportModel(grpc::CallbackServerContext* context,
                                                       const v1::ExportModelRequest* request,
                                                       v1::ExportModelResponse* response) {
  return Handle(context, services_, Permission::kExport, [&](const Caller&) {
    absl::StatusOr<VersionSelection> selection =
        FromProto(request->selector(), request->has_selector());
    if (!selection.ok()) return selection.status();
    absl::StatusOr<ExportedModel> exported =
        ExportVersion(services_.engine->models(), request->serial(), *selection);
    if (!exported.ok()) return exported.status();
    absl::StatusOr<StoredModel> stored =
        services_.engine->models().GetVersion(exported->serial, exported->version, false);
    if (!stored.ok()) return stored.status();
    ToProto(stored->info, response->mutable_info());
    response->set_file_name(ExportFileName(exported->serial, exported->version));
    response->set_file(EncodeExportFile(*exported));
    return absl::OkStatus();
  });
}

grpc::ServerUnaryReactor* RegistryService::ImportModel(grpc::CallbackServerContext* context,
                                                       const v1::ImportModelRequest* request,
                                                       v1::ImportModelResponse* response) {
  return Handle(context, services_, Permission::kImport, [&](const Caller& caller) {
    absl::StatusOr<ImportedModel> imported =
        ImportExportFile(services_.engine->models(), request->serial(), request->file(),
                         request->set_alias(), caller.name);
    if (!imported.ok()) return imported.status();
    spdlog::info("{}", LogEvent("model.imported")
                           .With("serial", imported->info.serial)
                           .With("version", imported->info.version)
                           .With("source_version", imported->source_version)
                           .With("caller", caller.name)
                           .With("peer", context->peer())
                           .line());
    ToProto(imported->info, response->mutable_info());
    response->set_source_version(imported->source_version);
    return absl::OkStatus();
  });
}

grpc::ServerUnaryReactor* RegistryService::SetScaleFactor(grpc::CallbackServerContext* context,
                                                          const v1::SetScaleFactorRequest* request,
                                                          v1::SetScaleFactorResponse* response) {
  return Handle(context, services_, Permission::kSetScaleFactor, [&](const Caller& caller) {
    if (absl::Status s = CheckSerial(request->serial()); !s.ok()) return s;
    absl::StatusOr<std::optional<double>> value = ScaleFactorFromProto(*request);
    if (!value.ok()) return value.status();
    absl::StatusOr<ScaleFactorEvent> event = services_.engine->models().registry().SetScaleFactor(
        request->serial(), *value, caller.name);
    if (!event.ok()) return event.status();
    spdlog::info("{}", LogEvent("scale_factor.set")
                           .With("serial", request->serial())
                           .With("hz_per_deg_per_h", value->value_or(0.0))
                           .With("caller", caller.name)
                           .With("peer", context->peer())
                           .line());
    ToProto(*event, response->mutable_event());
    return absl::OkStatus();
  });
}

grpc::ServerUnaryReactor* RegistryService::GetScaleFactor(grpc::CallbackServerContext* context,
                                                          const v1::GetScaleFactorRequest* request,
                                                          v1::GetScaleFactorResponse* response) {
  return Handle(context, services_, Permission::kReadRegistry, [&](const Caller&) {
    if (absl::Status s = CheckSerial(request->serial()); !s.ok()) return s;
    ModelRegistry& registry = services_.engine->models().registry();
    absl::StatusOr<std::optional<double>> value = registry.GetScaleFactor(request->serial());
    if (!value.ok()) return value.status();
    absl::StatusOr<std::vector<ScaleFactorEvent>> history =
        registry.ScaleFactorHistory(request->serial());
    if (!history.ok()) return history.status();
    if (value->has_value()) {
      response->set_hz_per_deg_per_h(**value);
      response->set_arcsec_per_pulse(1.0 / **value);
    }
    for (const ScaleFactorEvent& e : *history) ToProto(e, response->add_history());
    return absl::OkStatus();
  });
}

grpc::ServerUnaryReactor* RegistryService::CompareModels(grpc::CallbackServerContext* context,
                                                         const v1::CompareModelsRequest* request,
                                                         v1::CompareModelsResponse* response) {
  return Handle(context, services_, Permission::kReadRegistry, [&](const Caller&) {
    if (absl::Status s = CheckSerial(request->serial()); !s.ok()) return s;
    std::optional<std::int64_t> shadow;
    if (request->has_shadow()) {
      absl::StatusOr<VersionSelection> selection = FromProto(request->shadow(), true);
      if (!selection.ok()) return selection.status();
      std::string resolved_from;
      absl::StatusOr<std::int64_t> version =
          services_.engine->models().ResolveVersion(request->serial(), *selection, &resolved_from);
      if (!version.ok()) return version.status();
      shadow = *version;
    }
    absl::StatusOr<std::vector<ShadowComparison>> list =
        services_.engine->shadows().List(request->serial());
    if (!list.ok()) return list.status();
    response->set_serial(request->serial());
    for (const ShadowComparison& c : *list) {
      if (!shadow.has_value() || c.shadow_version == *shadow) {
        ToProto(c, response->add_comparisons());
      }
    }
    return absl::OkStatus();
  });
}

}  // namespace gyrocomp
