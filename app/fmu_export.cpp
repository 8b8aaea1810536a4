#include "fmu_export.h"

#include <QCryptographicHash>
#include <QDateTime>
#include <QFile>
#include <QXmlStreamWriter>
#include <set>

#include "core/enum_names.h"
#include "core/format.h"
#include "fmi/joint_variables.h"
#include "fmi/si_units.h"
#include "fmi/zip_archive.h"

namespace hil::app {

namespace {

using fmi::Causality;
using fmi::JointSignal;
using fmi::VariableType;

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), qsizetype(s.size())); }
QString number(double v) { return QString::fromStdString(shortest(v)); }
QString model_label(PlantKind kind) { return qs(kPlantKindNames[index_of(kind)].label); }

// The FMU's name of a unit core writes ("m³" → "m3"); "" for a dimensionless one.
QString fmi_unit(std::string_view core_unit) {
    const fmi::SiUnit* u = fmi::find_si_unit(core_unit);
    return u ? qs(u->fmi) : QString();
}

double input_start(const RunConfig& c, unsigned vr) {
    return vr == fmi::kVrSupply ? c.plant.p_s : 0.0;  // u_A and tau_ext start at 0
}

// One row of the exported variables, signals then parameters, in ModelVariables' order.
struct Row {
    const JointSignal* signal = nullptr;
    const ParameterInfo* parameter = nullptr;
};

std::vector<Row> rows(const RunConfig& c) {
    std::vector<Row> out;
    for (const JointSignal& s : fmi::kJointSignals)
        if (fmi::signal_in_model(s, c.plant_model)) out.push_back({&s, nullptr});
    for (const ParameterInfo& p : parameter_table()) out.push_back({nullptr, &p});
    return out;
}

QByteArray start_values(const RunConfig& c, double max_substep_s) {
    QByteArray text = "model " + QByteArray(name_of(c.plant_model).data()) + "\n";
    text += "max_substep_s " + QByteArray::fromStdString(shortest(max_substep_s)) + "\n";
    for (const ParameterInfo& p : parameter_table())
        text += "param " + QByteArray(p.key.data(), qsizetype(p.key.size())) + " " +
                QByteArray::fromStdString(shortest(c.plant.*p.member)) + "\n";
    for (const JointSignal& s : fmi::kJointSignals)
        if (s.causality == Causality::Input)
            text += "input " + QByteArray(s.name.data(), qsizetype(s.name.size())) + " " +
                    QByteArray::fromStdString(shortest(input_start(c, s.vr))) + "\n";
    return text;
}

QString guid_of(const QByteArray& values) {
    const QByteArray h = QCryptographicHash::hash("hilbench " HILBENCH_VERSION "\n" + values,
                                                  QCryptographicHash::Sha1)
                             .toHex();
    return QString("{%1-%2-%3-%4-%5}")
        .arg(QString(h.mid(0, 8)), QString(h.mid(8, 4)), QString(h.mid(12, 4)),
             QString(h.mid(16, 4)), QString(h.mid(20, 12)));
}

void write_units(QXmlStreamWriter& x, const std::vector<Row>& all) {
    std::set<QString> used;
    for (const Row& r : all) used.insert(fmi_unit(r.signal ? r.signal->unit : r.parameter->unit));
    x.writeStartElement("UnitDefinitions");
    for (const fmi::SiUnit& u : fmi::kSiUnits) {
        if (!used.count(qs(u.fmi))) continue;
        x.writeStartElement("Unit");
        x.writeAttribute("name", qs(u.fmi));
        x.writeStartElement("BaseUnit");
        for (std::size_t i = 0; i < u.exponents.size(); ++i)
            if (u.exponents[i] != 0)
                x.writeAttribute(qs(fmi::kBaseUnitNames[i]), QString::number(u.exponents[i]));
        x.writeEndElement();
        x.writeEndElement();
    }
    x.writeEndElement();
}

