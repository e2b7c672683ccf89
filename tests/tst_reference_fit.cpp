#include "TestSupport.h"
#include "fit/ReferenceFit.h"
#include "sim/Simulator.h"

#include <Eigen/Geometry>

#include <QTest>

#include <cmath>

using namespace magbench;

namespace {

Recording simulate(const PaperParams& p, const Trajectory& t, double noise, std::uint64_t seed,
                   Projection projection = Projection::SmallAngle)
{
    SimulatorConfig c;
    c.params = p;
    c.noiseNt = noise;
    c.seed = seed;
    c.projection = projection;
    return Simulator(c).run(t);
}

} // namespace

class TestReferenceFit : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void noiseFreeDataGiveEveryParameter_data()
    {
        QTest::addColumn<int>("projection");
        QTest::newRow("small-angle") << static_cast<int>(Projection::SmallAngle);
        QTest::newRow("exact-angle") << static_cast<int>(Projection::ExactAngle);
    }

    void noiseFreeDataGiveEveryParameter()
    {
        QFETCH(int, projection);
        const auto proj = static_cast<Projection>(projection);
        std::mt19937_64 rng(21);
        for (int trial = 0; trial < 10; ++trial) {
            const PaperParams truth = testsupport::randomParams(rng);
            const Recording r = simulate(truth, trajectory::sphere(200, trial + 1), 0.0, 1, proj);
            ReferenceFitOptions o;
            o.projection = proj;
            const ReferenceFitReport f = fitReference(r.output, r.reference, o);
            QVERIFY2(f.ok, qPrintable(f.error));
            QVERIFY(f.stats.identifiability.identifiable);
            const auto est = f.params.toArray(), want = truth.toArray();
            for (int i = 0; i < PaperParams::Count; ++i) {
                QVERIFY2(std::abs(est[i] - want[i]) <= 1e-9 * std::abs(want[i]),
                         qPrintable(QString("%1: %2 vs %3")
                                        .arg(PaperParams::names()[i])
                                        .arg(est[i], 0, 'g', 17)
                                        .arg(want[i], 0, 'g', 17)));
            }
            QVERIFY(f.residualRms < 1e-6);
        }
    }

    void sigmasAreHonest()
    {
        // Over many seeds, (estimate − truth)/σ must spread like a unit normal.
        const PaperParams truth = PaperParams::paperTrue();
        const int runs = 300;
        std::array<double, PaperParams::Count> sum2{};
        for (int seed = 1; seed <= runs; ++seed) {
            const Recording r = simulate(truth, trajectory::sphere(60, 1000 + seed), 20.0, seed);
            const ReferenceFitReport f = fitReference(r.output, r.reference);
            QVERIFY(f.ok && f.stats.identifiability.identifiable);
            const auto est = f.params.toArray(), want = truth.toArray();
            for (int i = 0; i < PaperParams::Count; ++i) {
                QVERIFY(f.stats.sigma[i] > 0.0);
                const double z = (est[i] - want[i]) / f.stats.sigma[i];
                sum2[i] += z * z;
            }
        }
        double pooled = 0.0;
        for (int i = 0; i < PaperParams::Count; ++i) {
            const double spread = std::sqrt(sum2[i] / runs);
            pooled += sum2[i];
            // 300 runs: the spread itself is known to about ±4 %.
            QVERIFY2(spread > 0.85 && spread < 1.15,
                     qPrintable(QString("%1: spread %2").arg(PaperParams::names()[i]).arg(spread)));
        }
        pooled = std::sqrt(pooled / (runs * PaperParams::Count));
        QVERIFY2(pooled > 0.93 && pooled < 1.07, qPrintable(QString::number(pooled)));
    }

    void yawOnlyWithFreeOffsetsIsUndetermined()
    {
        const Recording r = simulate(PaperParams::paperTrue(), trajectory::yaw(120), 5.0, 3);
        const ReferenceFitReport f = fitReference(r.output, r.reference);
        QVERIFY(f.ok);
        QVERIFY(!f.stats.identifiability.identifiable);
        QCOMPARE(f.stats.identifiability.rank, 6);
        QStringList names = f.stats.undeterminedNames;
        names.sort();
        QCOMPARE(names, QStringList({"alpha", "gamma", "kz", "qx_nT", "qy_nT", "qz_nT"}));
        // The confounded pairs are exactly the ones the geometry predicts.
        std::vector<QStringList> groups = f.stats.confoundedGroups;
        std::sort(groups.begin(), groups.end());
        QCOMPARE(static_cast<int>(groups.size()), 3);
        QCOMPARE(groups[0], QStringList({"alpha", "qy_nT"}));
        QCOMPARE(groups[1], QStringList({"gamma", "qx_nT"}));
        QCOMPARE(groups[2], QStringList({"kz", "qz_nT"}));
        // Nothing undetermined comes back as a number.
        for (const QString& n : f.stats.undeterminedNames) {
            const int i = *PaperParams::indexOf(n);
            QVERIFY(std::isnan(f.params.toArray()[i]));
            QVERIFY(std::isnan(f.stats.sigma[i]));
            QVERIFY(!f.stats.determined[i]);
        }
        QVERIFY(f.stats.advice.contains("second axis"));
        QVERIFY(f.stats.advice.contains("--fix-offset"));
        QVERIFY(f.stats.advice.contains("(0.000, 0.000, 1.000)"));
        // What the data do fix is still reported with a σ.
        QVERIFY(f.stats.determined[PaperParams::Kx] && f.stats.sigma[PaperParams::Kx] > 0.0);
        QVERIFY(std::abs(f.params.kx - 0.912) < 10 * f.stats.sigma[PaperParams::Kx]);
    }

    void nearlyYawOnlyIsBarelyOrNotDetermined_data()
    {
        QTest::addColumn<double>("wobble");
        QTest::addColumn<bool>("determined");
        QTest::newRow("±0.6° wobble: σ of hundreds of nT and more") << 0.01 << false;
        QTest::newRow("±6° wobble: barely told apart") << 0.1 << true;
    }

    void nearlyYawOnlyIsBarelyOrNotDetermined()
    {
        QFETCH(double, wobble);
        QFETCH(bool, determined);
        // A turn about z with a small wobble: full rank, yet kz and qz barely separable.
        Trajectory t;
        for (int i = 0; i < 200; ++i) {
            const double a = 0.0314 * i;
            t.push_back((Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) *
                         Eigen::AngleAxisd(wobble * std::sin(7 * a), Eigen::Vector3d::UnitX()))
                            .toRotationMatrix());
        }
        const Recording r = simulate(PaperParams::paperTrue(), t, 5.0, 8);
        const ReferenceFitReport f = fitReference(r.output, r.reference);
        QVERIFY(f.ok);
        QCOMPARE(f.stats.identifiability.rank, 9);
        QVERIFY(!f.stats.wellDetermined);
        if (determined) {
            QVERIFY(f.stats.identifiability.identifiable);
            QVERIFY(!f.stats.stronglyCorrelated.empty());
            QVERIFY(f.stats.advice.contains("barely"));
        } else {
            // σ so large the values mean nothing: reported undetermined, not as numbers.
            QVERIFY(!f.stats.identifiability.identifiable);
            QVERIFY(f.stats.undeterminedBySigma);
            QVERIFY(f.stats.undeterminedNames.contains("qz_nT"));
            QVERIFY(std::isnan(f.params.offset.z()));
            QVERIFY(f.stats.advice.contains("cannot tell apart"));
        }

        const Recording sphere =
            simulate(PaperParams::paperTrue(), trajectory::sphere(200, 8), 5.0, 8);
        const ReferenceFitReport good = fitReference(sphere.output, sphere.reference);
        QVERIFY(good.stats.wellDetermined && good.stats.stronglyCorrelated.empty() &&
                good.stats.advice.isEmpty());
    }

    void yawOnlyWithKnownOffsetsIsDetermined()
    {
        const PaperParams truth = PaperParams::paperTrue();
        const Recording r = simulate(truth, trajectory::yaw(120), 0.0, 3);
        ReferenceFitOptions o;
        o.holdOffsets(truth.offset);
        const ReferenceFitReport f = fitReference(r.output, r.reference, o);
        QVERIFY(f.ok && f.stats.identifiability.identifiable);
        QVERIFY(f.stats.undeterminedNames.isEmpty());
        QCOMPARE(f.stats.sigma[PaperParams::Qz], 0.0);
        QVERIFY(f.stats.held[PaperParams::Qz] && !f.stats.held[PaperParams::Kz]);
        QVERIFY(std::abs(f.params.kz - truth.kz) < 1e-12);
    }

    void heldParameterStaysAtItsValue()
    {
        const PaperParams truth = PaperParams::paperTrue();
        const Recording r = simulate(truth, trajectory::sphere(100, 4), 2.0, 4);
        ReferenceFitOptions o;
        o.held[PaperParams::Kx] = 0.9;
        const ReferenceFitReport f = fitReference(r.output, r.reference, o);
        QVERIFY(f.ok);
        QCOMPARE(f.params.kx, 0.9);
        QCOMPARE(f.stats.sigma[PaperParams::Kx], 0.0);
        QVERIFY(f.residualRms > 100.0); // a wrong held scale shows up in the residual
    }

    void badInputIsRefused()
    {
        const Recording r = simulate(PaperParams::paperTrue(), trajectory::sphere(8, 1), 0.0, 1);
        ReferenceFitReport f = fitReference(r.output, r.reference);
        QVERIFY(!f.ok);
        QVERIFY(f.error.contains("fewer than the 9 parameters"));

        Recording big = simulate(PaperParams::paperTrue(), trajectory::sphere(50, 1), 0.0, 1);
        big.output[17].y() = std::numeric_limits<double>::quiet_NaN();
        f = fitReference(big.output, big.reference);
        QVERIFY(!f.ok);
        QVERIFY(f.error.contains("sample 18"));

        big.reference.pop_back();
        QVERIFY(!fitReference(big.output, big.reference).ok);

        ReferenceFitOptions all;
        for (auto& h : all.held)
            h = 1.0;
        QVERIFY(fitReference(r.output, r.reference, all).error.contains("nothing to fit"));
    }

    void cancelStopsTheFit()
    {
        // Start far from the truth so that the solver needs more than one iteration.
        PaperParams truth = PaperParams::paperTrue();
        const Recording r =
            simulate(truth, trajectory::sphere(200, 4), 1.0, 4, Projection::ExactAngle);
        ReferenceFitOptions o;
        o.projection = Projection::ExactAngle;
        o.cancel = [] { return true; };
        const ReferenceFitReport f = fitReference(r.output, r.reference, o);
        QVERIFY(!f.ok);
        QCOMPARE(f.error, QString("cancelled"));
    }
};

QTEST_GUILESS_MAIN(TestReferenceFit)
#include "tst_reference_fit.moc"
