#ifndef GYROCOMP_CORE_MODEL_MODEL_CODEC_H_
#define GYROCOMP_CORE_MODEL_MODEL_CODEC_H_

#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "core/model/model.h"

namespace gyrocomp {

// Versioned, checksummed binary encoding of a Model (normaliser, networks,
// preprocessing and recipe name). Little-endian, IEEE-754 doubles stored
// bit-exactly, so a decoded model computes bit-identical numbers.
//
// Layout: magic "GYROMDL\0" | u32 format version | u64 payload length |
// payload | 32-byte SHA-256 of everything before it.
//
// Version 2 appends the mode-hop tracking (threshold, settle ratio,
// tolerance, then level, offset and slope per mode) to the version 1
// payload. Version 3 appends instead a u8 "hops present", the hop tracking
// if present, and the confidence scale (f64, Model::confidence_scale). A
// model is written in the oldest version that holds it (1 without hop
// tracking and confidence, 2 with hop tracking only), so its bytes are the
// same as before; every version is read.
inline constexpr int kModelFormatVersion = 3;
inline constexpr int kOldestModelFormatVersion = 1;
inline constexpr std::string_view kModelCodecMagic("GYROMDL\0", 8);

std::string EncodeModel(const Model& model);

// DATA_LOSS for truncated or corrupt bytes (bad magic, checksum mismatch,
// impossible sizes); FAILED_PRECONDITION for an unknown format version.
// Never crashes and never allocates from an unchecked length field.
absl::StatusOr<Model> DecodeModel(std::string_view bytes);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_MODEL_MODEL_CODEC_H_
