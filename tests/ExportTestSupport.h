#pragma once

// The profiles the export suites share: the paper's triangular matrix and symmetric ones, in the
// units firmwares read, and raw samples of their reference field.

#include "TestSupport.h"

#include "model/PaperModel.h"
#include "profile/CalibrationProfile.h"

#include <random>
#include <vector>

namespace exporttest {

using namespace magbench;
using Eigen::Matrix3d;
using Eigen::Vector3d;

struct Case
{
    QString name;
    CalibrationProfile profile;
};

inline CalibrationProfile baseProfile(const QString& model, const QString& units, double ntPerUnit)
{
    CalibrationProfile p;
    p.sensorId = QStringLiteral("SN-*/42"); // "*/" must not end the C header's comment
    p.created = QDateTime(QDate(2026, 3, 4), QTime(5, 6, 7), Qt::UTC);
    p.model = model;
    p.inputUnits = units;
    p.inputNtPerUnit = ntPerUnit;
    p.referenceFieldNt = 48793.1;
    p.referenceSource = QStringLiteral("given");
    return p;
}

/// The paper's triangular (C·P)⁻¹ with realistic errors and offsets of tens of µT.
inline CalibrationProfile paper9(std::uint64_t seed, const QString& units, double ntPerUnit)
{
    std::mt19937_64 rng(seed);
    CalibrationProfile p = baseProfile("paper9", units, ntPerUnit);
    p.correction = PaperModel(testsupport::randomParams(rng, 0.05, 60000.0)).toAffine();
    return p;
}

/// A symmetric positive-definite matrix near scale·I.
inline CalibrationProfile affine12(std::uint64_t seed, const QString& units, double ntPerUnit,
                                   double scale = 1.0)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> d(-0.12, 0.12), o(-0.04, 0.04), q(-60000.0, 60000.0);
    Matrix3d m;
    m << 1 + d(rng), o(rng), o(rng), 0, 1 + d(rng), o(rng), 0, 0, 1 + d(rng);
    m.triangularView<Eigen::StrictlyLower>() = m.transpose().triangularView<Eigen::StrictlyLower>();
    CalibrationProfile p = baseProfile("affine12", units, ntPerUnit);
    p.correction = AffineModel(scale * m, Vector3d(q(rng), q(rng), q(rng)));
    return p;
}

inline std::vector<Case> cases()
{
    return {{"paper9 gauss", paper9(1, "gauss", 1e5)},
            {"paper9 0.1 uT counts", paper9(2, "counts", 100.0)},
            {"paper9 nT", paper9(3, "nT", 1.0)},
            {"affine12 uT", affine12(4, "uT", 1000.0)},
            {"affine12 gauss, scale 0.6", affine12(5, "gauss", 1e5, 0.6)}};
}

/// Raw samples (the profile's units) of the reference field in random directions.
inline std::vector<Vector3d> rawSamples(const CalibrationProfile& p, int n = 200,
                                        std::uint64_t seed = 7)
{
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g;
    std::vector<Vector3d> raw;
    for (int i = 0; i < n; ++i) {
        const Vector3d u = Vector3d(g(rng), g(rng), g(rng)).normalized();
        raw.push_back(p.correction.output(p.referenceFieldNt * u) / p.inputNtPerUnit);
    }
    return raw;
}

} // namespace exporttest
