#pragma once

#include <cstdint>
#include <string>

#include "core/sample.h"

namespace hil::rt {

// Proves a consumer saw every sample a producer stamped: feed it every popped sample in order.
// Sequences are expected to start at first_expected and rise by one; a jump forward is a gap
// (its size counted as lost rows), anything not above the previous one is out of order.
// finish(produced) also counts samples lost after the last one seen.
class SequenceChecker {
  public:
    explicit SequenceChecker(std::uint64_t first_expected = 0) : expected_(first_expected) {}

    void feed(const hil::Sample& sample) noexcept { feed(sample.sequence); }
    void feed(std::uint64_t sequence) noexcept;

    // Call once the producer is done, with how many sequences it stamped in all.
    void finish(std::uint64_t produced_total) noexcept;

    std::uint64_t received() const noexcept { return received_; }
    std::uint64_t lost() const noexcept { return lost_; }
    std::uint64_t gaps() const noexcept { return gaps_; }
    std::uint64_t out_of_order() const noexcept { return out_of_order_; }
    bool continuous() const noexcept { return lost_ == 0 && out_of_order_ == 0; }

    std::string text() const;  // see continuity_text

  private:
    std::uint64_t expected_;
    std::uint64_t received_ = 0;
    std::uint64_t lost_ = 0;
    std::uint64_t gaps_ = 0;
    std::uint64_t out_of_order_ = 0;
};

// "300 rows, continuous" or "290 rows, 10 lost in 2 gaps" (plus any out-of-order count).
std::string continuity_text(std::uint64_t rows, std::uint64_t lost, std::uint64_t gaps,
                            std::uint64_t out_of_order);

}  // namespace hil::rt
