#pragma once

#include <cstdint>
#include <string>

#include "app/run_config.h"
#include "rt_worker/board_nodes.h"
#include "rt_worker/controller_node.h"
#include "rt_worker/plant_node.h"
#include "rt_worker/recorder.h"

namespace hil::app {

// The split HIL nodes' summaries: one line of JSON each, --batch's summary (summary_json: status,
// metrics, periods, times, realtime and the timing statistics) followed by the node's own
// fields: "role", "ended" (duration, signal, non_finite, plant_silent), both links' counters
// (sent, send_failed, received, accepted, lost, late, duplicated, malformed, receive_errors),
// and for the plant the watchdog and the loop delay, for the controller what it answered.
// `recorder` is null when no CSV was written.
std::string plant_node_json(const RunConfig& config, const rt::PlantNodeReport& report,
                            const rt::RecorderReport* recorder, std::uint64_t csv_rows,
                            const std::string& message);
std::string controller_node_json(const RunConfig& config, const rt::ControllerNodeReport& report,
                                 const std::string& message);
// A node on a board (daq.backend "comedi"): --batch's summary with its "comedi" object (the
// board, the insnlists' cost, the wires' counters), then "role", "ended", and for the plant
// "held_periods" and "started_after_s". Status daq_failed when an insnlist failed.
std::string board_node_json(const RunConfig& config, const rt::BoardNodeReport& report, bool plant,
                            const rt::RecorderReport* recorder, std::uint64_t csv_rows,
                            const std::string& message);

}  // namespace hil::app
