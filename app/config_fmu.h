#pragma once

#include <QJsonObject>
#include <QString>

#include "app/run_config.h"

namespace hil::app {

class ConfigErrors;
class ObjectReader;

// plant.model "fmu" and plant.fmu (docs/fmi.md): reads the mapping into c.plant_fmu and sets
// c.plant_model to the native model whose sensors the FMU gives (two_chamber with p1 and p2).
void read_plant_fmu(ObjectReader& plant, RunConfig& c, const QString& base_dir);
// Once the whole config is read: opens the FMU, checks the mapping against it and that the
// controller (or the observer) gets every channel it reads; sets c.external_plant.
void attach_plant_fmu(RunConfig& c, ConfigErrors& errors);
// plant.fmu as the config file writes it.
QJsonObject plant_fmu_json(const fmi::FmuSpec& spec);

}  // namespace hil::app
