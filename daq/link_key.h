#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "daq/udp_datagram.h"

namespace hil::daq {

// The split HIL's shared secret, from a file only its owner may read: exactly 32 bytes, either
// raw or as 64 hex digits (one trailing newline allowed). Make one with
//   umask 077; head -c 32 /dev/urandom > hil.key
// and copy it to both hosts. Refused (nullopt, *error says why, naming the file): missing or
// unreadable, not a regular file, any permission bit for group or others (mode & 077), any
// other size or content, all zero.
std::optional<LinkKey> load_link_key(const std::string& path, std::string* error);

// A fresh random session id for one run of the plant node (never 0: 0 means "not chosen yet").
std::uint64_t random_session_id();

}  // namespace hil::daq
