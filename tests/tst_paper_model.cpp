#include "TestSupport.h"
#include "model/PaperModel.h"

#include <Eigen/LU>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <random>

using namespace magbench;

class TestPaperModel : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void correctionInvertsModel_data()
    {
        QTest::addColumn<int>("projection");
        QTest::newRow("small-angle") << static_cast<int>(Projection::SmallAngle);
        QTest::newRow("exact-angle") << static_cast<int>(Projection::ExactAngle);
    }

    void correctionInvertsModel()
    {
        QFETCH(int, projection);
        std::mt19937_64 rng(7);
        std::normal_distribution<double> n(0.0, 30000.0);
        double worst = 0.0;
        for (int trial = 0; trial < 2000; ++trial) {
            const PaperModel model(testsupport::randomParams(rng),
                                   static_cast<Projection>(projection));
            const Eigen::Vector3d b(n(rng), n(rng), n(rng));
            const Eigen::Vector3d back = model.correct(model.output(b));
            worst = std::max(worst, (back - b).norm() / b.norm());
        }
        QVERIFY2(worst < 1e-12, qPrintable(QString("worst relative error %1").arg(worst)));
    }

    void templatedCorrectionMatchesTheMatrixOne()
    {
        std::mt19937_64 rng(5);
        for (int proj : {0, 1}) {
            const PaperParams p = testsupport::randomParams(rng);
            const PaperModel model(p, static_cast<Projection>(proj));
            const auto values = p.toArray();
            const Eigen::Vector3d y(31000.0, -12000.0, 40000.0);
            Eigen::Vector3d b;
            paperModelCorrect(values.data(), y.data(), static_cast<Projection>(proj), b.data());
            QVERIFY((b - model.correct(y)).norm() < 1e-9);
        }
    }

    void outputIsTheModelEquation()
    {
        // Y = C·P·B + Q written out by hand for one case, against the model.
        PaperParams p = PaperParams::paperTrue();
        const Eigen::Vector3d b(1000.0, -2000.0, 3000.0);
        const Eigen::Vector3d y = PaperModel(p).output(b);
        QCOMPARE(y.x(), p.kx * (b.x() + p.beta * b.y() + p.gamma * b.z()) + p.offset.x());
        QCOMPARE(y.y(), p.ky * (b.y() + p.alpha * b.z()) + p.offset.y());
        QCOMPARE(y.z(), p.kz * b.z() + p.offset.z());
    }

    void closedFormInverseMatchesNumeric()
    {
        std::mt19937_64 rng(11);
        for (int trial = 0; trial < 500; ++trial) {
            const PaperParams p = testsupport::randomParams(rng);
            const Eigen::Matrix3d numeric = PaperModel(p).gain().inverse();
            const Eigen::Matrix3d closed = PaperModel::closedFormInverseGain(p);
            QVERIFY((numeric - closed).norm() <= 1e-12 * numeric.norm());
            QVERIFY((PaperModel(p).inverseGain() - closed).norm() <= 1e-12 * numeric.norm());
        }
    }

    void exactProjectionRowsAreUnitAxes()
    {
        const PaperModel m(PaperParams::paperTrue(), Projection::ExactAngle);
        const Eigen::Matrix3d p = m.projectionMatrix();
        for (int r = 0; r < 3; ++r)
            QVERIFY(std::abs(p.row(r).norm() - 1.0) < 1e-15);
        // The small-angle form agrees to second order in the angles.
        const Eigen::Matrix3d small = PaperModel(PaperParams::paperTrue()).projectionMatrix();
        QVERIFY((p - small).cwiseAbs().maxCoeff() < 1e-3);
        QVERIFY((p - small).cwiseAbs().maxCoeff() > 1e-6);
    }

    void affineFormGivesTheSameCorrection()
    {
        std::mt19937_64 rng(3);
        for (int trial = 0; trial < 200; ++trial) {
            const PaperModel model(testsupport::randomParams(rng));
            const AffineModel affine = model.toAffine();
            const Eigen::Vector3d y(40000.0 * (trial % 3 - 1), 12000.0, -30000.0 + trial);
            QVERIFY((affine.correct(y) - model.correct(y)).norm() < 1e-9);
            QVERIFY((affine.output(model.correct(y)) - y).norm() < 1e-8);
        }
        const auto json = PaperModel(PaperParams::paperTrue()).toAffine().toJson();
        QCOMPARE(json.value("offset_nT").toArray().at(0).toDouble(), 147.0);
    }

    void shippedParameterFileIsThePapers()
    {
        QFile f(QStringLiteral(MAGBENCH_SOURCE_DIR "/resources/params/paper.json"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QString error;
        const auto p = PaperParams::fromJson(QJsonDocument::fromJson(f.readAll()).object(), &error);
        QVERIFY2(p, qPrintable(error));
        QCOMPARE(p->toArray(), PaperParams::paperTrue().toArray());
    }

    void paramsJsonRoundTripAndErrors()
    {
        const PaperParams p = PaperParams::paperTrue();
        QString error;
        const auto back = PaperParams::fromJson(p.toJson(), &error);
        QVERIFY(back.has_value());
        QCOMPARE(back->toArray(), p.toArray());

        QJsonObject missing = p.toJson();
        missing.remove("kz");
        QVERIFY(!PaperParams::fromJson(missing, &error));
        QVERIFY(error.contains("kz"));

        QJsonObject negative = p.toJson();
        negative.insert("ky", -1.0);
        QVERIFY(!PaperParams::fromJson(negative, &error));
        QVERIFY(error.contains("positive"));
        QCOMPARE(PaperParams::indexOf("qy_nT").value(), static_cast<int>(PaperParams::Qy));
        QVERIFY(!PaperParams::indexOf("nope"));
    }
};

QTEST_GUILESS_MAIN(TestPaperModel)
#include "tst_paper_model.moc"
