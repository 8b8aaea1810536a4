// libFuzzer target: a sweep spec's bytes through the spec reader (the JSON gate, the schema,
// the grid and Monte Carlo rules, the point count's overflow checks, the base config), then
// the configs of its first points as a sweep builds them. Must never crash, hang or leak.
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "app/sweep_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    QStringList errors;
    const auto spec = hil::app::parse_sweep_spec(bytes, "/nonexistent/fuzz_spec.json", &errors);
    if (!spec) return 0;
    // The first and the last points: the grid's ends and the last Monte Carlo sample.
    for (std::uint64_t i : {std::uint64_t(0), spec->points() - 1}) {
        QStringList point_errors;
        (void)hil::app::point_config(*spec, i, &point_errors);
    }
    return 0;
}
