#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "daq/udp_link.h"

namespace hil::rt {

// Shared by the split HIL nodes (plant_node.h, controller_node.h).

// Why a node's loop ended.
enum class NodeEnd : std::uint8_t {
    running,      // not ended yet
    duration,     // the run's period count was reached
    stopped,      // asked to stop (the stop flag a SIGINT/SIGTERM handler sets)
    failed,       // the plant state or the controller's command turned non-finite
    peer_silent,  // controller node only: the plant node stopped sending
};

inline const char* to_string(NodeEnd end) noexcept {
    switch (end) {
        case NodeEnd::running:
            return "running";
        case NodeEnd::duration:
            return "duration";
        case NodeEnd::stopped:
            return "signal";
        case NodeEnd::failed:
            return "non_finite";
        case NodeEnd::peer_silent:
            return "plant_silent";
    }
    return "unknown";
}

// One end of a node's link: bound to address:local_port (0 = any free port), sending to
// address:remote_port (0 = receive only), channel_count values per datagram.
inline daq::UdpLinkConfig node_link(const std::string& address, std::uint16_t local_port,
                                    std::uint16_t remote_port, std::size_t channel_count) {
    daq::UdpLinkConfig c;
    c.local_address = address;
    c.local_port = local_port;
    c.remote_address = address;
    c.remote_port = remote_port;
    c.channel_count = channel_count;
    return c;
}

}  // namespace hil::rt
