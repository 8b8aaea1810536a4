// libFuzzer target: a results CSV's bytes through the one CSV reader and the results table
// (what merge and plot read: comments, quoting, control characters, field counts). Must never
// crash, hang or leak; a table it returns must be rectangular.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "app/sweep_results.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    QString error;
    const auto table = hil::app::parse_results(bytes, "fuzz.csv", &error);
    if (!table) return 0;
    for (const QStringList& row : table->rows) {
        if (row.size() != table->columns.size()) std::abort();  // the reader promised otherwise
    }
    // What it reads back is what the writer writes again.
    (void)hil::app::results_preamble(*table);
    return 0;
}
