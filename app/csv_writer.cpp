#include "csv_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

#include "core/units.h"

namespace hil::app {

namespace {

// Appends ",value" (or "," for NaN); `first` omits the comma.
char* put(char* out, double value, bool first = false) {
    if (!first) *out++ = ',';
    if (std::isnan(value)) return out;
    return std::to_chars(out, out + 32, value).ptr;
}

// The internal-signal columns: every controller's, in table order, each name once.
std::vector<std::string_view> internal_columns() {
    std::vector<std::string_view> columns;
    for (const ControllerInfo& row : controller_table()) {
        for (const SignalInfo& signal : row.internal_signals) {
            if (std::find(columns.begin(), columns.end(), signal.column) == columns.end())
                columns.push_back(signal.column);
        }
    }
    return columns;
}

}  // namespace

std::string CsvWriter::header() {
    std::string line =
        "t_s,theta_deg,theta_ref_deg,error_deg,theta_dot_rad_s,p_L_Pa,p1_Pa,p2_Pa,x_v_m,"
        "x_v_dot_m_s,u_A";
    for (std::string_view column : internal_columns()) (line += ',') += column;
    return line + ",command_clipped,endstop_hit";
}

CsvWriter::~CsvWriter() {
    std::string ignored;
    close(&ignored);
}

bool CsvWriter::open(const std::string& path, std::string* error) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) {
        *error = "cannot create the CSV file " + path + ": " + std::strerror(errno);
        return false;
    }
    path_ = path;
    buffer_.reserve(kBufferBytes + 1024);
    line_ends_.reserve(kBufferBytes / 64);
    return true;
}

void CsvWriter::append_line(const char* text, std::size_t size, bool row) {
    if (row) ++rows_given_;
    if (fd_ < 0 || failed()) return;
    buffer_.append(text, size);
    buffer_ += '\n';
    line_ends_.push_back({buffer_.size(), row});
    if (buffer_.size() >= kBufferBytes) flush();
}

void CsvWriter::comment(const std::string& line) { append_line(line.data(), line.size(), false); }

void CsvWriter::write_header(const ControllerInfo* active) {
    internal_slots_.clear();
    for (std::string_view column : internal_columns()) {
        int slot = -1;
        for (std::size_t i = 0; active && i < active->internal_signals.size(); ++i) {
            if (active->internal_signals[i].column == column) slot = static_cast<int>(i);
        }
        internal_slots_.push_back(slot);
    }
    line_.resize(33 * (internal_slots_.size() + 28));  // <= 33 chars a field, 25 fixed fields
    std::string text = header();
    if (rig_columns_) text += ",tau_ext_Nm,p_s_plant_Pa,faults_active,safety";
    if (measured_theta_) text += ",theta_measured_deg";
    if (estimate_columns_) {
        text += reduced_
                    ? ",theta_hat_deg,theta_dot_hat_rad_s,p_L_hat_Pa,x_v_hat_m,x_v_dot_hat_m_s,nees"
                    : ",theta_hat_deg,theta_dot_hat_rad_s,p1_hat_Pa,p2_hat_Pa,x_v_hat_m,"
                      "x_v_dot_hat_m_s,nees";
    }
    append_line(text.data(), text.size(), false);
}

void CsvWriter::add_columns_for(const RunConfig& config) {
    if (uses_real_rig(config)) add_rig_columns(has_sensor_fault(config));
    if (config.observer.kind != ObserverKind::None) add_estimate_columns(config.plant_model);
    if (config.daq.csv_measured) write_measured_values();
}

void CsvWriter::write(const Sample& s) {
    char* const line = line_.data();
    char* out = put(line, s.t_s, true);
    const Measurement state =
        measured_values_ ? s.measured
                         : Measurement{s.theta_rad, s.theta_dot_rad_s, s.p_L_pa,     s.p1_pa,
                                       s.p2_pa,     s.x_v_m,           s.x_v_dot_m_s};
    out = put(out, state.theta_rad * kDegPerRad);
    out = put(out, s.theta_ref_rad * kDegPerRad);
    out = put(out, (state.theta_rad - s.theta_ref_rad) * kDegPerRad);
    out = put(out, state.theta_dot_rad_s);
    out = put(out, state.p_L_pa);
    out = put(out, state.p1_pa);
    out = put(out, state.p2_pa);
    out = put(out, state.x_v_m);
    out = put(out, state.x_v_dot_m_s);
    out = put(out, measured_values_ ? s.u_applied_a : s.u_a);
    for (int slot : internal_slots_) {
        out = put(out, slot < 0 ? std::numeric_limits<double>::quiet_NaN()
                                : s.internal[static_cast<std::size_t>(slot)]);
    }
    *out++ = ',';
    *out++ = s.command_clipped ? '1' : '0';
    *out++ = ',';
    *out++ = s.endstop_hit ? '1' : '0';
    if (rig_columns_) {
        out = put(out, s.tau_ext_nm);
        out = put(out, s.p_s_plant_pa);
        *out++ = ',';
        out = std::to_chars(out, out + 16, s.faults_active).ptr;
        *out++ = ',';
        *out++ = s.safety ? '1' : '0';
    }
    if (measured_theta_) out = put(out, s.theta_measured_rad * kDegPerRad);
    if (estimate_columns_) {
        const std::size_t states = reduced_ ? 5 : 6;
        out = put(out, s.estimate[0] * kDegPerRad);
        for (std::size_t i = 1; i < states; ++i) out = put(out, s.estimate[i]);
        out = put(out, s.estimate_nees);
    }
    append_line(line, static_cast<std::size_t>(out - line), true);
}

void CsvWriter::fail(int error_number, const char* what) {
    if (failed()) return;
    error_ =
        std::string(what) + " the CSV file " + path_ + " failed: " + std::strerror(error_number);
}

bool CsvWriter::flush() {
    std::size_t written = 0;
    int error_number = 0;
    while (written < buffer_.size()) {
        const ssize_t n = ::write(fd_, buffer_.data() + written, buffer_.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            error_number = n < 0 ? errno : ENOSPC;  // errno now, before anything can change it
            break;
        }
        written += static_cast<std::size_t>(n);
    }
    std::size_t whole = 0;  // bytes of the whole lines that reached the file
    for (const LineEnd& line : line_ends_) {
        if (line.end > written) break;
        whole = line.end;
        if (line.row) ++rows_on_disk_;
    }
    bytes_on_disk_ += static_cast<std::int64_t>(whole);
    if (error_number != 0) {
        fail(error_number, "writing");
        // A partial line at the end would read as a row with missing fields: cut it off.
        if (written > whole && ::ftruncate(fd_, bytes_on_disk_) != 0) {
            // not a regular file (/dev/full): there is no partial line to cut
        }
    }
    buffer_.clear();
    line_ends_.clear();
    return error_number == 0;
}

bool CsvWriter::close(std::string* error) {
    if (fd_ < 0) return true;
    if (!failed()) flush();
    if (::close(fd_) != 0) fail(errno, "closing");
    fd_ = -1;
    if (!failed()) return true;
    *error = error_ + "; it keeps " + std::to_string(rows_on_disk_) + " of the " +
             std::to_string(rows_given_) + " rows";
    return false;
}

}  // namespace hil::app
