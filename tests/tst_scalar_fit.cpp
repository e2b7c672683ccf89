#include "TestSupport.h"
#include "fit/EllipsoidFit.h"
#include "fit/ScalarFit.h"
#include "sim/Simulator.h"

#include <Eigen/LU>

#include <QTest>

#include <cmath>
#include <numbers>

using namespace magbench;

namespace {

/// The realistic ranges: scale 0.8–1.2, angles up to 3°, offsets up to ±2000 nT.
PaperParams realisticParams(std::mt19937_64& rng)
{
    return testsupport::randomParams(rng, 3.0 * std::numbers::pi / 180.0, 2000.0);
}

Recording simulate(const PaperParams& p, const Trajectory& t, double noise, std::uint64_t seed)
{
    SimulatorConfig c;
    c.params = p;
    c.noiseNt = noise;
    c.seed = seed;
    return Simulator(c).run(t);
}

double rmsWith(const PaperModel& m, const std::vector<Eigen::Vector3d>& y, double f)
{
    double s = 0.0;
    for (const auto& v : y)
        s += std::pow(m.correct(v).norm() - f, 2);
    return std::sqrt(s / y.size());
}

ScalarFitOptions paper9(double field = 50000.0)
{
    ScalarFitOptions o;
    o.model = ScalarModel::Paper9;
    o.fieldNt = field;
    return o;
}

} // namespace

