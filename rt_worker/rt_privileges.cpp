#include "rt_worker/rt_privileges.h"

#include <linux/capability.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <string>

namespace hil::rt {
namespace {

std::string errno_text(int error_number) {
    const char* name = strerrorname_np(error_number);
    return std::string(std::strerror(error_number)) + " (" +
           (name ? name : "errno " + std::to_string(error_number)) + ")";
}

std::string limit_text(rlim_t value, const char* unit) {
    if (value == RLIM_INFINITY) return "unlimited";
    return std::to_string(static_cast<unsigned long long>(value)) + unit;
}

std::string rlimit_text(int resource, const char* name, const char* unit, rlim_t divisor) {
    rlimit lim{};
    if (getrlimit(resource, &lim) != 0) return std::string(name) + " unreadable";
    auto scaled = [divisor](rlim_t v) { return v == RLIM_INFINITY ? v : v / divisor; };
    return std::string(name) + " soft " + limit_text(scaled(lim.rlim_cur), unit) + ", hard " +
           limit_text(scaled(lim.rlim_max), unit);
}

// VmSize from /proc/self/status in KiB, or -1.
long long vm_size_kib() {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("VmSize:", 0) == 0) return std::stoll(line.substr(7));
    }
    return -1;
}

std::string who_am_i() {
    return geteuid() == 0 ? "running as root (euid 0)"
                          : "running as uid " + std::to_string(geteuid());
}

}  // namespace

bool has_effective_capability(int capability) {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("CapEff:", 0) == 0) {
            const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
            return capability >= 0 && capability < 64 && ((mask >> capability) & 1ULL) != 0;
        }
    }
    return false;
}

std::string explain_sched_fifo_refusal(int error_number, int priority) {
    std::string msg = "SCHED_FIFO priority " + std::to_string(priority) +
                      " refused: " + errno_text(error_number) + "; " + who_am_i() + "; ";
    rlimit lim{};
    const bool rtprio_ok =
        getrlimit(RLIMIT_RTPRIO, &lim) == 0 &&
        (lim.rlim_cur == RLIM_INFINITY || lim.rlim_cur >= static_cast<rlim_t>(priority));
    const bool nice_cap = has_effective_capability(CAP_SYS_NICE);
    if (!nice_cap && !rtprio_ok) {
        msg += "missing: CAP_SYS_NICE, and RLIMIT_RTPRIO is below " + std::to_string(priority) +
               " (" + rlimit_text(RLIMIT_RTPRIO, "RLIMIT_RTPRIO", "", 1) + ")";
        msg +=
            "; grant it with `ulimit -r 99` in the starting shell (the hard limit must allow it: "
            "add `<user> - rtprio 99` to /etc/security/limits.conf and log in again), or "
            "`sudo setcap cap_sys_nice,cap_ipc_lock+ep <binary>`, or run as root";
    } else {
        msg += "CAP_SYS_NICE " + std::string(nice_cap ? "present" : "absent") + ", " +
               rlimit_text(RLIMIT_RTPRIO, "RLIMIT_RTPRIO", "", 1) +
               ", yet the kernel refused: real-time scheduling is withheld by the system "
               "(a cgroup with cpu.rt_runtime_us = 0, kernel.sched_rt_runtime_us, or a container "
               "without CAP_SYS_NICE); grant RT runtime to this cgroup or run on the host";
    }
    return msg;
}

std::string explain_mlockall_refusal(int error_number) {
    std::string msg =
        "mlockall(MCL_CURRENT|MCL_FUTURE|MCL_ONFAULT) refused: " + errno_text(error_number) + "; " +
        who_am_i() + "; ";
    const bool lock_cap = has_effective_capability(CAP_IPC_LOCK);
    msg += std::string("CAP_IPC_LOCK ") + (lock_cap ? "present" : "missing") + ", " +
           rlimit_text(RLIMIT_MEMLOCK, "RLIMIT_MEMLOCK", " KiB", 1024);
    const long long vm_kib = vm_size_kib();
    if (vm_kib >= 0) msg += " for a process of " + std::to_string(vm_kib) + " KiB";
    msg +=
        "; grant it with `ulimit -l unlimited` (limits.conf: `<user> - memlock unlimited`), or "
        "`sudo setcap cap_sys_nice,cap_ipc_lock+ep <binary>`, or run as root";
    return msg;
}

}  // namespace hil::rt
