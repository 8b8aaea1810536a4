#pragma once

#include <QJsonObject>
#include <QMainWindow>
#include <QSize>
#include <QString>
#include <QStringList>
#include <memory>
#include <optional>
#include <vector>

#include "app/run_config.h"
#include "ui/run_bridge.h"

class QAction;
class QLabel;
class QDockWidget;
class QMenu;

namespace hil::ui {

class CompareTable;
struct RunTrace;
class ControllerPanel;
class FaultsPanel;
class ParameterPanel;
class PlotPanel;
class RecentFiles;
class RunHistory;
class RunPanel;
class RunsPanel;
class SensingPanel;
class StatusPanel;
class TuneDialog;
class IdentifyDialog;
class WaveEditor;
class XyPlot;

// QSettings key: whether a full run history asks before it drops an unexported run.
extern const char* const kAskBeforeDroppingKey;

// The workbench: parameters, controller, reference and run setup in docks around the live plots,
// the status panel beside them. It drives the RT worker through a RunBridge (never runs the
// plant itself), and reads, runs and saves exactly the JSON config `--batch` reads.
class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    enum class Severity { Info, Warning, Error };
    static constexpr QSize kDefaultSize{1600, 1000};  // where the screen has room
    static constexpr QSize kFrameAllowance{16, 48};   // title bar and borders of a window manager
    static constexpr int kMinRunDockPx = 200;  // Start/Stop, the duration, the mode: else tabs

    // restore_layout: the window geometry and docks remembered in QSettings (off for tests and
    // screenshots, which want the default layout).
    explicit MainWindow(bool restore_layout = true, QWidget* parent = nullptr);
    ~MainWindow() override;

    // Configs: a file or a built-in preset (":/presets/NAME.json"); errors in words.
    bool open_config(const QString& path, QString* error);
    void load(const RunConfig& config, const QString& source);
    bool save_config_to(const QString& path, QString* error);
    // The panels over the loaded config (not yet validated), and validated as --batch reads it.
    RunConfig edited_config() const;
    std::optional<RunConfig> checked_config(QStringList* errors) const;

    bool start_run();
    void pause_run();
    void resume_run();
    void stop_run();
    void reset_run();

    // The current run's CSV: while it runs, the rows so far (whole rows, continuous).
    bool export_csv(const QString& path, QString* error);
    bool export_run(int history_index, const QString& path, QString* error);
    // .png (at `png_size`; empty: as on the screen) or .pdf
    // The run's CSV rows between the cursors A and B (when both are set), else those in the
    // plots' visible time range: the CSV's own lines, its comments and header kept.
    bool export_visible_csv(const QString& path, QString* error);
    bool export_plots(const QString& path, QString* error, QSize png_size = {}) const;

    // Comparing (main_window_compare.cpp): run `history_index` (or a run's CSV from disk, which
    // joins the history as such) overlaid on the plots, its figures beside the current run's;
    // up to LivePlot::kMaxOverlays at once (one more is refused in words).
    bool overlay_run(int history_index, QString* error);
    bool is_overlaid(const QString& csv_path) const;
    void remove_overlay(const QString& csv_path);
    int overlay_count() const;
    // A run's label as the user typed it (the Runs list's Run cell): in the list, the legends,
    // the compare table and the next session's list. An empty one is refused in words.
    void rename_run(int history_index, const QString& label);
    bool open_overlay_csv(const QString& path, QString* error);
    // The Runs list across restarts: closing keeps where each run's CSV is (QSettings
    // "runs/last_session"); the next window lists those still on disk again, as runs from disk
    // with their error figures from the rows. Returns how many came back.
    void save_session_runs() const;
    int restore_session_runs();
    // Runs ▸ Open CSV's action on a chosen file: overlaid, or refused in the banner.
    void overlay_csv_file(const QString& path);
    void clear_overlay();
    CompareTable* compare() const { return compare_; }
    XyPlot* xy() const { return xy_; }

    // A question with buttons (the first is the default); the index clicked, -1 for Escape.
    int ask(const QString& title, const QString& text, const QStringList& buttons);
    // The same with a check box under the text ("Don't ask again"); *checked says how it was left.
    int ask(const QString& title, const QString& text, const QStringList& buttons,
            const QString& check_box, bool* checked);
    // SIGTERM/SIGINT: stop a run, keep its CSV; says where it is (for stderr).
    QString stop_for_signal();
    void set_recordings_folder(const QString& folder);

