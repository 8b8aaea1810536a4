#include "run_config.h"

#include <cmath>
#include <stdexcept>

namespace hil {

PlantParameters controller_model(const SimConfig& config) {
    PlantParameters model = config.plant;
    for (const auto& [key, value] : config.controller_model_overrides) {
        if (const ParameterInfo* info = find_parameter(key)) model.*info->member = value;
    }
    return model;
}

bool uses_real_rig(const SimConfig& c) {
    return c.disturbance.torque_on || c.disturbance.supply_on || c.disturbance.payload_on ||
           c.faults.count > 0 || c.safety.enabled;
}

bool has_sensor_fault(const SimConfig& c) {
    for (std::size_t i = 0; i < c.faults.count; ++i)
        if (c.faults.items[i].target.is_sensor()) return true;
    return false;
}

unsigned long long period_count(const SimConfig& config) {
    return static_cast<unsigned long long>(
        std::llround(config.duration_s / config.control_period_s));
}

std::unique_ptr<Waveform> make_waveform(const WaveConfig& w) {
    if (w.shape.kind != WaveKind::Table) return make_waveform(w.shape);
    std::string error;
    auto table = make_waveform(w.table, &error);
    // Said, not silently replaced by a flat 0 (the config reader checks the samples first, so
    // this is a caller's mistake, e.g. a table shape without its samples).
    if (!table)
        throw std::invalid_argument("the trajectory" +
                                    (w.table_file.empty() ? std::string() : " " + w.table_file) +
                                    ": " + error);
    return table;
}

std::unique_ptr<Controller> make_controller(const SimConfig& config) {
    const ControllerInfo& info = controller_info(config.controller);
    ControllerSetup setup;
    setup.gains = config.gains.get(config.controller);
    setup.model = controller_model(config);
    setup.period_s = config.control_period_s;
    if (info.uses_stimulus) setup.stimulus = make_waveform(config.stimulus);
    if (info.uses_derivatives) setup.derivatives = config.derivatives;
    if (info.uses_replay) setup.replay = config.replay.track;
    if (info.uses_adaptation) setup.adaptation = config.adaptation;
    return info.make(std::move(setup));
}

std::array<bool, kSensorCount> sensed_channels(const SimConfig& config) {
    if (config.observer.kind != ObserverKind::None) return config.observer.sensed;
    std::array<bool, kSensorCount> all{};
    for (Sensor s : plant_sensors(config.plant_model)) all[static_cast<std::size_t>(s)] = true;
    return all;
}

SensorProcessing make_sensor_processing(const SimConfig& config) {
    const PlantParameters model = controller_model(config);
    MeasurementFilters filters(config.filters, config.control_period_s,
                               config.plant_model == PlantKind::TwoChamber, derive(model).alpha);
    std::unique_ptr<EkfObserver> observer;
    if (config.observer.kind == ObserverKind::Ekf) {
        ObserverConfig o = config.observer;
        for (std::size_t i = 0; i < o.measurement_noise.size(); ++i)
            if (!std::isfinite(o.measurement_noise[i]))
                o.measurement_noise[i] = o.default_measurement_noise[i];
        observer =
            std::make_unique<EkfObserver>(config.plant_model, model, config.control_period_s, o);
    }
    return {filters, std::move(observer)};
}

SimulationSetup make_setup(const SimConfig& config) {
    SimulationSetup setup;
    setup.plant_kind = config.plant_model;
    setup.plant_parameters = config.plant;
    setup.integrator = config.integrator;
    setup.period_s = config.control_period_s;
    setup.controller = make_controller(config);
    setup.sensing = make_sensor_processing(config);
    setup.reference = config.reference.shape;
    if (config.reference.shape.kind == WaveKind::Table)
        setup.reference_table = make_waveform(config.reference);
    if (config.disturbance.torque_on)
        setup.rig.torque_nm = make_waveform(config.disturbance.torque);
    if (config.disturbance.supply_on)
        setup.rig.supply_pa = make_waveform(config.disturbance.supply);
    if (config.disturbance.payload_on)
        setup.rig.payload_kg = make_waveform(config.disturbance.payload);
    setup.rig.faults = config.faults;
    setup.rig.faults_seed = config.faults_seed;
    setup.safety = config.safety;
    setup.external_plant = config.external_plant;
    return setup;
}

LiveSettings live_settings(const SimConfig& config) {
    return {{config.gains.get(config.controller), controller_model(config)},
            config.reference.shape,
            config.plant};
}

}  // namespace hil
