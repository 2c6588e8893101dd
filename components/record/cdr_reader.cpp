#include "components/record/cdr_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstring>

#include "sim/base/input_error.h"

namespace hydestoc::record {
namespace {

// The encapsulation identifiers of plain CDR (RTPS 2.3 §10.5, XTypes 1.3).
constexpr std::uint16_t kCdrBe = 0x0000, kCdrLe = 0x0001, kCdr2Be = 0x0006, kCdr2Le = 0x0007;

template <typename T>
T byteswap(T v) {
  std::uint8_t b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  std::reverse(b, b + sizeof(T));
  std::memcpy(&v, b, sizeof(T));
  return v;
}

}  // namespace

CdrReader::CdrReader(std::span<const std::uint8_t> bytes, std::string what)
    : what_(std::move(what)) {
  if (bytes.size() < 4)
    throw InputError(fmt::format("{}: {} bytes, shorter than the CDR header", what_, bytes.size()));
  const auto id = static_cast<std::uint16_t>(bytes[0] << 8 | bytes[1]);
  if (id != kCdrBe && id != kCdrLe && id != kCdr2Be && id != kCdr2Le)
    throw InputError(fmt::format("{}: encapsulation 0x{:04x}, expected plain CDR", what_, id));
  const bool little = id == kCdrLe || id == kCdr2Le;
  swap_ = little != (std::endian::native == std::endian::little);
  max_align_ = (id == kCdr2Be || id == kCdr2Le) ? 4 : 8;
  body_ = bytes.subspan(4);
}

const std::uint8_t* CdrReader::take(std::size_t size, std::size_t align) {
  align = std::min(align, max_align_);
  const std::size_t at = (pos_ + align - 1) / align * align;
  if (at + size > body_.size())
    throw InputError(fmt::format("{}: ends at byte {} inside a field", what_, body_.size() + 4));
  pos_ = at + size;
  return body_.data() + at;
}

#define HYDESTOC_CDR_PRIMITIVE(Name, T)                     \
  T CdrReader::Name() {                                     \
    T v;                                                    \
    std::memcpy(&v, take(sizeof(T), sizeof(T)), sizeof(T)); \
    return swap_ ? byteswap(v) : v;                         \
  }
HYDESTOC_CDR_PRIMITIVE(u8, std::uint8_t)
HYDESTOC_CDR_PRIMITIVE(u32, std::uint32_t)
HYDESTOC_CDR_PRIMITIVE(i32, std::int32_t)
HYDESTOC_CDR_PRIMITIVE(u64, std::uint64_t)
HYDESTOC_CDR_PRIMITIVE(i64, std::int64_t)
HYDESTOC_CDR_PRIMITIVE(f64, double)
#undef HYDESTOC_CDR_PRIMITIVE

bool CdrReader::boolean() {
  const std::uint8_t v = u8();
  if (v > 1)
    throw InputError(fmt::format("{}: a boolean of {} at byte {}", what_, v, pos_ + 3));
  return v == 1;
}

std::string CdrReader::text(std::uint32_t bound) {
  const std::uint32_t length = u32();
  if (length == 0 || length > bound + 1)
    throw InputError(
        fmt::format("{}: a string of length {} where at most {} fit", what_, length, bound));
  const auto* chars = reinterpret_cast<const char*>(take(length, 1));
  if (chars[length - 1] != '\0')
    throw InputError(fmt::format("{}: a string without its NUL", what_));
  return std::string(chars, length - 1);
}

void CdrReader::finish() const {
  // Cyclone pads the body to a multiple of 4 (the header's options say how
  // much; the padding is zero either way).
  if (!at_end())
    throw InputError(fmt::format("{}: {} bytes after the last field", what_, body_.size() - pos_));
}

}  // namespace hydestoc::record
