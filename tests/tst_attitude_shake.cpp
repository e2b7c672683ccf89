// The paper's shake error as MagBench measures it (shake::attitude): the change of |B| a turn of
// a stated size makes, separated from noise; the same figure in the CLI's shake and calibrate.
#include "TestSupport.h"
#include "analysis/AttitudeShake.h"
#include "sim/Simulator.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace magbench;

namespace {

Recording simulate(const Trajectory& t, const PaperParams& params, double noise,
                   std::uint64_t seed = 1, double rateHz = 100.0)
{
    SimulatorConfig c;
    c.params = params;
    c.noiseNt = noise;
    c.seed = seed;
    c.rateHz = rateHz;
    return Simulator(c).run(t);
}

QJsonObject json(const testsupport::Run& r)
{
    return QJsonDocument::fromJson(r.out).object();
}

} // namespace

class TestAttitudeShake : public QObject
{
    Q_OBJECT

    testsupport::Run cli(const QStringList& args)
    {
        return testsupport::run(QStringLiteral(MAGBENCH_CLI), args);
    }

private Q_SLOTS:
    void thePapersSweepGivesThePapersFigures_data()
    {
        QTest::addColumn<double>("step");
        QTest::addColumn<double>("expected"); // paper-model.md §4, the exact model's values
        QTest::newRow("1°") << 1.0 << 109.50;
        QTest::newRow("2°") << 2.0 << 218.96;
        QTest::newRow("5°") << 5.0 << 546.89;
    }

    void thePapersSweepGivesThePapersFigures()
    {
        QFETCH(double, step);
        QFETCH(double, expected);
        const PaperParams paper = PaperParams::paperTrue();
        const Recording rec = simulate(trajectory::sweep(1.0, step), paper, 0.0);
        const ShakeFigure raw = shake::attitude(rec.output, std::nullopt, step);
        QVERIFY(raw.valid());
        QVERIFY2(std::abs(raw.rawNt - expected) < 0.01 * step,
                 qPrintable(QString::number(raw.rawNt, 'f', 3)));
        QVERIFY(!raw.correctedNt && !raw.ratio);
        // Corrected with the true parameters nothing is left; the pairs are then measured in
        // true angles, and the raw figure is the paper's still.
        const ShakeFigure both = shake::attitude(rec.output, PaperModel(paper).toAffine(), step);
        QVERIFY2(std::abs(both.rawNt - expected) < 0.01 * step,
                 qPrintable(QString("%1, turns %2–%3")
                                .arg(both.rawNt)
                                .arg(both.pairAngleMin)
                                .arg(both.pairAngleMax)));
        QVERIFY2(both.correctedNt && *both.correctedNt < 1e-3 * step,
                 qPrintable(QString::number(both.correctedNt.value_or(-1))));
        // (exactly 0 when the model has nothing left: then there is no ratio)
        QVERIFY2(!both.ratio || *both.ratio > 1e4,
                 qPrintable(QString("%1 / %2").arg(both.rawNt).arg(both.correctedNt.value_or(-1))));
        QVERIFY(both.pairAngleMin > 0.99 * step && both.pairAngleMax < 1.01 * step);
    }

    void noiseIsSeparatedFromTheShake()
    {
        // A hand turning the sensor, the same motion with 0, 1 and 30 nT of noise: the raw
        // figure stays (it is the sensor's errors, not the noise; 30 nT makes each pair's turn
        // uncertain by 0.05°, a few percent of the step) and the corrected one stays far below.
        const PaperParams paper = PaperParams::paperTrue();
        const Trajectory t = trajectory::tumble(8000, 100.0, 5);
        const AffineModel truth = PaperModel(paper).toAffine();
        const ShakeFigure clean = shake::attitude(simulate(t, paper, 0.0).output, truth, 1.0);
        QVERIFY(clean.valid() && clean.rawNt > 50.0);
        for (double noise : {1.0, 30.0}) {
            const Recording rec = simulate(t, paper, noise, 7);
            const ShakeFigure f = shake::attitude(rec.output, truth, 1.0);
            QVERIFY2(std::abs(f.rawNt - clean.rawNt) < 0.1 * clean.rawNt,
                     qPrintable(QString("%1 vs %2").arg(f.rawNt).arg(clean.rawNt)));
            QVERIFY2(*f.ratio >= 10.0, qPrintable(QString::number(*f.ratio)));
        }
    }

    void aSensorThatDoesNotTurnHasNoShakeFigure()
    {
        std::vector<Eigen::Vector3d> still(500, Eigen::Vector3d(20000, 10000, 40000));
        QVERIFY(!shake::attitude(still, std::nullopt, 1.0).valid());
        QVERIFY(!shake::attitude({}, std::nullopt, 1.0).valid());
        // NaN and zero samples are ignored by the model, never a NaN figure.
        std::vector<Eigen::Vector3d> bad =
            simulate(trajectory::sweep(1.0, 1.0), PaperParams{}, 0.0).output;
        bad[10] = Eigen::Vector3d::Zero();
        bad[20] = Eigen::Vector3d(std::nan(""), 0, 0);
        const ShakeFigure f = shake::attitude(bad, std::nullopt, 1.0);
        QVERIFY(std::isfinite(f.rawNt));
    }

