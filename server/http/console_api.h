#ifndef GYROCOMP_SERVER_HTTP_CONSOLE_API_H_
#define GYROCOMP_SERVER_HTTP_CONSOLE_API_H_

#include <cstdint>
#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "nlohmann/json_fwd.hpp"
#include "server/engine/engine.h"
#include "server/engine/open_streams.h"
#include "server/rpc/auth.h"

namespace gyrocomp {

// The console's JSON API without HTTP: each method is one endpoint of
// docs/API.md ("Console JSON API"), takes the already-authorised caller
// and returns the response object or the error the gRPC call would give
// (same codes, same messages: it calls the same engine and registry).
// Field names carry their units like the CLI's --json output.
//
// Thread-safe (the engine and registry are).
class ConsoleApi {
 public:
  // REQUIRES: both outlive this.
  ConsoleApi(Engine* engine, OpenStreams* streams) : engine_(engine), streams_(streams) {}

  // {caller, role, can_write}.
  nlohmann::json Session(const Caller& caller) const;

  // One page of gyros in serial order whose serial starts with `prefix`
  // ("" for all): for each its versions, aliases and newest version's
  // recipe, held-out ratio, trained-at time and station.
  // page_size 1..1000 (0: 50). INVALID_ARGUMENT for a bad page token.
  absl::StatusOr<nlohmann::json> Gyros(const std::string& prefix, const std::string& page_token,
                                       int page_size);

  // A gyro: every version (newest first, with parent and held-out ratio),
  // its aliases and the whole alias history (oldest first).
  absl::StatusOr<nlohmann::json> Gyro(const std::string& serial);

  // A version's model card: its metadata, the aliases at it, the training
  // report as stored (parsed JSON), the live shadow comparisons it is
  // the primary or the shadow of (all replicas', as CompareModels), and
  // "validation_figures": the plots of the report's validation traces
  // (validation_figures.h; empty for a report without them, with
  // "validation_figures_error" when they do not parse).
  absl::StatusOr<nlohmann::json> Model(const std::string& serial, std::int64_t version);

  // Moves `alias` to `version` with compare-and-set (expected_version 0:
  // the alias must not exist yet; nullopt: unconditional), recorded under
  // caller.name. Returns the history event.
  absl::StatusOr<nlohmann::json> SetAlias(const Caller& caller, const std::string& serial,
                                          const std::string& alias, std::int64_t version,
                                          std::optional<std::int64_t> expected_version);

  absl::StatusOr<nlohmann::json> DeleteVersion(const Caller& caller, const std::string& serial,
                                               std::int64_t version);

  // Scores CSV records (each {name, csv}: the text of a gyrocomp CSV
  // file) against the version `selector` picks ("latest", a number or an
  // alias): the score table per record and overall, and per record the
  // bias, drift and Allan figures as SVG documents (core/plot), the Allan
  // figures (per record and overall) with the fitted IEEE Std 952 lines of
  // both curves, in Hz.
  // INVALID_ARGUMENT naming file, line and column for a bad CSV.
  absl::StatusOr<nlohmann::json> Evaluate(const std::string& serial, const std::string& selector,
                                          const nlohmann::json& records);

  // The Compensate streams open now.
  nlohmann::json Streams() const;

  // One Live update of stream `id`: its info, the rolling std of raw and
  // compensated bias over the last `window_s` of stream time, and the bias
  // figure of the kept bins (bin means). NOT_FOUND once it has closed.
  absl::StatusOr<nlohmann::json> LiveUpdate(std::int64_t id, double window_s) const;

 private:
  Engine* engine_;
  OpenStreams* streams_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_HTTP_CONSOLE_API_H_
