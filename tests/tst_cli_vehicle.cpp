#include "TestSupport.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

/// A flight controller's compass calibrated end to end through the real executables: the
/// simulated vehicle (serve-sim --protocol mavlink-ardupilot|mavlink-px4) recorded over MAVLink,
/// calibrated, written by PARAM_SET and proved by read-back, and the vehicle's own |B| before
/// and after; and every way the write must refuse or not call itself confirmed.
class TestCliVehicle : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QMap<QString, QString> m_profiles; ///< autopilot → its passing profile

    struct Run
    {
        int code = -1;
        QString out, err;
    };
    static Run cli(const QStringList& args)
    {
        const auto r = testsupport::run(MAGBENCH_CLI, args);
        return {r.code, QString::fromUtf8(r.out), QString::fromUtf8(r.err)};
    }

    static QString serve(QProcess& vehicle, const QStringList& args)
    {
        vehicle.start(QStringLiteral(MAGBENCH_CLI), QStringList{"serve-sim"} + args);
        if (!vehicle.waitForReadyRead(10000))
            return {};
        return QString::fromUtf8(vehicle.readLine()).trimmed();
    }
    static QStringList vehicleArgs(const QString& autopilot, const QStringList& more = {})
    {
        return QStringList{"--protocol", "mavlink-" + autopilot,
                           "--rate",     "100",
                           "--speed",    "8",
                           "--params",   "random",
                           "--seed",     "25",
                           "--noise",    "20",
                           "--field",    "50000",
                           "--seconds",  "300"} +
               more;
    }
    static void stop(QProcess& p)
    {
        p.terminate();
        p.waitForFinished(5000);
    }

    /// Records and calibrates the vehicle's compass 1: the profile's path.
    QString calibrateVehicle(const QString& autopilot)
    {
        if (m_profiles.contains(autopilot))
            return m_profiles[autopilot];
        QProcess vehicle;
        const QString port = serve(vehicle, vehicleArgs(autopilot, {"--vehicle-start", "stale"}));
        const QString csv = m_dir.filePath(autopilot + ".csv");
        const Run rec = cli(
            {"record", "--port", port, "--protocol", "mavlink", "--seconds", "15", "--out", csv});
        stop(vehicle);
        if (rec.code != 0) {
            qWarning().noquote() << rec.out << rec.err;
            return {};
        }
        const QString json = m_dir.filePath(autopilot + ".json");
        const Run cal = cli({"calibrate", csv, "--field", "50000", "--sensor-id",
                             autopilot + "-compass1", "--out", json, "--no-history"});
        if (cal.code != 0) {
            qWarning().noquote() << cal.out << cal.err;
            return {};
        }
        m_profiles[autopilot] = json;
        return json;
    }

    /// The profile with its vehicle's device id (or compass) changed: another sensor's.
    QString edited(const QString& json, const QString& key, double value)
    {
        QFile f(json);
        if (!f.open(QIODevice::ReadOnly))
            return {};
        QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
        if (key == "none") {
            o.remove("vehicle");
        } else {
            QJsonObject v = o.value("vehicle").toObject();
            v.insert(key, value);
            o.insert("vehicle", v);
        }
        const QString out = m_dir.filePath(QStringLiteral("edited-%1-%2.json").arg(key).arg(value));
        QFile g(out);
        if (!g.open(QIODevice::WriteOnly))
            return {};
        g.write(QJsonDocument(o).toJson());
        return out;
    }

    /// The rms deviation (%) of the vehicle's own |B| that `write` printed, before or after.
    static double ownRms(const QString& out, const QString& when)
    {
        const QRegularExpression re(QStringLiteral("own \\|B\\| %1:\\s+mean [0-9]+ nT, rms "
                                                   "deviation [0-9.]+ nT \\(([0-9.]+) %\\)")
                                        .arg(when));
        const auto m = re.match(out);
        return m.hasMatch() ? m.captured(1).toDouble() : -1.0;
    }

