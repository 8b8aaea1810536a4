#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "daq/comedi_board.h"
#include "daq/comedi_wiring.h"
#include "daq/latency_histogram.h"
#include "daq/relaxed_counter.h"

namespace hil::daq {

// What a run did on its board, for the summary.
struct ComediReport {
    struct Wire {
        std::string signal;
        std::string direction;
        int subdevice = 0;
        int channel = 0;
        int range = 0;
        std::string conversion;  // "softcal" (comedilib's soft calibration) or "linear"
        std::uint64_t clipped_low = 0;
        std::uint64_t clipped_high = 0;
        std::uint64_t non_finite = 0;
    };
    std::string device;
    std::string driver;
    std::string board;
    std::vector<Wire> wires;
    std::uint64_t insnlists = 0;  // exchanges run (one comedi_do_insnlist each)
    ChannelSummary latency;       // of each, ns
    std::string failure;          // "" unless an insnlist failed
    bool outputs_safe = false;    // every output took its safe volts at the end (the caller's)
};

// The I/O of a run on one Comedi board. Each exchange is one comedi_do_insnlist that writes
// some wires and then reads others (one system call, whatever the channel count), built
// before the first period: run() converts, calls, converts back, and allocates nothing.
// Readings at either end of the converter (comedilib's out-of-range behaviour set to NaN)
// count as clipped per wire and read as that end of the range, like the simulated card.
// Every output is written to its safe volts when the I/O is built and when it is destroyed
// (and by write_safe()), so every way out of a run leaves the valve centred.
// Not thread-safe: one thread runs the exchanges; counters are readable from any thread.
class ComediIo {
  public:
    // Conversion per wire: comedilib's soft calibration where the subdevice has one and its
    // calibration file parses, else the range's straight line; then the wire's own {gain,
    // offset_V}. Throws ComediError if writing the safe values fails.
    ComediIo(std::unique_ptr<ComediBoard> board, std::vector<ResolvedWire> wires);
    ~ComediIo();
    ComediIo(const ComediIo&) = delete;
    ComediIo& operator=(const ComediIo&) = delete;

    // An exchange of the wires `writes` (written first, with the values set()) and `reads`
    // (read after); its index for run(). Set up only: allocates.
    std::size_t add_exchange(std::span<const std::size_t> writes,
                             std::span<const std::size_t> reads);
    // One insnlist; false (and failure() says why) when comedilib refused it or ran only part.
    bool run(std::size_t exchange) noexcept;
    // Writes every output's safe volts in one insnlist, and if that fails each on its own
    // (comedi_do_insn), so one refused instruction does not keep the others from safety; false
    // if any did not land.
    bool write_safe() noexcept;

    void set(std::size_t wire, double value) noexcept { values_[wire] = value; }
    double get(std::size_t wire) const noexcept { return values_[wire]; }
    // The index of the wire carrying `signal` in direction `d`, or -1.
    int find(const WireSignal& signal, WireDirection d) const noexcept;

    const ComediBoard& board() const noexcept { return *board_; }
    const std::vector<ResolvedWire>& wires() const noexcept { return wires_; }
    bool soft_calibrated(std::size_t wire) const noexcept;
    std::uint64_t clipped_low(std::size_t wire) const noexcept { return low_[wire].value(); }
    std::uint64_t clipped_high(std::size_t wire) const noexcept { return high_[wire].value(); }
    std::uint64_t non_finite(std::size_t wire) const noexcept { return bad_[wire].value(); }
    std::uint64_t clipped_inputs() const noexcept;
    std::uint64_t clipped_outputs() const noexcept;
    std::uint64_t exchanges() const noexcept { return exchanges_.value(); }
    // The time of each run() (its insnlist and conversions), ns.
    ChannelSummary latency() const noexcept { return latency_.summary(); }
    // Whether an insnlist failed, and why in words ("" when none did; after the loop: allocates).
    bool failed() const noexcept { return failed_; }
    int failure_errno() const noexcept { return failure_errno_; }
    std::string failure() const;
    ComediReport report() const;  // allocates

  private:
    struct Conversion;
    struct Exchange;
    std::unique_ptr<Exchange> make_exchange(std::span<const std::size_t> writes,
                                            std::span<const std::size_t> reads);
    bool call(Exchange& exchange) noexcept;
    std::uint32_t to_raw(std::size_t wire, double volts) noexcept;
    double from_raw(std::size_t wire, std::uint32_t raw) noexcept;

    std::unique_ptr<ComediBoard> board_;
    std::vector<ResolvedWire> wires_;
    std::vector<Conversion> conv_;
    std::vector<double> values_;
    std::vector<RelaxedCounter> low_, high_, bad_;
    std::vector<std::unique_ptr<Exchange>> exchanges_list_;
    std::unique_ptr<Exchange> safe_;
    RelaxedCounter exchanges_;
    LatencyHistogram latency_{20'000};
    bool failed_ = false;
    int failure_errno_ = 0;
    int failure_done_ = 0;   // instructions comedilib reported done (-1: it refused the list)
    int failure_total_ = 0;  // instructions in the failed list
};

}  // namespace hil::daq