    RunBridge& run() { return run_; }
    ParameterPanel* parameters() const { return parameters_; }
    ControllerPanel* controller() const { return controller_; }
    WaveEditor* reference() const { return reference_; }
    RunPanel* run_panel() const { return run_panel_; }
    PlotPanel* plots() const { return plots_; }
    StatusPanel* status() const { return status_; }
    RunHistory& history() { return *history_; }
    RunsPanel* runs_panel() const { return runs_panel_; }
    FaultsPanel* faults_panel() const { return faults_; }
    SensingPanel* sensing_panel() const { return sensing_; }
    // "Inject now" (main_window_faults.cpp): `fault` into the running loop at its next period,
    // logged in the CSV as a change, marked on the plots once it is in effect; false (with
    // *error in words) when no run is going or the run has kMaxFaults faults already.
    bool inject_fault(const FaultSpec& fault, QString* error);
    QAction* run_action(const QString& name) const;  // "start", "pause", "resume", "stop", "reset"
    bool unsaved() const;
    // Whether replacing or closing an edited config asks first (default: the interactive window).
    void set_asks_before_discarding(bool asks) { asks_before_discarding_ = asks; }
    QLabel* banner() const { return banner_; }
    // Who put the banner up. A banner belongs to its action: that action's later success
    // takes it down (another action's banner stays), a newer banner replaces it.
    enum class BannerOwner { Run, Edit, Files, Overlay, Faults };
    void show_banner(const QString& text, Severity severity, BannerOwner owner = BannerOwner::Run);
    // `owner`'s action succeeded: its banner (if it is the one up) goes, and the status bar
    // tells `what` happened.
    void action_succeeded(BannerOwner owner, const QString& what);
    // "running in real time" or "running free ...", as the run's mode is.
    QString running_text() const;
    // The default size (kDefaultSize) within the screen's available geometry (or `available`),
    // centred on it, and the docks sized for it.
    void fit_to_screen();
    void fit_to_screen(const QRect& available);
    // View ▸ Reset layout: every dock back where a first start puts it (shown, docked, tabbed
    // as at first), the window at its default size and the docks sized for the screen.
    void reset_layout();
    void reset_layout(const QRect& available);
    static QSize default_size(const QSize& available, const QSize& minimum);

  protected:
    void closeEvent(QCloseEvent* event) override;
    void showEvent(QShowEvent* event) override;

  private:
    void build_docks();
    void size_docks();                 // once, after fit_to_screen, unless a saved layout came back
    QRect available_geometry() const;  // the screen's, or kDefaultSize without a screen
    bool size_docks_pending_ = false;
    QByteArray first_layout_;  // saveState() before a saved layout is restored
    void build_menus();
    void connect_panels();
    void connect_compare();
    void connect_faults();
    void connect_sensing();
    void refresh_sensing();
    void start_fault_events(const RunConfig& config);
    void on_fault_samples(const std::vector<Sample>& batch);
    void show_fault_report(const app::RunSummary& summary);
    void show_current_figures(const QString& label, const app::RunSummary* summary);
    QDockWidget* dock(const QString& title, const QString& name, QWidget* content,
                      Qt::DockWidgetArea area);
    void post_live();
    // Why `edited` cannot go to the running loop live because of the card's scaling ("" if it can).
    QString card_scaling_change(const RunConfig& edited) const;
    void on_samples(const std::vector<Sample>& batch);
    void on_state(RunBridge::State state);
    void on_ended(const app::RunSummary& summary);
    void refresh_setup_status();
    // The replay's recording just chosen, checked as Start would: refused in the banner, or its
    // rows and length in the status bar.
    void check_recording();
    void open_dialog();

  public:
    // Run ▸ Tune…: a TuneDialog over the checked config (null with a banner if it is invalid).
    TuneDialog* tune_dialog();
    // Run ▸ Identify from recording…: an IdentifyDialog starting from the checked config.
    IdentifyDialog* identify_dialog();

  private:
    bool save_dialog(bool ask);  // true when saved
    // Before the edited config is replaced or the window closes (`what` it is for): Save, Discard
    // or Cancel, as desktop editors ask. True: go on (saved, discarded, or nothing unsaved).
    bool edits_may_go(const QString& what);
    bool add_run_from_disk(const QString& path, const QString& label, QString* error);
    // The PNG export's size: as on the screen (an empty size) or a standard one; none: cancelled.
    std::optional<QSize> ask_png_size();
    void export_dialog(const QString& what);
    void export_run_dialog(int history_index);
    bool copy_csv(const QString& source, const QString& path, bool partial, QString* error) const;
    bool make_room_for_a_run();
    void set_keep(int runs);
    void update_run_actions();
    void update_title();

    RunBridge run_;
    RunConfig base_;
    QString config_path_;
    ParameterPanel* parameters_;
    ControllerPanel* controller_;
    WaveEditor* reference_;
    RunPanel* run_panel_;
    PlotPanel* plots_;
    StatusPanel* status_;
    QLabel* banner_;
    BannerOwner banner_owner_ = BannerOwner::Run;
    bool was_paused_ = false;  // the last state the loop reported was Paused
    CompareTable* compare_;
    QList<std::shared_ptr<const RunTrace>> overlays_;  // by slot; null: a free slot
    void show_overlays();  // on the plots, the XY dock, the compare table and the Runs list
    XyPlot* xy_;
    RunsPanel* runs_panel_ = nullptr;
    FaultList run_faults_;           // the running loop's faults, injected ones included
    std::uint32_t seen_faults_ = 0;  // faults_active of the last sample drawn
    bool seen_safety_ = false;
    RunHistory* history_;
    FaultsPanel* faults_;
    SensingPanel* sensing_;
    QList<QAction*> run_actions_;
    QString title_source_;
    QJsonObject live_json_;   // the config the running loop has now (for the change log)
    QJsonObject saved_json_;  // the config as last opened or saved: the unsaved mark compares to it
    bool closing_ = false;
    bool asks_before_discarding_;  // the interactive window asks; scripted runs and tests opt in
    int run_number_ = 0;
    RecentFiles* recent_ = nullptr;
    QMenu* recent_menu_ = nullptr;
    bool warned_endstop_ = false;
};

}  // namespace hil::ui
