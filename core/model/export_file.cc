#include "core/model/export_file.h"

#include <cmath>
#include <cstring>

#include "absl/strings/str_cat.h"
#include "core/base/sha256.h"
#include "core/model/byte_io.h"
#include "nlohmann/json.hpp"

namespace gyrocomp {
namespace {

constexpr char kMagic[8] = {'G', 'Y', 'R', 'O', 'E', 'X', 'P', '\0'};
constexpr std::size_t kDigestBytes = 32;
constexpr std::string_view kFormatName = "gyrocomp-model-export";

absl::Status Corrupt(absl::string_view what) {
  return absl::DataLossError(absl::StrCat("corrupt model export file: ", what));
}

}  // namespace

std::string EncodeExportFile(const ExportedModel& model) {
  nlohmann::json meta = {
      {"format", kFormatName},
      {"serial", model.serial},
      {"version", model.version},
      {"recipe", model.recipe},
      {"report_json", model.report_json},
      {"data_fingerprint", model.data_fingerprint},
      {"station", model.station},
      {"notes", model.notes},
      {"parent_version", nullptr},
      {"created_at", absl::FormatTime(absl::RFC3339_full, model.created_at, absl::UTCTimeZone())},
      {"model_sha256", Sha256Hex(model.model_bytes)},
      {"model_size_bytes", model.model_bytes.size()},
  };
  if (model.parent_version.has_value()) meta["parent_version"] = *model.parent_version;
  // Written only when known, so files without one stay byte-identical.
  if (model.scale_factor_hz_per_deg_per_h.has_value()) {
    meta["scale_factor_hz_per_deg_per_h"] = *model.scale_factor_hz_per_deg_per_h;
  }
  // Replacement of invalid UTF-8 keeps dump() from throwing on odd notes.
  const std::string meta_text = meta.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);

  ByteWriter out;
  out.Bytes(std::string_view(kMagic, sizeof(kMagic)));
  out.U32(kExportFormatVersion);
  out.U64(meta_text.size());
  out.Bytes(meta_text);
  out.U64(model.model_bytes.size());
  out.Bytes(model.model_bytes);
  out.Bytes(Sha256(out.out()));
  return std::move(out.out());
}

absl::StatusOr<ExportedModel> DecodeExportFile(std::string_view bytes) {
  if (bytes.size() < sizeof(kMagic) + 4 + 8 + 8 + kDigestBytes) {
    return Corrupt(absl::StrCat("only ", bytes.size(), " bytes"));
  }
  if (std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) {
    return Corrupt("bad magic (not a gyrocomp export file)");
  }
  const std::string_view body = bytes.substr(0, bytes.size() - kDigestBytes);
  if (Sha256(body) != bytes.substr(bytes.size() - kDigestBytes)) {
    return Corrupt("checksum mismatch");
  }
  ByteReader in(body.substr(sizeof(kMagic)));
  const std::uint32_t format = in.U32("format version").value_or(0);
  if (format != kExportFormatVersion) {
    return absl::FailedPreconditionError(absl::StrCat("model export format version ", format,
                                                      " is not supported (this build reads ",
                                                      kExportFormatVersion, ")"));
  }
  // ByteReader checks each length against the bytes left before copying.
  absl::StatusOr<std::string> meta_text =
      in.Take("metadata", in.U64("metadata length").value_or(~0ull));
  if (!meta_text.ok()) return Corrupt("metadata length exceeds the file");
  absl::StatusOr<std::string> model_bytes =
      in.Take("model", in.U64("model length").value_or(~0ull));
  if (!model_bytes.ok()) return Corrupt("model length exceeds the file");
  if (in.remaining() != 0) return Corrupt("trailing bytes after the model");

  const nlohmann::json meta =
      nlohmann::json::parse(*meta_text, nullptr, /*allow_exceptions=*/false);
  if (!meta.is_object()) return Corrupt("metadata is not a JSON object");
  ExportedModel out;
  try {
    if (meta.at("format").get<std::string>() != kFormatName) return Corrupt("unknown format name");
    out.serial = meta.at("serial").get<std::string>();
    out.version = meta.at("version").get<std::int64_t>();
    out.recipe = meta.at("recipe").get<std::string>();
    out.report_json = meta.at("report_json").get<std::string>();
    out.data_fingerprint = meta.at("data_fingerprint").get<std::string>();
    out.station = meta.at("station").get<std::string>();
    out.notes = meta.at("notes").get<std::string>();
    if (!meta.at("parent_version").is_null()) {
      out.parent_version = meta.at("parent_version").get<std::int64_t>();
    }
    std::string err;
    if (!absl::ParseTime(absl::RFC3339_full, meta.at("created_at").get<std::string>(),
                         &out.created_at, &err)) {
      return Corrupt(absl::StrCat("created_at: ", err));
    }
    if (meta.at("model_sha256").get<std::string>() != Sha256Hex(*model_bytes)) {
      return Corrupt("model digest does not match the metadata");
    }
    if (meta.at("model_size_bytes").get<std::uint64_t>() != model_bytes->size()) {
      return Corrupt("model size does not match the metadata");
    }
    // Optional: files written before it existed have none.
    if (auto it = meta.find("scale_factor_hz_per_deg_per_h"); it != meta.end() && !it->is_null()) {
      const double s = it->get<double>();
      if (!(std::isfinite(s) && s > 0.0)) {
        return Corrupt(absl::StrCat("scale_factor_hz_per_deg_per_h is ", s));
      }
      out.scale_factor_hz_per_deg_per_h = s;
    }
  } catch (const nlohmann::json::exception& e) {
    return Corrupt(absl::StrCat("metadata: ", e.what()));
  }
  out.model_bytes = *std::move(model_bytes);
  return out;
}

std::string ExportFileName(const std::string& serial, std::int64_t version) {
  std::string safe = serial;
  for (char& c : safe) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '.' || c == '-';
    if (!ok) c = '_';
  }
  return absl::StrCat(safe, "_v", version, kExportFileExtension);
}

}  // namespace gyrocomp
