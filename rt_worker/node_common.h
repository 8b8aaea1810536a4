#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>

#include "core/simulation.h"
#include "daq/channel.h"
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
    safety_stop,  // the controller's safety monitor ended the run (its `stop` reaction)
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
        case NodeEnd::safety_stop:
            return "safety_stop";
    }
    return "unknown";
}

// The command datagram: u in volts, then the controller's safety monitor as flags (a small
// integer carried as a double, authenticated with the rest): the monitor runs in the controller
// node, its reactions act at the plant's valve.
inline constexpr std::size_t kCommandValues = 2;
inline constexpr unsigned kFlagViolated = 1;  // a rule is violated in the period answered
inline constexpr unsigned kFlagCentre = 2;    // centre_valve: u = 0 at the valve from now on
inline constexpr unsigned kFlagStop = 4;      // stop: the run ends at the period answered
inline constexpr daq::ValueRange kFlagRange{0.0, 7.0};

// The reference a plant node records its error against, taken out of its setup: the table
// (a trajectory file) where there is one, else the shape (a Table shape without samples holds
// θ_d = 0).
inline std::unique_ptr<Waveform> reference_of(SimulationSetup& s) {
    if (s.reference.kind == WaveKind::Table && s.reference_table)
        return std::move(s.reference_table);
    return make_waveform(s.reference);
}

// Where a node is and who its peer is, and what they share (from the config).
struct NodeAddress {
    std::string bind_address = "127.0.0.1";  // this node's socket
    std::uint16_t own_port = 0;              // 0 = any free port
    std::string peer_address = "127.0.0.1";  // the other node: the only sender heard
    std::uint16_t peer_port = 0;
    daq::LinkKey key{};  // daq.key_file's bytes
};

// A node's one socket: bound to bind_address:own_port, connected to peer_address:peer_port.
inline daq::UdpLinkConfig node_link(const NodeAddress& a, std::size_t send_count,
                                    std::size_t receive_count) {
    daq::UdpLinkConfig c;
    c.local_address = a.bind_address;
    c.local_port = a.own_port;
    c.remote_address = a.peer_address;
    c.remote_port = a.peer_port;
    c.send_count = send_count;
    c.receive_count = receive_count;
    c.key = a.key;
    return c;
}

// A card channel's volt range as the plausible range of what arrives for it: volts outside
// what the converter can produce are not the peer's.
inline daq::ValueRange volt_range(const daq::AnalogChannel& channel) {
    const double margin = 1e-9 * (channel.config().v_max - channel.config().v_min);
    return {channel.config().v_min - margin, channel.config().v_max + margin};
}

}  // namespace hil::rt