private Q_SLOTS:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void aVehicleCompassIsCalibratedAndWrittenByReadBack_data()
    {
        QTest::addColumn<QString>("autopilot");
        QTest::addColumn<QString>("vehicleWords");
        QTest::addColumn<QString>("deviceId");
        QTest::addColumn<QString>("idParameter");
        QTest::newRow("ArduPilot") << "ardupilot"
                                   << "ArduPilot Copter"
                                   << "97539"
                                   << "";
        QTest::newRow("PX4") << "px4"
                             << "PX4 Copter"
                             << "396825"
                             << "CAL_MAG0_ID";
    }
    void aVehicleCompassIsCalibratedAndWrittenByReadBack()
    {
        QFETCH(QString, autopilot);
        QFETCH(QString, vehicleWords);
        QFETCH(QString, deviceId);
        QFETCH(QString, idParameter);
        const QString json = calibrateVehicle(autopilot);
        QVERIFY(!json.isEmpty());
        QFile csv(m_dir.filePath(autopilot + ".csv"));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QByteArray head = csv.read(4096);
        QVERIFY2(head.contains("# vehicle: {") && head.contains(deviceId.toUtf8()), head.left(300));
        QFile p(json);
        QVERIFY(p.open(QIODevice::ReadOnly));
        const QJsonObject vehicle = QJsonDocument::fromJson(p.readAll())["vehicle"].toObject();
        QCOMPARE(vehicle["device_id"].toDouble(), deviceId.toDouble());
        QCOMPARE(vehicle["compass"].toInt(), 1);
        QVERIFY(!vehicle["as_found_parameters"].toObject().isEmpty());

        QProcess sim;
        const QString port = serve(sim, vehicleArgs(autopilot, {"--vehicle-start", "stale"}));
        QVERIFY(!port.isEmpty());
        const Run w = cli({"write", json, "--port", port, "--verify-seconds", "3"});
        stop(sim);
        QVERIFY2(w.code == 0, qPrintable(w.out + w.err));
        QVERIFY2(w.err.contains(vehicleWords) && w.err.contains("device id " + deviceId),
                 qPrintable(w.err));
        QVERIFY2(w.out.contains("confirmed by read-back"), qPrintable(w.out));
        const int confirmed = int(w.out.count(QRegularExpression("read back \\S+\\s+confirmed")));
        QCOMPARE(confirmed, autopilot == "ardupilot" ? 10 : 10);
        if (!idParameter.isEmpty())
            QVERIFY2(w.out.contains(QRegularExpression(idParameter + "\\s+\\S+ → " + deviceId)),
                     qPrintable(w.out));
        const double before = ownRms(w.out, "before"), after = ownRms(w.out, "after");
        qInfo().noquote() << autopilot << ": the vehicle's own |B| rms deviation before" << before
                          << "% after" << after << "%";
        QVERIFY2(before > 0 && after >= 0, qPrintable(w.out));
        QVERIFY2(after < 1.0 && after < before / 5, qPrintable(w.out));
    }

    void anotherSensorsCalibrationIsRefused_data()
    {
        QTest::addColumn<QString>("key");
        QTest::addColumn<double>("value");
        QTest::addColumn<QStringList>("extra");
        QTest::addColumn<QString>("words");
        QTest::newRow("another device id")
            << "device_id" << 12345.0 << QStringList{} << "another sensor's";
        // The profile says compass 2, which this vehicle has with another device id.
        QTest::newRow("another compass") << "compass" << 2.0 << QStringList{} << "another sensor's";
        QTest::newRow("asked for compass 2")
            << "device_id" << 97539.0 << QStringList{"--compass", "2"} << "not of compass 2";
        QTest::newRow("no vehicle") << "none" << 0.0 << QStringList{"--protocol", "mavlink"}
                                    << "was not recorded from a flight controller";
    }
    void anotherSensorsCalibrationIsRefused()
    {
        QFETCH(QString, key);
        QFETCH(double, value);
        QFETCH(QStringList, extra);
        QFETCH(QString, words);
        const QString json = calibrateVehicle("ardupilot");
        QVERIFY(!json.isEmpty());
        const QString other = edited(json, key, value);
        QProcess sim;
        const QString port = serve(sim, vehicleArgs("ardupilot"));
        const Run w =
            cli(QStringList{"write", other, "--port", port, "--verify-seconds", "0"} + extra);
        stop(sim);
        QCOMPARE(w.code, 5);
        QVERIFY2(w.err.contains(words), qPrintable(w.err));
        QVERIFY2(w.err.contains("Nothing was sent"), qPrintable(w.err));
        QVERIFY2(!w.out.contains("PARAM") && !w.out.contains("Writing"), qPrintable(w.out));
    }

    void aVehicleThatDoesNotStoreWhatWasSentIsNeverConfirmed_data()
    {
        QTest::addColumn<QString>("fault");
        QTest::addColumn<QString>("words");
        QTest::newRow("rounds") << "round"
                                << "back as it was";
        QTest::newRow("refuses") << "refuse"
                                 << "back as it was";
        QTest::newRow("silent") << "silent"
                                << "could not be put back";
    }
    void aVehicleThatDoesNotStoreWhatWasSentIsNeverConfirmed()
    {
        QFETCH(QString, fault);
        QFETCH(QString, words);
        const QString json = calibrateVehicle("ardupilot");
        QVERIFY(!json.isEmpty());
        QProcess sim;
        const QString port = serve(sim, vehicleArgs("ardupilot", {"--vehicle-fault", fault}));
        const Run w =
            cli({"write", json, "--port", port, "--verify-seconds", "0", "--timeout-ms", "300"});
        stop(sim);
        QCOMPARE(w.code, 4);
        QVERIFY2(w.out.contains("Not confirmed") && w.out.contains(words), qPrintable(w.out));
        QVERIFY2(!w.out.contains("confirmed by read-back: all"), qPrintable(w.out));
    }

    void aFloodOfOtherMessagesLosesNoSample()
    {
        QProcess sim;
        const QString port = serve(sim, vehicleArgs("ardupilot", {"--vehicle-fault", "flood"}));
        const Run rec = cli({"record", "--port", port, "--protocol", "mavlink", "--seconds", "6",
                             "--out", m_dir.filePath("flood.csv")});
        stop(sim);
        QVERIFY2(rec.code == 0, qPrintable(rec.out + rec.err));
        QVERIFY2(rec.out.contains("nothing rejected"), qPrintable(rec.out));
        // Every SCALED_IMU frame of compass 1 from the moment its correction was known is a
        // sample (those before were held, by design): the flood costs none of them.
        const long long samples = rec.out.section("recorded ", 1).section(' ', 0, 0).toLongLong();
        const long long frames =
            rec.out.section("compass 1 (device id 97539, ", 1).section(' ', 0, 0).toLongLong();
        QVERIFY2(frames >= 150 && samples >= 50 && samples <= frames, qPrintable(rec.out));
    }

    void theParamFilesCarryTheDeviceId()
    {
        const QString json = calibrateVehicle("px4");
        QVERIFY(!json.isEmpty());
        const QString params = m_dir.filePath("px4.params");
        const Run e = cli({"export", json, "--format", "px4", "--out", params});
        QVERIFY2(e.code == 0, qPrintable(e.err));
        QFile f(params);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QVERIFY(f.readAll().contains("\tCAL_MAG0_ID\t396825\t6\n"));
        // Without a vehicle and without --device-id PX4 gets no file.
        const QString plain = edited(json, "none", 0);
        const Run refused =
            cli({"export", plain, "--format", "px4", "--out", m_dir.filePath("plain.params")});
        QCOMPARE(refused.code, 1);
        QVERIFY2(refused.err.contains("--device-id"), qPrintable(refused.err));
        QVERIFY(!QFile::exists(m_dir.filePath("plain.params")));
        // --device-id against the profile's own: another compass, refused.
        const Run other = cli({"export", json, "--format", "px4", "--device-id", "1234", "--out",
                               m_dir.filePath("other.params")});
        QCOMPARE(other.code, 1);
        QVERIFY2(other.err.contains("another compass"), qPrintable(other.err));
    }
};

QTEST_GUILESS_MAIN(TestCliVehicle)
#include "tst_cli_vehicle.moc"
