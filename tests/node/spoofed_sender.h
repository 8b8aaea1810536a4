#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <QByteArray>
#include <cstdint>
#include <cstring>
#include <vector>

#include "daq/udp_datagram.h"

// Datagrams as an attacker on the host makes them: with any key, session, sequence and values,
// and (through a raw socket, root only) with the source address and port of a node's peer, so
// that they pass the kernel's connected-socket filter and reach the node's own checks. Only to
// 127.0.0.1.
class SpoofedSender {
  public:
    SpoofedSender() : fd_(::socket(AF_INET, SOCK_RAW, IPPROTO_RAW)) {}  // implies IP_HDRINCL
    ~SpoofedSender() {
        if (fd_ >= 0) ::close(fd_);
    }
    SpoofedSender(const SpoofedSender&) = delete;
    SpoofedSender& operator=(const SpoofedSender&) = delete;
    bool ok() const { return fd_ >= 0; }

    // One UDP datagram from 127.0.0.1:from_port to 127.0.0.1:to_port.
    bool send(std::uint16_t from_port, std::uint16_t to_port,
              const std::vector<std::uint8_t>& payload) const {
        std::vector<std::uint8_t> packet(20 + 8 + payload.size());
        std::uint8_t* ip = packet.data();
        ip[0] = 0x45;  // IPv4, 5 words; length, id and checksum are the kernel's
        ip[8] = 64;    // TTL
        ip[9] = IPPROTO_UDP;
        const std::uint32_t loopback = htonl(INADDR_LOOPBACK);
        std::memcpy(ip + 12, &loopback, 4);
        std::memcpy(ip + 16, &loopback, 4);
        std::uint8_t* udp = ip + 20;
        const std::uint16_t fields[4] = {htons(from_port), htons(to_port),
                                         htons(static_cast<std::uint16_t>(8 + payload.size())), 0};
        std::memcpy(udp, fields, 8);  // checksum 0: none (allowed for UDP over IPv4)
        if (!payload.empty())
            std::memcpy(udp + 8, payload.data(), payload.size());  // data() may be null
        sockaddr_in to{};
        to.sin_family = AF_INET;
        to.sin_addr.s_addr = loopback;
        return ::sendto(fd_, packet.data(), packet.size(), 0,
                        reinterpret_cast<const sockaddr*>(&to),
                        sizeof to) == static_cast<ssize_t>(packet.size());
    }

  private:
    int fd_;
};

// A HILB datagram tagged under `key` (32 bytes).
inline std::vector<std::uint8_t> tagged(const QByteArray& key, std::uint64_t session,
                                        std::uint64_t sequence, const std::vector<double>& values) {
    hil::daq::LinkKey k{};
    std::memcpy(k.data(), key.constData(), std::min<std::size_t>(k.size(), key.size()));
    std::vector<std::uint8_t> out(hil::daq::datagram_size(values.size()));
    hil::daq::encode_datagram(k, session, sequence, values, out);
    return out;
}

// A plain UDP datagram to 127.0.0.1:to_port from a port of its own: a foreign sender.
inline bool send_from_elsewhere(std::uint16_t to_port, const std::vector<std::uint8_t>& bytes) {
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(to_port);
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const bool sent =
        ::sendto(fd, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to),
                 sizeof to) == static_cast<ssize_t>(bytes.size());
    ::close(fd);
    return sent;
}
