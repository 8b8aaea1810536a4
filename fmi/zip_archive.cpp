#include "zip_archive.h"

#include <zip.h>

#include <filesystem>
#include <fstream>

namespace hil::fmi {

namespace {

std::string zip_error_text(int code) {
    zip_error_t error;
    zip_error_init_with_code(&error, code);
    std::string text = zip_error_strerror(&error);
    zip_error_fini(&error);
    return text;
}

bool safe_name(const std::string& name) {
    if (name.empty() || name.front() == '/' || name.find('\\') != std::string::npos) return false;
    const std::filesystem::path p(name);
    for (const auto& part : p)
        if (part == "..") return false;
    return true;
}

}  // namespace

std::string write_zip(const std::string& path, const std::vector<ZipEntry>& entries) {
    int code = 0;
    zip_t* archive = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
    if (!archive) return path + ": " + zip_error_text(code);
    for (const ZipEntry& e : entries) {
        zip_source_t* source = zip_source_buffer(archive, e.bytes.data(), e.bytes.size(), 0);
        const zip_int64_t index =
            source ? zip_file_add(archive, e.name.c_str(), source, ZIP_FL_ENC_UTF_8) : -1;
        if (index < 0) {
            if (source) zip_source_free(source);
            const std::string what = zip_strerror(archive);
            zip_discard(archive);
            return path + ": adding " + e.name + ": " + what;
        }
        const zip_uint32_t mode = e.executable ? 0100755 : 0100644;
        zip_file_set_external_attributes(archive, zip_uint64_t(index), 0, ZIP_OPSYS_UNIX,
                                         mode << 16);
    }
    if (zip_close(archive) != 0) {
        const std::string what = zip_strerror(archive);
        zip_discard(archive);
        return path + ": " + what;
    }
    return {};
}

std::string unpack_zip(const std::string& path, const std::string& folder) {
    int code = 0;
    zip_t* archive = zip_open(path.c_str(), ZIP_RDONLY, &code);
    if (!archive) {
        if (code == ZIP_ER_NOZIP) return path + ": not a zip archive (an FMU is a zip file)";
        return path + ": " + zip_error_text(code);
    }
    std::string problem;
    const zip_int64_t count = zip_get_num_entries(archive, 0);
    for (zip_int64_t i = 0; i < count && problem.empty(); ++i) {
        const char* raw = zip_get_name(archive, zip_uint64_t(i), 0);
        const std::string name = raw ? raw : "";
        if (!safe_name(name)) {
            problem = path + ": the entry \"" + name + "\" would land outside the FMU's folder";
            break;
        }
        const std::filesystem::path target = std::filesystem::path(folder) / name;
        std::error_code ec;
        if (name.back() == '/') {
            std::filesystem::create_directories(target, ec);
            continue;
        }
        std::filesystem::create_directories(target.parent_path(), ec);
        zip_file_t* file = zip_fopen_index(archive, zip_uint64_t(i), 0);
        std::ofstream out(target, std::ios::binary);
        if (!file || !out) {
            problem = path + ": cannot unpack " + name +
                      (file ? " (writing " + target.string() + ")"
                            : ": " + std::string(zip_strerror(archive)));
            if (file) zip_fclose(file);
            break;
        }
        char buffer[65536];
        for (zip_int64_t got; (got = zip_fread(file, buffer, sizeof buffer)) != 0;) {
            if (got < 0) {
                problem = path + ": reading " + name + ": " + zip_file_strerror(file);
                break;
            }
            out.write(buffer, got);
        }
        zip_fclose(file);
        if (!out.flush()) problem = path + ": writing " + target.string() + " failed";
    }
    zip_discard(archive);
    return problem;
}

}  // namespace hil::fmi
