// rt_probe: starts a PeriodicThread, lets it run, prints what it got.
//   rt_probe [--period-us N] [--priority P] [--duration-ms D] [--cpu C] [--no-lock]
// Prints the status line ("real-time: ..." / "not real-time: ..."), the scheduling policy seen
// from inside the loop, the period counts and the timing summary. Exit 0 when the loop ran,
// 2 on a usage error, 1 when it could not start.
#include <pthread.h>
#include <sched.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include "rt_worker/rt_thread.h"

namespace {

int usage(const char* bad) {
    std::fprintf(stderr,
                 "rt_probe: bad argument '%s'\nusage: rt_probe [--period-us N] [--priority P] "
                 "[--duration-ms D] [--cpu C] [--no-lock]\n",
                 bad);
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    hil::rt::RtConfig config;
    long duration_ms = 50;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> long {
            return i + 1 < argc ? std::strtol(argv[++i], nullptr, 10) : -1;
        };
        if (arg == "--period-us") {
            config.period_ns = value() * 1000;
        } else if (arg == "--priority") {
            config.priority = static_cast<int>(value());
        } else if (arg == "--duration-ms") {
            duration_ms = value();
        } else if (arg == "--cpu") {
            config.cpu = static_cast<int>(value());
        } else if (arg == "--no-lock") {
            config.lock_memory = false;
        } else {
            return usage(argv[i]);
        }
    }
    if (duration_ms <= 0) return usage("--duration-ms");

    int policy = -1;
    int priority = -1;
    const auto slots = static_cast<std::uint64_t>(duration_ms * 1'000'000 / config.period_ns);
    hil::rt::PeriodicThread thread;
    try {
        thread.start(config, [&](std::uint64_t index) {
            if (index == 0) {
                sched_param p{};
                pthread_getschedparam(pthread_self(), &policy, &p);
                priority = p.sched_priority;
            }
            return index + 1 < slots;
        });
        thread.join();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rt_probe: %s\n", e.what());
        return 1;
    }
    const auto summary = thread.summary();
    std::printf("rt_probe: %s\n", thread.status().text().c_str());
    std::printf("policy_in_loop=%s priority_in_loop=%d\n",
                policy == SCHED_FIFO    ? "SCHED_FIFO"
                : policy == SCHED_OTHER ? "SCHED_OTHER"
                                        : "other",
                priority);
    std::printf("periods_run=%llu missed=%llu\n",
                static_cast<unsigned long long>(summary.periods_run),
                static_cast<unsigned long long>(summary.missed_periods));
    std::printf("%s", hil::rt::to_text(summary).c_str());
    std::printf("json={\"realtime\":%s,\"memory_locked\":%s,%s}\n",
                thread.status().realtime ? "true" : "false",
                thread.status().memory_locked ? "true" : "false",
                hil::rt::to_json_fields(summary).c_str());
    return 0;
}
