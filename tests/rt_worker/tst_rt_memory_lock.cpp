// lock_loop_memory: every mapping the loop can touch resident and locked whole, Qt's and ICU's
// libraries locked only as they are touched, and later memory locked on first touch.
#include <sys/mman.h>

#include <QtTest>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rt_test_config.h"
#include "rt_worker/memory_lock.h"

using hil::rt::lock_loop_memory;
using hil::rt::outside_the_loop;

namespace {

// One /proc/self/smaps entry, sizes in KiB.
struct Entry {
    std::uintptr_t start = 0;
    std::string perms, path;
    long size = 0, rss = 0, locked = 0;
};

std::vector<Entry> smaps() {
    std::vector<Entry> out;
    std::ifstream in("/proc/self/smaps");
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream fields(line);
        std::string first;
        fields >> first;
        if (first.find('-') != std::string::npos && first.back() != ':') {
            Entry e;
            e.start = std::stoull(first.substr(0, first.find('-')), nullptr, 16);
            std::string offset, device, inode;
            fields >> e.perms >> offset >> device >> inode;
            std::getline(fields >> std::ws, e.path);
            out.push_back(e);
        } else if (!out.empty()) {
            long kib = 0;
            fields >> kib;
            if (first == "Size:") out.back().size = kib;
            if (first == "Rss:") out.back().rss = kib;
            if (first == "Locked:") out.back().locked = kib;
        }
    }
    return out;
}

Entry entry_at(const void* address) {
    Entry found;
    for (const Entry& e : smaps()) {
        if (e.start <= reinterpret_cast<std::uintptr_t>(address)) found = e;
    }
    return found;
}

QString described(const Entry& e) {
    return QString("%1 %2: size %3 KiB, rss %4, locked %5")
        .arg(QString::fromStdString(e.path), QString::fromStdString(e.perms))
        .arg(e.size)
        .arg(e.rss)
        .arg(e.locked);
}

}  // namespace

class TestMemoryLock : public QObject {
    Q_OBJECT
  private slots:
    void the_loop_never_runs_qt_icu_or_fonts() {
        QVERIFY(outside_the_loop("/usr/lib/x86_64-linux-gnu/libQt6Widgets.so.6.4.2"));
        QVERIFY(outside_the_loop("/usr/lib/x86_64-linux-gnu/libicudata.so.72.1"));
        QVERIFY(outside_the_loop("/usr/lib/x86_64-linux-gnu/qt6/plugins/platforms/libqxcb.so"));
        QVERIFY(outside_the_loop("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"));
        QVERIFY(outside_the_loop("/memfd:xorg (deleted)"));
        QVERIFY(!outside_the_loop(""));
        QVERIFY(!outside_the_loop("[heap]"));
        QVERIFY(!outside_the_loop("[stack]"));
        QVERIFY(!outside_the_loop("/usr/lib/x86_64-linux-gnu/libgsl.so.27.0.0"));
        QVERIFY(!outside_the_loop("/usr/lib/x86_64-linux-gnu/libstdc++.so.6.0.30"));
        QVERIFY(!outside_the_loop("/work/main/build/hilbench"));
    }

    void the_loops_mappings_are_resident_and_locked_whole_the_rest_as_touched() {
        if (!kLockMemoryInTests) QSKIP("sanitizer build: mlockall is a no-op there");
        if (const int error = lock_loop_memory(); error != 0)
            QSKIP(qPrintable(QString("mlockall refused here: errno %1").arg(error)));
        const Entry code = entry_at(reinterpret_cast<const void*>(&lock_loop_memory));
        QVERIFY2(code.size > 0 && code.locked == code.size, qPrintable(described(code)));
        static int in_data = 0;
        const Entry data = entry_at(&in_data);
        QVERIFY2(data.locked == data.size, qPrintable(described(data)));

        Entry icu;  // the data itself: the largest of its mappings
        for (const Entry& e : smaps()) {
            if (e.path.find("libicudata") != std::string::npos && e.size > icu.size) icu = e;
        }
        QVERIFY2(icu.size > 1024, "Qt Core maps ICU's data; this test expects to see it");
        QVERIFY2(icu.rss < icu.size / 2, qPrintable(described(icu)));  // not paged in whole
        QCOMPARE(icu.locked, icu.rss);                                 // what is there is locked

        // Allocated after the lock: locked page by page as it is touched, not whole.
        const std::size_t bytes = 8 << 20;
        void* later =
            mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        QVERIFY(later != MAP_FAILED);
        QCOMPARE(entry_at(later).rss, 0L);
        static_cast<volatile char*>(later)[0] = 1;
        const Entry touched = entry_at(later);
        QVERIFY2(touched.rss > 0 && touched.rss <= 64 && touched.locked == touched.rss,
                 qPrintable(described(touched)));
        munmap(later, bytes);
        munlockall();
    }
};

QTEST_GUILESS_MAIN(TestMemoryLock)
#include "tst_rt_memory_lock.moc"
