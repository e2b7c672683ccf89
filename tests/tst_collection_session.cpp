#include "calibration/CollectionSession.h"
#include "sim/Simulator.h"

#include <Eigen/Geometry>

#include <QTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace magbench;

class TestCollectionSession : public QObject
{
    Q_OBJECT

    static CollectionOptions knownField()
    {
        CollectionOptions o;
        o.calibration.fit.fieldNt = 50000.0;
        return o;
    }

    /// A session that has seen the whole sphere of an ideal sensor and fitted it.
    static CollectionSession fitted()
    {
        CollectionSession s(knownField());
        SimulatorConfig c;
        c.params = PaperParams{};
        const Recording sphere = Simulator(c).run(trajectory::sphere(1000, 5));
        for (int i = 0; i < sphere.size(); ++i)
            s.addSample(0.01 * i, sphere.output[static_cast<std::size_t>(i)]);
        s.refit();
        return s;
    }

private Q_SLOTS:
    void aSensorLeftStillDoesNotFloodTheFit()
    {
        CollectionSession s(knownField());
        for (int i = 0; i < 500; ++i)
            s.addSample(0.01 * i, Eigen::Vector3d(30000.0, 1000.0 + 0.01 * i, 40000.0));
        QCOMPARE(s.received(), 500);
        QCOMPARE(s.accepted(), 1);
        QVERIFY(!s.addSample(6.0, Eigen::Vector3d(std::nan(""), 0, 0)));
        QCOMPARE(s.received(), 500);
    }

    void aFullTumbleFinishesWithEveryGate()
    {
        SimulatorConfig c;
        c.noiseNt = 10.0;
        const Recording r = Simulator(c).run(trajectory::sphere(3000, 4));
        CollectionSession s(knownField());
        int steps = 0, lastStep = 0;
        for (int i = 0; i < r.size() && !s.finished(); ++i) {
            s.addSample(0.01 * i, r.output[static_cast<std::size_t>(i)]);
            if (s.stepIndex() != lastStep) {
                QCOMPARE(s.stepIndex(), lastStep + 1); // one step at a time, in order
                lastStep = s.stepIndex();
                ++steps;
            }
            if (s.refitDue())
                s.refit();
        }
        QVERIFY(s.finished());
        QCOMPARE(steps, static_cast<int>(CollectionSession::steps().size()) - 1);
        QVERIFY(s.coverage() >= 0.7);
        QVERIFY(s.accepted() < s.received() || s.accepted() < 3000);
        QVERIFY(s.fit()->passed);
        QVERIFY(std::abs(s.fit()->fit.stats.values[s.fit()->fit.stats.indexOf("kz")] - 1.109) <
                0.01);
    }

    void theHintPointsIntoTheGap()
    {
        CollectionSession s(knownField());
        // Only the northern half of the field directions, about a known zero offset.
        std::mt19937_64 rng(3);
        std::normal_distribution<double> n;
        for (int i = 0; i < 2000; ++i) {
            Eigen::Vector3d d(n(rng), n(rng), std::abs(n(rng)));
            s.addSample(0.01 * i, 50000.0 * d.normalized());
        }
        const auto next = s.nextDirection();
        QVERIFY(next);
        QVERIFY2(next->z() < -0.5, qPrintable(QString::number(next->z())));
    }

    void theMotionMeterReadsRateAndShake()
    {
        // Once a fit knows the offset, the meter reads the turn: 90°/s about z, with the field in
        // the sensor's xy plane, sampled at 100 Hz.
        CollectionSession s = fitted();
        const double rate = 90.0;
        for (int i = 0; i < 300; ++i) {
            const double a = rate * std::numbers::pi / 180.0 * 0.01 * i;
            s.addSample(20.0 + 0.01 * i, 50000.0 * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0));
        }
        QVERIFY2(std::abs(s.motion().rateDegPerS - rate) < 0.15 * rate,
                 qPrintable(QString::number(s.motion().rateDegPerS)));
        QVERIFY(s.fit()->ok);
        QVERIFY(s.motion().hint.isEmpty());

        CollectionSession fast(knownField());
        for (int i = 0; i < 100; ++i) {
            const double a = 400.0 * std::numbers::pi / 180.0 * 0.01 * i;
            fast.addSample(0.01 * i,
                           50000.0 * Eigen::Vector3d(0.6 * std::cos(a), 0.6 * std::sin(a), 0.8));
        }
        QVERIFY(fast.motion().hint.contains("slow down"));

        CollectionSession shaky = fitted();
        for (int i = 0; i < 100; ++i) // the total field jumps by 2 µT from sample to sample
            shaky.addSample(20.0 + 0.01 * i,
                            (i % 2 ? 52000.0 : 50000.0) * Eigen::Vector3d(0.6, 0.0, 0.8));
        QVERIFY(shaky.motion().jitterNt > 1000.0);
        QVERIFY(shaky.motion().hint.contains("steadier"));

        CollectionSession still(knownField());
        for (int i = 0; i < 400; ++i)
            still.addSample(0.01 * i, 50000.0 * Eigen::Vector3d(0.6, 0.0, 0.8));
        QVERIFY(still.motion().hint.contains("keep turning"));
    }
};

QTEST_GUILESS_MAIN(TestCollectionSession)
#include "tst_collection_session.moc"
