#ifndef GYROCOMP_TESTS_TESTUTIL_FORWARDING_REGISTRY_H_
#define GYROCOMP_TESTS_TESTUTIL_FORWARDING_REGISTRY_H_

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "registry/model_registry.h"

namespace gyrocomp::testing {

// A ModelRegistry that passes every call to `base`: a test overrides the
// calls it wants to fail, slow down or count.
class ForwardingRegistry : public ModelRegistry {
 public:
  explicit ForwardingRegistry(std::unique_ptr<ModelRegistry> base) : base_(std::move(base)) {}

  absl::StatusOr<ModelVersionInfo> PutVersion(const NewModelVersion& v) override {
    return base_->PutVersion(v);
  }
  absl::StatusOr<StoredModel> GetVersion(const std::string& serial, std::int64_t version,
                                         bool include_model) override {
    return base_->GetVersion(serial, version, include_model);
  }
  absl::StatusOr<std::int64_t> Resolve(const std::string& serial,
                                       const std::string& selector) override {
    return base_->Resolve(serial, selector);
  }
  absl::StatusOr<Page<GyroInfo>> ListGyros(const PageRequest& page) override {
    return base_->ListGyros(page);
  }
  absl::StatusOr<Page<ModelVersionInfo>> ListModels(const std::string& serial,
                                                    const PageRequest& page) override {
    return base_->ListModels(serial, page);
  }
  absl::StatusOr<AliasEvent> SetAlias(const std::string& serial, const std::string& alias,
                                      std::int64_t version,
                                      std::optional<std::int64_t> expected_version,
                                      const std::string& actor) override {
    return base_->SetAlias(serial, alias, version, expected_version, actor);
  }
  absl::StatusOr<std::vector<AliasInfo>> ListAliases(const std::string& serial) override {
    return base_->ListAliases(serial);
  }
  absl::StatusOr<std::vector<AliasEvent>> AliasHistory(const std::string& serial,
                                                       const std::string& alias) override {
    return base_->AliasHistory(serial, alias);
  }
  absl::StatusOr<ScaleFactorEvent> SetScaleFactor(const std::string& serial,
                                                  std::optional<double> hz_per_deg_per_h,
                                                  const std::string& actor) override {
    return base_->SetScaleFactor(serial, hz_per_deg_per_h, actor);
  }
  absl::StatusOr<std::optional<double>> GetScaleFactor(const std::string& serial) override {
    return base_->GetScaleFactor(serial);
  }
  absl::StatusOr<std::vector<ScaleFactorEvent>> ScaleFactorHistory(
      const std::string& serial) override {
    return base_->ScaleFactorHistory(serial);
  }
  absl::StatusOr<std::int64_t> AppendAlarm(const StoredAlarm& alarm) override {
    return base_->AppendAlarm(alarm);
  }
  absl::StatusOr<std::vector<StoredAlarm>> ListAlarms(const std::string& serial_prefix,
                                                      int limit) override {
    return base_->ListAlarms(serial_prefix, limit);
  }
  absl::Status AddShadowComparison(const ShadowComparison& delta) override {
    return base_->AddShadowComparison(delta);
  }
  absl::StatusOr<std::vector<ShadowComparison>> ListShadowComparisons(
      const std::string& serial) override {
    return base_->ListShadowComparisons(serial);
  }
  absl::Status DeleteVersion(const std::string& serial, std::int64_t version) override {
    return base_->DeleteVersion(serial, version);
  }
  absl::Status CheckIntegrity() override { return base_->CheckIntegrity(); }
  absl::StatusOr<RegistrySize> Size() override { return base_->Size(); }
  absl::Status Watch(RegistryWatcher* watcher) override { return base_->Watch(watcher); }

 private:
  std::unique_ptr<ModelRegistry> base_;
};

}  // namespace gyrocomp::testing

#endif  // GYROCOMP_TESTS_TESTUTIL_FORWARDING_REGISTRY_H_
