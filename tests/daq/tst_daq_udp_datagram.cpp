// The HILB datagram: wire layout, round trip, the tag, each kind of rejection, random garbage.
#include <QtTest>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "daq/udp_datagram.h"

using namespace hil::daq;

namespace {

const LinkKey kKey = [] {
    LinkKey k{};
    for (std::size_t i = 0; i < k.size(); ++i) k[i] = static_cast<std::uint8_t>(7 * i + 1);
    return k;
}();
constexpr std::uint64_t kSession = 0x1122334455667788ULL;

std::vector<std::uint8_t> encoded(std::uint64_t seq, const std::vector<double>& values,
                                  std::uint64_t session = kSession) {
    std::vector<std::uint8_t> buffer(datagram_size(values.size()));
    const EncodeResult r = encode_datagram(kKey, session, seq, values, buffer);
    if (r.error != DatagramError::ok || r.size != buffer.size()) throw std::runtime_error("encode");
    return buffer;
}

DatagramError decode_error(const std::vector<std::uint8_t>& bytes, std::size_t expected_count,
                           bool reject_non_finite = false) {
    std::vector<double> out(expected_count, -123.0);
    const DecodeResult r = decode_datagram(kKey, bytes, out, reject_non_finite);
    if (r.error != DatagramError::ok) {
        for (double v : out) {
            if (v != -123.0) throw std::runtime_error("output written on error");
        }
    }
    return r.error;
}

}  // namespace

class TestUdpDatagram : public QObject {
    Q_OBJECT

  private slots:
    void wireLayoutIsLittleEndian() {
        const auto bytes = encoded(0x0123456789abcdefULL, {1.0, -2.0});
        QCOMPARE(bytes.size(), std::size_t{24 + 16 + 32});
        const std::uint8_t header[24] = {'H',  'I',  'L',  'B',  0x02, 0x00, 0x02, 0x00,
                                         0x88, 0x77, 0x66, 0x55, 0x44, 0x33, 0x22, 0x11,
                                         0xef, 0xcd, 0xab, 0x89, 0x67, 0x45, 0x23, 0x01};
        for (std::size_t i = 0; i < 24; ++i) QCOMPARE(bytes[i], header[i]);
        const std::uint8_t one[8] = {0, 0, 0, 0, 0, 0, 0xf0, 0x3f};        // 1.0
        const std::uint8_t minus_two[8] = {0, 0, 0, 0, 0, 0, 0x00, 0xc0};  // -2.0
        for (std::size_t i = 0; i < 8; ++i) {
            QCOMPARE(bytes[24 + i], one[i]);
            QCOMPARE(bytes[32 + i], minus_two[i]);
        }
    }

    void theTagCoversEveryByteAndTheKey() {
        const auto good = encoded(42, {1.0, 2.0});
        QCOMPARE(decode_error(good, 2), DatagramError::ok);
        for (std::size_t i = 8; i < good.size(); ++i) {  // session, sequence, values, tag
            auto bad = good;
            bad[i] ^= 0x01;
            QCOMPARE(decode_error(bad, 2), DatagramError::bad_mac);
        }
        LinkKey other = kKey;
        other[31] ^= 0x80;
        std::vector<double> out(2);
        QCOMPARE(decode_datagram(other, good, out).error, DatagramError::bad_mac);
        // The tag is checked before the values: a forged NaN is a bad tag, not a NaN.
        auto forged_nan = encoded(1, {1.0, std::numeric_limits<double>::quiet_NaN()});
        forged_nan[2 * 8 + 24 - 1] ^= 0x01;
        QCOMPARE(decode_error(forged_nan, 2, true), DatagramError::bad_mac);
        std::vector<double> values(2);
        const DecodeResult r = decode_datagram(kKey, encoded(5, {1, 2}, 99), values);
        QCOMPARE(r.session, std::uint64_t{99});
        QCOMPARE(r.sequence, std::uint64_t{5});
    }

    void roundTrip() {
        const std::vector<double> values = {0.0,
                                            -0.0,
                                            -1.5,
                                            3.141592653589793,
                                            1e-300,
                                            std::numeric_limits<double>::denorm_min(),
                                            std::numeric_limits<double>::max(),
                                            -21e6};
        const auto bytes = encoded(987654321987654321ULL, values);
        std::vector<double> out(values.size());
        const DecodeResult r = decode_datagram(kKey, bytes, out, true);
        QCOMPARE(r.error, DatagramError::ok);
        QCOMPARE(r.sequence, std::uint64_t{987654321987654321ULL});
        QCOMPARE(r.session, kSession);
        for (std::size_t i = 0; i < values.size(); ++i) {
            QCOMPARE(std::bit_cast<std::uint64_t>(out[i]), std::bit_cast<std::uint64_t>(values[i]));
        }
        std::vector<double> none;
        QCOMPARE(decode_datagram(kKey, encoded(5, {}), none).error, DatagramError::ok);
    }

