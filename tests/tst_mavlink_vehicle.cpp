// The simulated flight controller (issue 25): MavlinkVehicle driven with frames the codec builds
// (parameters, their wire encoding per autopilot, faults, message rates, the correction each
// firmware applies with what it holds), and the vehicle as `magbench-cli serve-sim` on a pty.
#include "MavlinkVehicleTestSupport.h"

#include <QElapsedTimer>
#include <QProcess>
#include <QtTest>

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cmath>

using namespace vehicletest;

class TestMavlinkVehicle : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void parameterList_data()
    {
        QTest::addColumn<Autopilot>("autopilot");
        QTest::newRow("ardupilot") << Autopilot::ArduPilot;
        QTest::newRow("px4") << Autopilot::Px4;
    }

    void parameterList()
    {
        QFETCH(Autopilot, autopilot);
        Bench b(config(autopilot));
        mav::ParamRequestList list;
        list.targetSystem = 1;
        const auto frames = b.send(list);
        const auto values = paramValues(frames);
        const auto names = b.vehicle.parameterNames();
        QVERIFY(names.size() >= 30);
        QCOMPARE(values.size(), names.size());
        for (std::size_t i = 0; i < values.size(); ++i) {
            QCOMPARE(values[i].paramIndex, std::uint16_t(i));
            QCOMPARE(values[i].paramCount, std::uint16_t(names.size()));
            QCOMPARE(values[i].paramId, names[i]);
        }
        for (const auto& f : frames)
            QCOMPARE(f.systemId, MavlinkVehicle::kSystemId);
        auto has = [&](const QByteArray& n) {
            return std::find(names.begin(), names.end(), n) != names.end();
        };
        if (autopilot == Autopilot::ArduPilot) {
            for (const char* n :
                 {"COMPASS_OFS_X", "COMPASS_OFS2_Z", "COMPASS_DIA_Y", "COMPASS_DIA2_Z",
                  "COMPASS_ODI_X", "COMPASS_ODI2_Z", "COMPASS_SCALE", "COMPASS_SCALE2",
                  "COMPASS_DEV_ID", "COMPASS_DEV_ID2", "COMPASS_ORIENT", "COMPASS_USE",
                  "COMPASS_USE2", "COMPASS_OFFS_MAX", "SYSID_THISMAV", "FRAME_CLASS"})
                QVERIFY2(has(n), n);
            QCOMPARE(*b.vehicle.parameter("COMPASS_DIA2_Y"), 1.0);
            QCOMPARE(*b.vehicle.parameter("COMPASS_OFS_X"), 0.0);
            QCOMPARE(*b.vehicle.parameter("COMPASS_OFFS_MAX"), 1800.0);
            QCOMPARE(*b.vehicle.parameter("COMPASS_SCALE"), 0.0);
            // The firmware's third compass: its parameters, nothing fitted.
            QCOMPARE(*b.vehicle.parameter("COMPASS_DEV_ID3"), 0.0);
            QCOMPARE(*b.vehicle.parameter("COMPASS_DIA3_X"), 1.0);
            // ArduPilot: "requesting parameters is a convenient way to get extra information".
            QVERIFY(countOf(frames, mav::kStatusText) >= 1);
            QVERIFY(
                mav::StatusText::parse(frames[0].payload).text.startsWith("ArduCopter V4.5.7 ("));
        } else {
            for (const char* n :
                 {"CAL_MAG0_ID", "CAL_MAG0_PRIO", "CAL_MAG0_ROT", "CAL_MAG0_XOFF",
                  "CAL_MAG0_ZSCALE", "CAL_MAG0_YODIAG", "CAL_MAG1_ID", "CAL_MAG1_ZOFF",
                  "CAL_MAG1_XSCALE", "CAL_MAG1_ZODIAG", "MAV_SYS_ID", "SYS_AUTOSTART"})
                QVERIFY2(has(n), n);
            QVERIFY(std::is_sorted(names.begin(), names.end()));
            QCOMPARE(*b.vehicle.parameter("CAL_MAG1_YSCALE"), 1.0);
            QCOMPARE(*b.vehicle.parameter("CAL_MAG0_PRIO"), -1.0);
            QCOMPARE(*b.vehicle.parameter("CAL_MAG2_ID"), 0.0); // unused slots
            QCOMPARE(*b.vehicle.parameter("CAL_MAG3_XSCALE"), 1.0);
            QCOMPARE(countOf(frames, mav::kStatusText), 0);
        }
    }

    /// INT32 parameters: ArduPilot puts the number in the float, PX4 the int32's bytes.
    void int32OnTheWire()
    {
        Bench ap(config(Autopilot::ArduPilot));
        auto v = paramValues(ap.send(paramRead("COMPASS_DEV_ID")));
        QCOMPARE(v.size(), std::size_t(1));
        QCOMPARE(v[0].paramType, mav::kParamTypeInt32);
        QCOMPARE(v[0].paramValue, 97539.0f);
        QCOMPARE(paramValues(ap.send(paramRead("COMPASS_DEV_ID2")))[0].paramValue, 131874.0f);
        QCOMPARE(paramValues(ap.send(paramRead("COMPASS_ORIENT")))[0].paramType, kInt8);

        Bench px4(config(Autopilot::Px4));
        v = paramValues(px4.send(paramRead("CAL_MAG0_ID")));
        QCOMPARE(v.size(), std::size_t(1));
        QCOMPARE(v[0].paramType, mav::kParamTypeInt32);
        QCOMPARE(mav::floatBits(v[0].paramValue), 396825u);
        QCOMPARE(mav::floatBits(paramValues(px4.send(paramRead("CAL_MAG1_ID")))[0].paramValue),
                 462361u);
        const std::uint32_t minusOne =
            mav::floatBits(paramValues(px4.send(paramRead("CAL_MAG0_ROT")))[0].paramValue);
        QCOMPARE(static_cast<std::int32_t>(minusOne), -1);

        // Setting them: each firmware reads the float its own way.
        v = paramValues(ap.send(paramSet("COMPASS_DEV_ID2", 123456.0f, mav::kParamTypeInt32)));
        QCOMPARE(v.size(), std::size_t(1));
        QCOMPARE(v[0].paramValue, 123456.0f);
        QCOMPARE(*ap.vehicle.parameter("COMPASS_DEV_ID2"), 123456.0);
        ap.send(paramSet("COMPASS_ORIENT", 2.999f)); // AP_Param::set_float: +0.01, truncated
        QCOMPARE(*ap.vehicle.parameter("COMPASS_ORIENT"), 3.0);
        ap.send(paramSet("COMPASS_ORIENT", 400.0f)); // clamped to its INT8
        QCOMPARE(*ap.vehicle.parameter("COMPASS_ORIENT"), 127.0);
        QVERIFY(paramValues(ap.send(paramSet("COMPASS_OFS_X", NAN))).empty());
        QCOMPARE(*ap.vehicle.parameter("COMPASS_OFS_X"), 0.0);

        v = paramValues(
            px4.send(paramSet("CAL_MAG1_ID", mav::floatOfBits(123456u), mav::kParamTypeInt32)));
        QCOMPARE(v.size(), std::size_t(1));
        QCOMPARE(mav::floatBits(v[0].paramValue), 123456u);
        QCOMPARE(*px4.vehicle.parameter("CAL_MAG1_ID"), 123456.0);
        // A type that is not the parameter's: PX4 drops it, unanswered.
        QVERIFY(paramValues(px4.send(paramSet("CAL_MAG1_ID", 7.0f))).empty());
        QCOMPARE(*px4.vehicle.parameter("CAL_MAG1_ID"), 123456.0);
        QCOMPARE(px4.vehicle.paramSetsReceived().size(), std::size_t(2));
        QVERIFY(!px4.vehicle.paramSetsReceived().back().stored);
    }

    void readByNameAndIndex()
    {
        Bench b(config(Autopilot::ArduPilot));
        const auto names = b.vehicle.parameterNames();
        const auto byName = paramValues(b.send(paramRead("COMPASS_OFS2_Y")));
        QCOMPARE(byName.size(), std::size_t(1));
        QCOMPARE(names[byName[0].paramIndex], QByteArray("COMPASS_OFS2_Y"));
        const auto byIndex = paramValues(b.send(paramRead("COMPASS_OFS2_Y", 5)));
        QCOMPARE(byIndex.size(), std::size_t(1)); // an index ≥ 0 wins over the name
        QCOMPARE(byIndex[0].paramIndex, std::uint16_t(5));
        QCOMPARE(byIndex[0].paramId, names[5]);
        QVERIFY(paramValues(b.send(paramRead("NO_SUCH_PARAM"))).empty());
        QVERIFY(paramValues(b.send(paramRead("", int(names.size())))).empty());
        // Not for it: another system, another component.
        auto other = paramRead("COMPASS_OFS_X");
        other.targetSystem = 2;
        QVERIFY(b.send(other).empty());
        other.targetSystem = 1;
        other.targetComponent = 5;
        QVERIFY(b.send(other).empty());
        other.targetSystem = other.targetComponent = 0; // broadcast
        QCOMPARE(paramValues(b.send(other)).size(), std::size_t(1));
    }

    void setParameter_data()
    {
        QTest::addColumn<Autopilot>("autopilot");
        QTest::addColumn<QByteArray>("name");
        QTest::newRow("ardupilot") << Autopilot::ArduPilot << QByteArray("COMPASS_OFS_X");
        QTest::newRow("px4") << Autopilot::Px4 << QByteArray("CAL_MAG0_XOFF");
    }

    void setParameter()
    {
        QFETCH(Autopilot, autopilot);
        QFETCH(QByteArray, name);
        Bench b(config(autopilot));
        const auto v = paramValues(b.send(paramSet(name, -0.125f)));
        QCOMPARE(v.size(), std::size_t(1));
        QCOMPARE(v[0].paramId, name);
        QCOMPARE(v[0].paramValue, -0.125f);
        const auto names = b.vehicle.parameterNames();
        // ArduPilot answers through send_parameter_value() (index −1), PX4 with the index.
        const auto index =
            std::uint16_t(std::find(names.begin(), names.end(), name) - names.begin());
        QCOMPARE(v[0].paramIndex,
                 autopilot == Autopilot::ArduPilot ? std::uint16_t(0xffff) : index);
        QCOMPARE(*b.vehicle.parameter(name), -0.125);
        QCOMPARE(paramValues(b.send(paramRead(name)))[0].paramValue, -0.125f);

        // A name it does not have: ignored, as both firmwares do.
        QVERIFY(b.send(paramSet("COMPASS_OFS9_X", 1.0f)).empty());
        QCOMPARE(b.vehicle.parameterNames(), names);
        // Not addressed to it: not even seen.
        QVERIFY(b.send(paramSet(name, 4.0f, mav::kParamTypeReal32, 7)).empty());
        QCOMPARE(*b.vehicle.parameter(name), -0.125);
        const auto& seen = b.vehicle.paramSetsReceived();
        QCOMPARE(seen.size(), std::size_t(2));
        QVERIFY(seen[0].stored && seen[0].name == name && seen[0].value == -0.125f);
        QVERIFY(!seen[1].stored);
    }

    void faults_data()
    {
        QTest::addColumn<Autopilot>("autopilot");
        QTest::addColumn<VehicleFault>("fault");
        QTest::addColumn<int>("replies");
        QTest::addColumn<float>("answered");
        QTest::addColumn<double>("held");
        const float sent = 1.23456f;
        for (const auto a : {Autopilot::ArduPilot, Autopilot::Px4}) {
            const QByteArray n = a == Autopilot::ArduPilot ? "ardupilot " : "px4 ";
            QTest::newRow(n + "none") << a << VehicleFault::None << 1 << sent << double(sent);
            QTest::newRow(n + "rounds")
                << a << VehicleFault::Rounds << 1 << 1.235f << double(1.235f);
            QTest::newRow(n + "refuses") << a << VehicleFault::Refuses << 1 << 1.0f << 1.0;
            QTest::newRow(n + "silent") << a << VehicleFault::Silent << 0 << 0.0f << double(sent);
        }
    }

    void faults()
    {
        QFETCH(Autopilot, autopilot);
        QFETCH(VehicleFault, fault);
        QFETCH(int, replies);
        QFETCH(float, answered);
        QFETCH(double, held);
        Bench b(config(autopilot, fault));
        const QByteArray name =
            autopilot == Autopilot::ArduPilot ? "COMPASS_DIA_X" : "CAL_MAG0_XSCALE";
        const auto v = paramValues(b.send(paramSet(name, 1.23456f)));
        QCOMPARE(int(v.size()), replies);
        if (replies > 0)
            QCOMPARE(v[0].paramValue, answered);
        QCOMPARE(*b.vehicle.parameter(name), held);
        QCOMPARE(b.vehicle.paramSetsReceived().size(), std::size_t(1));
    }

    void heartbeatBannerAndFlood()
    {
        Bench quiet(config(Autopilot::Px4));
        auto frames = quiet.passes(100); // one second of the vehicle's clock
        QCOMPARE(countOf(frames, mav::kHeartbeat), 1);
        QCOMPARE(countOf(frames, mav::kAttitude), 0);
        const auto hb = mav::Heartbeat::parse(frames[0].payload);
        QCOMPARE(hb.type, mav::kTypeQuadrotor);
        QCOMPARE(hb.autopilot, mav::kAutopilotPx4);
        QCOMPARE(countOf(frames, mav::kStatusText), 1);
        QCOMPARE(mav::StatusText::parse(frames[1].payload).text, QByteArray("PX4 v1.15.0"));
        QCOMPARE(countOf(quiet.passes(200), mav::kHeartbeat), 2);

        Bench flood(config(Autopilot::ArduPilot, VehicleFault::Flood));
        frames = flood.passes(100);
        QCOMPARE(mav::Heartbeat::parse(frames[0].payload).autopilot, mav::kAutopilotArdupilotmega);
        QCOMPARE(countOf(frames, mav::kHeartbeat), 1);
        QCOMPARE(countOf(frames, mav::kAttitude), 50);
        QCOMPARE(countOf(frames, mav::kGpsRawInt), 50);
        QCOMPARE(flood.parser.badCrc(), 0LL);
    }

    void messageRates()
    {
        VehicleConfig c = config(Autopilot::ArduPilot);
        c.imuRateHz = 50;
        Bench b(c);
        auto frames = b.send(setInterval(mav::kScaledImu2, 100000)); // 10 Hz
        QCOMPARE(countOf(frames, mav::kCommandAck), 1);
        auto ack = mav::CommandAck::parse(frames[0].payload);
        QCOMPARE(ack.command, mav::kCmdSetMessageInterval);
        QCOMPARE(ack.result, mav::kResultAccepted);
        QCOMPARE(ack.targetSystem, kGcsSystem);
        QCOMPARE(ack.targetComponent, kGcsComponent);
        QCOMPARE(b.vehicle.messageRateHz(mav::kScaledImu2), 10.0);
        QCOMPARE(b.control.rateHz, 50.0);
        QByteArray out;
        for (int i = 0; i < 50; ++i)
            out += b.vehicle.sampleBytes(SimSample{}, b.control);
        frames = b.frames(out);
        QCOMPARE(countOf(frames, mav::kScaledImu), 50);
        QCOMPARE(countOf(frames, mav::kScaledImu2), 10);

        b.send(setInterval(mav::kScaledImu, 5000)); // 200 Hz: the sample clock follows
        QCOMPARE(b.control.rateHz, 200.0);
        b.send(setInterval(mav::kScaledImu, -1)); // off
        QCOMPARE(b.vehicle.messageRateHz(mav::kScaledImu), 0.0);
        QCOMPARE(b.control.rateHz, 10.0);
        b.send(setInterval(mav::kScaledImu, 0)); // its default
        QCOMPARE(b.vehicle.messageRateHz(mav::kScaledImu), 50.0);
        b.send(setInterval(mav::kHeartbeat, 500000));
        QCOMPARE(countOf(b.passes(100), mav::kHeartbeat), 2);
        ack = mav::CommandAck::parse(b.send(setInterval(33, 100000))[0].payload);
        QCOMPARE(ack.result, std::uint8_t(4)); // MAV_RESULT_FAILED: a message it does not send
        mav::CommandLong arm;
        arm.targetSystem = 1;
        arm.command = 400;
        QCOMPARE(mav::CommandAck::parse(b.send(arm)[0].payload).result, std::uint8_t(3));
        auto other = setInterval(mav::kScaledImu, 1000);
        other.targetSystem = 9;
        QVERIFY(b.send(other).empty());

        mav::RequestDataStream r;
        r.targetSystem = 1;
        r.streamId = mav::kDataStreamRawSensors;
        r.rateHz = 5;
        QVERIFY(b.send(r).empty()); // no answer
        QCOMPARE(b.vehicle.messageRateHz(mav::kScaledImu), 5.0);
        QCOMPARE(b.vehicle.messageRateHz(mav::kScaledImu2), 5.0);
        QCOMPARE(b.control.rateHz, 5.0);
        r.startStop = 0;
        b.send(r);
        QVERIFY(!b.control.streaming);
    }

    /// The right parameters written, the vehicle's own |B| is flat: compass 1's exact inverse of
    /// the simulator's errors, compass 2's of its own.
    void calibratedVehicleIsFlat_data()
    {
        QTest::addColumn<Autopilot>("autopilot");
        QTest::addColumn<VehicleStart>("start");
        QTest::newRow("ardupilot factory") << Autopilot::ArduPilot << VehicleStart::Factory;
        QTest::newRow("ardupilot stale") << Autopilot::ArduPilot << VehicleStart::Stale;
        // PX4 takes a change only when it is larger than 0.01 (see px4SmallChangeIsIgnored): from
        // a stale calibration every change here is (all written between two sensor cycles).
        QTest::newRow("px4 stale") << Autopilot::Px4 << VehicleStart::Stale;
    }

    void calibratedVehicleIsFlat()
    {
        QFETCH(Autopilot, autopilot);
        QFETCH(VehicleStart, start);
        VehicleConfig c = config(autopilot, VehicleFault::None, start);
        c.noiseNt = 20;
        Bench b(c);
        const PaperModel model(PaperParams::paperTrue());
        const Spread before = spread(b, model, 20, 11);
        QVERIFY2(before.sd[0] > 1000 && before.sd[1] > 500,
                 qPrintable(QString("%1 %2").arg(before.sd[0]).arg(before.sd[1])));

        // B = G⁻¹(y − Q); its symmetric form A = ((G·Gᵀ)⁻¹)^½ has the same |B|.
        const Eigen::Matrix3d g = model.gain();
        const QString e1 = writeCalibration(b, 0, symmetricSqrt((g * g.transpose()).inverse()),
                                            model.params().offset);
        QVERIFY2(e1.isEmpty(), qPrintable(e1));
        const QString e2 = writeCalibration(b, 1, MavlinkVehicle::secondCompassMatrix().inverse(),
                                            MavlinkVehicle::secondCompassOffsetNt());
        QVERIFY2(e2.isEmpty(), qPrintable(e2));

        const Spread after = spread(b, model, 20, 12);
        for (int k = 0; k < 2; ++k) {
            const QString said = QString("compass %1: |B| %2 ± %3 nT over %4")
                                     .arg(k + 1)
                                     .arg(after.mean[k])
                                     .arg(after.sd[k])
                                     .arg(after.n[k]);
            QVERIFY2(after.n[k] == 1500, qPrintable(said));
            // Noise 20 nT and the message's 1 mG (100 nT) steps, truncated towards zero.
            QVERIFY2(after.sd[k] < 60, qPrintable(said));
            QVERIFY2(std::abs(after.mean[k] - 50000.0) < 150, qPrintable(said));
        }
    }

    /// PX4's Magnetometer::set_offset takes a new offset only when it is > 0.01 G away from the
    /// one in use: compass 2's few hundred nT, written after a factory start, are never applied.
    void px4SmallChangeIsIgnored()
    {
        Bench b(config(Autopilot::Px4));
        const Eigen::Vector3d raw(20000, -15000, 41000);
        const QString e = writeCalibration(b, 1, Eigen::Matrix3d::Identity(),
                                           MavlinkVehicle::secondCompassOffsetNt());
        QVERIFY2(e.isEmpty(), qPrintable(e));
        b.cycle();
        QCOMPARE(*b.vehicle.parameter("CAL_MAG1_XOFF"), double(3.5e-3f));
        QVERIFY((b.vehicle.parameters().corrected(1, raw) - raw).norm() < 1e-6);
        // Without PX4's threshold (VehicleConfig::px4MinChange 0): applied.
        VehicleConfig any = config(Autopilot::Px4);
        any.px4MinChange = 0;
        Bench all(any);
        QVERIFY(writeCalibration(all, 1, Eigen::Matrix3d::Identity(),
                                 MavlinkVehicle::secondCompassOffsetNt())
                    .isEmpty());
        all.cycle();
        const Eigen::Vector3d expected = raw - MavlinkVehicle::secondCompassOffsetNt();
        QVERIFY((all.vehicle.parameters().corrected(1, raw) - expected).norm() < 0.01);

        // One sensor cycle per PARAM_SET: each vector is compared to the one in use after every
        // write, so from the stale start CAL_MAG1_ZSCALE's step of 0.0099 is never taken.
        const Eigen::Matrix3d inverse = MavlinkVehicle::secondCompassMatrix().inverse();
        Bench slow(config(Autopilot::Px4, VehicleFault::None, VehicleStart::Stale));
        QVERIFY(writeCalibration(slow, 1, inverse, MavlinkVehicle::secondCompassOffsetNt(), true)
                    .isEmpty());
        Bench fast(config(Autopilot::Px4, VehicleFault::None, VehicleStart::Stale));
        QVERIFY(
            writeCalibration(fast, 1, inverse, MavlinkVehicle::secondCompassOffsetNt()).isEmpty());
        fast.cycle();
        const Eigen::Vector3d b0(0, 0, 50000), raw2 = MavlinkVehicle::secondCompassMatrix() * b0 +
                                                      MavlinkVehicle::secondCompassOffsetNt();
        QVERIFY((fast.vehicle.parameters().corrected(1, raw2) - b0).norm() < 1);
        const double zError = slow.vehicle.parameters().corrected(1, raw2)[2] - b0[2];
        QVERIFY2(std::abs(zError) > 300, qPrintable(QString::number(zError)));
    }

    /// PX4 binds CAL_MAGn to a compass by its device id, not by position; ArduPilot by position.
    void px4BindsByDeviceId()
    {
        Bench b(config(Autopilot::Px4, VehicleFault::None, VehicleStart::Stale));
        const auto& p = b.vehicle.parameters();
        const Eigen::Vector3d raw(20000, -15000, 41000);
        const Eigen::Vector3d slot0 = p.corrected(0, raw), slot1 = p.corrected(1, raw);
        QVERIFY((slot0 - raw).norm() > 1000);
        QVERIFY((slot1 - raw).norm() > 1000);
        QVERIFY((slot0 - slot1).norm() > 1000);
        b.send(paramSet("CAL_MAG0_ID", mav::floatOfBits(12345u), mav::kParamTypeInt32));
        QVERIFY((p.corrected(0, raw) - slot0).norm() < 1e-6); // until its next sensor cycle
        b.cycle();
        QVERIFY((p.corrected(0, raw) - raw).norm() < 1e-6); // no slot for 396825: uncorrected
        b.send(paramSet("CAL_MAG1_ID", mav::floatOfBits(396825u), mav::kParamTypeInt32));
        b.cycle();
        QVERIFY((p.corrected(0, raw) - slot1).norm() < 1e-6); // compass 1 now uses slot 1
        QVERIFY((p.corrected(1, raw) - raw).norm() < 1e-6);   // and compass 2 has none

        Bench ap(config(Autopilot::ArduPilot, VehicleFault::None, VehicleStart::Stale));
        const Eigen::Vector3d before = ap.vehicle.parameters().corrected(0, raw);
        ap.send(paramSet("COMPASS_DEV_ID", 12345.0f, mav::kParamTypeInt32));
        QVERIFY((ap.vehicle.parameters().corrected(0, raw) - before).norm() < 1e-6);
    }

    /// ArduPilot: M·s·(raw + OFS); DIA all zero is 1; SCALE only inside its valid range.
    void arduPilotCorrection()
    {
        Bench b(config(Autopilot::ArduPilot));
        const auto& p = b.vehicle.parameters();
        const Eigen::Vector3d raw(20000, -15000, 41000);
        QVERIFY((p.corrected(0, raw) - raw).norm() < 1e-6);
        b.send(paramSet("COMPASS_OFS_X", 10.0f)); // mG, added
        QVERIFY((p.corrected(0, raw) - Eigen::Vector3d(21000, -15000, 41000)).norm() < 1e-6);
        for (const char* n : {"COMPASS_DIA_X", "COMPASS_DIA_Y", "COMPASS_DIA_Z"})
            b.send(paramSet(n, 0.0f));
        QVERIFY((p.corrected(0, raw) - Eigen::Vector3d(21000, -15000, 41000)).norm() < 1e-6);
        b.send(paramSet("COMPASS_ODI_Z", 0.5f)); // y += 0.5 z, z += 0.5 y
        QVERIFY((p.corrected(0, raw) - Eigen::Vector3d(21000, 5500, 33500)).norm() < 1e-6);
        b.send(paramSet("COMPASS_ODI_Z", 0.0f));
        b.send(paramSet("COMPASS_SCALE", 1.2f));
        QVERIFY((p.corrected(0, raw) - 1.2 * Eigen::Vector3d(21000, -15000, 41000)).norm() < 0.1);
        b.send(paramSet("COMPASS_SCALE", 1.6f)); // out of its range: not applied
        QVERIFY((p.corrected(0, raw) - Eigen::Vector3d(21000, -15000, 41000)).norm() < 1e-6);
        // Compass 2 has its own.
        QVERIFY((p.corrected(1, raw) - raw).norm() < 1e-6);
    }

    /// The stale start: what it sends is already corrected by something.
    void staleStart()
    {
        for (const auto a : {Autopilot::ArduPilot, Autopilot::Px4}) {
            Bench b(config(a, VehicleFault::None, VehicleStart::Stale));
            const Eigen::Vector3d raw(20000, -15000, 41000);
            QVERIFY((b.vehicle.parameters().corrected(0, raw) - raw).norm() > 1000);
            QVERIFY((b.vehicle.parameters().corrected(1, raw) - raw).norm() > 1000);
        }
        Bench ap(config(Autopilot::ArduPilot, VehicleFault::None, VehicleStart::Stale));
        QCOMPARE(*ap.vehicle.parameter("COMPASS_OFS_X"), -120.0);
        Bench px4(config(Autopilot::Px4, VehicleFault::None, VehicleStart::Stale));
        QCOMPARE(*px4.vehicle.parameter("CAL_MAG0_XOFF"), double(0.12f));
        // Both hold the same physical correction.
        const Eigen::Vector3d raw(20000, -15000, 41000);
        QVERIFY(
            (ap.vehicle.parameters().corrected(0, raw) - px4.vehicle.parameters().corrected(0, raw))
                .norm() < 0.5);
    }

    /// The vehicle as `magbench-cli serve-sim --protocol mavlink-ardupilot`, on its pty.
    void servedOnThePty()
    {
        QProcess device;
        device.start(QStringLiteral(MAGBENCH_CLI),
                     {"serve-sim", "--protocol", "mavlink-ardupilot", "--vehicle-start", "stale",
                      "--rate", "50", "--seconds", "60"});
        QVERIFY(device.waitForReadyRead(10000));
        const QString path = QString::fromUtf8(device.readLine()).trimmed();
        QVERIFY2(path.startsWith("/dev/"), qPrintable(path));
        const int fd = ::open(path.toLocal8Bit().constData(), O_RDWR | O_NOCTTY | O_NONBLOCK);
        QVERIFY2(fd >= 0, qPrintable(path));
        mav::Parser parser;
        std::vector<mav::Frame> frames;
        auto readUntil = [&](auto done) {
            QElapsedTimer t;
            t.start();
            while (!done() && t.elapsed() < 15000) {
                pollfd p{fd, POLLIN, 0};
                if (::poll(&p, 1, 100) <= 0)
                    continue;
                char buf[4096];
                const ssize_t n = ::read(fd, buf, sizeof buf);
                if (n > 0)
                    parser.feed(QByteArrayView(buf, n), frames);
            }
            return done();
        };
        auto has = [&](std::uint32_t id, int n) {
            return [&frames, id, n] { return countOf(frames, id) >= n; };
        };
        QVERIFY(readUntil(has(mav::kHeartbeat, 1)));
        QVERIFY(readUntil(has(mav::kScaledImu, 10)));
        QVERIFY(readUntil(has(mav::kScaledImu2, 10)));
        for (const auto& f : frames) {
            QCOMPARE(f.systemId, std::uint8_t(1));
            QCOMPARE(f.componentId, std::uint8_t(1));
            if (f.messageId == mav::kHeartbeat) {
                const auto hb = mav::Heartbeat::parse(f.payload);
                QCOMPARE(hb.autopilot, mav::kAutopilotArdupilotmega);
                QCOMPARE(hb.type, mav::kTypeQuadrotor);
            }
        }
        auto write = [&](const auto& message) {
            const QByteArray b = mav::encodeFrame(mav::frameOf(message, kGcsSystem, kGcsComponent));
            return ::write(fd, b.constData(), b.size()) == b.size();
        };
        auto paramValue = [&](const QByteArray& name, std::uint16_t index) {
            return [&frames, name, index] {
                for (const auto& v : paramValues(frames)) {
                    if (v.paramId == name && (index == 0 || v.paramIndex == index))
                        return true;
                }
                return false;
            };
        };
        QVERIFY(write(paramRead("COMPASS_OFS_X")));
        QVERIFY(readUntil(paramValue("COMPASS_OFS_X", 0)));
        frames.clear();
        QVERIFY(write(paramSet("COMPASS_OFS_X", 5.0f)));
        QVERIFY(readUntil(paramValue("COMPASS_OFS_X", 0xffff)));
        for (const auto& v : paramValues(frames)) {
            if (v.paramId == "COMPASS_OFS_X")
                QCOMPARE(v.paramValue, 5.0f);
        }
        ::close(fd);
        device.terminate();
        QVERIFY(device.waitForFinished(10000));
        const QString said = QString::fromUtf8(device.readAllStandardError());
        QVERIFY2(said.contains("stored COMPASS_OFS_X = 5"), qPrintable(said));
        QVERIFY2(said.contains("parameters stored: 1"), qPrintable(said));
    }

    void serveSimRejectsUnknownVehicleFlags()
    {
        for (const QStringList& args :
             {QStringList{"--vehicle-fault", "melt"}, QStringList{"--vehicle-start", "used"}}) {
            QProcess p;
            p.start(QStringLiteral(MAGBENCH_CLI),
                    QStringList{"serve-sim", "--protocol", "mavlink-px4"} + args);
            QVERIFY(p.waitForFinished(10000));
            QCOMPARE(p.exitCode(), 2);
            QVERIFY(QString::fromUtf8(p.readAllStandardError()).contains(args[0]));
        }
    }
};

QTEST_GUILESS_MAIN(TestMavlinkVehicle)
#include "tst_mavlink_vehicle.moc"
