// Issue 25, the window part: the real window as a ground station of a simulated ArduPilot flight
// controller (`magbench-cli serve-sim --protocol mavlink-ardupilot`, its own process, on a pty):
// the vehicle identified, its compasses offered, a calibration collected to PASS, written by
// PARAM_SET and proved by read-back; the writes refused, in words, with nothing sent.
#include "GuiTestSupport.h"

#include "ConnectionPanel.h"
#include "LinePanel.h"
#include "MainWindow.h"
#include "VerdictBanner.h"

#include "device/ParameterWriter.h"
#include "device/VehicleLink.h"
#include "profile/CalibrationProfile.h"

#include <QAction>
#include <QComboBox>
#include <QFile>
#include <QLineEdit>
#include <QMessageBox>
#include <QProcess>
#include <QRegularExpression>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

using namespace magbench;
using namespace guitest;

namespace {

/// The flight controller as its own process; its pty's path.
QString serveVehicle(QProcess& sim, const QStringList& extra = {})
{
    sim.start(QStringLiteral(MAGBENCH_CLI),
              QStringList{"serve-sim", "--protocol", "mavlink-ardupilot", "--rate", "200",
                          "--speed", "8", "--trajectory", "tumble", "--seconds", "120"} +
                  extra);
    if (!sim.waitForReadyRead(10000))
        return {};
    return QString::fromUtf8(sim.readLine()).trimmed();
}

/// The format combo set to MAVLink, as the operator picks it.
bool chooseMavlink(ConnectionPanel* panel)
{
    auto* format = panel->findChild<QComboBox*>("format");
    const int i = format ? format->findData(static_cast<int>(Protocol::Mavlink)) : -1;
    if (i < 0)
        return false;
    format->setCurrentIndex(i);
    return true;
}

/// Asks the vehicle for a parameter again; its value once a new answer came.
std::optional<double> reread(MainWindow& w, const QString& name)
{
    VehicleLink* v = w.vehicleLink();
    const auto it = v->parameters().find(name);
    const std::uint64_t heard = it == v->parameters().end() ? 0 : it->second.heard;
    v->requestParameter(name);
    const auto answered = [&] {
        const auto now = v->parameters().find(name);
        return now != v->parameters().end() && now->second.heard > heard;
    };
    for (int i = 0; i < 100 && !answered(); ++i)
        QTest::qWait(20);
    if (!answered())
        return std::nullopt;
    return v->parameters().at(name).value;
}

} // namespace

class TestGuiVehicle : public QObject
{
    Q_OBJECT

