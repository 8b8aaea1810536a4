#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

// comedilib's handle, without its header in every file that includes this one.
struct comedi_t_struct;

namespace hil::daq {

// A Comedi board could not be opened or used. bad_input: the user can fix it in the config or on
// the machine (no such device, no permission, a channel the board lacks); otherwise the board
// failed. The message says what happened and, where there is one, the fix.
class ComediError : public std::runtime_error {
  public:
    ComediError(const std::string& message, bool bad_input)
        : std::runtime_error(message), bad_input_(bad_input) {}
    bool bad_input() const noexcept { return bad_input_; }

  private:
    bool bad_input_;
};

struct ComediRangeInfo {
    double min = 0.0;
    double max = 0.0;
    std::string unit;  // "V", "mA" or "" (none)
};

// What `hilbench daq probe` shows of one subdevice.
struct ComediSubdeviceInfo {
    int index = 0;
    int type = 0;           // COMEDI_SUBD_*
    std::string type_name;  // "ai", "ao", "dio", ...
    int channels = 0;
    std::uint32_t maxdata = 0;  // of channel 0 (maxdata_per_channel: it differs by channel)
    int bits = 0;               // log2(maxdata + 1), 0 if maxdata + 1 is no power of two
    bool maxdata_per_channel = false;
    std::vector<ComediRangeInfo> ranges;  // of channel 0 (ranges_per_channel: they differ)
    bool ranges_per_channel = false;
    unsigned flags = 0;
    std::vector<std::string> flag_names;  // "readable", "writable", "ground", "diff", ...
};

struct ComediBoardInfo {
    std::string device;
    std::string driver;
    std::string board;
    std::vector<ComediSubdeviceInfo> subdevices;
};

// An open Comedi device (closed when destroyed). Not thread-safe; the loop uses it from one
// thread once set up.
class ComediBoard {
  public:
    // Throws ComediError (bad_input) naming the device, what the system said and how to fix it:
    // no such device (load a driver: comedi_config, the comedi_test driver for a first try),
    // permission denied (the device's group and how to join it), not a Comedi device.
    explicit ComediBoard(const std::string& device);
    ~ComediBoard();
    ComediBoard(const ComediBoard&) = delete;
    ComediBoard& operator=(const ComediBoard&) = delete;

    comedi_t_struct* handle() const noexcept { return handle_; }
    const std::string& device() const noexcept { return device_; }
    const ComediBoardInfo& info() const noexcept { return info_; }

  private:
    std::string device_;
    comedi_t_struct* handle_ = nullptr;
    ComediBoardInfo info_;
};

// The name of a COMEDI_SUBD_* type as probe prints it ("ai", "ao", "di", "do", "dio", ...).
std::string comedi_subdevice_type_name(int type);

// What to tell a user whose device could not be opened with errno `error`: the cause in words
// and the fix (for EACCES the device's group, from stat()).
std::string comedi_open_advice(const std::string& device, int error);

}  // namespace hil::daq
