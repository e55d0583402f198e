#include "registry/migrate/table_checksum.h"

#include <openssl/evp.h>

#include <cstdint>
#include <string>

#include "absl/base/casts.h"
#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"

namespace gyrocomp::registry_migrate {

struct TableChecksum::Digest {
  Digest() : ctx(EVP_MD_CTX_new()) { EVP_DigestInit_ex(ctx, EVP_sha256(), nullptr); }
  ~Digest() { EVP_MD_CTX_free(ctx); }
  EVP_MD_CTX* ctx;
};

TableChecksum::TableChecksum() : digest_(std::make_unique<Digest>()) {}
TableChecksum::~TableChecksum() = default;

void TableChecksum::Add(char tag, absl::string_view bytes) {
  unsigned char header[9];
  header[0] = static_cast<unsigned char>(tag);
  const std::uint64_t size = bytes.size();
  for (int i = 0; i < 8; ++i) {
    header[1 + i] = static_cast<unsigned char>(size >> (8 * i));
  }
  EVP_DigestUpdate(digest_->ctx, header, sizeof(header));
  EVP_DigestUpdate(digest_->ctx, bytes.data(), bytes.size());
}

void TableChecksum::AddNull() { Add('N', ""); }
void TableChecksum::AddInt(std::int64_t value) { Add('I', absl::StrCat(value)); }
void TableChecksum::AddOptionalInt(std::optional<std::int64_t> value) {
  if (value.has_value()) {
    AddInt(*value);
  } else {
    AddNull();
  }
}
void TableChecksum::AddDouble(double value) {
  const std::uint64_t bits = absl::bit_cast<std::uint64_t>(value);
  char bytes[8];
  for (int i = 0; i < 8; ++i) bytes[i] = static_cast<char>(bits >> (8 * i));
  Add('D', absl::string_view(bytes, 8));
}
void TableChecksum::AddBytes(absl::string_view bytes) { Add('B', bytes); }

std::string TableChecksum::FinishHex() {
  unsigned char out[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  EVP_DigestFinal_ex(digest_->ctx, out, &size);
  return absl::BytesToHexString(absl::string_view(reinterpret_cast<const char*>(out), size));
}

absl::Status FinishTargetChecksum(TableChecksum& sum, TableCopy* copy) {
  copy->target_sha256 = sum.FinishHex();
  if (sum.rows() != copy->rows || copy->target_sha256 != copy->source_sha256) {
    return absl::DataLossError(absl::StrCat(copy->table, " differs after the copy: source ",
                                            copy->rows, " rows sha256 ", copy->source_sha256,
                                            ", target ", sum.rows(), " rows sha256 ",
                                            copy->target_sha256, "; nothing was committed"));
  }
  return absl::OkStatus();
}

}  // namespace gyrocomp::registry_migrate