    void nonFiniteValuesOnlyRejectedOnRequest() {
        const auto nan = encoded(1, {1.0, std::numeric_limits<double>::quiet_NaN()});
        QCOMPARE(decode_error(nan, 2, false), DatagramError::ok);
        QCOMPARE(decode_error(nan, 2, true), DatagramError::non_finite);
        const auto inf = encoded(1, {-std::numeric_limits<double>::infinity(), 1.0});
        QCOMPARE(decode_error(inf, 2, true), DatagramError::non_finite);
    }

    void rejectsEachMalformedKind() {
        const auto good = encoded(42, {1.0, 2.0, 3.0});
        QCOMPARE(decode_error(good, 3), DatagramError::ok);

        QCOMPARE(decode_error({}, 3), DatagramError::too_short);
        QCOMPARE(decode_error(std::vector<std::uint8_t>(good.begin(), good.begin() + 55), 3),
                 DatagramError::too_short);

        for (std::size_t i = 0; i < 4; ++i) {
            auto bad = good;
            bad[i] ^= 0x20;  // 'h' for 'H' etc.
            QCOMPARE(decode_error(bad, 3), DatagramError::bad_magic);
        }
        for (std::uint8_t version : {std::uint8_t{0}, std::uint8_t{1}, std::uint8_t{3}}) {
            auto bad = good;
            bad[4] = version;
            QCOMPARE(decode_error(bad, 3), DatagramError::bad_version);
        }
        auto high_version = good;
        high_version[5] = 0x01;  // 257
        QCOMPARE(decode_error(high_version, 3), DatagramError::bad_version);

        QCOMPARE(decode_error(good, 2), DatagramError::count_mismatch);
        QCOMPARE(decode_error(good, 4), DatagramError::count_mismatch);
        auto count_says_four = good;
        count_says_four[6] = 4;
        QCOMPARE(decode_error(count_says_four, 4), DatagramError::truncated);

        for (std::size_t cut : {1u, 7u, 8u, 24u}) {
            QCOMPARE(decode_error(std::vector<std::uint8_t>(good.begin(), good.end() - cut), 3),
                     DatagramError::truncated);
        }
        auto longer = good;
        longer.push_back(0);
        QCOMPARE(decode_error(longer, 3), DatagramError::oversized);
    }

    void encodeRejectsWhatDoesNotFit() {
        const std::vector<double> values(3, 1.0);
        std::vector<std::uint8_t> small(datagram_size(3) - 1, 0xAA);
        const EncodeResult r = encode_datagram(kKey, kSession, 1, values, small);
        QCOMPARE(r.error, DatagramError::buffer_too_small);
        QCOMPARE(r.size, std::size_t{0});
        for (std::uint8_t b : small) QCOMPARE(b, std::uint8_t{0xAA});  // untouched

        const std::vector<double> many(kMaxDatagramValues + 1, 0.0);
        std::vector<std::uint8_t> big(datagram_size(many.size()));
        QCOMPARE(encode_datagram(kKey, kSession, 1, many, big).error,
                 DatagramError::too_many_values);
    }

    void errorNamesAreDistinct() {
        std::set<std::string_view> names;
        for (int e = 0; e <= static_cast<int>(DatagramError::too_many_values); ++e) {
            names.insert(to_string(static_cast<DatagramError>(e)));
        }
        QCOMPARE(names.size(), std::size_t{11});
    }

    void garbageNeverCrashes() {
        // Random buffers, half of them with a valid magic/version so the decoder gets past the
        // first checks. Each buffer is a vector of exactly its length, so a read past the end
        // shows under AddressSanitizer.
        std::mt19937_64 rng(2024);
        std::map<DatagramError, int> seen;
        for (int trial = 0; trial < 5000; ++trial) {
            const std::size_t count = rng() % 13;
            const std::size_t expected = rng() % 2 ? count : rng() % 13;
            std::size_t length = rng() % 120;
            if (trial % 2 == 0) length = datagram_size(count) + rng() % 5 - 2;  // near the size
            std::vector<std::uint8_t> bytes(length);
            for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
            if (trial % 2 == 0 && length >= 8) {
                bytes[0] = 'H', bytes[1] = 'I', bytes[2] = 'L', bytes[3] = 'B';
                bytes[4] = 2, bytes[5] = 0;
                bytes[6] = static_cast<std::uint8_t>(count), bytes[7] = 0;
            }
            std::vector<double> out(expected);
            const DecodeResult r = decode_datagram(kKey, bytes, out, trial % 4 == 0);
            ++seen[r.error];
            QVERIFY(r.error != DatagramError::ok);  // random bytes never carry a valid tag
        }
        for (DatagramError e :
             {DatagramError::bad_mac, DatagramError::too_short, DatagramError::bad_magic,
              DatagramError::count_mismatch, DatagramError::truncated, DatagramError::oversized}) {
            QVERIFY2(seen[e] > 0, to_string(e).data());
        }
    }
};

QTEST_GUILESS_MAIN(TestUdpDatagram)
#include "tst_daq_udp_datagram.moc"
