#pragma once

// Reads one serialized sample as Cyclone puts it on the wire: a 4-byte
// encapsulation header, then the fields in order, little- or big-endian,
// each aligned to its size (XCDR1; XCDR2 caps the alignment at 4). A
// recording is read back with it against the IDL, independently of the
// library that wrote the bytes.

#include <cstdint>
#include <span>
#include <string>

namespace hydestoc::record {

class CdrReader {
 public:
  /// Refuses (InputError naming `what`) a header of no plain CDR encoding.
  CdrReader(std::span<const std::uint8_t> bytes, std::string what);

  bool boolean();
  std::uint8_t u8();
  std::uint32_t u32();
  std::int32_t i32();
  std::uint64_t u64();
  std::int64_t i64();
  double f64();
  /// A bounded string: its length (with the NUL) ≤ bound + 1, NUL-terminated.
  std::string text(std::uint32_t bound);
  /// Refuses bytes left over after the last field (beyond the padding).
  void finish() const;
  /// Whether only the padding is left: a sample of an older IDL ends here,
  /// before fields added at its end.
  bool at_end() const { return body_.size() - pos_ < 4; }

 private:
  const std::uint8_t* take(std::size_t size, std::size_t align);

  std::span<const std::uint8_t> body_;
  std::string what_;
  std::size_t pos_ = 0;
  std::size_t max_align_ = 8;
  bool swap_ = false;
};

}  // namespace hydestoc::record
