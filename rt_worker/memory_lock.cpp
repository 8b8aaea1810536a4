#include "rt_worker/memory_lock.h"

#include <sys/mman.h>

#include <cerrno>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

namespace hil::rt {

namespace {

// Fields of one /proc/self/maps line: "start-end perms offset dev inode [path]".
struct Mapping {
    std::uintptr_t start = 0, end = 0;
    std::string perms, path;
};

bool parse(const std::string& line, Mapping& m) {
    std::istringstream in(line);
    std::string range, offset, device, inode;
    if (!(in >> range >> m.perms >> offset >> device >> inode)) return false;
    std::getline(in >> std::ws, m.path);
    const auto dash = range.find('-');
    if (dash == std::string::npos) return false;
    m.start = std::stoull(range.substr(0, dash), nullptr, 16);
    m.end = std::stoull(range.substr(dash + 1), nullptr, 16);
    return true;
}

bool contains(std::string_view path, std::string_view part) {
    return path.find(part) != std::string_view::npos;
}

}  // namespace

bool outside_the_loop(std::string_view path) {
    return contains(path, "/libQt6") || contains(path, "/qt6/plugins/") ||
           contains(path, "/libicu") || contains(path, "/fonts/") ||
           path.rfind("/memfd:", 0) == 0 || path.rfind("/dev/", 0) == 0;
}

int lock_loop_memory() {
    if (mlockall(MCL_CURRENT | MCL_FUTURE | MCL_ONFAULT) != 0) return errno;
    std::ifstream maps("/proc/self/maps");
    std::string line;
    Mapping m;
    while (std::getline(maps, line)) {
        // No access (guard pages, reserved ranges): nothing to page in. [vsyscall] and the
        // like are not the process's own mappings; mlock skips what it cannot page.
        if (!parse(line, m) || m.perms.rfind("---", 0) == 0 || outside_the_loop(m.path) ||
            m.path == "[vsyscall]")
            continue;
        mlock(reinterpret_cast<const void*>(m.start), m.end - m.start);
    }
    return 0;
}

}  // namespace hil::rt
