#include "rt_worker/rt_config.h"

#include <unistd.h>

#include <string>

namespace hil::rt {
namespace {

template <class T>
void check_range(std::vector<std::string>& errors, const char* field, T value, T lo, T hi) {
    if (value < lo || value > hi) {
        errors.push_back(std::string(field) + " = " + std::to_string(value) + " is out of range [" +
                         std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
}

}  // namespace

std::vector<std::string> RtConfig::validate() const {
    std::vector<std::string> errors;
    check_range(errors, "period_ns", period_ns, kMinPeriodNs, kMaxPeriodNs);
    check_range(errors, "priority", priority, kMinPriority, kMaxPriority);
    const long cpus = sysconf(_SC_NPROCESSORS_CONF);
    const int max_cpu = cpus > 0 ? static_cast<int>(cpus) - 1 : 0;
    if (cpu != -1 && (cpu < 0 || cpu > max_cpu)) {
        errors.push_back("cpu = " + std::to_string(cpu) +
                         " is out of range: -1 (no affinity) or [0, " + std::to_string(max_cpu) +
                         "] on this machine");
    }
    return errors;
}

}  // namespace hil::rt
