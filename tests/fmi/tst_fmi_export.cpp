// `hilbench export-fmu` through the real binary, then the FMU as another tool takes it: its
// modelDescription checked against the FMI 2.0 rules importers rely on (read with Qt's XML
// reader, not the project's importer), its binary's dependencies and exports (readelf, nm), and
// the binary itself loaded with dlopen and driven through the fmi2 functions: steps against
// core's native plant, a parameter out of range, reset, state get/set and serialization.
#include <dlfcn.h>

#include <QMap>
#include <QRegularExpression>
#include <QSet>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QtTest>
#include <cstdarg>
#include <cstring>

#include "cli_runner.h"
#include "core/plant_stage.h"
#include "fmi/fmi2_api.h"
#include "fmi/zip_archive.h"

namespace {

QStringList g_log;  // what the FMU said through the logger

void logger(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String message, ...) {
    char text[1024];
    va_list args;
    va_start(args, message);
    std::vsnprintf(text, sizeof text, message, args);
    va_end(args);
    g_log << text;
}

struct Variable {
    QString name, causality, variability, initial, type, unit;
    unsigned vr = 0;
    std::optional<double> start, min, max;
};

struct Description {
    QString version, guid, model_identifier;
    QMap<QString, QString> cosimulation;
    QSet<QString> units;
    QList<Variable> variables;
    QList<int> outputs, initial_unknowns;
};

std::optional<double> number_attr(const QXmlStreamAttributes& a, const char* name) {
    if (!a.hasAttribute(name)) return std::nullopt;
    return a.value(name).toDouble();
}

Description read_description(const QByteArray& xml, QString* error) {
    Description d;
    QXmlStreamReader x(xml);
    QString section;
    while (!x.atEnd()) {
        if (x.readNext() != QXmlStreamReader::StartElement) continue;
        const auto a = x.attributes();
        const QString name = x.name().toString();
        if (name == "fmiModelDescription") {
            d.version = a.value("fmiVersion").toString();
            d.guid = a.value("guid").toString();
        } else if (name == "CoSimulation") {
            for (const auto& attr : a)
                d.cosimulation[attr.name().toString()] = attr.value().toString();
            d.model_identifier = a.value("modelIdentifier").toString();
        } else if (name == "Unit") {
            d.units.insert(a.value("name").toString());
        } else if (name == "ScalarVariable") {
            Variable v;
            v.name = a.value("name").toString();
            v.vr = a.value("valueReference").toUInt();
            v.causality = a.hasAttribute("causality") ? a.value("causality").toString() : "local";
            v.variability =
                a.hasAttribute("variability") ? a.value("variability").toString() : "continuous";
            v.initial = a.value("initial").toString();
            d.variables << v;
        } else if (name == "Real" || name == "Boolean" || name == "Integer") {
            Variable& v = d.variables.last();
            v.type = name;
            v.unit = a.value("unit").toString();
            v.start = number_attr(a, "start");
            v.min = number_attr(a, "min");
            v.max = number_attr(a, "max");
        } else if (name == "Outputs" || name == "InitialUnknowns") {
            section = name;
        } else if (name == "Unknown") {
            (section == "Outputs" ? d.outputs : d.initial_unknowns) << a.value("index").toInt();
        }
    }
    if (x.hasError()) *error = x.errorString();
    return d;
}

// FMI 2.0 section 2.2.7's table: which causality/variability pairs exist, and which initial
// each allows (empty: the attribute must be absent).
bool combination_allowed(const Variable& v, QString* why) {
    const QString c = v.causality, var = v.variability, i = v.initial;
    if (c == "parameter") {
        if (var != "fixed" && var != "tunable")
            return *why = "a parameter is fixed or tunable", false;
        if (!i.isEmpty() && i != "exact") return *why = "a parameter's initial is exact", false;
        if (!v.start) return *why = "a parameter needs a start value", false;
        return true;
    }
    if (c == "input") {
        if (var == "constant" || var == "fixed" || var == "tunable")
            return *why = "an input is discrete or continuous", false;
        if (!i.isEmpty()) return *why = "an input has no initial attribute", false;
        if (!v.start) return *why = "an input needs a start value", false;
        return true;
    }
    if (c == "output") {
        if (var == "fixed" || var == "tunable")
            return *why = "an output is not fixed/tunable", false;
        if (!i.isEmpty() && i != "calculated" && i != "exact" && i != "approx")
            return *why = "an output's initial is exact, approx or calculated", false;
        if (i == "calculated" && v.start) return *why = "a calculated output has no start", false;
        return true;
    }
    return *why = "unexpected causality " + c, false;
}

// The exported FMU, unpacked, and its binary loaded.
struct ExportedFmu {
    QTemporaryDir dir;
    QString fmu, folder;
    Description description;
    void* library = nullptr;
    ~ExportedFmu() {
        if (library) dlclose(library);
    }
    template <class F>
    F* fn(const char* name) const {
        return reinterpret_cast<F*>(dlsym(library, name));
    }
    QString binary() const { return folder + "/binaries/linux64/hilbench_joint.so"; }
    QString resources_uri() const { return "file://" + folder + "/resources"; }
};

bool export_fmu(ExportedFmu& e, const QStringList& extra = {}) {
    e.fmu = e.dir.filePath("joint.fmu");
    e.folder = e.dir.filePath("unpacked");
    QDir().mkpath(e.folder);
    const CliResult r = run_hilbench(QStringList{"export-fmu", "-o", e.fmu} + extra);
    if (r.exit_code != 0) {
        qWarning("%s", qPrintable(r.err));
        return false;
    }
    if (!hil::fmi::unpack_zip(e.fmu.toStdString(), e.folder.toStdString()).empty()) return false;
    QFile xml(e.folder + "/modelDescription.xml");
    if (!xml.open(QIODevice::ReadOnly)) return false;
    QString error;
    e.description = read_description(xml.readAll(), &error);
    if (!error.isEmpty()) {
        qWarning("modelDescription.xml: %s", qPrintable(error));
        return false;
    }
    e.library = dlopen(e.binary().toLocal8Bit().constData(), RTLD_NOW | RTLD_LOCAL);
    if (!e.library) qWarning("dlopen: %s", dlerror());
    return e.library != nullptr;
}

unsigned vr_of(const Description& d, const QString& name) {
    for (const Variable& v : d.variables)
        if (v.name == name) return v.vr;
    qFatal("no variable %s", qPrintable(name));
}

// An instance, stepped through the fmi2 functions.
struct Instance {
    const ExportedFmu& fmu;
    fmi2CallbackFunctions callbacks{logger, nullptr, nullptr, nullptr, nullptr};
    fmi2Component c = nullptr;