    void theCliShakeAndCalibrateGiveTheSameObject()
    {
        QTemporaryDir dir;
        const QString sweep = dir.filePath("sweep.csv"), hand = dir.filePath("hand.csv"),
                      profile = dir.filePath("p.json");
        QCOMPARE(cli({"simulate", "--trajectory", "sweep", "--step", "1", "--params", "paper",
                      "--noise", "0", "--out", sweep})
                     .code,
                 0);
        auto r = cli({"shake", sweep, "--step", "1", "--json"});
        QCOMPARE(r.code, 0);
        QJsonObject o = json(r);
        QCOMPARE(QString::number(o["raw_nT"].toDouble(), 'f', 1), QString("109.5"));
        QVERIFY(o["corrected_nT"].isNull() && o["ratio"].isNull());
        QCOMPARE(o["step_deg"].toDouble(), 1.0);
        QVERIFY(o["definition"].toString().contains("turned by 1°"));
        // In words, in the unit asked for.
        r = cli({"shake", sweep, "--units", "uT"});
        QCOMPARE(r.code, 0);
        QVERIFY2(QString::fromUtf8(r.out).contains("raw 0.1095 µT"), r.out.constData());

        // A smooth hand-like rotation with 1 nT of noise, calibrated: raw ÷ corrected ≥ 10,
        // and calibrate --json carries the very object shake --profile prints.
        QCOMPARE(cli({"simulate", "--trajectory", "tumble", "--samples", "6000", "--noise", "1",
                      "--rate", "100", "--params", "random", "--seed", "4", "--out", hand})
                     .code,
                 0);
        r = cli({"calibrate", hand, "--out", profile, "--no-history", "--json"});
        const QJsonObject fromCalibrate = json(r)["shake"].toObject();
        QVERIFY2(fromCalibrate["ratio"].toDouble() >= 10.0, r.out.left(400).constData());
        r = cli({"shake", hand, "--profile", profile, "--json"});
        QCOMPARE(r.code, 0);
        QCOMPARE(json(r), fromCalibrate);
        // On the calibration's own samples the corrected figure is in-sample, and says so; a
        // figure of another file (here one simulated the same way) is not.
        QCOMPARE(fromCalibrate["in_sample"].toBool(), true);
        const QString other = dir.filePath("other.csv");
        QCOMPARE(cli({"simulate", "--trajectory", "tumble", "--samples", "6000", "--noise", "1",
                      "--rate", "100", "--params", "random", "--seed", "4", "--out", other})
                     .code,
                 0);
        r = cli({"shake", other, "--profile", profile, "--json"});
        QCOMPARE(json(r)["in_sample"].toBool(true), false);
        QVERIFY(json(r)["corrected_nT"].isDouble());
        QVERIFY(json(r)["in_sample"].isBool());
        r = cli({"shake", hand, "--profile", profile});
        QVERIFY(r.out.contains("corrected") && r.out.contains("× smaller"));
        QVERIFY(r.out.contains("optimistic"));
    }

    void theCliRefusesWhatItCannotMeasure_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("code");
        QTest::addColumn<QString>("says");
        QTest::newRow("no file") << QStringList{"shake"} << 2 << "needs one FILE.csv";
        QTest::newRow("step 0") << QStringList{"shake", "X", "--step", "0"} << 2 << "--step";
        QTest::newRow("step NaN") << QStringList{"shake", "X", "--step", "nan"} << 2 << "--step";
        QTest::newRow("unit") << QStringList{"shake", "X", "--units", "furlong"} << 2
                              << "nT, uT (µT), mG";
        QTest::newRow("missing") << QStringList{"shake", "/nonexistent.csv"} << 1
                                 << "/nonexistent.csv";
    }

    void theCliRefusesWhatItCannotMeasure()
    {
        QFETCH(QStringList, args);
        QFETCH(int, code);
        QFETCH(QString, says);
        QTemporaryDir dir;
        for (QString& a : args) {
            if (a == "X")
                a = testsupport::writeFile(dir.filePath("x.csv"), "x,y,z\n1,2,3\n4,5,6\n");
        }
        const auto r = cli(args);
        QCOMPARE(r.code, code);
        QVERIFY2(QString::fromUtf8(r.err).contains(says), r.err.constData());
    }

    void aStillRecordingSaysWhyThereIsNoFigure()
    {
        QTemporaryDir dir;
        QByteArray csv = "x,y,z\n";
        for (int i = 0; i < 300; ++i)
            csv += "20000,10000,40000\n";
        const auto r = cli({"shake", testsupport::writeFile(dir.filePath("still.csv"), csv)});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.out.contains("no pairs of samples"), r.out.constData());
    }
};

QTEST_GUILESS_MAIN(TestAttitudeShake)
#include "tst_attitude_shake.moc"
