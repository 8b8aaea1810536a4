// MainWindow: the Sensing dock (measurement filters, observer) follows the run setup: the plant
// model's channels, T's Nyquist bound and the DAQ channels' σ.
#include <exception>

#include "app/daq_setup.h"
#include "ui/main_window.h"
#include "ui/run_panel.h"
#include "ui/sensing_panel.h"

namespace hil::ui {

void MainWindow::connect_sensing() {
    connect(sensing_, &SensingPanel::changed, this, &MainWindow::update_title);
    connect(sensing_, &SensingPanel::changed, this, &MainWindow::refresh_setup_status);
    connect(sensing_, &SensingPanel::changed, this, &MainWindow::refresh_sensing);
    connect(run_panel_, &RunPanel::changed, this, &MainWindow::refresh_sensing);
}

void MainWindow::refresh_sensing() {
    const RunConfig config = edited_config();
    std::array<double, kSensorCount> sigma = config.observer.default_measurement_noise;
    try {
        sigma = app::daq_measurement_noise(config);
    } catch (const std::exception&) {
        // A card set that cannot carry the wiring: Start says so; the defaults stay shown.
    }
    sensing_->set_setup(config.plant_model, config.control_period_s, sigma);
}

}  // namespace hil::ui