    explicit Instance(const ExportedFmu& f, const QString& guid = {}) : fmu(f) {
        const QByteArray g = (guid.isEmpty() ? f.description.guid : guid).toUtf8();
        const QByteArray uri = f.resources_uri().toUtf8();
        c = f.fn<fmi2InstantiateTYPE>("fmi2Instantiate")("test", fmi2CoSimulation, g.constData(),
                                                         uri.constData(), &callbacks, fmi2False,
                                                         fmi2False);
    }
    ~Instance() {
        if (c) {
            fmu.fn<fmi2TerminateTYPE>("fmi2Terminate")(c);
            fmu.fn<fmi2FreeInstanceTYPE>("fmi2FreeInstance")(c);
        }
    }
    fmi2Status initialise() {
        fmu.fn<fmi2SetupExperimentTYPE>("fmi2SetupExperiment")(c, fmi2False, 0, 0, fmi2False, 0);
        fmu.fn<fmi2EnterInitializationModeTYPE>("fmi2EnterInitializationMode")(c);
        return fmu.fn<fmi2ExitInitializationModeTYPE>("fmi2ExitInitializationMode")(c);
    }
    fmi2Status set(const QString& name, double value) {
        const fmi2ValueReference vr = vr_of(fmu.description, name);
        return fmu.fn<fmi2SetRealTYPE>("fmi2SetReal")(c, &vr, 1, &value);
    }
    double get(const QString& name) {
        const fmi2ValueReference vr = vr_of(fmu.description, name);
        double value = NAN;
        fmu.fn<fmi2GetRealTYPE>("fmi2GetReal")(c, &vr, 1, &value);
        return value;
    }
    fmi2Status step(double t, double h) {
        return fmu.fn<fmi2DoStepTYPE>("fmi2DoStep")(c, t, h, fmi2True);
    }
};

double u_of(int k) { return 4e-3 * std::sin(2e-3 * k) + (k > 300 ? 2e-3 : 0.0); }

}  // namespace

