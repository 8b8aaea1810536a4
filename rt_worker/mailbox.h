#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <type_traits>

namespace hil::rt {

// Hands the latest value of T from one writer (GUI/control thread) to one reader (the RT loop)
// through a triple buffer: the writer fills its own slot and swaps it with the shared "middle"
// slot in one atomic exchange; the reader swaps the middle slot with its own only when a fresh
// value is there. Both sides are wait-free, nothing blocks, nothing allocates, and a value is
// never seen half-written: a post is seen whole at the next poll (intermediate posts between two
// polls are overwritten, the newest wins).
template <class T>
class Mailbox {
    static_assert(std::is_trivially_copyable_v<T>, "Mailbox<T> copies T as plain data");

  public:
    Mailbox() = default;
    explicit Mailbox(const T& initial) {
        for (auto& slot : slots_) slot.value = initial;
    }
    Mailbox(const Mailbox&) = delete;
    Mailbox& operator=(const Mailbox&) = delete;

    // Writer only.
    void post(const T& value) noexcept {
        slots_[write_index_].value = value;
        const std::uint8_t previous =
            middle_.exchange(write_index_ | kFresh, std::memory_order_acq_rel);
        write_index_ = previous & kIndexMask;
    }

    // Reader only. True (and `out` set) when a value was posted since the last successful poll.
    bool poll(T& out) noexcept {
        if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
        const std::uint8_t previous = middle_.exchange(read_index_, std::memory_order_acq_rel);
        read_index_ = previous & kIndexMask;
        out = slots_[read_index_].value;
        return true;
    }

  private:
    static constexpr std::uint8_t kIndexMask = 0x3;
    static constexpr std::uint8_t kFresh = 0x4;

    struct alignas(64) Slot {
        T value{};
    };

    std::array<Slot, 3> slots_{};
    alignas(64) std::atomic<std::uint8_t> middle_{1};
    alignas(64) std::uint8_t write_index_ = 0;  // writer only
    alignas(64) std::uint8_t read_index_ = 2;   // reader only
    static_assert(std::atomic<std::uint8_t>::is_always_lock_free);
};

}  // namespace hil::rt
