#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "app/batch_run.h"
#include "app/csv_writer.h"
#include "app/run_config.h"
#include "core/step_response.h"
#include "rt_worker/run_engine.h"

namespace hil::ui {

// How the window runs a config: paced on the RT thread or free-running; to the config's
// duration or until stopped.
struct RunMode {
    bool paced = true;
    bool continuous = false;
};

// One run as the window drives it. Wired exactly as app::run_batch wires a batch run (the
// same engine_options, make_wired_setup, recorder thread writing the CSV with CsvWriter), so
// a config run here and by `--batch` computes the same thing; but it does not block: the
// caller drains the live ring on a timer and calls finish() once ended() says so.
class RunSession {
  public:
    // 16 s at 1 kHz: the window drains it 30-60 times a second, so only a window stalled that
    // long loses plotted samples (counted; the CSV has its own 65 s ring). A sample is ~390 bytes
    // and the ring is locked memory: 1 << 16 held 24.5 MiB of the window's RSS.
    static constexpr std::size_t kLiveRingCapacity = 1 << 14;
    // 33 s at 1 kHz for the recorder to write the CSV through a stalled disk (a batch run keeps
    // 65 s); an overrun is counted and said in the summary, never silent. 12 MiB less locked.
    static constexpr std::size_t kRecordRingCapacity = 1 << 15;

    // Builds the engine, opens the CSV and starts the loop. Throws std::exception with a
    // readable message when the run cannot start (card set, RT config, unwritable CSV).
    RunSession(const RunConfig& config, RunMode mode, const std::string& csv_path);
    ~RunSession();
    RunSession(const RunSession&) = delete;
    RunSession& operator=(const RunSession&) = delete;

    void pause() { engine_->pause(); }
    void resume() { engine_->resume(); }
    void request_stop() { engine_->request_stop(); }
    // A live change for the loop, with the lines that describe it ("controller.gains.k_2 200 ->
    // 400"): the recorder writes them as "# change: t=... s ..." comment lines just before the
    // first row that ran with it, so the CSV alone tells what happened and when.
    void post(LiveSettings settings, const std::vector<std::string>& description);
    // A fault added now (engine().inject: at the next period boundary), logged like a change
    // ("# change: t=... s: faults[3] injected: ...") before the first row it was in effect in.
    // False when the run already has kMaxFaults faults.
    bool inject(const FaultSpec& fault, const std::string& description);
    std::size_t fault_count() const { return fault_count_; }  // the config's and injected

    // The loop has ended by itself (duration reached, a failure) or after request_stop().
    bool ended() const { return !engine_->running(); }
    bool finished() const { return finished_; }

    // Calls f(const Sample&) for every sample in the live ring now; returns how many.
    template <class F>
    std::size_t drain(F&& f) {
        return engine_->live_ring()->drain(f);
    }

    // Waits for the loop (at most one period once ended or stopped), drains the recorder,
    // closes the CSV and says how the run went, as run_batch would. Once.
    const app::RunSummary& finish();
    const app::RunSummary& summary() const { return summary_; }

    rt::RunEngine& engine() { return *engine_; }
    const rt::RunEngine& engine() const { return *engine_; }
    const RunConfig& config() const { return config_; }
    RunMode mode() const { return mode_; }
    const std::string& csv_path() const { return csv_path_; }

  private:
    RunConfig config_;
    RunMode mode_;
    std::string csv_path_;
    app::CsvWriter csv_;
    void record(const Sample& sample);  // recorder thread
    StepResponseAccumulator step_;      // recorder thread, read once the recorder has drained

    std::unique_ptr<rt::RunEngine> engine_;
    std::uint32_t posted_ = 0;       // the generation of the last post (GUI thread)
    std::uint32_t written_gen_ = 0;  // recorder thread
    std::mutex changes_mutex_;       // GUI thread ↔ recorder thread (neither is the RT loop)
    std::deque<std::pair<std::uint32_t, std::string>> changes_;
    std::size_t fault_count_ = 0;                                 // GUI thread
    std::deque<std::pair<std::size_t, std::string>> injections_;  // fault index, under the mutex
    std::uint32_t written_faults_ = 0;                            // recorder thread
    app::RunSummary summary_;
    bool finished_ = false;
};

}  // namespace hil::ui
