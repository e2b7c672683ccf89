#include "DeviceTestSupport.h"

#include "device/DeviceSession.h"
#include "device/MavlinkDecoder.h"
#include "device/ParameterWriter.h"
#include "device/VehicleLink.h"
#include "sim/MavlinkVehicle.h"

#include <QSignalSpy>
#include <QTest>

#include <mutex>

using namespace magbench;

/// The ground station's side in one process, over a real pty: VehicleLink identifying the
/// simulated vehicle and reading its compasses, ParameterWriter writing and refusing.
class TestParameterWriter : public QObject
{
    Q_OBJECT

    struct Bench
    {
        explicit Bench(Autopilot a, VehicleStart start = VehicleStart::Factory)
        {
            VehicleConfig v;
            v.autopilot = a;
            v.start = start;
            v.onParameterStored = [this](const QByteArray& name, double value) {
                std::lock_guard lock(mutex);
                stored.emplace_back(QString::fromLatin1(name), value);
            };
            VirtualDeviceConfig c;
            c.protocol = Protocol::Mavlink;
            c.rateHz = 50;
            c.vehicle = v;
            device = std::make_unique<testsupport::RunningDevice>(c);
        }
        std::vector<std::pair<QString, double>> storedNow()
        {
            std::lock_guard lock(mutex);
            return stored;
        }
        std::mutex mutex;
        std::vector<std::pair<QString, double>> stored;
        std::unique_ptr<testsupport::RunningDevice> device;
    };

    /// A session on the bench's vehicle with a VehicleLink that has identified it.
    struct Station
    {
        Station(Bench& bench, int compass = 1)
        {
            SessionOptions o;
            o.serial.port = bench.device->device.path();
            o.protocol = Protocol::Mavlink;
            VehicleLink::prepare(o, compass);
            VehicleLinkOptions v;
            v.compass = compass;
            v.paramTimeoutMs = 300;
            link = std::make_unique<VehicleLink>(session, v);
            QSignalSpy identified(link.get(), &VehicleLink::identified);
            QString error;
            ok = session.start(o, &error) && identified.wait(10000);
        }
        ~Station() { session.stop(); }
        DeviceSession session;
        std::unique_ptr<VehicleLink> link;
        bool ok = false;
    };

    static ParameterWriteResult write(VehicleLink& link, const std::vector<FirmwareParameter>& p)
    {
        ParameterWriter writer(link);
        QSignalSpy done(&writer, &ParameterWriter::finished);
        writer.write(p, 300, 1);
        if (!done.wait(20000))
            return {};
        return done.takeFirst().at(0).value<ParameterWriteResult>();
    }

private Q_SLOTS:
    void theVehicleAndItsCompassesAreKnown()
    {
        Bench bench(Autopilot::ArduPilot, VehicleStart::Stale);
        Station st(bench);
        QVERIFY(st.ok);
        QVERIFY2(st.link->summary().startsWith("ArduPilot Copter, compass 1 (device id 97539)"),
                 qPrintable(st.link->summary()));
        QTRY_VERIFY_WITH_TIMEOUT(st.link->compasses().size() == 2, 5000);
        QCOMPARE(st.link->compasses()[1].deviceId, 131874u);
        // As found: the stale calibration the vehicle held, as its firmware applies it.
        const auto asFound = st.link->asFound();
        QVERIFY(asFound);
        QCOMPARE(asFound->offset().x(), 120.0 * 100.0); // COMPASS_OFS_X −120 mG is added
        QVERIFY(std::abs(asFound->matrix()(0, 0) - 1.02) < 1e-6);
        const auto compass = st.link->compass();
        QVERIFY(compass);
        QCOMPARE(compass->asFoundParameters.at("COMPASS_OFS_X"), -120.0);
        // The samples go out with that correction undone: held until it was known.
        auto* d = dynamic_cast<MavlinkDecoder*>(st.session.decoder());
        QVERIFY(d && d->released());
        QTRY_VERIFY_WITH_TIMEOUT(st.session.sampleCount() > 20, 5000);
    }

    void aParameterTheVehicleDoesNotHaveRefusesTheWholeWrite()
    {
        Bench bench(Autopilot::ArduPilot);
        Station st(bench);
        QVERIFY(st.ok);
        const ParameterWriteResult r =
            write(*st.link, {{"COMPASS_OFS_X", 12.5, 9}, {"COMPASS_NOPE_X", 1.0, 9}});
        QVERIFY(r.refused);
        QVERIFY(!r.confirmed);
        QVERIFY2(r.message.contains("COMPASS_NOPE_X") && r.message.contains("nothing was sent"),
                 qPrintable(r.message));
        QTest::qWait(300);
        QVERIFY(bench.storedNow().empty());
    }

    void aNonFiniteValueIsNeverSent()
    {
        Bench bench(Autopilot::ArduPilot);
        Station st(bench);
        QVERIFY(st.ok);
        const ParameterWriteResult r =
            write(*st.link, {{"COMPASS_OFS_X", std::numeric_limits<double>::quiet_NaN(), 9}});
        QVERIFY(r.refused);
        QVERIFY(bench.storedNow().empty());
    }

    void px4TakesItsDeviceIdBytewise()
    {
        Bench bench(Autopilot::Px4);
        Station st(bench);
        QVERIFY(st.ok);
        QCOMPARE(st.link->compass()->deviceId, 396825u);
        // An id above INT32_MAX: PX4 holds it as the int32 of the same bits.
        const ParameterWriteResult r =
            write(*st.link, {{"CAL_MAG0_ID", 3000000000.0, 6}, {"CAL_MAG0_XOFF", 0.25, 9}});
        QVERIFY2(r.confirmed, qPrintable(r.message));
        QCOMPARE(r.changes[0].before.value_or(0), 396825.0);
        QCOMPARE(static_cast<std::uint32_t>(static_cast<std::int64_t>(*r.changes[0].readBack)),
                 3000000000u);
        const auto stored = bench.storedNow();
        QCOMPARE(stored.size(), std::size_t(2));
        QCOMPARE(stored[0].first, QStringLiteral("CAL_MAG0_ID"));
    }

    void theUndoFollowsWhatTheVehicleNowApplies()
    {
        Bench bench(Autopilot::ArduPilot);
        Station st(bench);
        QVERIFY(st.ok);
        QVERIFY(st.link->correction()->offset().isZero());
        const ParameterWriteResult r = write(*st.link, {{"COMPASS_OFS_Y", -40.0, 9}});
        QVERIFY2(r.confirmed, qPrintable(r.message));
        QCOMPARE(st.link->correction()->offset().y(), 4000.0); // −40 mG added = +4000 nT
        QCOMPARE(st.link->asFound()->offset().y(), 0.0);       // as found stays as found
    }
};

QTEST_GUILESS_MAIN(TestParameterWriter)
#include "tst_parameter_writer.moc"
