// UdpLink over loopback: counters for lost, duplicated, late and malformed datagrams, crafted
// byte by byte and sent from a plain socket at the link's peer port; what the link refuses (a
// wrong tag, another session, a sequence jump past the window or the limit, implausible values,
// a foreign sender); the poll bound; no allocation in send/poll.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <QtTest>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <system_error>
#include <thread>
#include <vector>

#include "alloc_counter.h"
#include "daq/udp_link.h"
#include "test_support.h"

using namespace hil::daq;
using hil::test::error_of;

namespace {

const LinkKey kKey = [] {
    LinkKey k{};
    k.fill(0x5c);
    k[0] = 1;
    return k;
}();
constexpr std::uint64_t kSession = 77;

// A plain UDP socket on a port of its own on 127.0.0.1, sending arbitrary bytes to a port there:
// the link's peer (when the link is connected to its port) or a foreign sender.
class RawSender {
  public:
    RawSender() : fd_(::socket(AF_INET, SOCK_DGRAM, 0)) {
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        socklen_t length = sizeof a;
        ::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a);
        ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &length);
        port_ = ntohs(a.sin_port);
    }
    ~RawSender() { ::close(fd_); }
    std::uint16_t port() const { return port_; }
    bool send(std::uint16_t to_port, const std::vector<std::uint8_t>& bytes) const {
        sockaddr_in to{};
        to.sin_family = AF_INET;
        to.sin_port = htons(to_port);
        to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        return ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to),
                        sizeof to) == static_cast<ssize_t>(bytes.size());
    }

  private:
    int fd_;
    std::uint16_t port_ = 0;
};

// Two distinct ports nobody uses right now, for a pair of links that connect to each other.
std::pair<std::uint16_t, std::uint16_t> two_free_ports() {
    std::uint16_t a = 0, b = 0;
    {
        const RawSender first, second;  // both held at once, so they differ
        a = first.port();
        b = second.port();
    }
    return {a, b};
}

std::vector<std::uint8_t> datagram(std::uint64_t seq, const std::vector<double>& values,
                                   std::uint64_t session = kSession, const LinkKey& key = kKey) {
    std::vector<std::uint8_t> bytes(datagram_size(values.size()));
    encode_datagram(key, session, seq, values, bytes);
    return bytes;
}

std::uint64_t datagrams_read(const UdpLinkCounters& c) {
    return c.received + c.malformed + c.bad_mac + c.wrong_session + c.foreign;
}

// Polls until `total` datagrams (well-formed or not) have been read, or 2 s have passed.
void poll_until(UdpLink& link, std::uint64_t total) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (std::chrono::steady_clock::now() < deadline) {
        link.poll();
        if (datagrams_read(link.counters()) >= total) return;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
}

// A link receiving `channels` values, connected to `peer`'s port.
UdpLinkConfig receiver(std::size_t channels, const RawSender& peer) {
    UdpLinkConfig config;
    config.receive_count = channels;
    config.send_count = channels;
    config.remote_port = peer.port();
    config.key = kKey;
    config.session = kSession;
    return config;
}

}  // namespace

class TestUdpLink : public QObject {
    Q_OBJECT

