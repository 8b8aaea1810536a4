#include "comedi_report.h"

#include "json_fields.h"

namespace hil::app {

std::string comedi_report_json(const daq::ComediReport& r) {
    JsonFields latency;
    latency.count("count", r.latency.count)
        .number("min", static_cast<double>(r.latency.min_ns))
        .number("mean", r.latency.mean_ns)
        .number("p99", static_cast<double>(r.latency.p99_ns))
        .number("max", static_cast<double>(r.latency.max_ns));
    std::string wires;
    for (const daq::ComediReport::Wire& w : r.wires) {
        JsonFields o;
        o.text("signal", w.signal)
            .text("direction", w.direction)
            .count("subdevice", static_cast<std::uint64_t>(w.subdevice))
            .count("channel", static_cast<std::uint64_t>(w.channel))
            .count("range", static_cast<std::uint64_t>(w.range))
            .text("conversion", w.conversion)
            .count("clipped_low", w.clipped_low)
            .count("clipped_high", w.clipped_high)
            .count("non_finite", w.non_finite);
        wires += (wires.empty() ? "" : ",") + o.object();
    }
    JsonFields j;
    j.text("device", r.device)
        .text("driver", r.driver)
        .text("board", r.board)
        .count("insnlists", r.insnlists)
        .raw("latency_ns", latency.object())
        .raw("channels", "[" + wires + "]")
        .flag("outputs_safe", r.outputs_safe);
    if (!r.failure.empty()) j.text("failure", r.failure);
    return j.object();
}

std::string comedi_csv_comment(const daq::ComediBoardInfo& board) {
    return "daq: comedi " + board.device + " (driver " + board.driver + ", board " + board.board +
           ")";
}

}  // namespace hil::app