class TestFmiExport : public QObject {
    Q_OBJECT

  private slots:
    // The rules of FMI 2.0 that importers rely on: version, unique value references, the
    // causality/variability/initial combinations, units defined, starts within min/max, the
    // outputs listed in ModelStructure; and the variables the joint promises, with their units.
    void model_description_follows_the_standard() {
        ExportedFmu e;
        QVERIFY(export_fmu(e));
        const Description& d = e.description;
        QCOMPARE(d.version, QString("2.0"));
        QVERIFY(QRegularExpression(
                    "^\\{[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}\\}$")
                    .match(d.guid)
                    .hasMatch());
        QCOMPARE(d.model_identifier, QString("hilbench_joint"));
        QCOMPARE(d.cosimulation["canHandleVariableCommunicationStepSize"], QString("true"));
        QCOMPARE(d.cosimulation["canGetAndSetFMUstate"], QString("true"));
        QCOMPARE(d.cosimulation["canSerializeFMUstate"], QString("true"));
        QSet<QString> names;
        QMap<QString, QSet<unsigned>> vrs;  // per type
        QList<int> outputs;
        for (int i = 0; i < d.variables.size(); ++i) {
            const Variable& v = d.variables[i];
            QVERIFY2(!names.contains(v.name), qPrintable("name twice: " + v.name));
            names.insert(v.name);
            QVERIFY2(!vrs[v.type].contains(v.vr), qPrintable("value reference twice: " + v.name));
            vrs[v.type].insert(v.vr);
            QString why;
            QVERIFY2(combination_allowed(v, &why), qPrintable(v.name + ": " + why));
            QVERIFY2(v.unit.isEmpty() || d.units.contains(v.unit),
                     qPrintable(v.name + ": unit " + v.unit + " not in UnitDefinitions"));
            if (v.start && v.min) QVERIFY2(*v.start >= *v.min, qPrintable(v.name));
            if (v.start && v.max) QVERIFY2(*v.start <= *v.max, qPrintable(v.name));
            if (v.causality == "output") outputs << i + 1;
        }
        QCOMPARE(d.outputs, outputs);
        QCOMPARE(d.initial_unknowns, outputs);  // every output is initial="calculated"
        const QMap<QString, QString> expected{{"u_A", "input A"},
                                              {"tau_ext_Nm", "input N.m"},
                                              {"p_s_Pa", "input Pa"},
                                              {"theta_rad", "output rad"},
                                              {"theta_dot_rad_s", "output rad/s"},
                                              {"p1_Pa", "output Pa"},
                                              {"p2_Pa", "output Pa"},
                                              {"p_L_Pa", "output Pa"},
                                              {"x_v_m", "output m"},
                                              {"x_v_dot_m_s", "output m/s"},
                                              {"endstop", "output "},
                                              {"beta_e", "parameter Pa"},
                                              {"c_li", "parameter m3/(s.Pa)"},
                                              {"I_z", "parameter kg.m2"},
                                              {"D", "parameter m"}};
        for (auto it = expected.begin(); it != expected.end(); ++it) {
            bool found = false;
            for (const Variable& v : d.variables)
                if (v.name == it.key()) {
                    found = true;
                    QCOMPARE(v.causality + " " + v.unit, it.value());
                }
            QVERIFY2(found, qPrintable("missing " + it.key()));
        }
        // Every parameter of the plant (29 rows), with its variability.
        int parameters = 0;
        for (const Variable& v : d.variables) {
            if (v.causality != "parameter") continue;
            ++parameters;
            if (v.name == "D" || v.name == "V_h1") QCOMPARE(v.variability, QString("fixed"));
            if (v.name == "beta_e" || v.name == "F_N") QCOMPARE(v.variability, QString("tunable"));
        }
        QCOMPARE(parameters, int(hil::parameter_table().size()));
        QVERIFY(QFile::exists(e.folder + "/documentation/index.html"));
    }

    // The reduced model has no chambers: no p1 and p2.
    void the_reduced_model_exports_its_own_outputs() {
        ExportedFmu e;
        QVERIFY(export_fmu(e, {"--set", "plant.model=reduced"}));
        QStringList names;
        for (const Variable& v : e.description.variables) names << v.name;
        QVERIFY(names.contains("p_L_Pa"));
        QVERIFY(!names.contains("p1_Pa") && !names.contains("p2_Pa"));
    }