    QTemporaryDir m_data; ///< the user's data directory: the history, the sessions
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName("MagBenchTestVehicle");
        qputenv("XDG_DATA_HOME", m_data.path().toUtf8());
    }

    void init() { freshSettings(); }

    void theCompassIsChosenBeforeConnecting()
    {
        Bench b(QSize(1024, 640));
        ConnectionPanel* panel = b.window.connectionPanel();
        auto* compass = panel->findChild<QComboBox*>("compass");
        QVERIFY(compass);
        QVERIFY(!compass->toolTip().isEmpty());
        QCOMPARE(compass->count(), 3);
        // Shown for a format that may be MAVLink (auto, MAVLink), not for another.
        QVERIFY(compass->isVisible()); // auto
        auto* format = panel->findChild<QComboBox*>("format");
        format->setCurrentIndex(format->findData(static_cast<int>(Protocol::MotionCal)));
        QVERIFY(!compass->isVisible());
        QVERIFY(chooseMavlink(panel));
        QVERIFY(compass->isVisible());
        // Nothing connected: Write to device says so, and nothing is written.
        QString error;
        QVERIFY(!b.window.writeToDevice(&error));
        QVERIFY2(!error.isEmpty(), qPrintable(error));
        QVERIFY(!b.window.writeAction()->isEnabled());
        QVERIFY(!b.window.lastVehicleWrite());
    }

    void aCalibrationGoesIntoTheVehicleConfirmedByReadBack()
    {
        QProcess sim;
        const QString port = serveVehicle(sim);
        QVERIFY2(!port.isEmpty(), qPrintable(sim.readAllStandardError()));
        Bench b(QSize(1024, 640));
        MainWindow& w = b.window;
        ConnectionPanel* panel = w.connectionPanel();
        QVERIFY(chooseMavlink(panel));
        panel->setSensorId("FC-1-COMPASS-1");
        panel->requestConnect(port, 115200);

        // Identified: the folded line names the vehicle, its compass and device id; the combo
        // offers both compasses with theirs.
        QTRY_VERIFY_WITH_TIMEOUT(w.vehicleLink()->compass().has_value(), 15000);
        QTRY_VERIFY2_WITH_TIMEOUT(panel->summary().contains("ArduPilot") &&
                                      panel->summary().contains("device id 97539"),
                                  qPrintable(panel->summary()), 5000);
        QVERIFY(panel->folded());
        auto* compass = panel->findChild<QComboBox*>("compass");
        QVERIFY(compass->isVisible());
        QTRY_VERIFY_WITH_TIMEOUT(compass->findText("Compass 2 — device id 131874") >= 0, 5000);
        QCOMPARE(compass->currentText(), QString("Compass 1 — device id 97539"));

        // Collected to PASS, as the bench does.
        QTRY_VERIFY_WITH_TIMEOUT(b.controller.stopped(), 40000);
        QCOMPARE(w.verdictBanner()->kind(), VerdictBanner::Kind::Pass);
        QVERIFY(w.writeAction()->isEnabled());

        // Write to device: the confirmation names the port, the vehicle, compass and device
        // id, the verdict and residual; accepted.
        QString asked;
        DialogAnswerer answerer([&](QWidget* d) {
            if (auto* box = qobject_cast<QMessageBox*>(d))
                asked = box->text();
            answer(d, d->objectName() == "writeConfirmation" ? "write" : "OK");
        });
        w.writeAction()->trigger();
        for (const QString& part :
             {port, QString("ArduPilot Copter"), QString("compass 1"), QString("device id 97539"),
              QString("PASS, residual"), QString("COMPASS_OFS_X = 0")})
            QVERIFY2(asked.contains(part), qPrintable(part + " not in: " + asked));
        qInfo().noquote() << asked;
        QTRY_VERIFY_WITH_TIMEOUT(w.lastVehicleWrite().has_value(), 20000);
        const ParameterWriteResult r = *w.lastVehicleWrite();
        QVERIFY2(r.confirmed, qPrintable(r.message));
        QVERIFY(w.lastWriteBack() && w.lastWriteBack()->confirmed);
        // The banner: confirmed, and each parameter old → new with its read-back.
        QString banner = w.verdictBanner()->text();
        QVERIFY2(banner.contains("confirmed by read-back"), qPrintable(banner));
        const QRegularExpression ofs(
            "COMPASS_OFS_X 0 → (-?[0-9.e+-]+) \\(read back (-?[0-9.e+-]+)\\)");
        const auto m = ofs.match(banner);
        QVERIFY2(m.hasMatch(), qPrintable(banner));
        QCOMPARE(m.captured(1), m.captured(2));
        QVERIFY(m.captured(1).toDouble() != 0.0);
        QVERIFY2(banner.contains("COMPASS_DIA_X 1 → "), qPrintable(banner));
        // The vehicle holds it: asked again, it says so.
        double sent = 0.0;
        for (const auto& c : r.changes)
            if (c.name == "COMPASS_OFS_X")
                sent = c.sent;
        const auto held = reread(w, "COMPASS_OFS_X");
        QVERIFY(held);
        QCOMPARE(float(*held), float(sent));
        // Its own |B| before and after, over a few seconds.
        QTRY_VERIFY2_WITH_TIMEOUT(w.verdictBanner()->text().contains("After: mean"),
                                  qPrintable(w.verdictBanner()->text()), 8000);
        banner = w.verdictBanner()->text();
        QVERIFY2(banner.contains("own |B| before: mean"), qPrintable(banner));
        QTest::qWait(100);
        QVERIFY(w.grab().save("/tmp/gui-vehicle.png"));
        shoot(w, "gui-vehicle.png");

        // Saved: the profile names the compass it comes from, with its parameters as found.
        QString error;
        const QString saved = m_dir.filePath("fc1.json");
        QVERIFY2(w.saveProfile(saved, &error), qPrintable(error));
        auto profile = CalibrationProfile::load(saved, &error);
        QVERIFY2(profile && profile->vehicle, qPrintable(error));
        QCOMPARE(profile->vehicle->compass, 1);
        QCOMPARE(profile->vehicle->deviceId, std::uint32_t(97539));
        QCOMPARE(profile->vehicle->autopilot, Autopilot::ArduPilot);
        QCOMPARE(profile->vehicle->asFoundParameters.at("COMPASS_OFS_X"), 0.0);

        // Another sensor's calibration (another device id): refused in words, nothing sent.
        CalibrationProfile other = *profile;
        other.vehicle->deviceId = 123456;
        w.verifyProfile(other, "other.json");
        QVERIFY(!w.writeToDevice(&error, true));
        QVERIFY2(error.contains("device id 97539") && error.contains("another sensor's") &&
                     error.contains("Nothing was sent"),
                 qPrintable(error));
        QVERIFY(!w.writeAction()->isEnabled());
        QVERIFY2(w.writeAction()->toolTip().contains("another sensor's"),
                 qPrintable(w.writeAction()->toolTip()));
        // A calibration not recorded from a vehicle: refused too.
        CalibrationProfile plain = *profile;
        plain.vehicle.reset();
        w.verifyProfile(plain, "plain.json");
        QVERIFY(!w.writeToDevice(&error, true));
        QVERIFY2(error.contains("was not recorded from a flight controller's compass"),
                 qPrintable(error));
        const auto still = reread(w, "COMPASS_OFS_X");
        QVERIFY(still);
        QCOMPARE(float(*still), float(sent)); // what the first write left, untouched
        QVERIFY(w.lastVehicleWrite()->confirmed);
        w.closeVerification();

        // Compass 2 chosen while connected: reconnected on it (the session is saved: no
        // question), and compass 1's calibration is not for it.
        compass->setCurrentIndex(compass->findData(2));
        Q_EMIT compass->activated(compass->currentIndex());
        QTRY_VERIFY2_WITH_TIMEOUT(w.vehicleLink()->compass() &&
                                      w.vehicleLink()->compass()->compass == 2,
                                  qPrintable(panel->summary()), 15000);
        QTRY_VERIFY2_WITH_TIMEOUT(panel->summary().contains("compass 2 (device id 131874)"),
                                  qPrintable(panel->summary()), 5000);
        QVERIFY(!w.lastVehicleWrite()); // of the session before
        // A FAIL (finished early) is not written unless the operator says so.
        QTRY_VERIFY_WITH_TIMEOUT(b.controller.collection().accepted() > 40, 15000);
        QVERIFY(w.finishNow());
        QVERIFY(!b.controller.collection().fit()->passed);
        QVERIFY(!w.writeToDevice(&error, false));
        QVERIFY2(error.contains("Its verdict is FAIL"), qPrintable(error));
        w.verifyProfile(*profile, "fc1.json");
        QVERIFY(!w.writeToDevice(&error, true));
        QVERIFY2(error.contains("not of compass 2"), qPrintable(error));
        w.closeVerification();

        // Disconnected: nothing to write into, said.
        b.controller.disconnectDevice();
        QTRY_VERIFY_WITH_TIMEOUT(!portOpen(b.controller.session().link().state()), 5000);
        w.verifyProfile(*profile, "fc1.json");
        QVERIFY(!w.writeToDevice(&error, true));
        QVERIFY2(error.contains("No device is connected"), qPrintable(error));
        QVERIFY(!w.writeAction()->isEnabled());
        sim.terminate();
        sim.waitForFinished(5000);
    }

    void aRecordingOfAVehicleKeepsItsCompass()
    {
        // A recording with the line record --protocol mavlink writes after its header.
        QFile in(QStringLiteral(MAGBENCH_SOURCE_DIR
                                "/tests/data/sunsided_set2_full_sphere_hmc5883l_gauss.csv"));
        QVERIFY(in.open(QIODevice::ReadOnly));
        QByteArray bytes = in.readAll();
        const qsizetype header = bytes.indexOf('\n') + 1;
        bytes.insert(header, "# vehicle: {\"autopilot\":\"px4\",\"compass\":2,"
                             "\"device_id\":462361,\"system_id\":1,\"vehicle_type\":\"Copter\"}\n");
        const QString path = m_dir.filePath("px4-compass2.csv");
        QFile out(path);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(bytes);
        out.close();
        Bench b(QSize(1024, 640));
        b.window.calibrateRecordingFile(path);
        QTRY_VERIFY_WITH_TIMEOUT(!b.window.recordingJobRunning(), 60000);
        b.window.connectionPanel()->setSensorId("PX4-COMPASS-2");
        QString error;
        const QString json = m_dir.filePath("px4-compass2.json");
        QVERIFY2(b.window.saveProfile(json, &error), qPrintable(error));
        const auto p = CalibrationProfile::load(json, &error);
        QVERIFY2(p && p->vehicle, qPrintable(error));
        QCOMPARE(p->vehicle->deviceId, 462361u);
        QCOMPARE(p->vehicle->compass, 2);
    }

    void theBenchNamesMagBenchsOwnSystemId()
    {
        QSettings().setValue("bench/mavlinkSystemId", 42);
        QProcess sim;
        const QString port = serveVehicle(sim);
        QVERIFY(!port.isEmpty());
        Bench b(QSize(1024, 640));
        MainWindow& w = b.window;
        QVERIFY(chooseMavlink(w.connectionPanel()));
        w.connectionPanel()->requestConnect(port, 115200);
        QTRY_VERIFY_WITH_TIMEOUT(w.vehicleLink()->compass().has_value(), 15000);
        QCOMPARE(int(w.vehicleLink()->options().systemId), 42);
        // And the units the samples are in, said once the vehicle is known.
        QVERIFY2(w.vehicleLink()->unitsNote().contains("mgauss (1 mgauss = 100 nT)"),
                 qPrintable(w.vehicleLink()->unitsNote()));
        sim.kill();
        sim.waitForFinished(3000);
    }

    void aVehicleThatKeepsItsOldValuesIsNotConfirmed()
    {
        // It answers PARAM_SET with the old value: never "confirmed", and what was sent is put
        // back (confirmed by read-back), said in the banner and in a box.
        QProcess sim;
        const QString port = serveVehicle(sim, {"--vehicle-fault", "refuse"});
        QVERIFY2(!port.isEmpty(), qPrintable(sim.readAllStandardError()));
        Bench b(QSize(1024, 640));
        MainWindow& w = b.window;
        QVERIFY(chooseMavlink(w.connectionPanel()));
        w.connectionPanel()->setSensorId("FC-2");
        w.connectionPanel()->requestConnect(port, 115200);
        QTRY_VERIFY_WITH_TIMEOUT(b.controller.stopped(), 40000);
        QString boxTitle;
        DialogAnswerer answerer([&](QWidget* d) {
            boxTitle = d->windowTitle();
            answer(d, "OK");
        });
        QString error;
        QVERIFY2(w.writeToDevice(&error), qPrintable(error));
        QTRY_VERIFY_WITH_TIMEOUT(w.lastVehicleWrite().has_value(), 30000);
        const ParameterWriteResult r = *w.lastVehicleWrite();
        QVERIFY(!r.confirmed && !r.refused);
        QVERIFY2(r.restored, qPrintable(r.message));
        QVERIFY(w.lastWriteBack() && !w.lastWriteBack()->confirmed);
        const QString banner = w.verdictBanner()->text();
        QVERIFY2(!banner.contains("Written into") &&
                     banner.contains("NOT confirmed by ArduPilot Copter, compass 1"),
                 qPrintable(banner));
        QVERIFY2(banner.contains("back as it was") && banner.contains("put back)"),
                 qPrintable(banner));
        QTRY_COMPARE_WITH_TIMEOUT(boxTitle, QString("Calibration not confirmed"), 5000);
        sim.terminate();
        sim.waitForFinished(5000);
    }

    void lineModeWritesIntoTheVehicle()
    {
        // Line mode's Write to device is the window's: on a MAVLink link, the vehicle's.
        QProcess sim;
        const QString port = serveVehicle(sim);
        QVERIFY2(!port.isEmpty(), qPrintable(sim.readAllStandardError()));
        Bench b(QSize(1024, 640));
        MainWindow& w = b.window;
        BenchSettings s = w.benchSettings();
        s.lineProfileDir = m_dir.filePath("line");
        s.linePolicy.writeDevice = true;
        QString error;
        QVERIFY2(w.setBenchSettings(s, false, &error), qPrintable(error));
        QVERIFY(chooseMavlink(w.connectionPanel()));
        w.connectionPanel()->requestConnect(port, 115200);
        QTRY_VERIFY_WITH_TIMEOUT(w.vehicleLink()->compass().has_value(), 15000);
        QVERIFY(w.setLineMode(true));
        QLineEdit* id = w.linePanel()->idField();
        QTest::keyClicks(id, "FC-LINE-1");
        QTest::keyClick(id, Qt::Key_Return);
        QVERIFY2(w.lineShift().busy(), qPrintable(w.linePanel()->message()));
        QTRY_VERIFY_WITH_TIMEOUT(w.lineShift().passed() == 1, 40000);
        QTRY_VERIFY2_WITH_TIMEOUT(w.linePanel()->deviceOutcome().contains("confirmed by read-back"),
                                  qPrintable(w.linePanel()->deviceOutcome()), 20000);
        QVERIFY2(w.linePanel()->deviceOutcome().contains("COMPASS_OFS_X 0 → "),
                 qPrintable(w.linePanel()->deviceOutcome()));
        QVERIFY(w.lastVehicleWrite() && w.lastVehicleWrite()->confirmed);
        QTRY_VERIFY2_WITH_TIMEOUT(w.linePanel()->message().contains("Scan the next sensor"),
                                  qPrintable(w.linePanel()->message()), 5000);
        sim.terminate();
        sim.waitForFinished(5000);
    }
};

QTEST_MAIN(TestGuiVehicle)
#include "tst_gui_vehicle.moc"
