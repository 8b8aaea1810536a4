#include "daq/link_key.h"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace hil::daq {

namespace {

constexpr char kHowToMake[] = "a key is 32 random bytes: umask 077; head -c 32 /dev/urandom > FILE";

int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

bool fail(std::string* error, const std::string& path, const std::string& why) {
    if (error) *error = "daq.key_file \"" + path + "\": " + why;
    return false;
}

// Raw 32 bytes, or 64 hex digits with at most one trailing newline.
bool parse_key(const char* bytes, std::size_t size, LinkKey& key) {
    if (size == kLinkKeyBytes) {
        std::memcpy(key.data(), bytes, kLinkKeyBytes);
        return true;
    }
    if (size == 2 * kLinkKeyBytes + 1 && bytes[size - 1] == '\n') --size;
    if (size != 2 * kLinkKeyBytes) return false;
    for (std::size_t i = 0; i < kLinkKeyBytes; ++i) {
        const int hi = hex_digit(bytes[2 * i]), lo = hex_digit(bytes[2 * i + 1]);
        if (hi < 0 || lo < 0) return false;
        key[i] = static_cast<std::uint8_t>(hi * 16 + lo);
    }
    return true;
}

}  // namespace

std::optional<LinkKey> load_link_key(const std::string& path, std::string* error) {
    if (path.empty()) {
        fail(error, path, std::string("no key file given; ") + kHowToMake);
        return std::nullopt;
    }
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
    if (fd < 0) {
        fail(error, path, std::string("cannot open: ") + std::strerror(errno));
        return std::nullopt;
    }
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        fail(error, path, "not a regular file");
        return std::nullopt;
    }
    if ((st.st_mode & 077) != 0) {
        char mode[8];
        std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
        fail(error, path,
             std::string("mode ") + mode +
                 " lets group or others at the key; allowed: owner only (chmod 600 FILE)");
        return std::nullopt;
    }
    std::array<char, 2 * kLinkKeyBytes + 2> buffer{};  // one byte more than any valid file
    std::size_t size = 0;
    while (size < buffer.size()) {
        const ssize_t n = ::read(fd, buffer.data() + size, buffer.size() - size);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            fail(error, path, std::string("cannot read: ") + std::strerror(errno));
            return std::nullopt;
        }
        if (n == 0) break;
        size += static_cast<std::size_t>(n);
    }
    LinkKey key{};
    if (!parse_key(buffer.data(), size, key)) {
        fail(error, path,
             (size >= buffer.size() ? std::string("more than 65 bytes")
                                    : std::to_string(size) + " bytes") +
                 ", not 32 raw bytes or 64 hex digits; " + kHowToMake);
        return std::nullopt;
    }
    sodium_memzero(buffer.data(), buffer.size());
    if (std::all_of(key.begin(), key.end(), [](std::uint8_t b) { return b == 0; })) {
        fail(error, path, std::string("the key is all zero; ") + kHowToMake);
        return std::nullopt;
    }
    return key;
}

std::uint64_t random_session_id() {
    if (sodium_init() < 0) throw std::runtime_error("libsodium could not be initialised");
    std::uint64_t id = 0;
    while (id == 0) randombytes_buf(&id, sizeof id);
    return id;
}

}  // namespace hil::daq
