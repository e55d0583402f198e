// gyrocomp models compare SERIAL [--shadow SELECTOR | --shadow-version N]:
// the live comparisons of shadow versions with primary versions that
// shadowed Compensate streams accumulated in gyrocomp-server's registry.

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "client/cli/exit_codes.h"
#include "client/cli/remote_connection.h"
#include "client/cli/remote_json.h"
#include "client/cli/remote_verbs.h"
#include "client/cli/table.h"
#include "client/client.h"
#include "nlohmann/json.hpp"

namespace gyrocomp::cli {
namespace {

struct CompareArgs {
  RemoteFlags remote;
  std::string serial;
  std::string shadow;            // a selector as typed: alias, version, latest
  long long shadow_version = 0;  // 0: not given
};

// The Allan taus the table shows: the first, then every fourth octave.
bool ShownOctave(std::size_t index) { return index % 4 == 0; }

std::string Fraction(std::int64_t flagged, std::int64_t samples) {
  return samples > 0 ? Sci(static_cast<double>(flagged) / static_cast<double>(samples), 3) : "-";
}

nlohmann::json ComparisonJson(const ModelComparison& c) {
  const ComparisonSummary& s = c.summary;
  nlohmann::json allan = nlohmann::json::array();
  for (const ComparisonPoint& p : s.allan) {
    allan.push_back({{"averaging_factor", p.averaging_factor},
                     {"tau_s", p.tau_s},
                     {"primary_adev_hz", p.primary_adev_hz},
                     {"shadow_adev_hz", p.shadow_adev_hz},
                     {"num_diffs", p.num_diffs}});
  }
  return {{"primary_version", c.primary_version},
          {"shadow_version", c.shadow_version},
          {"sample_period_s", c.sample_period_s},
          {"samples", s.samples},
          {"primary_std_hz", s.primary_std_hz},
          {"shadow_std_hz", s.shadow_std_hz},
          {"std_ratio", s.std_ratio},
          {"shadow_ahead", s.std_ratio > 0.0 && s.std_ratio < 1.0},
          {"primary_flagged", s.primary_flagged},
          {"shadow_flagged", s.shadow_flagged},
          {"allan", allan},
          {"updated_at", TimeText(c.updated_at)}};
}

int RunCompare(Client& client, const CompareArgs& a) {
  std::optional<ModelSelector> shadow;
  if (!a.shadow.empty() && a.shadow_version != 0) {
    return Fail(absl::InvalidArgumentError("give --shadow or --shadow-version, not both"));
  }
  if (a.shadow_version != 0) shadow = ModelSelector::Version(a.shadow_version);
  if (!a.shadow.empty()) {
    absl::StatusOr<ModelSelector> parsed = ParseModelSelector(a.shadow);
    if (!parsed.ok()) return Fail(parsed.status());
    shadow = *parsed;
  }
  absl::StatusOr<std::vector<ModelComparison>> list = client.CompareModels(a.serial, shadow);
  if (!list.ok()) return Fail(list.status());
  if (a.remote.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const ModelComparison& c : *list) out.push_back(ComparisonJson(c));
    std::cout << nlohmann::json{{"serial", a.serial}, {"comparisons", out}}.dump(2) << '\n';
    return kExitOk;
  }
  if (list->empty()) {
    std::cout << a.serial << ": no shadow comparisons yet (stream with a shadow first)\n";
    return kExitOk;
  }
  for (const ModelComparison& c : *list) {
    const ComparisonSummary& s = c.summary;
    std::cout << a.serial << ": version " << c.primary_version << " (primary) vs version "
              << c.shadow_version << " (shadow), " << s.samples << " samples, shadow "
              << (s.std_ratio > 0.0 && s.std_ratio < 1.0 ? "ahead" : "not ahead") << '\n';
    Table t({"", "primary", "shadow", "shadow/primary"});
    auto ratio = [](double p, double q) { return p > 0.0 ? Sci(q / p, 4) : std::string("-"); };
    t.AddRow({"std_hz", Sci(s.primary_std_hz, 4), Sci(s.shadow_std_hz, 4),
              ratio(s.primary_std_hz, s.shadow_std_hz)});
    for (std::size_t i = 0; i < s.allan.size(); ++i) {
      const ComparisonPoint& p = s.allan[i];
      if (!ShownOctave(i) && i + 1 != s.allan.size()) continue;
      t.AddRow({absl::StrCat("adev_hz tau=", Sci(p.tau_s, 3), "s"), Sci(p.primary_adev_hz, 4),
                Sci(p.shadow_adev_hz, 4), ratio(p.primary_adev_hz, p.shadow_adev_hz)});
    }
    t.AddRow({"flagged", Fraction(s.primary_flagged, s.samples),
              Fraction(s.shadow_flagged, s.samples), "-"});
    t.Print(std::cout);
  }
  return kExitOk;
}

}  // namespace

void AddModelsCompareCommand(CLI::App* models, int* exit_code) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = models->add_subcommand(
      "compare", "shadow versions' live comparison with the primary (Compensate --shadow)");
  AddRemoteFlags(cmd, &args->remote);
  cmd->add_option("serial,--serial", args->serial, "gyro serial number")->required();
  cmd->add_option("--shadow", args->shadow,
                  "only the shadow this selects now (alias, version number or latest)");
  cmd->add_option("--shadow-version", args->shadow_version, "only this shadow version");
  cmd->callback([args, exit_code] {
    absl::StatusOr<std::unique_ptr<Client>> client = ConnectFromFlags(args->remote);
    *exit_code = client.ok() ? RunCompare(**client, *args) : FailConnect(client.status());
  });
}

}  // namespace gyrocomp::cli
