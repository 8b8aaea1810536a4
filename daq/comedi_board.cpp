#include "daq/comedi_board.h"

#include <comedilib.h>
#include <grp.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace hil::daq {

namespace {

constexpr const char* kFirstSteps =
    "for a first try without a board: 'sudo modprobe comedi comedi_num_legacy_minors=4', "
    "'sudo modprobe comedi_test', 'sudo comedi_config /dev/comedi0 comedi_test'";

std::string group_of(const std::string& device) {
    struct stat st {};
    if (::stat(device.c_str(), &st) != 0) return {};
    const group* g = ::getgrgid(st.st_gid);
    return g ? g->gr_name : std::to_string(st.st_gid);
}

std::string unit_name(unsigned unit) {
    switch (unit) {
        case UNIT_volt:
            return "V";
        case UNIT_mA:
            return "mA";
        default:
            return "";
    }
}

std::vector<std::string> flag_names(unsigned flags) {
    static constexpr struct {
        unsigned bit;
        const char* name;
    } kFlags[] = {
        {SDF_READABLE, "readable"},
        {SDF_WRITABLE, "writable"},
        {SDF_GROUND, "ground"},
        {SDF_COMMON, "common"},
        {SDF_DIFF, "diff"},
        {SDF_OTHER, "other"},
        {SDF_CMD_READ, "cmd_read"},
        {SDF_CMD_WRITE, "cmd_write"},
        {SDF_SOFT_CALIBRATED, "soft_calibrated"},
        {SDF_LSAMPL, "lsampl"},
        {SDF_BUSY, "busy"},
        {SDF_LOCKED, "locked"},
    };
    std::vector<std::string> names;
    for (const auto& f : kFlags)
        if (flags & f.bit) names.emplace_back(f.name);
    return names;
}

int bits_of(std::uint32_t maxdata) {
    const std::uint64_t levels = std::uint64_t{maxdata} + 1;
    if ((levels & (levels - 1)) != 0) return 0;
    int bits = 0;
    while ((std::uint64_t{1} << bits) < levels) ++bits;
    return bits;
}

ComediSubdeviceInfo subdevice_info(comedi_t* handle, int index) {
    ComediSubdeviceInfo s;
    s.index = index;
    s.type = comedi_get_subdevice_type(handle, static_cast<unsigned>(index));
    s.type_name = comedi_subdevice_type_name(s.type);
    const int flags = comedi_get_subdevice_flags(handle, static_cast<unsigned>(index));
    s.flags = flags < 0 ? 0u : static_cast<unsigned>(flags);
    s.flag_names = flag_names(s.flags);
    if (s.type == COMEDI_SUBD_UNUSED) return s;
    const unsigned sub = static_cast<unsigned>(index);
    s.channels = std::max(0, comedi_get_n_channels(handle, sub));
    if (s.channels == 0) return s;
    s.maxdata = comedi_get_maxdata(handle, sub, 0);
    s.bits = bits_of(s.maxdata);
    s.maxdata_per_channel = comedi_maxdata_is_chan_specific(handle, sub) == 1;
    s.ranges_per_channel = comedi_range_is_chan_specific(handle, sub) == 1;
    const int n_ranges = comedi_get_n_ranges(handle, sub, 0);
    for (int r = 0; r < n_ranges; ++r) {
        const comedi_range* range = comedi_get_range(handle, sub, 0, static_cast<unsigned>(r));
        if (range) s.ranges.push_back({range->min, range->max, unit_name(range->unit)});
    }
    return s;
}

}  // namespace

std::string comedi_subdevice_type_name(int type) {
    static constexpr const char* kNames[] = {"unused", "ai",      "ao",    "di",     "do",
                                             "dio",    "counter", "timer", "memory", "calib",
                                             "proc",   "serial",  "pwm"};
    if (type >= 0 && type < static_cast<int>(std::size(kNames))) return kNames[type];
    return "type " + std::to_string(type);
}

std::string comedi_open_advice(const std::string& device, int error) {
    const std::string said = device + ": " + std::strerror(error);
    switch (error) {
        case ENOENT:
        case ENODEV:
        case ENXIO:
            return said +
                   ": no Comedi device there; load the board's driver and attach it "
                   "('sudo comedi_config " +
                   device +
                   " DRIVER [OPTIONS]'; PCI and USB boards attach themselves once "
                   "their driver module is loaded), or " +
                   kFirstSteps;
        case EACCES:
        case EPERM: {
            const std::string group = group_of(device);
            return said + ": this user may not open it; " +
                   (group.empty() || group == "root"
                        ? std::string("give the device to a group, e.g. 'sudo chgrp iocard ") +
                              device + " && sudo chmod g+rw " + device +
                              "' (a udev rule makes it last), then "
                        : "it belongs to group '" + group + "': ") +
                   "join the group with 'sudo usermod -aG " +
                   (group.empty() || group == "root" ? std::string("iocard") : group) +
                   " $USER' and log in again";
        }
        case ENOTTY:
        case EINVAL:
            return said +
                   ": not a Comedi device (a Comedi device answers COMEDI_DEVINFO); "
                   "is the path right? 'ls -l /dev/comedi*'";
        case EBUSY:
            return said + ": another program holds it (find it with 'fuser " + device + "')";
        default:
            return said;
    }
}

ComediBoard::ComediBoard(const std::string& device) : device_(device) {
    // comedilib prints its own complaints on stderr unless told not to: the messages here say it.
    comedi_loglevel(0);
    errno = 0;
    handle_ = comedi_open(device.c_str());
    if (!handle_) {
        const int error = errno != 0 ? errno : comedi_errno();
        throw ComediError(comedi_open_advice(device, error), true);
    }
    info_.device = device;
    info_.driver = comedi_get_driver_name(handle_) ? comedi_get_driver_name(handle_) : "";
    info_.board = comedi_get_board_name(handle_) ? comedi_get_board_name(handle_) : "";
    const int n = comedi_get_n_subdevices(handle_);
    for (int i = 0; i < n; ++i) info_.subdevices.push_back(subdevice_info(handle_, i));
}

ComediBoard::~ComediBoard() {
    if (handle_) comedi_close(handle_);
}

}  // namespace hil::daq