  private slots:
    void twoLinksTalk() {
        const auto [pa, pb] = two_free_ports();
        UdpLinkConfig plant_config;
        plant_config.local_port = pa;
        plant_config.remote_port = pb;
        plant_config.send_count = 2;
        plant_config.receive_count = 1;
        plant_config.key = kKey;
        plant_config.session = kSession;
        UdpLinkConfig controller_config = plant_config;
        controller_config.local_port = pb;
        controller_config.remote_port = pa;
        controller_config.send_count = 1;
        controller_config.receive_count = 2;
        controller_config.session = 0;
        UdpLink plant(plant_config);
        UdpLink controller(controller_config);

        const double values[2] = {0.25, -1.5e6};
        QVERIFY(!controller.send(1, std::span<const double>(values, 1)));  // no session yet
        QVERIFY(plant.send(7, values));
        poll_until(controller, 1);
        QVERIFY(controller.has_newest());
        QCOMPARE(controller.session(), kSession);
        QCOMPARE(controller.newest_sequence(), std::uint64_t{7});
        QCOMPARE(controller.newest()[0], 0.25);
        QCOMPARE(controller.newest()[1], -1.5e6);
        QVERIFY(controller.last_arrival_ns() > 0);
        const double u = 0.5;
        QVERIFY(controller.send(7, std::span<const double>(&u, 1)));
        poll_until(plant, 1);
        QCOMPARE(plant.newest()[0], 0.5);
        QCOMPARE(plant.counters().sent, std::uint64_t{1});
        QCOMPARE(controller.counters().accepted, std::uint64_t{1});
        QCOMPARE(controller.poll(), std::size_t{0});  // nothing new
    }

    void countsLostDuplicatedLateAndMalformed() {
        const RawSender raw;
        UdpLink link(receiver(2, raw));
        auto bad_magic = datagram(9, {1.0, 2.0});
        bad_magic[0] = 'X';
        const std::vector<std::vector<std::uint8_t>> sequence = {
            datagram(1, {1.0, 1.5}),
            datagram(2, {2.0, 2.5}),
            datagram(5, {5.0, 5.5}),  // 3 and 4 lost
            datagram(5, {5.0, 5.5}),  // duplicate
            datagram(3, {3.0, 3.5}),  // late
            {'x', 'y', 'z'},          // garbage
            bad_magic,
            datagram(10, {1.0, 2.0, 3.0}),  // wrong count
            datagram(11, {std::numeric_limits<double>::quiet_NaN(), 0.0}),
            datagram(6, {6.0, 6.5}),
            datagram(4, {4.0, 4.5}),  // late
        };
        for (const auto& bytes : sequence) QVERIFY(raw.send(link.local_port(), bytes));
        poll_until(link, sequence.size());

        const UdpLinkCounters c = link.counters();
        QCOMPARE(c.received, std::uint64_t{7});
        QCOMPARE(c.malformed, std::uint64_t{4});
        QCOMPARE(c.accepted, std::uint64_t{4});  // 1, 2, 5, 6
        QCOMPARE(c.lost, std::uint64_t{2});
        QCOMPARE(c.duplicated, std::uint64_t{1});
        QCOMPARE(c.late, std::uint64_t{2});
        QCOMPARE(c.receive_errors, std::uint64_t{0});
        QCOMPARE(link.newest_sequence(), std::uint64_t{6});
        QCOMPARE(link.newest()[0], 6.0);
        QCOMPARE(link.newest()[1], 6.5);

        QVERIFY(raw.send(link.local_port(), datagram(9, {9.0, 9.5})));  // gap 7, 8
        poll_until(link, sequence.size() + 1);
        QCOMPARE(link.counters().lost, std::uint64_t{4});
        QCOMPARE(link.newest()[0], 9.0);
    }

