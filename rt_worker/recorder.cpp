#include "rt_worker/recorder.h"

#include <exception>
#include <stdexcept>
#include <utility>

namespace hil::rt {

std::string RecorderReport::text() const {
    std::string out = continuity_text(rows, lost, gaps, out_of_order);
    if (ring_overruns > 0) out += " (ring overruns: " + std::to_string(ring_overruns) + ")";
    if (!sink_error.empty()) out += "; sink failed: " + sink_error;
    return out;
}

Recorder::Recorder(SampleRing& ring, Sink sink, std::chrono::microseconds idle_sleep)
    : ring_(ring), sink_(std::move(sink)), idle_sleep_(idle_sleep) {}

Recorder::~Recorder() {
    if (running()) stop();
}

void Recorder::start() {
    if (started_) throw std::logic_error("Recorder::start: a recorder runs once");
    started_ = true;
    thread_ = std::thread(&Recorder::run, this);
}

RecorderReport Recorder::stop() {
    if (!running()) return report_;
    // Everything stamped before this point is in the ring or was dropped by it; the drain below
    // delivers the former and finish() counts the latter at the tail.
    const std::uint64_t produced = ring_.produced();
    stop_requested_.store(true, std::memory_order_release);
    thread_.join();
    checker_.finish(produced);

    report_.rows = checker_.received();
    report_.lost = checker_.lost();
    report_.gaps = checker_.gaps();
    report_.out_of_order = checker_.out_of_order();
    report_.ring_overruns = ring_.overruns();
    report_.continuous = checker_.continuous() && sink_error_.empty();
    report_.sink_error = sink_error_;
    return report_;
}

void Recorder::deliver(const hil::Sample& sample) {
    checker_.feed(sample);
    rows_.fetch_add(1, std::memory_order_relaxed);
    if (!sink_ || !sink_error_.empty()) return;
    try {
        sink_(sample);
    } catch (const std::exception& e) {
        sink_error_ = e.what();
    } catch (...) {
        sink_error_ = "unknown exception";
    }
}

void Recorder::run() {
    auto deliver_one = [this](const hil::Sample& sample) { deliver(sample); };
    for (;;) {
        const bool stopping = stop_requested_.load(std::memory_order_acquire);
        const std::size_t drained = ring_.drain(deliver_one);
        if (drained > 0) continue;
        if (stopping) break;  // empty after the stop request: everything is out
        std::this_thread::sleep_for(idle_sleep_);
    }
}

}  // namespace hil::rt
