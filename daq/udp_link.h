#pragma once

#include <netinet/in.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "daq/relaxed_counter.h"
#include "daq/udp_datagram.h"

namespace hil::daq {

// A plausible interval for one received value (a card channel's volt range).
struct ValueRange {
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
};

struct UdpLinkConfig {
    std::string local_address = "127.0.0.1";   // IPv4 address to bind
    std::uint16_t local_port = 0;              // 0 = any free port; see UdpLink::local_port()
    std::string remote_address = "127.0.0.1";  // the peer: the only sender heard, where send() goes
    std::uint16_t remote_port = 0;             // the peer's port (required)
    std::size_t send_count = 1;                // values per datagram sent, 1..kMaxDatagramValues
    std::size_t receive_count = 1;             // values per datagram received
    LinkKey key{};                             // every datagram is tagged and checked under it
    std::uint64_t session = 0;  // sent and expected; 0 = take it from the first authentic datagram
    // Accept a sequence only up to this far beyond the newest (0 = any); see set_sequence_limit.
    std::uint64_t sequence_window = 0;
    std::vector<ValueRange> receive_ranges;     // per value; empty = any (finite, see below)
    bool reject_non_finite = true;              // datagrams with NaN/inf values are malformed
    std::size_t max_datagrams_per_poll = 1024;  // bound on one poll()'s work under a flood
};

// A snapshot of the link's counters. Every datagram read from the peer's address and port is
// exactly one of malformed (bad framing), bad_mac (not tagged under the key), wrong_session
// (authentic, another run's session) or `received`. A received one is then exactly one of:
//   implausible   — a value outside its receive range (e.g. 1e300 V on a ±10 V card): dropped;
//   accepted      — newer than every one before, within the window;
//   duplicated    — its sequence equals the newest;
//   late          — its sequence is older than the newest (out of order): dropped;
//   out_of_window — a jump beyond sequence_window or the sequence limit: dropped.
// `lost` adds up the forward gaps of accepted sequences (s after newest n adds s − n − 1).
// `foreign` counts datagrams from any other address or port, which the kernel keeps from the
// link (its socket is connected to the peer) and a second socket on the same port only counts.
// `unreachable` counts the peer's ICMP "port unreachable" (nobody listening there yet, or now).
struct UdpLinkCounters {
    std::uint64_t sent = 0;
    std::uint64_t send_failed = 0;  // socket full, unreachable, or wrong value count
    std::uint64_t received = 0;
    std::uint64_t accepted = 0;
    std::uint64_t lost = 0;
    std::uint64_t late = 0;
    std::uint64_t duplicated = 0;
    std::uint64_t malformed = 0;
    std::uint64_t bad_mac = 0;
    std::uint64_t wrong_session = 0;
    std::uint64_t out_of_window = 0;
    std::uint64_t implausible = 0;
    std::uint64_t foreign = 0;
    std::uint64_t unreachable = 0;
    std::uint64_t receive_errors = 0;  // recv() failures other than "nothing to read"
};

// One node's end of the split HIL link: a non-blocking UDP socket bound to the local address
// and connected to the peer's, so only the peer's datagrams reach it; each one tagged with
// libsodium's crypto_auth under the shared key and carrying the run's session id. The plant node
// sends its sensor values and receives the command; the controller node the reverse.
// Buffers are allocated in the constructor; send() and poll() do not allocate and never block.
// One thread uses the link; counters() may be read from any thread.
class UdpLink {
  public:
    // Throws std::invalid_argument for a bad configuration, std::system_error when the socket
    // cannot be created, bound or connected (the message names the address and port).
    explicit UdpLink(const UdpLinkConfig& config);
    ~UdpLink();
    UdpLink(const UdpLink&) = delete;
    UdpLink& operator=(const UdpLink&) = delete;

    std::uint16_t local_port() const noexcept { return local_port_; }
    std::size_t send_count() const noexcept { return config_.send_count; }
    std::uint64_t session() const noexcept { return session_; }

    // Sends one datagram; false (and send_failed counted) if it could not be handed to the
    // kernel right now, values.size() != send_count, or no session is known yet.
    bool send(std::uint64_t sequence, std::span<const double> values) noexcept;

    // Reads every datagram waiting (at most max_datagrams_per_poll) and keeps the newest
    // valid one. Returns how many were accepted (0: nothing new this period).
    std::size_t poll() noexcept;

    // No sequence above `limit` is accepted from now on (the plant: a command can only answer a
    // frame already sent), on top of sequence_window.
    void set_sequence_limit(std::uint64_t limit) noexcept { limit_ = limit; }

    // Blocks until a datagram is waiting to be read or `timeout` has passed (ppoll(2)): a node
    // waiting for its peer's datagram. False on timeout, on a signal (EINTR) and on error.
    // Reads nothing; never allocates.
    bool wait_readable(std::chrono::nanoseconds timeout) const noexcept;

    bool has_newest() const noexcept { return has_newest_; }
    std::uint64_t newest_sequence() const noexcept { return newest_sequence_; }
    // The newest accepted values; the span is valid until the next poll().
    std::span<const double> newest() const noexcept { return newest_; }
    // When the last plausible datagram of the session (received, not implausible) reached this
    // host: CLOCK_MONOTONIC ns, from the kernel's receive timestamp; 0 before the first.
    std::int64_t last_arrival_ns() const noexcept { return last_arrival_ns_; }

    UdpLinkCounters counters() const noexcept;

  private:
    void handle(std::span<const std::uint8_t> datagram, std::int64_t arrival_ns) noexcept;
    void drain_foreign() noexcept;

    UdpLinkConfig config_;
    int fd_ = -1;
    int foreign_fd_ = -1;  // unconnected, same port: takes what is not the peer's, to count it
    std::uint16_t local_port_ = 0;
    std::uint64_t session_ = 0;
    std::uint64_t limit_ = std::numeric_limits<std::uint64_t>::max();
    std::vector<std::uint8_t> tx_;
    std::vector<std::uint8_t> rx_;  // one maximal UDP payload
    std::vector<double> scratch_;
    std::vector<double> newest_;
    std::uint64_t newest_sequence_ = 0;
    std::int64_t last_arrival_ns_ = 0;
    bool has_newest_ = false;
    RelaxedCounter sent_, send_failed_, received_, accepted_, lost_, late_, duplicated_, malformed_,
        bad_mac_, wrong_session_, out_of_window_, implausible_, foreign_, unreachable_,
        receive_errors_;
};

}  // namespace hil::daq