    void refusesWhatIsNotThePeersOwn() {
        const RawSender raw, stranger;
        UdpLinkConfig config = receiver(2, raw);
        config.sequence_window = 100;
        config.receive_ranges = {{-10.0, 10.0}, {0.0, 10.0}};
        UdpLink link(config);
        LinkKey other_key = kKey;
        other_key[5] ^= 1;
        auto tampered = datagram(3, {1.0, 2.0});
        tampered[30] ^= 0x04;
        const std::vector<std::vector<std::uint8_t>> refused = {
            datagram(2, {1.0, 1.0}, kSession, other_key),  // bad_mac
            tampered,                                      // bad_mac
            datagram(2, {1.0, 1.0}, kSession + 1),         // wrong_session
            datagram(3, {1e300, 1.0}),                     // implausible
            datagram(3, {1.0, -0.5}),                      // implausible: below 0 V
        };
        QVERIFY(raw.send(link.local_port(), datagram(1, {1.0, 1.0})));
        for (const auto& bytes : refused) QVERIFY(raw.send(link.local_port(), bytes));
        QVERIFY(raw.send(link.local_port(), datagram(std::uint64_t{1} << 62, {1.0, 1.0})));
        QVERIFY(raw.send(link.local_port(), datagram(102, {1.0, 1.0})));     // 101 past 1: too far
        QVERIFY(stranger.send(link.local_port(), datagram(2, {1.0, 1.0})));  // authentic, foreign
        QVERIFY(raw.send(link.local_port(), datagram(101, {10.0, 10.0})));   // the edge: taken
        poll_until(link, 10);
        const UdpLinkCounters c = link.counters();
        QCOMPARE(c.bad_mac, std::uint64_t{2});
        QCOMPARE(c.wrong_session, std::uint64_t{1});
        QCOMPARE(c.implausible, std::uint64_t{2});
        QCOMPARE(c.out_of_window, std::uint64_t{2});
        QCOMPARE(c.foreign, std::uint64_t{1});
        QCOMPARE(c.accepted, std::uint64_t{2});
        QCOMPARE(link.newest_sequence(), std::uint64_t{101});
        link.set_sequence_limit(150);
        QVERIFY(raw.send(link.local_port(), datagram(151, {1.0, 1.0})));
        QVERIFY(raw.send(link.local_port(), datagram(150, {1.0, 1.0})));
        poll_until(link, 12);
        QCOMPARE(link.counters().out_of_window, std::uint64_t{3});
        QCOMPARE(link.newest_sequence(), std::uint64_t{150});
    }

    // A peer already sending when the link opens (a plant started before its controller): none
    // of its datagrams is counted foreign. Bound before it was connected, the link's twin
    // socket took those that came in between: node_split_netns saw one.
    void aPeerSendingBeforeTheLinkOpensIsNeverForeign() {
        const RawSender peer;
        const std::uint16_t port = two_free_ports().first;
        std::atomic<bool> stop{false}, sending{false};
        std::thread blast([&] {
            const std::vector<std::uint8_t> bytes = datagram(1, {0.5});
            while (!stop.load(std::memory_order_relaxed)) {
                peer.send(port, bytes);
                sending.store(true, std::memory_order_relaxed);
            }
        });
        while (!sending.load()) std::this_thread::yield();
        // 200 opens at least, and on until one has read (on a loaded machine the sender can be
        // descheduled through all 200: seen once under ASan with the suite running beside it).
        std::uint64_t foreign = 0, read = 0;
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
        for (int k = 0; k < 200 || (read == 0 && std::chrono::steady_clock::now() < deadline);
             ++k) {
            UdpLinkConfig config = receiver(1, peer);
            config.local_port = port;
            UdpLink link(config);
            link.poll();
            foreign += link.counters().foreign;
            read += datagrams_read(link.counters());
        }
        stop.store(true);
        blast.join();
        QVERIFY2(read > 0, "the peer's datagrams must reach the links");
        QCOMPARE(foreign, std::uint64_t{0});
    }

