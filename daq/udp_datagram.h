#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace hil::daq {

// The key both nodes of a split HIL run share (libsodium crypto_auth: HMAC-SHA-512-256).
inline constexpr std::size_t kLinkKeyBytes = 32;
using LinkKey = std::array<std::uint8_t, kLinkKeyBytes>;

// The wire format of the split HIL link (the paper's Figure 6 with UDP for the wires).
// All integers and doubles little-endian, encoded byte by byte (no struct memcpy):
//   offset 0       magic    4 bytes  'H' 'I' 'L' 'B'
//   offset 4       version  u16      kDatagramVersion
//   offset 6       count    u16      number of values
//   offset 8       session  u64      the plant node's random id of this run
//   offset 16      sequence u64      the plant's period the values belong to (or answer)
//   offset 24      values   count × IEEE-754 binary64
//   offset 24+8·count  tag  32 bytes crypto_auth (HMAC-SHA-512-256) of all bytes before it
// A datagram is exactly datagram_size(count) bytes.
inline constexpr std::array<std::uint8_t, 4> kDatagramMagic = {'H', 'I', 'L', 'B'};
inline constexpr std::uint16_t kDatagramVersion = 2;
inline constexpr std::size_t kDatagramHeaderSize = 24;
inline constexpr std::size_t kDatagramTagSize = 32;
inline constexpr std::size_t kMaxDatagramValues = 1024;  // 8248 bytes: well inside one UDP datagram

constexpr std::size_t datagram_size(std::size_t count) noexcept {
    return kDatagramHeaderSize + 8 * count + kDatagramTagSize;
}

enum class DatagramError : std::uint8_t {
    ok,
    too_short,         // fewer bytes than the header and the tag
    bad_magic,         // not 'HILB'
    bad_version,       // version != kDatagramVersion
    count_mismatch,    // header count differs from the number of values expected
    truncated,         // fewer bytes than the header's count needs
    oversized,         // bytes beyond the header's count
    bad_mac,           // the tag does not authenticate the bytes under the key
    non_finite,        // a value is NaN or ±inf (only when asked to reject them)
    buffer_too_small,  // encode: output buffer shorter than datagram_size(count)
    too_many_values,   // encode: more than kMaxDatagramValues values
};
std::string_view to_string(DatagramError error) noexcept;

struct EncodeResult {
    DatagramError error = DatagramError::ok;
    std::size_t size = 0;  // bytes written when ok
};

struct DecodeResult {
    DatagramError error = DatagramError::ok;
    std::uint64_t session = 0;   // valid when ok
    std::uint64_t sequence = 0;  // valid when ok
};

// Writes the datagram, tagged under `key`, into `out` (the caller's fixed buffer). Never throws
// or allocates.
EncodeResult encode_datagram(const LinkKey& key, std::uint64_t session, std::uint64_t sequence,
                             std::span<const double> values, std::span<std::uint8_t> out) noexcept;

// Parses `in`, expecting exactly values_out.size() values, and checks in this order: too_short,
// bad_magic, bad_version, count_mismatch, truncated, oversized, bad_mac (constant time), then
// (if reject_non_finite) non_finite: no value is looked at before the tag is verified. Reads
// only inside `in`; never throws or allocates. values_out is written only when the result is ok.
DecodeResult decode_datagram(const LinkKey& key, std::span<const std::uint8_t> in,
                             std::span<double> values_out, bool reject_non_finite = false) noexcept;

}  // namespace hil::daq
