// libFuzzer target: arbitrary bytes as a received HILB datagram, decoded under a fixed key for
// every value count the link uses (and a few more), with and without refusing non-finite values.
// The first input byte picks the mode: even, the bytes as they come (an attacker without the key:
// nothing may be accepted); odd, the rest of the input with its last 32 bytes replaced by the true
// tag, so the checks after the tag (non-finite values, the values' decoding) are reached too. An
// accepted datagram must encode back to the same bytes; a refused one must leave the values alone.
#include <sodium.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "daq/udp_datagram.h"

namespace {

const hil::daq::LinkKey kKey = [] {
    hil::daq::LinkKey k{};
    for (std::size_t i = 0; i < k.size(); ++i) k[i] = static_cast<std::uint8_t>(7 * i + 1);
    return k;
}();
constexpr double kUntouched = -123.0;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const bool retag = (data[0] & 1) != 0;
    std::vector<std::uint8_t> bytes(data + 1, data + size);
    if (retag && bytes.size() >= hil::daq::kDatagramTagSize) {
        const std::size_t body = bytes.size() - hil::daq::kDatagramTagSize;
        crypto_auth(bytes.data() + body, bytes.data(), body, kKey.data());
    }
    std::vector<double> values;
    std::vector<std::uint8_t> again;
    for (std::size_t count : {0, 1, 5, 6, 8, 1024}) {
        for (bool reject : {false, true}) {
            values.assign(count, kUntouched);
            const auto r = hil::daq::decode_datagram(kKey, bytes, values, reject);
            if (r.error != hil::daq::DatagramError::ok) {
                for (double v : values) {
                    if (std::memcmp(&v, &kUntouched, sizeof v) != 0) __builtin_trap();  // written
                }
                continue;
            }
            if (!retag) __builtin_trap();  // accepted bytes whose tag nobody computed
            again.assign(hil::daq::datagram_size(count), 0);
            const auto e = hil::daq::encode_datagram(kKey, r.session, r.sequence, values, again);
            if (e.error != hil::daq::DatagramError::ok || e.size != bytes.size() ||
                std::memcmp(again.data(), bytes.data(), bytes.size()) != 0) {
                __builtin_trap();  // decode and encode disagree
            }
        }
    }
    return 0;
}
