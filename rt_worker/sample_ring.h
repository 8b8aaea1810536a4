#pragma once

#include <atomic>
#include <boost/lockfree/spsc_queue.hpp>
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "core/sample.h"

namespace hil::rt {

// The one way samples leave the RT loop: a fixed-capacity single-producer/single-consumer ring
// (boost::lockfree::spsc_queue, sized at construction, the only allocation). The producer stamps
// Sample::sequence consecutively, dropped samples included, so a reader sees a gap where the ring
// was full; push() never blocks: on a full ring it counts an overrun and drops the sample.
// One thread may push, one other thread may pop.
class SampleRing {
  public:
    explicit SampleRing(std::size_t capacity) : queue_(check(capacity)), capacity_(capacity) {
        // Touch every slot now so that no page is first faulted in by the RT loop.
        const hil::Sample blank{};
        while (queue_.push(blank)) {
        }
        queue_.reset();
    }
    SampleRing(const SampleRing&) = delete;
    SampleRing& operator=(const SampleRing&) = delete;

    // Producer. Stamps the next sequence into a copy of `sample` and enqueues it; false (and one
    // more overrun) when the ring is full. Wait-free, no allocation.
    bool push(const hil::Sample& sample) noexcept {
        hil::Sample stamped = sample;
        stamped.sequence = next_sequence_;
        const bool accepted = queue_.push(stamped);
        if (!accepted) overruns_.fetch_add(1, std::memory_order_relaxed);
        ++next_sequence_;
        produced_.store(next_sequence_, std::memory_order_release);
        return accepted;
    }

    // Consumer. False when empty. Wait-free, no allocation.
    bool pop(hil::Sample& out) noexcept { return queue_.pop(out); }

    // Consumer: pops up to `max` samples into `out`, returns how many.
    std::size_t pop(hil::Sample* out, std::size_t max) noexcept { return queue_.pop(out, max); }

    // Consumer: calls f(sample) for everything available now, returns how many.
    template <class F>
    std::size_t drain(F&& f) {
        return queue_.consume_all(f);
    }

    std::size_t capacity() const noexcept { return capacity_; }
    std::size_t read_available() const noexcept { return queue_.read_available(); }    // consumer
    std::size_t write_available() const noexcept { return queue_.write_available(); }  // producer
    std::uint64_t overruns() const noexcept { return overruns_.load(std::memory_order_relaxed); }
    // Sequences stamped so far (pushed + dropped); readable from any thread.
    std::uint64_t produced() const noexcept { return produced_.load(std::memory_order_acquire); }

  private:
    static std::size_t check(std::size_t capacity) {
        if (capacity == 0) throw std::invalid_argument("SampleRing: capacity must be at least 1");
        return capacity;
    }

    boost::lockfree::spsc_queue<hil::Sample> queue_;
    std::size_t capacity_;
    std::uint64_t next_sequence_ = 0;  // producer only
    std::atomic<std::uint64_t> produced_{0};
    std::atomic<std::uint64_t> overruns_{0};
};

}  // namespace hil::rt
