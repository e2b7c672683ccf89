#include "paper/PaperReproduction.h"

#include <QJsonArray>
#include <QTest>

#include <cmath>

using namespace magbench;

// The exact values of the model, from shared/docs/paper-model.md section 4.
namespace expected {
struct Raw
{
    const char* step;
    double shakeMax;
};
constexpr double kSweepMin = 50043.7, kSweepMax = 56710.1;
constexpr Raw kRawShake[] = {{"1", 109.50}, {"2", 218.96}, {"5", 546.89}};
constexpr double kDynamicMin = 51034.1, kDynamicMax = 51066.9;
constexpr double kCorrErrMin = -0.214, kCorrErrMax = 0.059;
constexpr Raw kCorrShake[] = {{"1", 0.0027}, {"2", 0.0055}, {"5", 0.0137}};
constexpr double kCorrDynamic = -0.210;
} // namespace expected

class TestPaperReproduction : public QObject
{
    Q_OBJECT

    QJsonObject m_json;

    static bool near(double value, double want, double relative)
    {
        return std::abs(value - want) <= relative * std::abs(want);
    }

#define EXPECT_NEAR_REL(value, want, rel)                                                          \
    QVERIFY2(near((value), (want), (rel)), qPrintable(QString("%1 = %2, expected %3 within %4 %")  \
                                                          .arg(#value)                             \
                                                          .arg((value), 0, 'g', 10)                \
                                                          .arg(want)                               \
                                                          .arg(100.0 * (rel))))

private Q_SLOTS:
    void initTestCase()
    {
        m_json = reproducePaper().toJson();
    }

    void rawFiguresWithinHalfAPercent()
    {
        const QJsonObject raw = m_json["raw"].toObject();
        const QJsonObject s1 = raw["sweep"].toObject()["1"].toObject();
        EXPECT_NEAR_REL(s1["min_nT"].toDouble(), expected::kSweepMin, 0.005);
        EXPECT_NEAR_REL(s1["max_nT"].toDouble(), expected::kSweepMax, 0.005);
        for (const auto& r : expected::kRawShake) {
            const QJsonObject s = raw["sweep"].toObject()[r.step].toObject();
            EXPECT_NEAR_REL(s["shake_max_nT"].toDouble(), r.shakeMax, 0.005);
            // Every step sees the same total-field range.
            EXPECT_NEAR_REL(s["max_nT"].toDouble(), expected::kSweepMax, 0.005);
        }
        const QJsonObject d = raw["dynamic"].toObject();
        EXPECT_NEAR_REL(d["min_nT"].toDouble(), expected::kDynamicMin, 0.005);
        EXPECT_NEAR_REL(d["max_nT"].toDouble(), expected::kDynamicMax, 0.005);
    }

    void correctedWithPaperEstimatesWithinFivePercent()
    {
        const QJsonObject c = m_json["corrected_paper_estimates"].toObject();
        for (const auto& r : expected::kCorrShake) {
            const QJsonObject s = c["sweep"].toObject()[r.step].toObject();
            EXPECT_NEAR_REL(s["err_min_nT"].toDouble(), expected::kCorrErrMin, 0.05);
            EXPECT_NEAR_REL(s["err_max_nT"].toDouble(), expected::kCorrErrMax, 0.05);
            EXPECT_NEAR_REL(s["shake_max_nT"].toDouble(), r.shakeMax, 0.05);
        }
        const QJsonObject d = c["dynamic"].toObject();
        EXPECT_NEAR_REL(d["err_min_nT"].toDouble(), expected::kCorrDynamic, 0.05);
        EXPECT_NEAR_REL(d["err_max_nT"].toDouble(), expected::kCorrDynamic, 0.05);
    }

    void ownEstimatesRemoveTheShake()
    {
        const QJsonObject c = m_json["corrected_own_estimates"].toObject();
        for (const auto& r : expected::kCorrShake) {
            const QJsonObject s = c["sweep"].toObject()[r.step].toObject();
            QVERIFY(std::abs(s["shake_max_nT"].toDouble()) < 1e-6);
            QVERIFY(std::abs(s["err_min_nT"].toDouble()) < 1e-6);
            QVERIFY(std::abs(s["err_max_nT"].toDouble()) < 1e-6);
        }
        QVERIFY(std::abs(c["dynamic"].toObject()["err_min_nT"].toDouble()) < 1e-6);
    }

    void tableOneFitRecoversTheGivenParameters()
    {
        const QJsonObject f = m_json["fit_known_offset"].toObject();
        QVERIFY(f["identifiable"].toBool());
        const auto given = PaperParams::paperTrue().toJson();
        for (const QString& name : PaperParams::names()) {
            QVERIFY2(near(f[name].toDouble(), given[name].toDouble(), 1e-9), qPrintable(name));
            QVERIFY(f["sigma"].toObject()[name].isDouble());
        }
        QCOMPARE(f["held"].toArray().size(), 3);
    }

    void freeOffsetFitSaysUndetermined()
    {
        const QJsonObject f = m_json["fit_free_offset"].toObject();
        QCOMPARE(f["identifiable"].toBool(true), false);
        QStringList names;
        for (const auto& v : f["undetermined"].toArray())
            names << v.toString();
        names.sort();
        QCOMPARE(names, QStringList({"alpha", "gamma", "kz", "qx_nT", "qy_nT", "qz_nT"}));
        QVERIFY(f["kz"].isNull());
        QVERIFY(f["sigma"].toObject()["qz_nT"].isNull());
        QVERIFY(!f["advice"].toString().isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestPaperReproduction)
#include "tst_paper_reproduction.moc"
