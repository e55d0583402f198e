#ifndef GYROCOMP_SERVER_RPC_REGISTRY_SERVICE_H_
#define GYROCOMP_SERVER_RPC_REGISTRY_SERVICE_H_

#include "gyrocomp/v1/registry.grpc.pb.h"
#include "server/rpc/service_context.h"

namespace gyrocomp {

// gyrocomp.v1.Registry on the callback API. Every method checks the
// caller's permission, calls the engine / registry, converts and finishes.
// Registry reads and writes are short SQLite transactions, done on the
// calling gRPC thread.
class RegistryService final : public v1::Registry::CallbackService {
 public:
  explicit RegistryService(const ServiceContext& services) : services_(services) {}

  grpc::ServerUnaryReactor* ListGyros(grpc::CallbackServerContext* context,
                                      const v1::ListGyrosRequest* request,
                                      v1::ListGyrosResponse* response) override;
  grpc::ServerUnaryReactor* ListModels(grpc::CallbackServerContext* context,
                                       const v1::ListModelsRequest* request,
                                       v1::ListModelsResponse* response) override;
  grpc::ServerUnaryReactor* GetModel(grpc::CallbackServerContext* context,
                                     const v1::GetModelRequest* request,
                                     v1::GetModelResponse* response) override;
  grpc::ServerUnaryReactor* SetAlias(grpc::CallbackServerContext* context,
                                     const v1::SetAliasRequest* request,
                                     v1::SetAliasResponse* response) override;
  grpc::ServerUnaryReactor* ListAliases(grpc::CallbackServerContext* context,
                                        const v1::ListAliasesRequest* request,
                                        v1::ListAliasesResponse* response) override;
  grpc::ServerUnaryReactor* AliasHistory(grpc::CallbackServerContext* context,
                                         const v1::AliasHistoryRequest* request,
                                         v1::AliasHistoryResponse* response) override;
  grpc::ServerUnaryReactor* DeleteModel(grpc::CallbackServerContext* context,
                                        const v1::DeleteModelRequest* request,
                                        v1::DeleteModelResponse* response) override;
  grpc::ServerUnaryReactor* ExportModel(grpc::CallbackServerContext* context,
                                        const v1::ExportModelRequest* request,
                                        v1::ExportModelResponse* response) override;
  grpc::ServerUnaryReactor* ImportModel(grpc::CallbackServerContext* context,
                                        const v1::ImportModelRequest* request,
                                        v1::ImportModelResponse* response) override;
  grpc::ServerUnaryReactor* SetScaleFactor(grpc::CallbackServerContext* context,
                                           const v1::SetScaleFactorRequest* request,
                                           v1::SetScaleFactorResponse* response) override;
  grpc::ServerUnaryReactor* GetScaleFactor(grpc::CallbackServerContext* context,
                                           const v1::GetScaleFactorRequest* request,
                                           v1::GetScaleFactorResponse* response) override;
  grpc::ServerUnaryReactor* CompareModels(grpc::CallbackServerContext* context,
                                          const v1::CompareModelsRequest* request,
                                          v1::CompareModelsResponse* response) override;

 private:
  const ServiceContext services_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_REGISTRY_SERVICE_H_