void write_variable(QXmlStreamWriter& x, const RunConfig& c, const Row& r) {
    x.writeStartElement("ScalarVariable");
    if (r.signal) {
        const JointSignal& s = *r.signal;
        const bool input = s.causality == Causality::Input;
        x.writeAttribute("name", qs(s.name));
        x.writeAttribute("valueReference", QString::number(s.vr));
        x.writeAttribute("description", qs(s.description));
        x.writeAttribute("causality", input ? "input" : "output");
        x.writeAttribute("variability",
                         s.type == VariableType::Boolean ? "discrete" : "continuous");
        if (!input) x.writeAttribute("initial", "calculated");
        x.writeStartElement(s.type == VariableType::Boolean ? "Boolean" : "Real");
        if (!fmi_unit(s.unit).isEmpty()) x.writeAttribute("unit", fmi_unit(s.unit));
        if (input) x.writeAttribute("start", number(input_start(c, s.vr)));
    } else {
        const ParameterInfo& p = *r.parameter;
        const auto row = std::size_t(&p - parameter_table().data());
        x.writeAttribute("name", qs(p.key));
        x.writeAttribute("valueReference", QString::number(fmi::kParameterVrBase + row));
        x.writeAttribute("description", qs(p.description));
        x.writeAttribute("causality", "parameter");
        x.writeAttribute("variability", fmi::parameter_tunable(p.key) ? "tunable" : "fixed");
        x.writeAttribute("initial", "exact");
        x.writeStartElement("Real");
        if (!fmi_unit(p.unit).isEmpty()) x.writeAttribute("unit", fmi_unit(p.unit));
        x.writeAttribute("start", number(c.plant.*p.member));
        x.writeAttribute("min", number(p.min));
        x.writeAttribute("max", number(p.max));
    }
    x.writeEndElement();
    x.writeEndElement();
}

QByteArray model_description(const RunConfig& c, const QString& guid) {
    const std::vector<Row> all = rows(c);
    QByteArray xml;
    QXmlStreamWriter x(&xml);
    x.setAutoFormatting(true);
    x.writeStartDocument();
    x.writeStartElement("fmiModelDescription");
    x.writeAttribute("fmiVersion", "2.0");
    x.writeAttribute("modelName", kJointModelIdentifier);
    x.writeAttribute("guid", guid);
    x.writeAttribute(
        "description",
        "HIL Bench: 1-DOF hydraulic exoskeleton joint, " + model_label(c.plant_model) +
            (c.description.empty() ? QString()
                                   : " (" + QString::fromStdString(c.description) + ")"));
    x.writeAttribute("generationTool", "HIL Bench " HILBENCH_VERSION);
    x.writeAttribute("generationDateAndTime",
                     QDateTime::currentDateTimeUtc().toString(Qt::ISODate));
    x.writeAttribute("variableNamingConvention", "flat");
    x.writeAttribute("numberOfEventIndicators", "0");
    x.writeStartElement("CoSimulation");
    x.writeAttribute("modelIdentifier", kJointModelIdentifier);
    x.writeAttribute("needsExecutionTool", "false");
    x.writeAttribute("canHandleVariableCommunicationStepSize", "true");
    x.writeAttribute("canInterpolateInputs", "false");
    x.writeAttribute("maxOutputDerivativeOrder", "0");
    x.writeAttribute("canRunAsynchronuously", "false");  // the standard's spelling
    x.writeAttribute("canBeInstantiatedOnlyOncePerProcess", "false");
    x.writeAttribute("canNotUseMemoryManagementFunctions", "true");
    x.writeAttribute("canGetAndSetFMUstate", "true");
    x.writeAttribute("canSerializeFMUstate", "true");
    x.writeAttribute("providesDirectionalDerivative", "false");
    x.writeEndElement();
    write_units(x, all);
    x.writeStartElement("DefaultExperiment");
    x.writeAttribute("startTime", "0");
    x.writeAttribute("stopTime", number(c.duration_s));
    x.writeAttribute("stepSize", number(c.control_period_s));
    x.writeEndElement();
    x.writeStartElement("ModelVariables");
    for (const Row& r : all) write_variable(x, c, r);
    x.writeEndElement();
    x.writeStartElement("ModelStructure");
    for (const char* section : {"Outputs", "InitialUnknowns"}) {
        x.writeStartElement(section);
        for (std::size_t i = 0; i < all.size(); ++i) {
            if (!all[i].signal || all[i].signal->causality != Causality::Output) continue;
            x.writeStartElement("Unknown");
            x.writeAttribute("index", QString::number(i + 1));
            x.writeEndElement();
        }
        x.writeEndElement();
    }
    x.writeEndElement();
    x.writeEndElement();
    x.writeEndDocument();
    return xml;
}

