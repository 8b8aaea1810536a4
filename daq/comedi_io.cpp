#include "daq/comedi_io.h"

#include <comedilib.h>
#include <sys/stat.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace hil::daq {

namespace {

std::int64_t now_ns() noexcept {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

unsigned aref_of(WireAref aref) {
    switch (aref) {
        case WireAref::common:
            return AREF_COMMON;
        case WireAref::diff:
            return AREF_DIFF;
        case WireAref::other:
            return AREF_OTHER;
        case WireAref::ground:
            break;
    }
    return AREF_GROUND;
}

}  // namespace

// How one wire's raw codes become volts: comedilib's soft calibration or the range's line.
struct ComediIo::Conversion {
    comedi_range range{};
    bool softcal = false;
    comedi_polynomial_t polynomial{};
    std::uint32_t safe_raw = 0;
};

struct ComediIo::Exchange {
    std::vector<comedi_insn> insns;
    std::vector<lsampl_t> data;     // one sample per instruction
    std::vector<std::size_t> wire;  // the wire of each instruction
    std::size_t writes = 0;         // the first `writes` instructions write
    comedi_insnlist list{};
};

ComediIo::ComediIo(std::unique_ptr<ComediBoard> board, std::vector<ResolvedWire> wires)
    : board_(std::move(board)),
      wires_(std::move(wires)),
      conv_(wires_.size()),
      values_(wires_.size(), 0.0),
      low_(wires_.size()),
      high_(wires_.size()),
      bad_(wires_.size()) {
    comedi_t* handle = board_->handle();
    comedi_set_global_oor_behavior(COMEDI_OOR_NAN);
    // The calibration file only where a wire's subdevice is soft-calibrated and the file is
    // there (comedilib leaks a little when it parses no file at all).
    auto soft_calibrated_subdevice = [this](const ResolvedWire& w) {
        return (board_->info().subdevices[static_cast<std::size_t>(w.subdevice)].flags &
                SDF_SOFT_CALIBRATED) != 0;
    };
    const bool softcal_wanted =
        std::any_of(wires_.begin(), wires_.end(), soft_calibrated_subdevice);
    comedi_calibration_t* calibration = nullptr;
    if (char* path = softcal_wanted ? comedi_get_default_calibration_path(handle) : nullptr) {
        struct stat st {};
        if (::stat(path, &st) == 0 && S_ISREG(st.st_mode))
            calibration = comedi_parse_calibration_file(path);
        std::free(path);
    }
    std::vector<std::size_t> outputs;
    for (std::size_t i = 0; i < wires_.size(); ++i) {
        const ResolvedWire& w = wires_[i];
        const auto sub = static_cast<unsigned>(w.subdevice);
        const auto channel = static_cast<unsigned>(w.spec.channel);
        const auto range = static_cast<unsigned>(w.range);
        if (const comedi_range* r = comedi_get_range(handle, sub, channel, range))
            conv_[i].range = *r;
        if (calibration && soft_calibrated_subdevice(w)) {
            const auto direction =
                w.spec.direction == WireDirection::in ? COMEDI_TO_PHYSICAL : COMEDI_FROM_PHYSICAL;
            conv_[i].softcal = comedi_get_softcal_converter(sub, channel, range, direction,
                                                            calibration, &conv_[i].polynomial) == 0;
        }
        if (w.spec.direction == WireDirection::out) {
            outputs.push_back(i);
            conv_[i].safe_raw = to_raw(i, w.safe_v);
            values_[i] = w.scale.to_value(w.safe_v);
        }
    }
    if (calibration) comedi_cleanup_calibration(calibration);
    safe_ = make_exchange(outputs, {});
    for (std::size_t k = 0; k < safe_->insns.size(); ++k)
        safe_->data[k] = conv_[safe_->wire[k]].safe_raw;
    if (!write_safe()) throw ComediError("writing the safe values: " + failure(), false);
}
ComediIo::~ComediIo() { write_safe(); }

std::size_t ComediIo::add_exchange(std::span<const std::size_t> writes,
                                   std::span<const std::size_t> reads) {
    exchanges_list_.push_back(make_exchange(writes, reads));
    return exchanges_list_.size() - 1;
}

std::unique_ptr<ComediIo::Exchange> ComediIo::make_exchange(std::span<const std::size_t> writes,
                                                            std::span<const std::size_t> reads) {
    auto e = std::make_unique<Exchange>();
    const std::size_t n = writes.size() + reads.size();
    e->insns.resize(n);
    e->data.resize(n);
    e->writes = writes.size();
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = k < writes.size() ? writes[k] : reads[k - writes.size()];
        const ResolvedWire& w = wires_[i];
        comedi_insn& insn = e->insns[k];
        insn.insn = k < writes.size() ? INSN_WRITE : INSN_READ;
        insn.n = 1;
        insn.data = &e->data[k];
        insn.subdev = static_cast<unsigned>(w.subdevice);
        insn.chanspec = CR_PACK(static_cast<unsigned>(w.spec.channel),
                                static_cast<unsigned>(w.range), aref_of(w.spec.aref));
        e->wire.push_back(i);
    }
    e->list.n_insns = static_cast<unsigned>(n);
    e->list.insns = e->insns.data();
    return e;
}

