#include "daq/udp_link.h"

#include <arpa/inet.h>
#include <poll.h>
#include <sodium.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <system_error>

#include "daq/validation.h"

namespace hil::daq {

namespace {

constexpr std::size_t kMaxUdpPayload = 65536;

sockaddr_in ipv4_address(const std::string& address, std::uint16_t port, const char* role) {
    sockaddr_in sa{};
    sa.sin_family = AF_INET;
    sa.sin_port = htons(port);
    if (::inet_pton(AF_INET, address.c_str(), &sa.sin_addr) != 1) {
        throw std::invalid_argument(std::string("UDP link: ") + role + " address '" + address +
                                    "' is not an IPv4 address in dotted form (e.g. 127.0.0.1)");
    }
    return sa;
}

std::system_error socket_error(const std::string& what) {
    return std::system_error(errno, std::generic_category(), "UDP link: " + what);
}

std::int64_t now_ns(clockid_t clock) noexcept {
    timespec ts{};
    clock_gettime(clock, &ts);
    return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// A datagram socket bound to `local` with SO_REUSEADDR, so that the link's two sockets can
// share the port; the flag is cleared again once both are bound (UdpLink::UdpLink).
int bound_socket(const sockaddr_in& local, const std::string& where) {
    const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd < 0) throw socket_error("socket()");
    const int one = 1;
    if (::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one) != 0 ||
        ::bind(fd, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
        const std::system_error error = socket_error("cannot bind " + where);
        ::close(fd);
        throw error;
    }
    return fd;
}

bool set_flag(int fd, int level, int name, int value) {
    return ::setsockopt(fd, level, name, &value, sizeof value) == 0;
}

}  // namespace

UdpLink::UdpLink(const UdpLinkConfig& config) : config_(config), session_(config.session) {
    for (const auto& [name, count] : {std::pair{"send_count", config_.send_count},
                                      std::pair{"receive_count", config_.receive_count}}) {
        detail::require(count >= 1 && count <= kMaxDatagramValues, "UDP link", name,
                        static_cast<double>(count), "",
                        "[1, " + std::to_string(kMaxDatagramValues) + "]");
    }
    detail::require(config_.max_datagrams_per_poll >= 1, "UDP link", "max_datagrams_per_poll",
                    static_cast<double>(config_.max_datagrams_per_poll), "", "[1, inf)");
    detail::require(config_.remote_port != 0, "UDP link", "remote_port", 0.0, "", "[1, 65535]");
    detail::require(
        config_.receive_ranges.empty() || config_.receive_ranges.size() == config_.receive_count,
        "UDP link", "receive_ranges", static_cast<double>(config_.receive_ranges.size()), "",
        "0 or receive_count");
    if (sodium_init() < 0) throw std::runtime_error("UDP link: libsodium could not be initialised");
    sockaddr_in local = ipv4_address(config_.local_address, config_.local_port, "local");
    const sockaddr_in remote = ipv4_address(config_.remote_address, config_.remote_port, "remote");
    tx_.resize(datagram_size(config_.send_count));
    rx_.resize(kMaxUdpPayload);
    scratch_.resize(config_.receive_count);
    newest_.resize(config_.receive_count);

    const std::string where = config_.local_address + ":" + std::to_string(config_.local_port);
    fd_ = bound_socket(local, where);
    sockaddr_in bound{};
    socklen_t length = sizeof bound;
    if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &length) != 0) {
        const std::system_error error = socket_error("getsockname() after binding " + where);
        ::close(fd_);
        throw error;
    }
    local_port_ = ntohs(bound.sin_port);
    local.sin_port = bound.sin_port;
    // Connected before its twin exists: the kernel then hands this socket the peer's datagrams
    // (the best match) from the first one on. The twin, bound to the same port, gets the rest.
    // (Bound first, a peer already sending, as a plant started before its controller is, had
    // one of its datagrams land in the twin and counted foreign: seen in node_split_netns.)
    const std::string peer = config_.remote_address + ":" + std::to_string(config_.remote_port);
    if (::connect(fd_, reinterpret_cast<const sockaddr*>(&remote), sizeof remote) != 0) {
        const std::system_error error = socket_error("cannot connect " + where + " to " + peer);
        ::close(fd_);
        throw error;
    }
    try {
        foreign_fd_ =
            bound_socket(local, config_.local_address + ":" + std::to_string(local_port_));
    } catch (...) {
        ::close(fd_);
        throw;
    }
    // With SO_REUSEADDR cleared on both, no third socket can bind the port (and so none can
    // take the peer's datagrams).
    if (!set_flag(fd_, SOL_SOCKET, SO_REUSEADDR, 0) ||
        !set_flag(foreign_fd_, SOL_SOCKET, SO_REUSEADDR, 0) ||
        !set_flag(fd_, SOL_SOCKET, SO_TIMESTAMPNS, 1)) {
        const std::system_error error = socket_error("cannot set the options of " + where);
        ::close(fd_);
        ::close(foreign_fd_);
        throw error;
    }
}

UdpLink::~UdpLink() {
    if (fd_ >= 0) ::close(fd_);
    if (foreign_fd_ >= 0) ::close(foreign_fd_);
}

