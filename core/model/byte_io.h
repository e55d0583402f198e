#ifndef GYROCOMP_CORE_MODEL_BYTE_IO_H_
#define GYROCOMP_CORE_MODEL_BYTE_IO_H_

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"

namespace gyrocomp {

// Little-endian writer for the binary file formats (model codec, export).
class ByteWriter {
 public:
  void U8(std::uint8_t v) { out_.push_back(static_cast<char>(v)); }
  void U32(std::uint32_t v) { Raw(v); }
  void U64(std::uint64_t v) { Raw(v); }
  void I32(std::int32_t v) { Raw(static_cast<std::uint32_t>(v)); }
  void F64(double v) { Raw(std::bit_cast<std::uint64_t>(v)); }
  // u32 length followed by the bytes.
  void Str(std::string_view s) {
    U32(static_cast<std::uint32_t>(s.size()));
    out_.append(s);
  }
  void Bytes(std::string_view s) { out_.append(s); }
  std::string& out() { return out_; }

 private:
  template <typename T>
  void Raw(T v) {
    static_assert(std::endian::native == std::endian::little,
                  "big-endian hosts need byte swapping here");
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    out_.append(b, sizeof(T));
  }
  std::string out_;
};

// Bounds-checked little-endian reader. Every read fails with DATA_LOSS
// naming `what` instead of running past the end; lengths are checked
// against the bytes actually left before anything is allocated.
class ByteReader {
 public:
  explicit ByteReader(std::string_view bytes) : rest_(bytes) {}

  absl::StatusOr<std::uint8_t> U8(const std::string& what) {
    if (rest_.empty()) return Truncated(what);
    auto v = static_cast<std::uint8_t>(rest_[0]);
    rest_.remove_prefix(1);
    return v;
  }
  absl::StatusOr<std::uint32_t> U32(const std::string& what) { return Raw<std::uint32_t>(what); }
  absl::StatusOr<std::uint64_t> U64(const std::string& what) { return Raw<std::uint64_t>(what); }
  absl::StatusOr<std::int32_t> I32(const std::string& what) {
    auto v = Raw<std::uint32_t>(what);
    if (!v.ok()) return v.status();
    return static_cast<std::int32_t>(*v);
  }
  absl::StatusOr<double> F64(const std::string& what) {
    auto v = Raw<std::uint64_t>(what);
    if (!v.ok()) return v.status();
    return std::bit_cast<double>(*v);
  }
  // u32 length + bytes; the length may not exceed max_len nor what is left.
  absl::StatusOr<std::string> Str(const std::string& what, std::uint32_t max_len) {
    auto len = U32(what);
    if (!len.ok()) return len.status();
    if (*len > max_len) {
      return absl::DataLossError(absl::StrCat(what, ": length ", *len, " exceeds limit ", max_len));
    }
    return Take(what, *len);
  }
  absl::StatusOr<std::string> Take(const std::string& what, std::uint64_t len) {
    if (len > rest_.size()) return Truncated(what);
    std::string s(rest_.substr(0, len));
    rest_.remove_prefix(len);
    return s;
  }
  std::size_t remaining() const { return rest_.size(); }

 private:
  template <typename T>
  absl::StatusOr<T> Raw(const std::string& what) {
    if (rest_.size() < sizeof(T)) return Truncated(what);
    T v;
    std::memcpy(&v, rest_.data(), sizeof(T));
    rest_.remove_prefix(sizeof(T));
    return v;
  }
  static absl::Status Truncated(const std::string& what) {
    return absl::DataLossError(absl::StrCat("truncated while reading ", what));
  }
  std::string_view rest_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_MODEL_BYTE_IO_H_
