#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/run_config.h"
#include "core/controllers/controller_info.h"
#include "core/sample.h"

namespace hil::app {

// The run's CSV: one header line, then one row per control period. The first eleven columns (t_s ..
// u_A, docs/csv.md) are the same for every run and always in this order; then one column per
// internal signal any controller of the table declares (backstepping's e1..e5; a name two
// controllers share is one column), filled from Sample::internal for the run's controller; then the
// flags. Numbers are shortest round-trip doubles with '.' decimals whatever the locale; NaN (p1/p2
// of the reduced model, the internal signals of other controllers) is an empty field.
//
// Honest about the disk: lines are buffered and written with write(2); rows() counts only the
// rows whose bytes the kernel took. On the first failed write (a full disk, /dev/full) the
// errno is kept for the message, a partial last line is cut off again (ftruncate) so the file
// ends on a whole row, and every later row is counted as lost.
class CsvWriter {
  public:
    CsvWriter() = default;
    ~CsvWriter();
    CsvWriter(const CsvWriter&) = delete;
    CsvWriter& operator=(const CsvWriter&) = delete;

    // Creates the file. Then: any comment() lines, write_header(active), rows.
    bool open(const std::string& path, std::string* error);
    void comment(const std::string& line);  // "# ..." before the header
    // `active`: whose internal signals the rows carry (null: none, e.g. the plant node).
    void write_header(const ControllerInfo* active);
    // The real rig's columns (docs/model.md §6), appended after the others: tau_ext_Nm,
    // p_s_plant_Pa, faults_active (bit i: faults[i]), safety (0/1), and with `measured_theta`
    // theta_measured_deg. Only for a config that uses them: any other config's CSV has none of
    // them. Call before write_header.
    void add_rig_columns(bool measured_theta) {
        rig_columns_ = true;
        measured_theta_ = measured_theta;
    }
    // With an observer (observer.type != none), appended after every other column: its
    // estimate of each state (theta_hat_deg, theta_dot_hat_rad_s, p1_hat_Pa, p2_hat_Pa or, for
    // the reduced model, p_L_hat_Pa, x_v_hat_m, x_v_dot_hat_m_s) and nees, the normalised
    // estimation error squared against the true state. Call before write_header.
    void add_estimate_columns(PlantKind kind) {
        estimate_columns_ = true;
        reduced_ = kind == PlantKind::Reduced;
    }
    // The optional columns a config asks for (rig, measured θ, estimates): what both the batch
    // run and the window's run call.
    void add_columns_for(const RunConfig& config);
    // daq.csv_values "measured": θ .. ẋ_v and error_deg from Sample::measured (what the DAQ read),
    // u_A what the DAQ's output made of the command (quantized): a rig's log.
    void write_measured_values() { measured_values_ = true; }
    void write(const Sample& sample);
    // Flushes and closes; false (with *error: the path, the errno's text, the rows kept and
    // lost) if anything failed to reach the file.
    bool close(std::string* error);
    bool is_open() const { return fd_ >= 0; }
    bool failed() const { return !error_.empty(); }
    std::uint64_t rows() const { return rows_on_disk_; }  // complete rows in the file

    static std::string header();

  private:
    void append_line(const char* text, std::size_t size, bool row);
    bool flush();
    void fail(int error_number, const char* what);

    static constexpr std::size_t kBufferBytes = 64 * 1024;

    int fd_ = -1;
    std::string path_;
    std::string buffer_;
    struct LineEnd {
        std::size_t end;  // offset in buffer_ just past the '\n'
        bool row;
    };
    std::vector<LineEnd> line_ends_;
    std::int64_t bytes_on_disk_ = 0;  // whole lines only
    std::uint64_t rows_given_ = 0;
    std::uint64_t rows_on_disk_ = 0;
    std::string error_;
    std::vector<char> line_;  // one row's text, sized by write_header
    std::vector<int>
        internal_slots_;  // per internal-signal column: its Sample::internal index or -1
    bool rig_columns_ = false;
    bool measured_theta_ = false;
    bool measured_values_ = false;
    bool estimate_columns_ = false;
    bool reduced_ = false;
};

}  // namespace hil::app
