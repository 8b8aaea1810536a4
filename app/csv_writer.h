#pragma once

#include <cstdio>
#include <string>

#include "core/sample.h"

namespace hil::app {

// The run's CSV: one header line, then one row per control period. The first eleven columns
// are the contract of the foundation issue; the backstepping errors and flags follow.
// Numbers are shortest round-trip doubles with '.' decimals whatever the locale; NaN
// (p1/p2 of the reduced model, e_i of other controllers) is an empty field.
class CsvWriter {
public:
    CsvWriter() = default;
    ~CsvWriter();
    CsvWriter(const CsvWriter&) = delete;
    CsvWriter& operator=(const CsvWriter&) = delete;

    // Creates the file and writes the header, after `comment_lines` ("# ..." lines) if any.
    bool open(const std::string& path, const std::string& comment_lines, std::string* error);
    void write(const Sample& sample);
    // Flushes and closes; false (with *error) if anything failed to reach the file.
    bool close(std::string* error);
    bool is_open() const { return file_ != nullptr; }
    std::uint64_t rows() const { return rows_; }

    static const char* header();

private:
    std::FILE* file_ = nullptr;
    std::string path_;
    std::uint64_t rows_ = 0;
    bool failed_ = false;
};

}  // namespace hil::app
