// hilbench: the command line. The command table (command_table.h) chooses the handler; without
// arguments it opens the workbench window (ui/).
#include <QCoreApplication>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli_args.h"
#include "command_table.h"
#include "exit_status.h"
#include "rt_worker/thread_stacks.h"
#include "stop_signals.h"

namespace {

using namespace hil::app;

int run(int argc, char** argv) {
    // Before any thread exists: each would otherwise get (and, locked, hold) 8 MiB of stack.
    if (const std::string why = hil::rt::limit_default_thread_stack(); !why.empty())
        error_line(QString::fromStdString(why));
    const QString first = argc > 1 ? QString::fromLocal8Bit(argv[1]) : QString();
    const CommandInfo* command = find_command(first, argc < 2);
    if (!command) {
        error_line("unknown command " + first);
        std::fputs(qPrintable(help_text()), stderr);
        return kExitBadInput;
    }
    if (command->needs_display && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") &&
        qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY")) {
        error_line(QString(command->name) +
                   ": no display for the window: set DISPLAY, run under xvfb-run, or set "
                   "QT_QPA_PLATFORM=offscreen (hilbench --help lists the commands that need none)");
        return kExitBadInput;
    }
    if (command->run_window) {
        // The window's commands build their own QApplication and keep Ctrl-C's default until the
        // window is up. `hilbench window ...` is `hilbench ...`: the name is dropped.
        if (argc > 1 && first == "window") {
            std::vector<char*> rest{argv[0]};
            rest.insert(rest.end(), argv + 2, argv + argc);
            rest.push_back(nullptr);
            return command->run_window(argc - 1, rest.data());
        }
        return command->run_window(argc, argv);
    }
    // First of all: a SIGINT/SIGTERM from here on stops a run at a period boundary with its
    // summary, even while the config still loads.
    install_stop_signals();
    QCoreApplication application(argc, argv);
    return command->run(QCoreApplication::arguments().mid(2));
}

}  // namespace

int main(int argc, char** argv) {
    // Whatever a command throws ends here, in words, with exit 1: never an abort (134). The
    // stack unwinds first, so a CSV being written is flushed and closed with what it has.
    try {
        return run(argc, argv);
    } catch (const std::exception& error) {
        std::fflush(stdout);
        std::fprintf(stderr, "hilbench: failed: %s\n", error.what());
    } catch (...) {
        std::fflush(stdout);
        std::fprintf(stderr, "hilbench: failed: an unknown error\n");
    }
    return hil::app::kExitFailure;
}
