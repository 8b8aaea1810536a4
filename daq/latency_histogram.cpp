#include "daq/latency_histogram.h"

#include <algorithm>
#include <cmath>

namespace hil::daq {

LatencyHistogram::LatencyHistogram(std::size_t cap_us)
    : buckets_(std::max<std::size_t>(cap_us, 1), 0) {}

void LatencyHistogram::record(std::int64_t value_ns) noexcept {
    value_ns = std::max<std::int64_t>(value_ns, 0);
    if (count_ == 0) {
        min_ns_ = max_ns_ = value_ns;
    } else {
        min_ns_ = std::min(min_ns_, value_ns);
        max_ns_ = std::max(max_ns_, value_ns);
    }
    ++count_;
    sum_ns_ += value_ns;
    const auto index = static_cast<std::uint64_t>(value_ns / kBucketNs);
    if (index < buckets_.size()) {
        ++buckets_[index];
    } else {
        ++overflow_;
    }
}

void LatencyHistogram::reset() noexcept {
    std::fill(buckets_.begin(), buckets_.end(), 0);
    count_ = overflow_ = 0;
    min_ns_ = max_ns_ = sum_ns_ = 0;
}

std::int64_t LatencyHistogram::percentile_ns(double q) const noexcept {
    if (count_ == 0) return 0;
    q = std::clamp(q, 0.0, 1.0);
    // nearest rank: the smallest sample with at least q·N samples at or below it (1-based)
    const auto rank = std::max<std::uint64_t>(
        1, static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count_) - 1e-9)));
    std::uint64_t cumulative = 0;
    for (std::size_t i = 0; i < buckets_.size(); ++i) {
        cumulative += buckets_[i];
        if (cumulative >= rank) {
            const auto upper_edge_ns = static_cast<std::int64_t>(i + 1) * kBucketNs;
            return std::clamp(upper_edge_ns, min_ns_, max_ns_);
        }
    }
    return max_ns_;  // the rank lies among the overflows: max is the only bound we have
}

ChannelSummary LatencyHistogram::summary() const noexcept {
    ChannelSummary s;
    s.count = count_;
    s.min_ns = min_ns_;
    s.max_ns = max_ns_;
    s.mean_ns = count_ ? static_cast<double>(sum_ns_) / static_cast<double>(count_) : 0.0;
    s.p99_ns = percentile_ns(0.99);
    s.p999_ns = percentile_ns(0.999);
    s.overflow_count = overflow_;
    s.cap_ns = static_cast<std::int64_t>(buckets_.size()) * kBucketNs;
    return s;
}

}  // namespace hil::daq
