#include "CliSupport.h"
#include "Commands.h"

#include "Certificate.h"
#include "calibration/AsFound.h"
#include "calibration/BenchController.h"
#include "calibration/SensorTypes.h"
#include "history/CalibrationHistory.h"
#include "history/SessionStore.h"
#include "io/OutputGuard.h"
#include "io/SafeText.h"
#include "profile/CalibrationProfile.h"

#include <QDate>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTimer>

#include <algorithm>
#include <deque>
#include <iostream>
#include <string>
#include <thread>

namespace cli {

using namespace magbench;

namespace {

/// What a bench's policy does at a PASS, besides saving the profile and the recording.
struct LinePolicy
{
    bool certificate = false; ///< a PDF beside the profile
};

std::optional<LinePolicy> loadPolicy(const QString& path, QString* error)
{
    LinePolicy p;
    if (path.isEmpty())
        return p;
    QFile f(path);
    if (!inputRefusal(path).isEmpty() || !f.open(QIODevice::ReadOnly) || f.size() > (1 << 20)) {
        *error = QCoreApplication::translate("cli::line", "--policy %1: cannot be read").arg(path);
        return std::nullopt;
    }
    const QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
    for (auto it = o.begin(); it != o.end(); ++it) {
        if (it.key() == QLatin1String("certificate") && it.value().isBool()) {
            p.certificate = it.value().toBool();
        } else {
            *error = QCoreApplication::translate(
                         "cli::line", "--policy %1: \"%2\" is not a policy key (certificate: "
                                      "true/false)")
                         .arg(path, it.key());
            return std::nullopt;
        }
    }
    return p;
}

/// A sensor id read from the scanner or the keyboard: plain text, or refused.
QString cleanId(const std::string& line)
{
    return QString::fromUtf8(line.data(), static_cast<qsizetype>(line.size())).trimmed();
}

} // namespace

int runLine(const QStringList& args)
{
    Parser parser;
    parser.setApplicationDescription(QCoreApplication::translate(
        "cli::line",
        "The bench line, headless: sensor ids come on stdin, one a line (a barcode scanner "
        "types them with Enter); for each, the guided collection runs on the connected device "
        "until every gate passes (or --seconds runs out: a FAIL), the profile is saved in "
        "--out-dir as ID_DATE.json, the session's raw data kept, the calibration filed in the "
        "history with its as-found reading, and one JSON line printed: the id, the verdict, as "
        "found, as left, the files written. Nothing is written into the device. At the end of "
        "stdin the shift's counters go to stderr. Exit 0 when every sensor passed, 3 when one "
        "failed, 1 on an error."));
    parser.addOptions({
        {"port", QCoreApplication::translate("cli::line", "The device's port."), "PATH"},
        {"baud", QCoreApplication::translate("cli::line", "Baud rate."), "N", "115200"},
        {"field",
         QCoreApplication::translate("cli::line", "The reference field (nT); default: unknown."),
         "NT"},
        {"sensor-type",
         QCoreApplication::translate("cli::line", "The magnetometer (docs/sensor-types.md)."),
         "TYPE"},
        {"range",
         QCoreApplication::translate("cli::line",
                                     "The full-scale range of --sensor-type fluxgate (nT)."),
         "NT"},
        {"operator", QCoreApplication::translate("cli::line", "Who calibrates."), "NAME"},
        {"history",
         QCoreApplication::translate("cli::line", "The history database (default: the user's data "
                                                  "directory)."),
         "SPEC"},
        {"no-history", QCoreApplication::translate("cli::line", "Do not use the history.")},
        {"out-dir",
         QCoreApplication::translate("cli::line", "Where the profiles go (default: here)."), "DIR",
         "."},
        {"sessions",
         QCoreApplication::translate("cli::line",
                                     "Where each sensor's raw data is kept (default: the "
                                     "window's sessions folder)."),
         "DIR"},
        {"seconds",
         QCoreApplication::translate("cli::line",
                                     "Give up on a sensor after this long: its gates as they "
                                     "stand (a FAIL, or a PASS if they pass)."),
         "S", "300"},
        {"policy",
         QCoreApplication::translate("cli::line",
                                     "What else a PASS does (JSON): {\"certificate\": true} "
                                     "writes its certificate beside the profile."),
         "FILE"},
    });
    int code = 0;
    if (!parse(parser, args, &code))
        return code;
    if (!parser.isSet("port"))
        return fail(QCoreApplication::translate("cli::line", "line needs --port PATH"),
                    kUsageError);
    QString error;
    SessionOptions o;
    o.serial.port = parser.value("port");
    o.serial.baud =
        static_cast<qint32>(numberOption(parser, "baud", 115200, &error, 50, 1e7).value_or(0));
    const double seconds = numberOption(parser, "seconds", 300, &error, 5, 86400).value_or(300);
    std::optional<double> field;
    if (parser.isSet("field"))
        field = numberOption(parser, "field", 0, &error, 1000, CalibrationProfile::kMaxFieldNt);
    if (!error.isEmpty())
        return fail(error, kUsageError);
    if (safetext::hasControl(parser.value("operator")))
        return fail(
            QCoreApplication::translate("cli::line", "--operator holds a control character"),
            kUsageError);
    const auto policy = loadPolicy(parser.value("policy"), &error);
    if (!policy)
        return fail(error, kUsageError);
    const QString outDir = parser.value("out-dir");
    if (!QDir().mkpath(outDir))
        return fail(QCoreApplication::translate("cli::line", "--out-dir %1: cannot be created")
                        .arg(outDir));

    CollectionOptions co;
    if (field)
        co.calibration.fit.fieldNt = *field;
    QString gatesBasis, sensorType;
    if (!sensorTypeGates(parser, &co.calibration.gates, &gatesBasis, &sensorType, &error))
        return fail(error, kUsageError);
    CalibrationHistory history;
    if (!parser.isSet("no-history") && !history.open(parser.value("history"), &error))
        return fail(error);

    BenchController bench(co);
    bench.setSessionStore(
        parser.isSet("sessions") ? parser.value("sessions") : SessionStore::defaultRoot(), 0);
    if (!bench.connectPort(o, &error))
        return fail(error);
    err() << QCoreApplication::translate("cli::line", "Line on %1; gates: %2. Scan or type a "
                                                      "sensor id and Enter; end of input ends "
                                                      "the shift.")
                 .arg(o.serial.port, gatesBasis)
          << Qt::endl;

    // Ids from stdin, read on a thread of their own and handed to this one in order.
    std::deque<QString> ids;
    bool inputEnded = false;
    std::thread reader([&] {
        std::string line;
        while (std::getline(std::cin, line)) {
            const QString id = cleanId(line);
            QMetaObject::invokeMethod(qApp, [&, id] {
                if (!id.isEmpty())
                    ids.push_back(id);
            });
        }
        QMetaObject::invokeMethod(qApp, [&] { inputEnded = true; });
    });
    reader.detach(); // stdin may never end; the process does

    QString current;
    QElapsedTimer clock;
    int sensors = 0, passed = 0, failed = 0;
    std::vector<double> minutes;
    QTimer tick;
    auto finishSensor = [&] {
        const bool pass = bench.collection().finished();
        if (!pass)
            bench.finishNow();
        const long long recorded = bench.recordedNow();
        QJsonObject line{{"sensor_id", current}};
        QString why;
        auto profile = bench.work().profile(current, parser.value("operator"),
                                            field ? QStringLiteral("given") : QString(), &why);
        const auto* fit = bench.collection().fit() ? &*bench.collection().fit() : nullptr;
        const bool ok = profile && fit && fit->ok;
        line.insert("verdict", ok && fit->passed ? "PASS" : "FAIL"); // notr
        if (ok) {
            profile->sensorType = sensorType;
            bench.work().sealRecording(&*profile, recorded, &why);
            double threshold = 0.0;
            for (const Gate& g : fit->gates) {
                if (g.name == QLatin1String("residual_rms"))
                    threshold = g.threshold;
            }
            if (const auto kept = bench.work().samples(recorded, &why)) {
                if (history.isOpen())
                    profile->asFound = asFoundFromHistory(history, current, kept->output,
                                                          fit->fit.fieldNt, threshold, &why);
                profile->asLeft =
                    scoreReading(kept->output, profile->correction, fit->fit.fieldNt, threshold);
            }
            const QString name = QStringLiteral("%1_%2.json")
                                     .arg(current, QDate::currentDate().toString(Qt::ISODate))
                                     .replace(QLatin1Char('/'), QLatin1Char('_'));
            const QString path = unusedPath(QDir(outDir).filePath(name));
            OutputRequest guard;
            guard.path = path;
            guard.databases << CalibrationHistory::defaultPath() << parser.value("history");
            guard.databases.removeAll(QString());
            QString refused = outputRefusal(guard);
            if (refused.isEmpty() && profile->save(path, &why)) {
                line.insert("profile", path);
                bench.noteSaved(path, current, &why);
                if (history.isOpen()) {
                    if (const auto id = history.add(*profile, &why))
                        line.insert("history_id", static_cast<double>(*id));
                    else
                        line.insert("history_error", why);
                }
                if (policy->certificate) {
                    CertificateInput input;
                    input.profile = *profile;
                    input.ownSamples = true;
                    if (const auto kept = bench.work().samples(recorded, &why)) {
                        input.t = kept->time;
                        input.rawNt = kept->output;
                    }
                    const QString pdf = unusedPath(path.chopped(5) + QStringLiteral(".pdf"));
                    if (writeCertificatePdf(input, pdf, &why))
                        line.insert("certificate", pdf);
                }
            } else {
                line.insert("error", refused.isEmpty() ? why : refused);
            }
            line.insert("recording", bench.work().recordingPath());
            line.insert("as_found", profile->asFound ? QJsonValue(asFoundToJson(*profile->asFound))
                                                     : QJsonValue());
            line.insert("as_left", profile->asLeft ? QJsonValue(readingToJson(*profile->asLeft))
                                                   : QJsonValue());
        } else {
            line.insert("error", fit ? fit->error : why);
            line.insert("recording", bench.work().recordingPath());
        }
        const double took = static_cast<double>(clock.elapsed()) / 60000.0;
        line.insert("minutes", took);
        minutes.push_back(took);
        ++sensors;
        (line.value("verdict").toString() == QLatin1String("PASS") ? passed : failed)++;
        out() << QJsonDocument(line).toJson(QJsonDocument::Compact) << Qt::endl;
        current.clear();
    };
    QObject::connect(&bench, &BenchController::finished, [&] {
        if (!current.isEmpty())
            finishSensor();
    });
    QObject::connect(&tick, &QTimer::timeout, [&] {
        if (!current.isEmpty() && clock.elapsed() > static_cast<qint64>(seconds * 1000))
            finishSensor();
        if (current.isEmpty() && !ids.empty()) {
            current = ids.front();
            ids.pop_front();
            clock.start();
            bench.restartCollection();
            err() << QCoreApplication::translate("cli::line", "Sensor %1: turn it through every "
                                                              "direction")
                         .arg(current)
                  << Qt::endl;
        }
        if (current.isEmpty() && ids.empty() && inputEnded)
            QCoreApplication::quit();
    });
    tick.start(100);
    QCoreApplication::exec();
    bench.disconnectDevice();
    std::sort(minutes.begin(), minutes.end());
    const double median = minutes.empty() ? 0.0 : minutes[minutes.size() / 2];
    err() << QCoreApplication::translate("cli::line", "Shift: %1 sensors, %2 passed, %3 failed; "
                                                      "median %4 min per sensor")
                 .arg(sensors)
                 .arg(passed)
                 .arg(failed)
                 .arg(median, 0, 'f', 2)
          << Qt::endl;
    return failed > 0 ? kGatesFailed : 0;
}

} // namespace cli