bool UdpLink::send(std::uint64_t sequence, std::span<const double> values) noexcept {
    const EncodeResult encoded = values.size() == config_.send_count && session_ != 0
                                     ? encode_datagram(config_.key, session_, sequence, values, tx_)
                                     : EncodeResult{DatagramError::count_mismatch, 0};
    if (encoded.error != DatagramError::ok) {
        send_failed_.add();
        return false;
    }
    const ssize_t n = ::send(fd_, tx_.data(), encoded.size, MSG_DONTWAIT | MSG_NOSIGNAL);
    if (n != static_cast<ssize_t>(encoded.size)) {
        send_failed_.add();
        return false;
    }
    sent_.add();
    return true;
}

std::size_t UdpLink::poll() noexcept {
    drain_foreign();
    const std::uint64_t accepted_before = accepted_.value();
    // The kernel stamps arrivals on CLOCK_REALTIME; carry them over to CLOCK_MONOTONIC.
    const std::int64_t realtime_to_monotonic = now_ns(CLOCK_MONOTONIC) - now_ns(CLOCK_REALTIME);
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
    for (std::size_t i = 0; i < config_.max_datagrams_per_poll; ++i) {
        iovec io{rx_.data(), rx_.size()};
        msghdr msg{};
        msg.msg_iov = &io;
        msg.msg_iovlen = 1;
        msg.msg_control = control;
        msg.msg_controllen = sizeof control;
        const ssize_t n = ::recvmsg(fd_, &msg, MSG_DONTWAIT);
        if (n < 0) {
            if (errno == EINTR) continue;
            if (errno == ECONNREFUSED) {  // the peer's ICMP port unreachable; more may follow
                unreachable_.add();
                continue;
            }
            if (errno != EAGAIN && errno != EWOULDBLOCK) receive_errors_.add();
            break;
        }
        std::int64_t arrival_ns = 0;
        for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
            if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
                timespec ts{};
                __builtin_memcpy(&ts, CMSG_DATA(c), sizeof ts);
                arrival_ns = static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec +
                             realtime_to_monotonic;
            }
        }
        if (arrival_ns == 0) arrival_ns = now_ns(CLOCK_MONOTONIC);
        handle(std::span<const std::uint8_t>(rx_.data(), static_cast<std::size_t>(n)), arrival_ns);
    }
    return static_cast<std::size_t>(accepted_.value() - accepted_before);
}

void UdpLink::drain_foreign() noexcept {
    for (std::size_t i = 0; i < config_.max_datagrams_per_poll; ++i) {
        const ssize_t n = ::recv(foreign_fd_, rx_.data(), rx_.size(), MSG_DONTWAIT);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) break;
        foreign_.add();
    }
}

bool UdpLink::wait_readable(std::chrono::nanoseconds timeout) const noexcept {
    const long long ns = timeout.count() > 0 ? timeout.count() : 0;
    const timespec ts{static_cast<time_t>(ns / 1'000'000'000),
                      static_cast<long>(ns % 1'000'000'000)};
    pollfd pfd{};
    pfd.fd = fd_;
    pfd.events = POLLIN;
    return ::ppoll(&pfd, 1, &ts, nullptr) == 1 && (pfd.revents & (POLLIN | POLLERR)) != 0;
}

void UdpLink::handle(std::span<const std::uint8_t> datagram, std::int64_t arrival_ns) noexcept {
    const DecodeResult decoded =
        decode_datagram(config_.key, datagram, scratch_, config_.reject_non_finite);
    if (decoded.error == DatagramError::bad_mac) {
        bad_mac_.add();
        return;
    }
    if (decoded.error != DatagramError::ok) {
        malformed_.add();
        return;
    }
    if (session_ == 0) session_ = decoded.session;  // the first authentic datagram names the run
    if (decoded.session != session_) {
        wrong_session_.add();
        return;
    }
    received_.add();
    for (std::size_t i = 0; i < config_.receive_ranges.size(); ++i) {
        const ValueRange& r = config_.receive_ranges[i];
        if (!(scratch_[i] >= r.min && scratch_[i] <= r.max)) {
            implausible_.add();
            return;
        }
    }
    last_arrival_ns_ = arrival_ns;
    const std::uint64_t seq = decoded.sequence;
    if (has_newest_ && seq == newest_sequence_) {
        duplicated_.add();
        return;
    }
    if (has_newest_ && seq < newest_sequence_) {
        late_.add();
        return;
    }
    if (seq > limit_ || (has_newest_ && config_.sequence_window != 0 &&
                         seq - newest_sequence_ > config_.sequence_window)) {
        out_of_window_.add();
        return;
    }
    if (has_newest_) lost_.add(seq - newest_sequence_ - 1);
    newest_.swap(scratch_);  // swapping equal-sized vectors moves pointers, never allocates
    newest_sequence_ = seq;
    has_newest_ = true;
    accepted_.add();
}

UdpLinkCounters UdpLink::counters() const noexcept {
    UdpLinkCounters c;
    c.sent = sent_.value();
    c.send_failed = send_failed_.value();
    c.received = received_.value();
    c.accepted = accepted_.value();
    c.lost = lost_.value();
    c.late = late_.value();
    c.duplicated = duplicated_.value();
    c.malformed = malformed_.value();
    c.bad_mac = bad_mac_.value();
    c.wrong_session = wrong_session_.value();
    c.out_of_window = out_of_window_.value();
    c.implausible = implausible_.value();
    c.foreign = foreign_.value();
    c.unreachable = unreachable_.value();
    c.receive_errors = receive_errors_.value();
    return c;
}

}  // namespace hil::daq