    // Another tool on another Linux: nothing but libc and libm, only fmi2* exported.
    void the_binary_needs_only_the_c_runtime() {
        ExportedFmu e;
        QVERIFY(export_fmu(e));
        const CliResult needed = run_program("readelf", {"-d", e.binary()});
        QCOMPARE(needed.exit_code, 0);
        QStringList libraries;
        for (const auto& m :
             QRegularExpression("Shared library: \\[([^\\]]+)\\]").globalMatch(needed.out))
            libraries << m.captured(1);
        QVERIFY2(!libraries.isEmpty(), qPrintable(needed.out));
#ifdef HIL_FMU_SHARED_CXX_RUNTIME
        const bool sanitizer_build = true;  // the C++ runtime shared: fmi/CMakeLists.txt says why
#else
        const bool sanitizer_build = false;
#endif
        for (const QString& lib : libraries)
            QVERIFY2(lib.startsWith("libc.so") || lib.startsWith("libm.so") ||
                         lib.startsWith("ld-linux") ||
                         (sanitizer_build &&
                          (lib.startsWith("libstdc++") || lib.startsWith("libgcc_s") ||
                           lib.startsWith("libasan") || lib.startsWith("libubsan"))),
                     qPrintable("the FMU needs " + lib));
        const CliResult symbols = run_program("nm", {"-D", "--defined-only", e.binary()});
        QCOMPARE(symbols.exit_code, 0);
        int fmi2 = 0;
        for (const QString& line : symbols.out.split('\n', Qt::SkipEmptyParts)) {
            const QString name = line.section(' ', -1);
            if (name.startsWith("fmi2"))
                ++fmi2;
            else if (!sanitizer_build)
                QFAIL(qPrintable("exported beyond fmi2*: " + name));
        }
        QCOMPARE(fmi2, 34);  // every function of FMI 2.0 Co-Simulation
    }

    // fmi2DoStep runs core's own plant: at the loop's period it equals PlantStage to the bit,
    // and a step of another size (2.5 ms) is taken in sub-steps of at most T/n_sub.
    void steps_equal_the_native_plant() {
        ExportedFmu e;
        QVERIFY(export_fmu(e));  // Table 6: Table 3 plant, T = 1 ms, n_sub = 10
        Instance fmu(e);
        QVERIFY(fmu.c);
        QCOMPARE(fmu.initialise(), fmi2OK);
        hil::PlantStage native(hil::PlantKind::TwoChamber, hil::PlantParameters{},
                               hil::IntegratorSettings{});
        bool hit = false;
        for (int k = 0; k < 1000; ++k) {
            QCOMPARE(fmu.set("u_A", u_of(k)), fmi2OK);
            QCOMPARE(fmu.step(k * 1e-3, 1e-3), fmi2OK);
            native.begin_period(k * 1e-3);
            QCOMPARE(native.advance(u_of(k), 1e-3, hit), hil::PeriodStatus::Ok);
            const hil::Measurement m = native.measure();
            QCOMPARE(fmu.get("theta_rad"), m.theta_rad);
            QCOMPARE(fmu.get("p1_Pa"), m.p1_pa);
            QCOMPARE(fmu.get("x_v_dot_m_s"), m.x_v_dot_m_s);
        }
        QCOMPARE(fmu.step(1.0, 2.5e-3), fmi2OK);
        QVERIFY(std::isfinite(fmu.get("theta_rad")));
    }

    // Out of range, a fixed parameter after initialisation, a wrong GUID: refused in words.
    void bad_values_are_refused_through_the_logger() {
        ExportedFmu e;
        QVERIFY(export_fmu(e));
        g_log.clear();
        QVERIFY(!Instance(e, "{00000000-0000-0000-0000-000000000000}").c);
        QVERIFY2(g_log.join('\n').contains("GUID"), qPrintable(g_log.join('\n')));
        Instance fmu(e);
        QVERIFY(fmu.c);
        QCOMPARE(fmu.initialise(), fmi2OK);
        g_log.clear();
        const double before = fmu.get("beta_e");
        QCOMPARE(fmu.set("beta_e", -5.0), fmi2Error);
        QVERIFY2(g_log.join('\n').contains("beta_e = -5 Pa is outside the allowed range"),
                 qPrintable(g_log.join('\n')));
        QCOMPARE(fmu.get("beta_e"), before);
        QCOMPARE(fmu.set("beta_e", 5e8), fmi2OK);  // tunable between steps
        QCOMPARE(fmu.get("beta_e"), 5e8);
        g_log.clear();
        QCOMPARE(fmu.set("D", 0.03), fmi2Error);
        QVERIFY2(g_log.join('\n').contains("D is fixed"), qPrintable(g_log.join('\n')));
    }