class TestScalarFit : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void ellipsoidFitIsExactOnNoiseFreeData()
    {
        const PaperParams truth = PaperParams::paperTrue();
        const Recording r = simulate(truth, trajectory::sphere(500, 2), 0.0, 1);
        const auto e = fitEllipsoid(r.output);
        QVERIFY(e);
        QVERIFY((e->center - truth.offset).norm() < 1e-6);
        // (Y − c)ᵀ M (Y − c) = 1 on every sample.
        for (const auto& y : r.output)
            QVERIFY(std::abs((y - e->center).dot(e->shape * (y - e->center)) - 1.0) < 1e-9);
        QString why;
        QVERIFY(!fitEllipsoid({{1, 2, 3}, {4, 5, 6}}, &why));
        QVERIFY(why.contains("10 samples"));
        std::vector<Eigen::Vector3d> flat;
        for (int i = 0; i < 50; ++i)
            flat.emplace_back(std::cos(i * 0.3), std::sin(i * 0.3), 0.0);
        QVERIFY(!fitEllipsoid(flat, &why));
    }

    void residualMatchesTheTrueParameters()
    {
        std::mt19937_64 rng(99);
        for (int trial = 0; trial < 8; ++trial) {
            const PaperParams truth = realisticParams(rng);
            const Recording r = simulate(truth, trajectory::sphere(2000, 50 + trial), 1.0, trial);
            const ScalarFitReport f = fitScalar(r.output, paper9());
            QVERIFY2(f.ok, qPrintable(f.error));
            QVERIFY(f.stats.wellDetermined);
            const double ideal = rmsWith(PaperModel(truth), r.output, 50000.0);
            QVERIFY2(f.residualRms <= 1.01 * ideal,
                     qPrintable(QString("%1 nT against %2 nT").arg(f.residualRms).arg(ideal)));
            QVERIFY(f.residualRms > 0.9 * ideal); // not over-fitted either
            // The physical parameters themselves come back, within a few σ.
            const auto want = truth.toArray();
            for (int i = 0; i < PaperParams::Count; ++i) {
                const double z = (f.stats.values[i] - want[i]) / f.stats.sigma[i];
                QVERIFY2(std::abs(z) < 5.0,
                         qPrintable(QString("%1: z = %2").arg(f.stats.names[i]).arg(z)));
            }
        }
    }

    void eachStretchInTimeIsPredictedWithoutItself()
    {
        // White noise: every stretch is predicted to about the noise, (20/50 000)².
        const PaperParams truth = PaperParams::paperTrue();
        Recording r = simulate(truth, trajectory::sphere(4000, 3), 20.0, 7);
        const ScalarFitReport clean = fitScalar(r.output, paper9());
        QVERIFY2(clean.ok, qPrintable(clean.error));
        QCOMPARE(clean.heldOutStretchMse.size(), std::size_t(10));
        const double noise = std::pow(20.0 / 50000.0, 2);
        for (double e : clean.heldOutStretchMse)
            QVERIFY2(e > 0.7 * noise && e < 1.5 * noise,
                     qPrintable(QString("%1 against %2").arg(e).arg(noise)));
        // The last tenth with its hard iron moved by 300 nT: that stretch, predicted by the fit
        // of the others, is off by the move; the others are not.
        for (std::size_t i = r.output.size() * 9 / 10; i < r.output.size(); ++i)
            r.output[i] += Eigen::Vector3d(300.0, 0.0, 0.0);
        const ScalarFitReport moved = fitScalar(r.output, paper9());
        QVERIFY(moved.ok);
        QCOMPARE(moved.heldOutStretchMse.size(), std::size_t(10));
        const double last = moved.heldOutStretchMse.back();
        QVERIFY2(last > 20.0 * noise, qPrintable(QString::number(last / noise)));
        for (std::size_t k = 0; k + 1 < moved.heldOutStretchMse.size(); ++k)
            QVERIFY2(moved.heldOutStretchMse[k] < 0.25 * last,
                     qPrintable(QString("stretch %1: %2").arg(k).arg(moved.heldOutStretchMse[k])));
        // Too short to be cut into stretches: none is reported.
        const std::vector<Eigen::Vector3d> few(r.output.begin(), r.output.begin() + 200);
        QVERIFY(fitScalar(few, paper9()).heldOutStretchMse.empty());
    }

    void sigmasAreHonest()
    {
        std::mt19937_64 rng(5);
        const PaperParams truth = realisticParams(rng);
        const int runs = 200;
        std::vector<double> sum2(PaperParams::Count, 0.0);
        for (int seed = 1; seed <= runs; ++seed) {
            const Recording r = simulate(truth, trajectory::sphere(300, 7000 + seed), 20.0, seed);
            const ScalarFitReport f = fitScalar(r.output, paper9());
            QVERIFY(f.ok);
            const auto want = truth.toArray();
            for (int i = 0; i < PaperParams::Count; ++i)
                sum2[i] += std::pow((f.stats.values[i] - want[i]) / f.stats.sigma[i], 2);
        }
        for (int i = 0; i < PaperParams::Count; ++i) {
            const double spread = std::sqrt(sum2[i] / runs);
            QVERIFY2(spread > 0.83 && spread < 1.17,
                     qPrintable(QString("%1: spread %2").arg(PaperParams::names()[i]).arg(spread)));
        }
    }

    void singleAxisTurnIsUndetermined()
    {
        const Recording r = simulate(PaperParams::paperTrue(), trajectory::yaw(200), 2.0, 1);
        const ScalarFitReport f = fitScalar(r.output, paper9());
        QVERIFY(f.ok);
        QVERIFY(!f.stats.identifiability.identifiable);
        QVERIFY(!f.stats.undeterminedNames.isEmpty());
        QVERIFY(f.stats.undeterminedNames.contains("kz"));
        QVERIFY(f.stats.undeterminedNames.contains("qz_nT"));
        QVERIFY(f.stats.advice.contains("second axis"));
        for (const QString& n : f.stats.undeterminedNames)
            QVERIFY(std::isnan(f.stats.values[f.stats.indexOf(n)]));
    }

    void robustLossIgnoresSpikes()
    {
        const PaperParams truth = PaperParams::paperTrue();
        Recording r = simulate(truth, trajectory::sphere(2000, 3), 5.0, 3);
        std::mt19937_64 rng(8);
        int spikes = 0;
        for (std::size_t i = 0; i < r.output.size(); i += 20) { // 5 % of the samples
            r.output[i] += Eigen::Vector3d(4000.0, -3000.0, 5000.0) * (rng() % 2 ? 1.0 : -1.0);
            ++spikes;
        }
        const ScalarFitReport plain = fitScalar(r.output, paper9());
        ScalarFitOptions ro = paper9();
        for (RobustLoss loss : {RobustLoss::Huber, RobustLoss::Cauchy}) {
            ro.robust = loss;
            const ScalarFitReport robust = fitScalar(r.output, ro);
            QVERIFY(robust.ok);
            QVERIFY(robust.robustScale > 0.0);
            const double share = static_cast<double>(spikes) / r.size();
            QVERIFY2(std::abs(robust.downWeightedShare - share) < 0.02,
                     qPrintable(QString::number(robust.downWeightedShare)));
            const double errRobust = (robust.correction.offset() - truth.offset).norm();
            const double errPlain = (plain.correction.offset() - truth.offset).norm();
            QVERIFY2(errRobust < 0.3 * errPlain && errRobust < 5.0,
                     qPrintable(QString("%1 against %2").arg(errRobust).arg(errPlain)));
        }
    }

    void unknownFieldKeepsTheVolume()
    {
        const Recording r = simulate(PaperParams::paperTrue(), trajectory::sphere(1000, 4), 1.0, 4);
        ScalarFitOptions o;
        const ScalarFitReport f = fitScalar(r.output, o);
        QVERIFY(f.ok);
        QVERIFY(!f.fieldKnown);
        QCOMPARE(f.stats.held[f.stats.indexOf("field_nT")], true);
        // The paper's gains multiply to 1.1348: the volume-keeping field is 50 000·1.1348^(1/3).
        const double kProduct = 0.912 * 1.122 * 1.109;
        QVERIFY(std::abs(f.fieldNt / (50000.0 * std::cbrt(kProduct)) - 1.0) < 1e-3);
        QVERIFY(std::abs(f.correction.matrix().determinant() - 1.0) < 1e-3);

        o.model = ScalarModel::Offset;
        const ScalarFitReport sphere = fitScalar(r.output, o);
        QVERIFY(sphere.ok);
        QCOMPARE(sphere.stats.held[sphere.stats.indexOf("field_nT")], false);
        QVERIFY(sphere.stats.sigma[sphere.stats.indexOf("field_nT")] > 0.0);
    }

    void referenceMagnetometerFollowsADriftingField()
    {
        // The field drifts by ±300 nT during the session; a reference magnetometer records it.
        const PaperParams truth = PaperParams::paperTrue();
        const PaperModel model(truth);
        const Trajectory t = trajectory::sphere(1500, 12);
        std::mt19937_64 rng(12);
        std::normal_distribution<double> noise(0.0, 2.0);
        std::vector<Eigen::Vector3d> y;
        std::vector<double> series;
        for (std::size_t i = 0; i < t.size(); ++i) {
            const double f = 50000.0 + 300.0 * std::sin(6.0 * i / t.size());
            const Eigen::Vector3d b = t[i] * Eigen::Vector3d(0.6, 0.0, 0.8) * f;
            y.push_back(model.output(b) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
            series.push_back(f);
        }
        ScalarFitOptions o = paper9();
        const ScalarFitReport constant = fitScalar(y, o);
        o.fieldSeriesNt = series;
        const ScalarFitReport followed = fitScalar(y, o);
        QVERIFY(constant.ok && followed.ok);
        QVERIFY2(followed.residualRms < 3.0, qPrintable(QString::number(followed.residualRms)));
        QVERIFY(constant.residualRms > 50.0);
        QVERIFY(followed.fieldKnown);
        QVERIFY((followed.correction.offset() - truth.offset).norm() < 1.0);
        o.fieldSeriesNt.pop_back();
        QVERIFY(fitScalar(y, o).error.contains("pair up"));
    }

    void everyModelFitsItsOwnKindOfSensor()
    {
        // A sensor with offsets and scales only: the scale model already reaches the noise.
        PaperParams p;
        p.kx = 1.1;
        p.ky = 0.95;
        p.kz = 1.02;
        p.offset = {300, -200, 800};
        const Recording r = simulate(p, trajectory::sphere(1500, 9), 2.0, 9);
        ScalarFitOptions o = paper9();
        for (ScalarModel m : scalarmodel::all()) {
            o.model = m;
            const ScalarFitReport f = fitScalar(r.output, o);
            QVERIFY2(f.ok, qPrintable(f.error));
            if (m == ScalarModel::Offset)
                QVERIFY(f.residualRms > 1000.0);
            else
                QVERIFY2(f.residualRms < 2.2, qPrintable(QString::number(f.residualRms)));
            QVERIFY((f.correction.offset() - p.offset).norm() <
                    (m == ScalarModel::Offset ? 2000 : 2));
        }
        QCOMPARE(scalarmodel::fromName("affine12").value(), ScalarModel::Affine12);
        QVERIFY(!scalarmodel::fromName("nine"));
    }

    void heldOffsetsStayPut()
    {
        const PaperParams truth = PaperParams::paperTrue();
        const Recording r = simulate(truth, trajectory::sphere(500, 6), 1.0, 6);
        ScalarFitOptions o = paper9();
        o.heldOffset = truth.offset;
        const ScalarFitReport f = fitScalar(r.output, o);
        QVERIFY(f.ok);
        QCOMPARE(f.correction.offset(), truth.offset);
        QCOMPARE(f.stats.sigma[f.stats.indexOf("qx_nT")], 0.0);
        QVERIFY(std::abs(f.stats.values[f.stats.indexOf("kz")] - truth.kz) < 1e-4);
    }

    void badInputIsRefused()
    {
        std::vector<Eigen::Vector3d> y(50, Eigen::Vector3d(1, 2, 3));
        y[7].x() = std::numeric_limits<double>::infinity();
        ScalarFitReport f = fitScalar(y, paper9());
        QVERIFY(!f.ok && f.error.contains("sample 8"));
        y[7].x() = 1.0;
        f = fitScalar(y, paper9());
        QVERIFY(!f.ok && f.error.contains("do not move"));
        f = fitScalar(simulate(PaperParams{}, trajectory::sphere(30, 1), 0, 1).output, paper9(-5));
        QVERIFY(!f.ok && f.error.contains("positive"));
    }
};

QTEST_GUILESS_MAIN(TestScalarFit)
#include "tst_scalar_fit.moc"