std::uint32_t ComediIo::to_raw(std::size_t i, double volts) noexcept {
    const ResolvedWire& w = wires_[i];
    const double board_v = (volts - w.spec.offset_v) / w.spec.gain;
    if (!std::isfinite(board_v)) {
        bad_[i].add();
        return conv_[i].safe_raw;
    }
    double v = board_v;
    if (v < w.range_min_v) {
        low_[i].add();
        v = w.range_min_v;
    } else if (v > w.range_max_v) {
        high_[i].add();
        v = w.range_max_v;
    }
    const double raw = conv_[i].softcal ? comedi_from_physical(v, &conv_[i].polynomial)
                                        : comedi_from_phys(v, &conv_[i].range, w.maxdata);
    return static_cast<std::uint32_t>(std::clamp(raw, 0.0, static_cast<double>(w.maxdata)));
}

double ComediIo::from_raw(std::size_t i, std::uint32_t raw) noexcept {
    const ResolvedWire& w = wires_[i];
    double board_v = 0.0;
    if (raw == 0) {  // the converter's ends: out of range as far as anyone can tell
        low_[i].add();
        board_v = w.range_min_v;
    } else if (raw >= w.maxdata) {
        high_[i].add();
        board_v = w.range_max_v;
    } else {
        board_v = conv_[i].softcal ? comedi_to_physical(raw, &conv_[i].polynomial)
                                   : comedi_to_phys(raw, &conv_[i].range, w.maxdata);
        if (!std::isfinite(board_v)) {
            bad_[i].add();
            return std::numeric_limits<double>::quiet_NaN();
        }
    }
    return w.spec.gain * board_v + w.spec.offset_v;
}

bool ComediIo::call(Exchange& e) noexcept {
    errno = 0;
    const int done = comedi_do_insnlist(board_->handle(), &e.list);
    if (done == static_cast<int>(e.list.n_insns)) return true;
    const int error = errno != 0 ? errno : comedi_errno();
    if (failed_) return false;  // the first failure is the one reported
    failed_ = true;
    failure_errno_ = error;
    failure_done_ = done;
    failure_total_ = static_cast<int>(e.list.n_insns);
    return false;
}

bool ComediIo::run(std::size_t exchange) noexcept {
    const std::int64_t start = now_ns();
    Exchange& e = *exchanges_list_[exchange];
    for (std::size_t k = 0; k < e.writes; ++k) {
        const std::size_t i = e.wire[k];
        e.data[k] = to_raw(i, wires_[i].scale.to_volts(values_[i]));
    }
    if (!call(e)) return false;
    for (std::size_t k = e.writes; k < e.insns.size(); ++k) {
        const std::size_t i = e.wire[k];
        values_[i] = wires_[i].scale.to_value(from_raw(i, e.data[k]));
    }
    exchanges_.add();
    latency_.record(now_ns() - start);
    return true;
}

bool ComediIo::write_safe() noexcept {
    if (!safe_ || safe_->insns.empty()) return true;
    const bool failed_before = failed_;
    if (call(*safe_)) return true;
    // The list failed (perhaps on one instruction): each output on its own, so the others still
    // reach their safe volts. The run's own failure, if there was one, stays the one reported.
    bool all = true;
    for (comedi_insn one : safe_->insns) all = comedi_do_insn(board_->handle(), &one) >= 0 && all;
    if (!failed_before) failed_ = !all;  // the list's failure was no failure if each write took
    return all;
}

bool ComediIo::soft_calibrated(std::size_t wire) const noexcept { return conv_[wire].softcal; }

int ComediIo::find(const WireSignal& signal, WireDirection d) const noexcept {
    for (std::size_t i = 0; i < wires_.size(); ++i)
        if (wires_[i].spec.signal == signal && wires_[i].spec.direction == d)
            return static_cast<int>(i);
    return -1;
}

std::uint64_t ComediIo::clipped_inputs() const noexcept {
    std::uint64_t n = 0;
    for (std::size_t i = 0; i < wires_.size(); ++i)
        if (wires_[i].spec.direction == WireDirection::in) n += low_[i].value() + high_[i].value();
    return n;
}

std::uint64_t ComediIo::clipped_outputs() const noexcept {
    std::uint64_t n = 0;
    for (std::size_t i = 0; i < wires_.size(); ++i)
        if (wires_[i].spec.direction == WireDirection::out) n += low_[i].value() + high_[i].value();
    return n;
}

std::string ComediIo::failure() const {
    if (!failed_) return {};
    std::string text = "comedi_do_insnlist on " + board_->device() + " failed: ";
    text += failure_errno_ != 0 ? std::strerror(failure_errno_) : "no error number";
    if (failure_errno_ != 0) text += " (errno " + std::to_string(failure_errno_) + ")";
    if (failure_done_ >= 0)
        text += "; it ran " + std::to_string(failure_done_) + " of " +
                std::to_string(failure_total_) + " instructions";
    return text;
}

ComediReport ComediIo::report() const {
    ComediReport r;
    r.device = board_->info().device;
    r.driver = board_->info().driver;
    r.board = board_->info().board;
    for (std::size_t i = 0; i < wires_.size(); ++i) {
        const ResolvedWire& w = wires_[i];
        r.wires.push_back({w.spec.signal.name(), std::string(name_of(w.spec.direction)),
                           w.subdevice, w.spec.channel, w.range,
                           conv_[i].softcal ? "softcal" : "linear", low_[i].value(),
                           high_[i].value(), bad_[i].value()});
    }
    r.insnlists = exchanges_.value();
    r.latency = latency_.summary();
    r.failure = failure();
    return r;
}

}  // namespace hil::daq