    // Reset returns to the start; a saved state restored (and serialized, deserialized)
    // continues exactly as the original did.
    void reset_and_state_round_trips() {
        ExportedFmu e;
        QVERIFY(export_fmu(e));
        Instance fmu(e);
        QCOMPARE(fmu.initialise(), fmi2OK);
        const double theta0 = fmu.get("theta_rad"), p1_0 = fmu.get("p1_Pa");
        for (int k = 0; k < 200; ++k) {
            fmu.set("u_A", u_of(k));
            QCOMPARE(fmu.step(k * 1e-3, 1e-3), fmi2OK);
        }
        fmi2FMUstate saved = nullptr;
        QCOMPARE(e.fn<fmi2GetFMUstateTYPE>("fmi2GetFMUstate")(fmu.c, &saved), fmi2OK);
        size_t size = 0;
        QCOMPARE(
            e.fn<fmi2SerializedFMUstateSizeTYPE>("fmi2SerializedFMUstateSize")(fmu.c, saved, &size),
            fmi2OK);
        QByteArray bytes(qsizetype(size), '\0');
        QCOMPARE(e.fn<fmi2SerializeFMUstateTYPE>("fmi2SerializeFMUstate")(fmu.c, saved,
                                                                          bytes.data(), size),
                 fmi2OK);
        auto run_on = [&] {
            for (int k = 200; k < 400; ++k) {
                fmu.set("u_A", u_of(k));
                fmu.step(k * 1e-3, 1e-3);
            }
            return std::pair(fmu.get("theta_rad"), fmu.get("p2_Pa"));
        };
        const auto first = run_on();
        QCOMPARE(e.fn<fmi2SetFMUstateTYPE>("fmi2SetFMUstate")(fmu.c, saved), fmi2OK);
        QCOMPARE(run_on(), first);
        fmi2FMUstate restored = nullptr;
        QCOMPARE(e.fn<fmi2DeSerializeFMUstateTYPE>("fmi2DeSerializeFMUstate")(
                     fmu.c, bytes.constData(), size, &restored),
                 fmi2OK);
        QCOMPARE(e.fn<fmi2SetFMUstateTYPE>("fmi2SetFMUstate")(fmu.c, restored), fmi2OK);
        QCOMPARE(run_on(), first);
        QCOMPARE(e.fn<fmi2DeSerializeFMUstateTYPE>("fmi2DeSerializeFMUstate")(fmu.c, "junk", 4,
                                                                              &restored),
                 fmi2Error);
        e.fn<fmi2FreeFMUstateTYPE>("fmi2FreeFMUstate")(fmu.c, &saved);
        e.fn<fmi2FreeFMUstateTYPE>("fmi2FreeFMUstate")(fmu.c, &restored);
        QVERIFY(!saved && !restored);
        QCOMPARE(e.fn<fmi2ResetTYPE>("fmi2Reset")(fmu.c), fmi2OK);
        QCOMPARE(fmu.initialise(), fmi2OK);
        QCOMPARE(fmu.get("theta_rad"), theta0);
        QCOMPARE(fmu.get("p1_Pa"), p1_0);
    }

    void bad_command_lines_exit_2() {
        QTemporaryDir dir;
        CliResult r = run_hilbench({"export-fmu"});
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(r.err.contains("needs -o FILE.fmu"), qPrintable(r.err));
        r = run_hilbench({"export-fmu", "-o", dir.path()});
        QCOMPARE(r.exit_code, 2);
        r = run_hilbench(
            {"export-fmu", "-o", dir.filePath("x.fmu"), "--set", "plant.parameters.beta_e=-1"});
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(r.err.contains("beta_e"), qPrintable(r.err));
        QVERIFY(!QFile::exists(dir.filePath("x.fmu")));
    }
};

QTEST_GUILESS_MAIN(TestFmiExport)
#include "tst_fmi_export.moc"
