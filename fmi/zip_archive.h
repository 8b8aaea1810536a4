#pragma once

#include <string>
#include <vector>

// FMUs are zip archives (FMI 2.0 section 2.3). Both directions through Debian's libzip.
namespace hil::fmi {

struct ZipEntry {
    std::string name;   // the path inside the archive, '/'-separated
    std::string bytes;  // the file's contents
    bool executable = false;
};

// Writes `entries` as a new zip at `path` (replaced). Empty on success, else what failed.
std::string write_zip(const std::string& path, const std::vector<ZipEntry>& entries);

// Unpacks every file of the zip at `path` under `folder` (which exists). Refuses entries whose
// names climb out of the folder ("../", absolute). Empty on success, else what is wrong, in
// words: "not a zip archive", an unreadable entry.
std::string unpack_zip(const std::string& path, const std::string& folder);

}  // namespace hil::fmi
