#include "core/model/model_codec.h"

#include <cmath>
#include <cstdint>
#include <utility>

#include "absl/strings/str_cat.h"
#include "core/base/sha256.h"
#include "core/base/status_macros.h"
#include "core/data/features.h"
#include "core/model/byte_io.h"

namespace gyrocomp {
namespace {

constexpr std::string_view kMagic = kModelCodecMagic;
constexpr std::size_t kDigestBytes = 32;
constexpr std::uint32_t kMaxString = 4096;
constexpr std::uint32_t kMaxMembers = 64;
constexpr std::uint32_t kMaxLayers = 16;
constexpr std::uint32_t kMaxModes = 16;

void EncodeHops(const Model& m, ByteWriter& w) {
  w.F64(m.hops.rule.jump_threshold);
  w.F64(m.hops.rule.settle_ratio);
  w.F64(m.hops.tolerance);
  w.U32(static_cast<std::uint32_t>(m.hops.levels.size()));
  for (std::size_t k = 0; k < m.hops.levels.size(); ++k) {
    w.F64(m.hops.levels[k]);
    w.F64(m.mode_offset[k]);
    w.F64(m.mode_slope[k]);
  }
}

absl::Status DecodeHops(ByteReader& r, Model& m) {
  GYRO_ASSIGN_OR_RETURN(auto threshold, r.F64("hops.jump_threshold"));
  GYRO_ASSIGN_OR_RETURN(auto settle, r.F64("hops.settle_ratio"));
  GYRO_ASSIGN_OR_RETURN(auto tolerance, r.F64("hops.tolerance"));
  if (!std::isfinite(threshold) || !(threshold > 0) || !(settle > 0 && settle <= 1) ||
      !std::isfinite(tolerance) || !(tolerance > 0)) {
    return absl::DataLossError("hop tracking rule out of range");
  }
  GYRO_ASSIGN_OR_RETURN(auto modes, r.U32("hops mode count"));
  if (modes < 1 || modes > kMaxModes) {
    return absl::DataLossError(absl::StrCat("hop mode count ", modes, " is impossible"));
  }
  m.hops.rule = {threshold, settle};
  m.hops.tolerance = tolerance;
  for (std::uint32_t k = 0; k < modes; ++k) {
    const std::string what = absl::StrCat("hop mode ", k);
    GYRO_ASSIGN_OR_RETURN(auto level, r.F64(what + " level"));
    GYRO_ASSIGN_OR_RETURN(auto offset, r.F64(what + " offset"));
    GYRO_ASSIGN_OR_RETURN(auto slope, r.F64(what + " slope"));
    if (!std::isfinite(level) || !std::isfinite(offset) || !std::isfinite(slope) ||
        (k > 0 && !(level > m.hops.levels.back()))) {
      return absl::DataLossError(what + ": non-finite or out of order");
    }
    m.hops.levels.push_back(level);
    m.mode_offset.push_back(offset);
    m.mode_slope.push_back(slope);
  }
  return absl::OkStatus();
}

void EncodeNetwork(const Network& net, ByteWriter& w) {
  w.U32(static_cast<std::uint32_t>(net.layer_sizes().size()));
  for (int size : net.layer_sizes()) w.I32(size);
  w.U32(static_cast<std::uint32_t>(net.num_params()));
  for (double p : net.params()) w.F64(p);
}

absl::StatusOr<Network> DecodeNetwork(ByteReader& r, std::uint32_t member) {
  const std::string what = absl::StrCat("network ", member);
  GYRO_ASSIGN_OR_RETURN(auto num_layers, r.U32(what + " layer count"));
  if (num_layers < 2 || num_layers > kMaxLayers) {
    return absl::DataLossError(absl::StrCat(what, ": ", num_layers, " layers is impossible"));
  }
  std::vector<int> sizes;
  for (std::uint32_t l = 0; l < num_layers; ++l) {
    GYRO_ASSIGN_OR_RETURN(auto size, r.I32(what + " layer size"));
    sizes.push_back(size);
  }
  if (sizes.front() != kNumFeatures || sizes.back() != 1) {
    return absl::DataLossError(
        absl::StrCat(what, ": needs ", kNumFeatures, " inputs and 1 output"));
  }
  auto net = Network::Create(sizes);
  if (!net.ok()) return absl::DataLossError(absl::StrCat(what, ": ", net.status().message()));
  GYRO_ASSIGN_OR_RETURN(auto num_params, r.U32(what + " parameter count"));
  if (static_cast<int>(num_params) != net->num_params()) {
    return absl::DataLossError(
        absl::StrCat(what, ": ", num_params, " parameters, layers need ", net->num_params()));
  }
  Eigen::VectorXd params(net->num_params());
  for (int i = 0; i < net->num_params(); ++i) {
    GYRO_ASSIGN_OR_RETURN(auto p, r.F64(what + " parameter"));
    if (!std::isfinite(p)) return absl::DataLossError(what + ": non-finite parameter");
    params[i] = p;
  }
  net->set_params(params);
  return *std::move(net);
}

absl::StatusOr<Model> DecodePayload(ByteReader& r, std::uint32_t version) {
  Model m;
  GYRO_ASSIGN_OR_RETURN(auto serial, r.Str("serial", kMaxString));
  GYRO_ASSIGN_OR_RETURN(auto recipe, r.Str("recipe", kMaxString));
  m.serial = std::move(serial);
  m.recipe = std::move(recipe);
  GYRO_ASSIGN_OR_RETURN(auto deglitch, r.U8("preprocess.deglitch"));
  GYRO_ASSIGN_OR_RETURN(auto half_window, r.I32("preprocess.hampel_half_window"));
  GYRO_ASSIGN_OR_RETURN(auto threshold, r.F64("preprocess.hampel_threshold"));
  GYRO_ASSIGN_OR_RETURN(auto factor, r.I32("preprocess.average_factor"));
  m.preprocess = {deglitch != 0, half_window, threshold, factor};
  GYRO_ASSIGN_OR_RETURN(auto period, r.F64("sample_period_s"));
  m.sample_period_s = period;
  GYRO_ASSIGN_OR_RETURN(auto bmin, r.F64("normaliser.bias_min_hz"));
  GYRO_ASSIGN_OR_RETURN(auto bmax, r.F64("normaliser.bias_max_hz"));
  GYRO_ASSIGN_OR_RETURN(auto imin, r.F64("normaliser.intensity_min_v"));
  GYRO_ASSIGN_OR_RETURN(auto imax, r.F64("normaliser.intensity_max_v"));
  m.normaliser = {bmin, bmax, imin, imax};
  const double spans[] = {m.normaliser.bias_span_hz(), m.normaliser.intensity_span_v(), period};
  for (double s : spans) {
    if (!std::isfinite(s) || !(s > 0)) {
      return absl::DataLossError("normaliser or sample period is not a positive finite number");
    }
  }
  if (half_window < 1 || !(threshold > 0) || factor < 1) {
    return absl::DataLossError("preprocessing options out of range");
  }
  GYRO_ASSIGN_OR_RETURN(auto anchored, r.U8("anchored"));
  if (anchored > 1) return absl::DataLossError("anchored flag is neither 0 nor 1");
  m.anchored = anchored == 1;
  GYRO_ASSIGN_OR_RETURN(auto members, r.U32("ensemble size"));
  if (members < 1 || members > kMaxMembers) {
    return absl::DataLossError(absl::StrCat("ensemble size ", members, " is impossible"));
  }
  for (std::uint32_t k = 0; k < members; ++k) {
    GYRO_ASSIGN_OR_RETURN(auto net, DecodeNetwork(r, k));
    m.ensemble.push_back(std::move(net));
  }
  if (version == 2) GYRO_RETURN_IF_ERROR(DecodeHops(r, m));
  if (version >= 3) {
    GYRO_ASSIGN_OR_RETURN(auto has_hops, r.U8("hops present"));
    if (has_hops > 1) return absl::DataLossError("hops-present flag is neither 0 nor 1");
    if (has_hops == 1) GYRO_RETURN_IF_ERROR(DecodeHops(r, m));
    GYRO_ASSIGN_OR_RETURN(auto scale, r.F64("confidence_scale"));
    if (!std::isfinite(scale) || scale < 0) {
      return absl::DataLossError("confidence scale is not a finite number >= 0");
    }
    m.confidence_scale = scale;
  }
  if (r.remaining() != 0) {
    return absl::DataLossError(absl::StrCat(r.remaining(), " unexpected bytes after the model"));
  }
  return m;
}

}  // namespace

std::string EncodeModel(const Model& model) {
  ByteWriter payload;
  payload.Str(model.serial);
  payload.Str(model.recipe);
  payload.U8(model.preprocess.deglitch ? 1 : 0);
  payload.I32(model.preprocess.hampel_half_window);
  payload.F64(model.preprocess.hampel_threshold);
  payload.I32(model.preprocess.average_factor);
  payload.F64(model.sample_period_s);
  payload.F64(model.normaliser.bias_min_hz);
  payload.F64(model.normaliser.bias_max_hz);
  payload.F64(model.normaliser.intensity_min_v);
  payload.F64(model.normaliser.intensity_max_v);
  payload.U8(model.anchored ? 1 : 0);
  payload.U32(static_cast<std::uint32_t>(model.ensemble.size()));
  for (const Network& net : model.ensemble) EncodeNetwork(net, payload);
  // The oldest version that holds the model, so that a model without
  // confidence (or without hop tracking) has the bytes it always had.
  const bool hops = model.hops.enabled();
  const bool confidence = model.confidence_scale != 0.0;
  std::uint32_t version = kOldestModelFormatVersion;
  if (confidence) {
    payload.U8(hops ? 1 : 0);
    if (hops) EncodeHops(model, payload);
    payload.F64(model.confidence_scale);
    version = 3;
  } else if (hops) {
    EncodeHops(model, payload);
    version = 2;
  }

  ByteWriter file;
  file.Bytes(kMagic);
  file.U32(version);
  file.U64(payload.out().size());
  file.Bytes(payload.out());
  const std::string digest = Sha256(file.out());
  file.Bytes(digest);
  return std::move(file.out());
}

absl::StatusOr<Model> DecodeModel(std::string_view bytes) {
  constexpr std::size_t kHeader = 8 + 4 + 8;
  if (bytes.size() < kHeader + kDigestBytes) {
    return absl::DataLossError(absl::StrCat("model is truncated: ", bytes.size(), " bytes"));
  }
  if (bytes.substr(0, kMagic.size()) != kMagic) {
    return absl::DataLossError("not a gyrocomp model (bad magic)");
  }
  ByteReader header(bytes.substr(kMagic.size(), kHeader - kMagic.size()));
  const std::uint32_t version = *header.U32("format version");
  const std::uint64_t length = *header.U64("payload length");
  // The length is only compared, never used to allocate.
  if (length != bytes.size() - kHeader - kDigestBytes) {
    return absl::DataLossError(absl::StrCat("model is truncated or padded: header says ", length,
                                            " payload bytes, file has ",
                                            bytes.size() - kHeader - kDigestBytes));
  }
  const std::string_view body = bytes.substr(0, bytes.size() - kDigestBytes);
  if (Sha256(body) != bytes.substr(bytes.size() - kDigestBytes)) {
    return absl::DataLossError("model checksum mismatch (corrupt bytes)");
  }
  if (version < kOldestModelFormatVersion || version > kModelFormatVersion) {
    return absl::FailedPreconditionError(
        absl::StrCat("model format version ", version, " is not supported (this build reads ",
                     kOldestModelFormatVersion, " to ", kModelFormatVersion, ")"));
  }
  ByteReader payload(bytes.substr(kHeader, length));
  return DecodePayload(payload, version);
}

}  // namespace gyrocomp
