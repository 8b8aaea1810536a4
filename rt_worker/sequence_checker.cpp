#include "rt_worker/sequence_checker.h"

namespace hil::rt {

void SequenceChecker::feed(std::uint64_t sequence) noexcept {
    ++received_;
    if (sequence == expected_) {
        ++expected_;
    } else if (sequence > expected_) {
        lost_ += sequence - expected_;
        ++gaps_;
        expected_ = sequence + 1;
    } else {
        ++out_of_order_;
    }
}

void SequenceChecker::finish(std::uint64_t produced_total) noexcept {
    if (produced_total > expected_) {
        lost_ += produced_total - expected_;
        ++gaps_;
        expected_ = produced_total;
    }
}

std::string SequenceChecker::text() const {
    return continuity_text(received_, lost_, gaps_, out_of_order_);
}

std::string continuity_text(std::uint64_t rows, std::uint64_t lost, std::uint64_t gaps,
                            std::uint64_t out_of_order) {
    std::string out = std::to_string(rows) + " rows, ";
    if (lost == 0) {
        out += "continuous";
    } else {
        out += std::to_string(lost) + " lost in " + std::to_string(gaps) +
               (gaps == 1 ? " gap" : " gaps");
    }
    if (out_of_order > 0) out += ", " + std::to_string(out_of_order) + " out of order";
    return out;
}

}  // namespace hil::rt
