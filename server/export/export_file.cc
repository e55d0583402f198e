#include "server/export/export_file.h"

#include <openssl/evp.h>

#include <cmath>
#include <cstring>

#include "absl/strings/str_cat.h"
#include "nlohmann/json.hpp"

namespace gyrocomp {
namespace {

constexpr char kMagic[8] = {'G', 'Y', 'R', 'O', 'E', 'X', 'P', '\0'};
constexpr std::size_t kDigestBytes = 32;
constexpr std::string_view kFormatName = "gyrocomp-model-export";

// Its own digest over OpenSSL, not core/model's: this library is read by
// navigation computers without core (see CMakeLists.txt).
std::string Sha256(std::string_view bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(bytes.data(), bytes.size(), digest, &len, EVP_sha256(), nullptr);
  return std::string(reinterpret_cast<const char*>(digest), len);
}

std::string Hex(std::string_view raw) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string hex;
  hex.reserve(raw.size() * 2);
  for (unsigned char c : raw) {
    hex.push_back(kHex[c >> 4]);
    hex.push_back(kHex[c & 15]);
  }
  return hex;
}

void PutU32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
void PutU64(std::string& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}

// A bounds-checked little-endian reader over the file bytes.
class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}
  std::size_t remaining() const { return bytes_.size() - pos_; }
  bool ReadU32(std::uint32_t* v) {
    if (remaining() < 4) return false;
    *v = 0;
    for (int i = 0; i < 4; ++i) {
      *v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes_[pos_ + i])) << (8 * i);
    }
    pos_ += 4;
    return true;
  }
  bool ReadU64(std::uint64_t* v) {
    if (remaining() < 8) return false;
    *v = 0;
    for (int i = 0; i < 8; ++i) {
      *v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[pos_ + i])) << (8 * i);
    }
    pos_ += 8;
    return true;
  }
  // A view of the next n bytes; false (and nothing read) if fewer remain.
  bool ReadBytes(std::uint64_t n, std::string_view* out) {
    if (n > remaining()) return false;
    *out = bytes_.substr(pos_, n);
    pos_ += n;
    return true;
  }

 private:
  std::string_view bytes_;
  std::size_t pos_ = 0;
};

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
      {"model_sha256", Hex(Sha256(model.model_bytes))},
      {"model_size_bytes", model.model_bytes.size()},
  };
  if (model.parent_version.has_value()) meta["parent_version"] = *model.parent_version;
  // Written only when known, so files without one stay byte-identical.
  if (model.scale_factor_hz_per_deg_per_h.has_value()) {
    meta["scale_factor_hz_per_deg_per_h"] = *model.scale_factor_hz_per_deg_per_h;
  }
  // Replacement of invalid UTF-8 keeps dump() from throwing on odd notes.
  const std::string meta_text =
      meta.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);

  std::string out(kMagic, sizeof(kMagic));
  PutU32(out, kExportFormatVersion);
  PutU64(out, meta_text.size());
  out += meta_text;
  PutU64(out, model.model_bytes.size());
  out += model.model_bytes;
  out += Sha256(out);
  return out;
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
  Reader in(body.substr(sizeof(kMagic)));
  std::uint32_t format = 0;
  in.ReadU32(&format);
  if (format != kExportFormatVersion) {
    return absl::FailedPreconditionError(absl::StrCat(
        "model export format version ", format, " is not supported (this build reads ",
        kExportFormatVersion, ")"));
  }
  std::uint64_t meta_len = 0;
  std::string_view meta_text;
  if (!in.ReadU64(&meta_len) || !in.ReadBytes(meta_len, &meta_text)) {
    return Corrupt("metadata length exceeds the file");
  }
  std::uint64_t model_len = 0;
  std::string_view model_bytes;
  if (!in.ReadU64(&model_len) || !in.ReadBytes(model_len, &model_bytes)) {
    return Corrupt("model length exceeds the file");
  }
  if (in.remaining() != 0) return Corrupt("trailing bytes after the model");

  const nlohmann::json meta = nlohmann::json::parse(meta_text, nullptr, /*allow_exceptions=*/false);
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
    if (meta.at("model_sha256").get<std::string>() != Hex(Sha256(model_bytes))) {
      return Corrupt("model digest does not match the metadata");
    }
    if (meta.at("model_size_bytes").get<std::uint64_t>() != model_bytes.size()) {
      return Corrupt("model size does not match the metadata");
    }
    // Optional: files written before it existed have none.
    if (auto it = meta.find("scale_factor_hz_per_deg_per_h");
        it != meta.end() && !it->is_null()) {
      const double s = it->get<double>();
      if (!(std::isfinite(s) && s > 0.0)) {
        return Corrupt(absl::StrCat("scale_factor_hz_per_deg_per_h is ", s));
      }
      out.scale_factor_hz_per_deg_per_h = s;
    }
  } catch (const nlohmann::json::exception& e) {
    return Corrupt(absl::StrCat("metadata: ", e.what()));
  }
  out.model_bytes = std::string(model_bytes);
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
