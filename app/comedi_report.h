#pragma once

#include <string>

#include "daq/comedi_io.h"

namespace hil::app {

// A run's board as the summary's "comedi" object: device, driver, board, the insnlists and their
// cost (latency_ns: min, mean, p99, max), and per wire its place, conversion and clip counts.
std::string comedi_report_json(const daq::ComediReport& report);
// "daq: comedi DEVICE (driver DRIVER, board BOARD)": which board a CSV's rows went through.
std::string comedi_csv_comment(const daq::ComediBoardInfo& board);

}  // namespace hil::app
