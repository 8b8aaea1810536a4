#include "daq/udp_datagram.h"

#include <sodium.h>

#include <bit>
#include <cmath>
#include <limits>

namespace hil::daq {

static_assert(std::numeric_limits<double>::is_iec559, "the wire format carries IEEE-754 doubles");
static_assert(kLinkKeyBytes == crypto_auth_KEYBYTES && kDatagramTagSize == crypto_auth_BYTES);

namespace {

template <class U>
void put_le(std::uint8_t* p, U value) noexcept {
    for (std::size_t i = 0; i < sizeof(U); ++i) p[i] = static_cast<std::uint8_t>(value >> (8 * i));
}

template <class U>
U get_le(const std::uint8_t* p) noexcept {
    U value = 0;
    for (std::size_t i = 0; i < sizeof(U); ++i) value |= static_cast<U>(U{p[i]} << (8 * i));
    return value;
}

}  // namespace

std::string_view to_string(DatagramError error) noexcept {
    switch (error) {
        case DatagramError::ok:
            return "ok";
        case DatagramError::too_short:
            return "too short for the header and the tag";
        case DatagramError::bad_magic:
            return "wrong magic (not HILB)";
        case DatagramError::bad_version:
            return "unsupported version";
        case DatagramError::count_mismatch:
            return "value count differs from the expected one";
        case DatagramError::truncated:
            return "truncated (fewer bytes than the count needs)";
        case DatagramError::oversized:
            return "trailing bytes after the tag";
        case DatagramError::bad_mac:
            return "the authentication tag does not match (wrong key or altered bytes)";
        case DatagramError::non_finite:
            return "a value is NaN or infinite";
        case DatagramError::buffer_too_small:
            return "output buffer too small";
        case DatagramError::too_many_values:
            return "too many values for one datagram";
    }
    return "unknown datagram error";
}

EncodeResult encode_datagram(const LinkKey& key, std::uint64_t session, std::uint64_t sequence,
                             std::span<const double> values, std::span<std::uint8_t> out) noexcept {
    if (values.size() > kMaxDatagramValues) return {DatagramError::too_many_values, 0};
    const std::size_t size = datagram_size(values.size());
    if (out.size() < size) return {DatagramError::buffer_too_small, 0};
    std::uint8_t* p = out.data();
    for (std::size_t i = 0; i < kDatagramMagic.size(); ++i) p[i] = kDatagramMagic[i];
    put_le<std::uint16_t>(p + 4, kDatagramVersion);
    put_le<std::uint16_t>(p + 6, static_cast<std::uint16_t>(values.size()));
    put_le<std::uint64_t>(p + 8, session);
    put_le<std::uint64_t>(p + 16, sequence);
    std::uint8_t* v = p + kDatagramHeaderSize;
    for (double value : values) {
        put_le<std::uint64_t>(v, std::bit_cast<std::uint64_t>(value));
        v += 8;
    }
    const std::size_t body = size - kDatagramTagSize;
    crypto_auth(p + body, p, body, key.data());
    return {DatagramError::ok, size};
}

DecodeResult decode_datagram(const LinkKey& key, std::span<const std::uint8_t> in,
                             std::span<double> values_out, bool reject_non_finite) noexcept {
    if (in.size() < kDatagramHeaderSize + kDatagramTagSize) return {DatagramError::too_short};
    const std::uint8_t* p = in.data();
    for (std::size_t i = 0; i < kDatagramMagic.size(); ++i) {
        if (p[i] != kDatagramMagic[i]) return {DatagramError::bad_magic};
    }
    if (get_le<std::uint16_t>(p + 4) != kDatagramVersion) return {DatagramError::bad_version};
    const std::size_t count = get_le<std::uint16_t>(p + 6);
    if (count != values_out.size()) return {DatagramError::count_mismatch};
    const std::size_t size = datagram_size(count);
    if (in.size() < size) return {DatagramError::truncated};
    if (in.size() > size) return {DatagramError::oversized};
    const std::size_t body = size - kDatagramTagSize;
    if (crypto_auth_verify(p + body, p, body, key.data()) != 0) return {DatagramError::bad_mac};
    const std::uint8_t* values = p + kDatagramHeaderSize;
    if (reject_non_finite) {
        for (std::size_t i = 0; i < count; ++i) {
            if (!std::isfinite(std::bit_cast<double>(get_le<std::uint64_t>(values + 8 * i)))) {
                return {DatagramError::non_finite};
            }
        }
    }
    for (std::size_t i = 0; i < count; ++i) {
        values_out[i] = std::bit_cast<double>(get_le<std::uint64_t>(values + 8 * i));
    }
    return {DatagramError::ok, get_le<std::uint64_t>(p + 8), get_le<std::uint64_t>(p + 16)};
}

}  // namespace hil::daq
