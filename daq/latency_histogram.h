#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hil::daq {

// Summary of one timed quantity, all in nanoseconds. Percentiles come from the 1 µs histogram:
// the upper edge of the bucket holding the nearest-rank sample, clamped to [min, max] (so a
// percentile is a bound: that fraction of samples was at or below it). A percentile that falls
// among the overflows is reported as the exact max.
struct ChannelSummary {
    std::uint64_t count = 0;
    std::int64_t min_ns = 0;
    std::int64_t max_ns = 0;
    double mean_ns = 0.0;
    std::int64_t p99_ns = 0;
    std::int64_t p999_ns = 0;
    std::uint64_t overflow_count = 0;  // samples at or above the histogram cap
    std::int64_t cap_ns = 0;           // the histogram covers [0, cap_ns)
};

// A fixed histogram of 1 µs buckets over [0, cap_us) plus exact min, max, sum and an overflow
// count. All storage is allocated (and touched) in the constructor; record() never allocates.
class LatencyHistogram {
  public:
    static constexpr std::int64_t kBucketNs = 1'000;

    explicit LatencyHistogram(std::size_t cap_us = 10'000);

    // Negative values (cannot happen with an absolute sleep, but a clock can jitter) count as 0.
    void record(std::int64_t value_ns) noexcept;
    void reset() noexcept;

    std::uint64_t count() const noexcept { return count_; }
    std::uint64_t overflow_count() const noexcept { return overflow_; }
    std::size_t cap_us() const noexcept { return buckets_.size(); }
    std::uint64_t bucket(std::size_t index_us) const { return buckets_.at(index_us); }

    // q in (0, 1]: nearest-rank percentile, as described at ChannelSummary. 0 when empty.
    std::int64_t percentile_ns(double q) const noexcept;
    ChannelSummary summary() const noexcept;

  private:
    std::vector<std::uint64_t> buckets_;
    std::uint64_t count_ = 0;
    std::uint64_t overflow_ = 0;
    std::int64_t min_ns_ = 0;
    std::int64_t max_ns_ = 0;
    std::int64_t sum_ns_ = 0;
};

}  // namespace hil::daq
