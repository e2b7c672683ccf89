#include "analysis/ShakeAnalysis.h"

#include <QTest>

using namespace magbench;

class TestShakeAnalysis : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void adjacentDifferencesOfTheTotalField()
    {
        // Total fields 10, 12, 9, 9: shake +2, −3, 0.
        const std::vector<Eigen::Vector3d> v = {{6, 8, 0}, {0, 0, 12}, {0, 9, 0}, {0, 0, -9}};
        const ShakeStats s = shake::analyze(v);
        QCOMPARE(s.samples, 4);
        QCOMPARE(s.fieldMin, 9.0);
        QCOMPARE(s.fieldMax, 12.0);
        QCOMPARE(static_cast<int>(s.shake.size()), 3);
        QCOMPARE(s.shake[0], 2.0);
        QCOMPARE(s.shake[1], -3.0);
        QCOMPARE(s.shake[2], 0.0);
        QCOMPARE(s.shakeMax, 3.0);
        QCOMPARE(s.shakeMean, 5.0 / 3.0);
        QCOMPARE(s.shakeRms, std::sqrt(13.0 / 3.0));
        QCOMPARE(s.shakeP50, 2.0);
        QVERIFY(s.shakeP95 > 2.0 && s.shakeP95 <= 3.0);
    }

    void emptyAndSingleSeriesAreHarmless()
    {
        QCOMPARE(shake::analyze({}).samples, 0);
        const ShakeStats one = shake::analyze({{1, 2, 2}});
        QCOMPARE(one.fieldMax, 3.0);
        QCOMPARE(one.shakeMax, 0.0);
        QVERIFY(one.shake.empty());
    }

    void histogramCountsEverything()
    {
        const std::vector<double> values = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
        const Histogram h = shake::histogram(values, 5);
        QCOMPARE(static_cast<int>(h.counts.size()), 5);
        int total = 0;
        for (int c : h.counts)
            total += c;
        QCOMPARE(total, 11);
        QCOMPARE(h.counts[0], 2); // 0, 1
        QCOMPARE(h.counts[4], 3); // 8, 9, 10
        QCOMPARE(shake::histogram({4, 4, 4}, 3).counts[0], 3);
    }
};

QTEST_GUILESS_MAIN(TestShakeAnalysis)
#include "tst_shake_analysis.moc"
