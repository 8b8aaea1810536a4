#include "fmu_package.h"

#include <dlfcn.h>
#include <stdlib.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "fmi/zip_archive.h"

namespace hil::fmi {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void refuse(const std::string& fmu, const std::string& why) {
    throw std::runtime_error(fmu + ": " + why);
}

std::string make_private_folder() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/hilbench-fmu-XXXXXX";
    if (!mkdtemp(pattern.data()))
        throw std::runtime_error("cannot make a temporary folder for the FMU (" + pattern + ")");
    return pattern;
}

// What binaries/ holds, for the message when linux64 is missing.
std::string platforms_in(const fs::path& binaries) {
    std::string list;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(binaries, ec))
        list += (list.empty() ? "" : ", ") + entry.path().filename().string();
    return list.empty() ? "none" : list;
}

template <class F>
void resolve(void* library, const char* name, F*& out, const std::string& fmu) {
    out = reinterpret_cast<F*>(dlsym(library, name));
    if (!out)
        refuse(fmu, std::string("its binary lacks ") + name +
                        " (every FMI 2.0 Co-Simulation function must be exported)");
}

}  // namespace

std::shared_ptr<const FmuPackage> FmuPackage::open(const std::string& fmu_path) {
    std::shared_ptr<FmuPackage> p(new FmuPackage);
    p->path_ = fmu_path;
    std::error_code ec;
    if (!fs::is_regular_file(fmu_path, ec)) refuse(fmu_path, "no such file");
    p->folder_ = make_private_folder();
    if (const std::string problem = unpack_zip(fmu_path, p->folder_); !problem.empty())
        throw std::runtime_error(problem);

    const fs::path folder(p->folder_);
    std::ifstream xml_file(folder / "modelDescription.xml", std::ios::binary);
    if (!xml_file) refuse(fmu_path, "the archive has no modelDescription.xml at its root");
    std::stringstream xml;
    xml << xml_file.rdbuf();
    std::string error;
    auto md = parse_model_description(xml.str(), &error);
    if (!md) refuse(fmu_path, error);
    p->description_ = std::move(*md);
    const ModelDescription& d = p->description_;
    if (d.cs_model_identifier.empty())
        refuse(fmu_path, std::string("it has no CoSimulation element") +
                             (d.has_model_exchange ? " (it is a Model Exchange FMU)" : "") +
                             "; HIL Bench runs FMI 2.0 Co-Simulation FMUs");

    const fs::path binary = folder / "binaries" / "linux64" / (d.cs_model_identifier + ".so");
    if (!fs::is_regular_file(binary, ec))
        refuse(fmu_path, "no binaries/linux64/" + d.cs_model_identifier +
                             ".so (its binaries: " + platforms_in(folder / "binaries") + ")");
    p->library_ = dlopen(binary.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!p->library_) refuse(fmu_path, std::string("cannot load its binary: ") + dlerror());

    Fmi2Functions& f = p->functions_;
    resolve(p->library_, "fmi2GetVersion", f.get_version, fmu_path);
    resolve(p->library_, "fmi2SetDebugLogging", f.set_debug_logging, fmu_path);
    resolve(p->library_, "fmi2Instantiate", f.instantiate, fmu_path);
    resolve(p->library_, "fmi2FreeInstance", f.free_instance, fmu_path);
    resolve(p->library_, "fmi2SetupExperiment", f.setup_experiment, fmu_path);
    resolve(p->library_, "fmi2EnterInitializationMode", f.enter_initialization_mode, fmu_path);
    resolve(p->library_, "fmi2ExitInitializationMode", f.exit_initialization_mode, fmu_path);
    resolve(p->library_, "fmi2Terminate", f.terminate, fmu_path);
    resolve(p->library_, "fmi2Reset", f.reset, fmu_path);
    resolve(p->library_, "fmi2GetReal", f.get_real, fmu_path);
    resolve(p->library_, "fmi2SetReal", f.set_real, fmu_path);
    resolve(p->library_, "fmi2DoStep", f.do_step, fmu_path);
    const std::string version = f.get_version();
    if (version != "2.0" && !version.starts_with("2.0."))
        refuse(fmu_path, "its binary says fmi2GetVersion() = \"" + version + "\", not 2.0");
    return p;
}

FmuPackage::~FmuPackage() {
    if (library_) dlclose(library_);
    std::error_code ec;
    if (!folder_.empty()) fs::remove_all(folder_, ec);
}

std::string FmuPackage::resource_uri() const {
    // RFC 3986: everything but the unreserved characters and '/' percent-encoded.
    std::string uri = "file://";
    for (const unsigned char c : folder_ + "/resources") {
        if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
            uri += char(c);
        } else {
            char hex[4];
            std::snprintf(hex, sizeof hex, "%%%02X", c);
            uri += hex;
        }
    }
    return uri;
}

}  // namespace hil::fmi