QByteArray documentation(const RunConfig& c, const QString& guid, double max_substep_s) {
    QString html =
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>hilbench_joint</title>"
        "<style>body{font-family:sans-serif;max-width:60em}td,th{padding:2px 8px;text-align:"
        "left}</style></head><body>\n<h1>hilbench_joint: a hydraulic exoskeleton joint</h1>\n";
    html +=
        "<p>A 1-DOF joint: a servo valve drives a single-rod cylinder that swings an arm, as "
        "HIL Bench models it (its docs/model.md), exported by HIL Bench " HILBENCH_VERSION
        ". Model: <b>" +
        model_label(c.plant_model).toHtmlEscaped() + "</b>. GUID " + guid + ".</p>\n";
    html +=
        "<h2>How it steps</h2><p>FMI 2.0 Co-Simulation. <code>fmi2DoStep(h)</code> holds the "
        "inputs over the step and integrates with classic RK4 in sub-steps of at most " +
        number(max_substep_s) +
        " s (the exporting config's T/n_sub), so any communication step works; a step of " +
        number(c.control_period_s) +
        " s reproduces HIL Bench's own loop to the bit. The arm stops at theta_min and "
        "theta_max as in HIL Bench's loop (a velocity into the stop becomes 0). The state "
        "can be saved, restored and serialized (fmi2Get/SetFMUstate).</p>\n";
    html +=
        "<h2>Variables</h2><table><tr><th>name</th><th>causality</th><th>variability</th>"
        "<th>unit</th><th>start</th><th>range</th><th>description</th></tr>\n";
    for (const Row& r : rows(c)) {
        if (r.signal) {
            const JointSignal& s = *r.signal;
            const bool input = s.causality == Causality::Input;
            html += "<tr><td>" + qs(s.name) + "</td><td>" + (input ? "input" : "output") +
                    "</td><td>" + (s.type == VariableType::Boolean ? "discrete" : "continuous") +
                    "</td><td>" + fmi_unit(s.unit) + "</td><td>" +
                    (input ? number(input_start(c, s.vr)) : QString()) + "</td><td></td><td>" +
                    qs(s.description).toHtmlEscaped() + "</td></tr>\n";
        } else {
            const ParameterInfo& p = *r.parameter;
            html += "<tr><td>" + qs(p.key) + "</td><td>parameter</td><td>" +
                    (fmi::parameter_tunable(p.key) ? "tunable" : "fixed") + "</td><td>" +
                    fmi_unit(p.unit) + "</td><td>" + number(c.plant.*p.member) + "</td><td>[" +
                    number(p.min) + ", " + number(p.max) + "]</td><td>" +
                    qs(p.description).toHtmlEscaped() + "</td></tr>\n";
        }
    }
    html +=
        "</table>\n<h2>Limits</h2><ul>"
        "<li>Co-Simulation only; no Model Exchange, no directional derivatives, no input "
        "derivatives (inputs are held over a step).</li>"
        "<li>A parameter set outside its range, or against another (d &lt; D, p_t &lt; p_s, "
        "theta_min &lt; theta_max), is refused with fmi2Error and the reason through the "
        "logger; a fixed parameter (the geometry) may be set only before "
        "fmi2ExitInitializationMode.</li>"
        "<li>p_s_Pa is the supply the valve sees during the run; the parameter p_s sets the "
        "initial chamber pressures (at rest, holding the arm against gravity).</li>"
        "<li>The rig's faults, the DAQ and the controllers of HIL Bench are not in the FMU: "
        "it is the plant alone.</li>"
        "<li>Binary: linux64, needing only libc and libm (the C++ runtime is linked in).</li>"
        "</ul></body></html>\n";
    return html.toUtf8();
}

}  // namespace

JointFmuFiles joint_fmu_files(const RunConfig& config) {
    const double max_substep_s = config.control_period_s / config.integrator.substeps;
    JointFmuFiles f;
    const QByteArray values = start_values(config, max_substep_s);
    f.guid = guid_of(values);
    f.start_values = "guid " + f.guid.toUtf8() + "\n" + values;
    f.model_description = model_description(config, f.guid);
    f.documentation = documentation(config, f.guid, max_substep_s);
    return f;
}

QString write_joint_fmu(const RunConfig& config, const QString& zip_path, QString* guid) {
    QFile file(":/fmi/hilbench_joint.so");
    if (!file.open(QIODevice::ReadOnly))
        return "this hilbench was built without the joint FMU's binary (:/fmi)";
    const QByteArray binary = file.readAll();
    const JointFmuFiles files = joint_fmu_files(config);
    if (guid) *guid = files.guid;
    const std::string so = std::string("binaries/linux64/") + kJointModelIdentifier + ".so";
    const std::vector<fmi::ZipEntry> entries = {
        {"modelDescription.xml", files.model_description.toStdString()},
        {so, binary.toStdString(), true},
        {"resources/start_values.txt", files.start_values.toStdString()},
        {"documentation/index.html", files.documentation.toStdString()},
    };
    return QString::fromStdString(fmi::write_zip(zip_path.toStdString(), entries));
}

}  // namespace hil::app
