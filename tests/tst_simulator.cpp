#include "sim/DeviceResponder.h"
#include "sim/Simulator.h"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace magbench;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

class TestSimulator : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void fieldVectorFollowsMagnitudeAndAngles()
    {
        const EarthField f{48000.0, 60.0 * kDeg, 10.0 * kDeg};
        const Eigen::Vector3d v = f.worldVector();
        QVERIFY(std::abs(v.norm() - 48000.0) < 1e-9);
        QVERIFY(std::abs(std::asin(v.z() / v.norm()) - 60.0 * kDeg) < 1e-12);
        QVERIFY(std::abs(std::atan2(v.y(), v.x()) - 10.0 * kDeg) < 1e-12);
    }

    void sweepIsThePapers()
    {
        QCOMPARE(static_cast<int>(trajectory::sweep(1.0, 1.0).size()), 361);
        QCOMPARE(static_cast<int>(trajectory::sweep(1.0, 2.0).size()), 181);
        QCOMPARE(static_cast<int>(trajectory::sweep(1.0, 5.0).size()), 73);
        // The paper's eq. 5: B = (F cosI cosφ, F cosI sinφ, F sinI) at φ = 1°, 2°, …
        SimulatorConfig c;
        const Recording r = Simulator(c).run(trajectory::sweep(1.0, 1.0));
        const double f = 50000.0, incl = 43.0 * kDeg;
        for (int i : {0, 1, 89, 360}) {
            const double phi = (1.0 + i) * kDeg;
            const Eigen::Vector3d expected(f * std::cos(incl) * std::cos(phi),
                                           f * std::cos(incl) * std::sin(phi), f * std::sin(incl));
            QVERIFY((r.reference[i] - expected).norm() < 1e-9);
            QVERIFY((r.output[i] - PaperModel(c.params).output(expected)).norm() < 1e-9);
        }
    }

    void shakeAlternatesTwoAngles()
    {
        const Trajectory t = trajectory::shake(1.0, 2.0, 6);
        QCOMPARE(static_cast<int>(t.size()), 6);
        QVERIFY(t[0].isApprox(t[2]) && t[1].isApprox(t[3]));
        QVERIFY(!t[0].isApprox(t[1]));
    }

    void sphereCoversEveryOctantEvenly()
    {
        const int n = 16000;
        SimulatorConfig c;
        const Recording r = Simulator(c).run(trajectory::sphere(n, 5));
        int octant[8] = {};
        for (const auto& b : r.reference) {
            QVERIFY(std::abs(b.norm() - 50000.0) < 1e-6);
            octant[(b.x() > 0) + 2 * (b.y() > 0) + 4 * (b.z() > 0)]++;
        }
        for (int k = 0; k < 8; ++k) // n/8 = 2000, binomial σ ≈ 42
            QVERIFY2(std::abs(octant[k] - n / 8) < 200, qPrintable(QString::number(octant[k])));
    }

    void yawKeepsTheVerticalComponent()
    {
        const Recording r = Simulator(SimulatorConfig{}).run(trajectory::yaw(50));
        QCOMPARE(r.size(), 50);
        for (const auto& b : r.reference)
            QVERIFY(std::abs(b.z() - r.reference[0].z()) < 1e-9);
    }

    void noiseHasTheGivenSpread()
    {
        SimulatorConfig noisy;
        noisy.noiseNt = 5.0;
        noisy.seed = 42;
        SimulatorConfig clean = noisy;
        clean.noiseNt = 0.0;
        const Trajectory t = trajectory::sphere(20000, 9);
        const Recording a = Simulator(noisy).run(t), b = Simulator(clean).run(t);
        double sum2 = 0.0;
        for (int i = 0; i < a.size(); ++i)
            sum2 += (a.output[i] - b.output[i]).squaredNorm();
        const double sd = std::sqrt(sum2 / (3.0 * a.size()));
        QVERIFY2(std::abs(sd - 5.0) < 0.1, qPrintable(QString::number(sd)));
    }

    void quantisationSnapsToTheLsb()
    {
        SimulatorConfig c;
        c.lsbNt = 6.67;
        const Recording r = Simulator(c).run(trajectory::sphere(200, 2));
        for (const auto& y : r.output) {
            for (int a = 0; a < 3; ++a) {
                const double steps = y[a] / c.lsbNt;
                QVERIFY(std::abs(steps - std::round(steps)) < 1e-9);
            }
        }
    }

    void seedRepeats()
    {
        SimulatorConfig c;
        c.noiseNt = 3.0;
        c.seed = 77;
        const Recording a = Simulator(c).run(trajectory::sphere(100, 77));
        const Recording b = Simulator(c).run(trajectory::sphere(100, 77));
        c.seed = 78;
        const Recording d = Simulator(c).run(trajectory::sphere(100, 78));
        QVERIFY(a.output == b.output);
        QVERIFY(a.output != d.output);
        QCOMPARE(a.time[10], 1.0); // 10 Hz by default
    }

    void firmwareLoopsReadAndEchoAsTheRealOnesDo_data()
    {
        QTest::addColumn<int>("model");
        QTest::addColumn<int>("phase");
        for (int phase : {0, 30, 50, 51, 82, 99}) {
            QTest::addRow("nxp, pass %d", phase) << int(EchoModel::Nxp) << phase;
            QTest::addRow("adafruit, pass %d", phase) << int(EchoModel::Adafruit) << phase;
            QTest::addRow("silent, pass %d", phase) << int(EchoModel::Silent) << phase;
        }
    }

    void firmwareLoopsReadAndEchoAsTheRealOnesDo()
    {
        // Pass by pass, without a clock: one byte per pass, Cal1: at 50, Cal2: at 100.
        QFETCH(int, model);
        QFETCH(int, phase);
        const auto m = static_cast<EchoModel>(model);
        auto fw = DeviceResponder::make(Protocol::MotionCal, {m, 20, phase});
        QCOMPARE(fw->passMs(), 20);
        StreamControl control;
        CalibrationPacket sent;
        sent.hardIron = {12.5f, -3.25f, 40.0f};
        sent.field = 47.0f;
        sent.invW = {1.02f, 0.98f, 1.01f, 0.01f, -0.02f, 0.005f};
        QVERIFY(fw->onHostBytes(sent.toBytes(), control).isEmpty()); // read in passes, not at once
        QByteArray printed;
        int storedAt = -1, newCal1At = -1, newCal2At = -1;
        for (int pass = 1; pass <= 400; ++pass) {
            const QByteArray out = fw->onPass(control);
            printed += out;
            if (storedAt < 0 && fw->calibrationsStored() == 1)
                storedAt = pass;
            if (newCal1At < 0 && out.contains(sent.cal1Line()))
                newCal1At = pass;
            if (newCal2At < 0 && out.contains(sent.cal2Line()))
                newCal2At = pass;
        }
        QCOMPARE(storedAt, 68);
        QCOMPARE(fw->calibrationsStored(), 1);
        QCOMPARE(fw->held(), sent);
        if (m == EchoModel::Silent) {
            QVERIFY(printed.isEmpty());
            return;
        }
        // About one pair per 100 passes: 4 Cal1: and 4 Cal2: in 400.
        QVERIFY2(printed.count("Cal1:") >= 4 && printed.count("Cal1:") <= 6, printed.constData());
        QVERIFY(printed.count("Cal2:") >= 4 && printed.count("Cal2:") <= 6);
        // Before the packet is whole, the fresh device's values.
        QVERIFY(printed.startsWith(CalibrationPacket{}.cal1Line()) ||
                printed.startsWith(CalibrationPacket{}.cal2Line()));
        if (m == EchoModel::Nxp) {
            QCOMPARE(newCal1At, 68); // echoed in the pass that stored it, both lines
            QCOMPARE(newCal2At, 68);
        } else {
            QVERIFY(newCal1At >= 68 && newCal2At >= 68 && newCal1At != newCal2At); // not restarted
            QVERIFY2(std::max(newCal1At, newCal2At) <= 68 + 100,
                     qPrintable(QString("%1 %2").arg(newCal1At).arg(newCal2At)));
        }
    }

    void firmwareSignatureRuleLosesAPacketAfterA117()
    {
        auto fw = DeviceResponder::make(Protocol::MotionCal, {EchoModel::Adafruit, 20, 0});
        StreamControl control;
        const QByteArray packet = CalibrationPacket{}.toBytes();
        fw->onHostBytes("\x75" + packet, control);
        for (int pass = 0; pass < 200; ++pass)
            fw->onPass(control);
        QCOMPARE(fw->calibrationsStored(), 0);
        auto immediate = DeviceResponder::make(Protocol::MotionCal);
        QCOMPARE(immediate->passMs(), 0);
        QVERIFY(immediate->onHostBytes("\x75" + packet, control).isEmpty());
        QVERIFY(immediate->onHostBytes(packet, control).startsWith("Cal1:"));
        QCOMPARE(immediate->calibrationsStored(), 1);
    }
};

QTEST_GUILESS_MAIN(TestSimulator)
#include "tst_simulator.moc"
