#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace hil::daq {

// A transport delay of a whole number of periods: push() once per period returns what was
// pushed `periods` calls earlier. The ring is allocated in the constructor; push() never
// allocates. Until `periods` values have gone in, the first value pushed comes out (the line
// is taken to have held it before the run began). periods = 0 returns the input itself.
template <class T>
class DelayLine {
  public:
    explicit DelayLine(std::size_t periods) : ring_(periods) {}

    std::size_t periods() const noexcept { return ring_.size(); }

    T push(const T& in) noexcept {
        if (ring_.empty()) return in;
        if (!primed_) {
            std::fill(ring_.begin(), ring_.end(), in);
            primed_ = true;
        }
        T out = ring_[head_];
        ring_[head_] = in;
        head_ = head_ + 1 == ring_.size() ? 0 : head_ + 1;
        return out;
    }

  private:
    std::vector<T> ring_;
    std::size_t head_ = 0;
    bool primed_ = false;
};

}  // namespace hil::daq