    void noOtherSocketCanTakeThePort() {
        const RawSender raw;
        UdpLink link(receiver(1, raw));
        const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
        const int one = 1;
        ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_port = htons(link.local_port());
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        const int bound = ::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a);
        const int error = errno;
        ::close(fd);
        QCOMPARE(bound, -1);
        QCOMPARE(error, EADDRINUSE);
    }

    void nonFiniteAcceptedWhenAllowed() {
        const RawSender raw;
        UdpLinkConfig config = receiver(1, raw);
        config.reject_non_finite = false;
        UdpLink link(config);
        QVERIFY(
            raw.send(link.local_port(), datagram(1, {std::numeric_limits<double>::infinity()})));
        poll_until(link, 1);
        QCOMPARE(link.counters().accepted, std::uint64_t{1});
        QVERIFY(std::isinf(link.newest()[0]));
    }

    void pollIsBounded() {
        const RawSender raw;
        UdpLinkConfig config = receiver(1, raw);
        config.max_datagrams_per_poll = 2;
        UdpLink link(config);
        for (std::uint64_t seq = 1; seq <= 5; ++seq) {
            QVERIFY(raw.send(link.local_port(), datagram(seq, {static_cast<double>(seq)})));
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        QCOMPARE(link.poll(), std::size_t{2});
        QCOMPARE(link.poll(), std::size_t{2});
        QCOMPARE(link.poll(), std::size_t{1});
        QCOMPARE(link.newest()[0], 5.0);
    }

    void garbageFromTheNetwork() {
        const RawSender raw;
        UdpLink link(receiver(3, raw));
        std::mt19937_64 rng(99);
        for (int i = 0; i < 300; ++i) {
            std::vector<std::uint8_t> bytes(rng() % 200);
            for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
            QVERIFY(raw.send(link.local_port(), bytes));
            if (i % 50 == 49) poll_until(link, static_cast<std::uint64_t>(i + 1));
        }
        poll_until(link, 300);
        QCOMPARE(link.counters().malformed, std::uint64_t{300});
        QVERIFY(!link.has_newest());
    }

    void sendFailures() {
        const RawSender raw;
        UdpLinkConfig config = receiver(2, raw);
        config.session = 0;
        UdpLink no_session(config);
        const double two[2] = {1.0, 2.0};
        QVERIFY(!no_session.send(1, two));
        UdpLink sender(receiver(2, raw));
        const double three[3] = {1.0, 2.0, 3.0};
        QVERIFY(!sender.send(1, three));
        QCOMPARE(no_session.counters().send_failed, std::uint64_t{1});
        QCOMPARE(sender.counters().send_failed, std::uint64_t{1});
        QCOMPARE(sender.counters().sent, std::uint64_t{0});
    }

    void sendAndPollDoNotAllocate() {
        const auto [pa, pb] = two_free_ports();
        UdpLinkConfig ca;
        ca.local_port = pa;
        ca.remote_port = pb;
        ca.send_count = ca.receive_count = 5;
        ca.key = kKey;
        ca.session = kSession;
        UdpLinkConfig cb = ca;
        cb.local_port = pb;
        cb.remote_port = pa;
        UdpLink a(ca), b(cb);
        const double values[5] = {1, 2, 3, 4, 5};
        std::uint64_t allocations = 0;
        {
            hil::test::AllocationCounter counter;
            for (std::uint64_t seq = 1; seq <= 200; ++seq) {
                a.send(seq, values);
                b.poll();
            }
            allocations = counter.count();
        }
        QCOMPARE(allocations, std::uint64_t{0});
        poll_until(b, 200);
        QCOMPARE(b.counters().received, std::uint64_t{200});
    }

    void configurationErrors() {
        const RawSender raw;
        UdpLinkConfig config = receiver(2, raw);
        config.local_address = "localhost";
        std::string e = error_of([&] { UdpLink link(config); });
        QVERIFY2(e.find("'localhost'") != std::string::npos, e.c_str());

        config = receiver(0, raw);
        e = error_of([&] { UdpLink link(config); });
        QVERIFY2(e.find("_count = 0") != std::string::npos, e.c_str());

        config = receiver(1, raw);
        config.remote_port = 0;
        e = error_of([&] { UdpLink link(config); });
        QVERIFY2(e.find("remote_port") != std::string::npos, e.c_str());

        UdpLink first(receiver(1, raw));
        config = receiver(1, raw);
        config.local_port = first.local_port();
        bool threw = false;
        try {
            UdpLink second(config);
        } catch (const std::system_error& error) {
            threw = true;
            const std::string what = error.what();
            QVERIFY2(what.find(std::to_string(first.local_port())) != std::string::npos,
                     what.c_str());
            QCOMPARE(error.code().value(), EADDRINUSE);
        }
        QVERIFY(threw);
    }
};

QTEST_GUILESS_MAIN(TestUdpLink)
#include "tst_daq_udp_link.moc"
