#pragma once

#include <netinet/in.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "daq/relaxed_counter.h"
#include "daq/udp_datagram.h"

namespace hil::daq {

struct UdpLinkConfig {
    std::string local_address = "127.0.0.1";    // IPv4 address to bind
    std::uint16_t local_port = 0;               // 0 = any free port; see UdpLink::local_port()
    std::string remote_address = "127.0.0.1";   // where send() goes
    std::uint16_t remote_port = 0;              // 0 = this link only receives
    std::size_t channel_count = 1;              // values per datagram, 1..kMaxDatagramValues
    bool reject_non_finite = true;              // datagrams with NaN/inf values are malformed
    std::size_t max_datagrams_per_poll = 1024;  // bound on one poll()'s work under a flood
};

// A snapshot of the link's counters. Every datagram read is either well-formed (`received`)
// or `malformed`. A well-formed one is then exactly one of:
//   accepted   — its sequence is newer than every one before: it becomes the newest;
//   duplicated — its sequence equals the newest;
//   late       — its sequence is older than the newest (out of order): dropped.
// `lost` adds up the forward gaps: accepting sequence s after newest n adds s − n − 1. A
// reordered datagram is thus counted in `lost` when the gap opens and in `late` when it
// arrives (to the controller it was missing when needed). Gaps before the first datagram are
// not counted.
struct UdpLinkCounters {
    std::uint64_t sent = 0;
    std::uint64_t send_failed = 0;  // socket full, no remote, or wrong value count
    std::uint64_t received = 0;
    std::uint64_t accepted = 0;
    std::uint64_t lost = 0;
    std::uint64_t late = 0;
    std::uint64_t duplicated = 0;
    std::uint64_t malformed = 0;
    std::uint64_t receive_errors = 0;  // recv() failures other than "nothing to read"
};

// One end of the split HIL link: a non-blocking UDP socket. The plant node sends its sensor
// values and polls for the command; the controller node does the reverse (two links, or one
// link per node with the two remotes crossed). Any sender reaching the bound address is heard.
// Buffers are allocated in the constructor; send() and poll() do not allocate and never block.
// One thread uses the link; counters() may be read from any thread.
class UdpLink {
  public:
    // Throws std::invalid_argument for a bad configuration, std::system_error when the socket
    // cannot be created or bound (the message names the address and port).
    explicit UdpLink(const UdpLinkConfig& config);
    ~UdpLink();
    UdpLink(const UdpLink&) = delete;
    UdpLink& operator=(const UdpLink&) = delete;

    std::uint16_t local_port() const noexcept { return local_port_; }
    std::size_t channel_count() const noexcept { return config_.channel_count; }

    // Sends one datagram; false (and send_failed counted) if it could not be handed to the
    // kernel right now or values.size() != channel_count.
    bool send(std::uint64_t sequence, std::span<const double> values) noexcept;

    // Reads every datagram waiting (at most max_datagrams_per_poll) and keeps the newest
    // valid one. Returns how many were accepted (0: nothing new this period).
    std::size_t poll() noexcept;

    // Blocks until a datagram is waiting to be read or `timeout` has passed (ppoll(2)): a node
    // waiting for its peer's datagram. False on timeout, on a signal (EINTR) and on error.
    // Reads nothing; never allocates.
    bool wait_readable(std::chrono::nanoseconds timeout) const noexcept;

    bool has_newest() const noexcept { return has_newest_; }
    std::uint64_t newest_sequence() const noexcept { return newest_sequence_; }
    // The newest accepted values; the span is valid until the next poll().
    std::span<const double> newest() const noexcept { return newest_; }
    DatagramError last_malformed() const noexcept { return last_malformed_; }

    UdpLinkCounters counters() const noexcept;

  private:
    void handle(std::span<const std::uint8_t> datagram) noexcept;

    UdpLinkConfig config_;
    int fd_ = -1;
    std::uint16_t local_port_ = 0;
    sockaddr_in remote_{};
    bool has_remote_ = false;
    std::vector<std::uint8_t> tx_;
    std::vector<std::uint8_t> rx_;  // one maximal UDP payload
    std::vector<double> scratch_;
    std::vector<double> newest_;
    std::uint64_t newest_sequence_ = 0;
    bool has_newest_ = false;
    DatagramError last_malformed_ = DatagramError::ok;
    RelaxedCounter sent_, send_failed_, received_, accepted_, lost_, late_, duplicated_, malformed_,
        receive_errors_;
};

}  // namespace hil::daq
