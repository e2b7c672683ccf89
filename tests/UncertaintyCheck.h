#pragma once

#include "calibration/Calibration.h"
#include "calibration/RecordingCalibration.h"
#include "sim/Simulator.h"

#include <QString>

#include <cmath>
#include <vector>

/// Whether a calibration's σ tells the truth: two independent calibrations of the same sensor
/// differ, parameter by parameter, by z = Δp / √(σ₁² + σ₂²), whose rms is about 1 when σ is
/// honest. Shared by tst_uncertainty (which asserts) and validate_uncertainty (which prints the
/// table of docs/uncertainty.md).
namespace uncertaintycheck {

using namespace magbench;

/// How a simulated bench records: the hand, the sensor's noise and the field's disturbances.
struct Scenario
{
    QString name;
    bool partial = false; ///< a hand that reaches only `coverage` of the sphere
    double coverage = 1.0;
    int samples = 3000;
    double rateHz = 50.0;
    double noiseNt = 2.0;       ///< white, per axis
    double disturbanceNt = 0.0; ///< AR(1) per world axis…
    double tauS = 4.0;          ///< …with this correlation time (ρ = 0.995 per sample at 50 Hz)
    double driftNtPerS = 0.0;
};

inline std::vector<Scenario> scenarios()
{
    std::vector<Scenario> s(3);
    s[0].name = "hand rotation, white noise 2 nT";
    s[1].name = "hand rotation, 2 nT + AR(1) 15 nT (rho 0.995) + drift 0.05 nT/s";
    s[1].disturbanceNt = 15.0;
    s[1].driftNtPerS = 0.05;
    s[2].name = "a quarter of the sphere, 2 nT + AR(1) 15 nT";
    s[2].partial = true;
    s[2].coverage = 0.25;
    s[2].disturbanceNt = 15.0;
    return s;
}

/// One recording of the sensor drawn from `sensorSeed`, on its own hand motion and noise.
inline std::vector<Eigen::Vector3d> record(const Scenario& sc, std::uint64_t sensorSeed,
                                           std::uint64_t runSeed)
{
    SimulatorConfig c;
    c.params = PaperParams::random(sensorSeed);
    c.field = {50000.0, 60.0 * M_PI / 180.0, 0.0};
    c.noiseNt = sc.noiseNt;
    c.rateHz = sc.rateHz;
    c.disturbanceNt = sc.disturbanceNt;
    c.disturbanceTauS = sc.tauS;
    c.fieldDriftNtPerS = sc.driftNtPerS;
    c.seed = runSeed;
    const Trajectory t = sc.partial ? trajectory::partial(sc.samples, sc.coverage, sc.rateHz,
                                                          runSeed * 7 + 1, c.field.worldVector())
                                    : trajectory::tumble(sc.samples, sc.rateHz, runSeed * 7 + 1);
    return Simulator(c).run(t).output;
}

/// The z of every parameter both fits determine (the model's own, not the field).
inline std::vector<double> zScores(const ScalarFitReport& a, const ScalarFitReport& b,
                                   bool white = false)
{
    std::vector<double> z;
    const ParameterAssessment& x = a.stats;
    const ParameterAssessment& y = b.stats;
    for (int i = 0; i < x.size() && i < y.size(); ++i) {
        if (x.names[i] == "field_nT" || x.held[i] || !x.determined[i] || !y.determined[i])
            continue;
        const auto& sa = white ? x.sigmaWhite : x.sigma;
        const auto& sb = white ? y.sigmaWhite : y.sigma;
        const double s = std::sqrt(sa[i] * sa[i] + sb[i] * sb[i]);
        if (s > 0.0 && std::isfinite(s))
            z.push_back((x.values[i] - y.values[i]) / s);
    }
    return z;
}

inline double rms(const std::vector<double>& v)
{
    double s = 0.0;
    for (double x : v)
        s += x * x;
    return v.empty() ? std::nan("") : std::sqrt(s / static_cast<double>(v.size()));
}

/// The same model fitted to both, from the calibration's own path; with no model given, each
/// the one its ladder recommends (compared only when both recommend the same).
inline std::pair<ScalarFitReport, ScalarFitReport>
fitPair(const std::vector<Eigen::Vector3d>& first, const std::vector<Eigen::Vector3d>& second,
        std::optional<ScalarModel> model, std::optional<double> fieldNt)
{
    CalibrationOptions o;
    o.fit.fieldNt = fieldNt;
    o.autoModel = !model;
    o.fit.model = model.value_or(ScalarModel::Paper9);
    auto a = calibrate(first, o).fit, b = calibrate(second, o).fit;
    if (a.model != b.model)
        b.stats = {}; // not comparable: no z
    return {a, b};
}

/// z over `pairs` independent pairs of recordings of one scenario (a new sensor each pair).
inline std::vector<double> scenarioZ(const Scenario& sc, int pairs, bool white,
                                     std::optional<ScalarModel> model = ScalarModel::Paper9)
{
    std::vector<double> all;
    for (int k = 0; k < pairs; ++k) {
        const std::uint64_t sensor = 100 + static_cast<std::uint64_t>(k);
        const auto [a, b] = fitPair(record(sc, sensor, 2 * sensor),
                                    record(sc, sensor, 2 * sensor + 1), model, 50000.0);
        const auto z = zScores(a, b, white);
        all.insert(all.end(), z.begin(), z.end());
    }
    return all;
}

/// A real recording split in its first and second half, each calibrated with `model`.
inline std::vector<double> splitZ(const QString& path, std::optional<ScalarModel> model, bool white)
{
    CalibrationOptions o;
    const RecordingCalibration run = calibrateRecording(path, QStringLiteral("auto"), o);
    if (!run.ok)
        return {};
    const auto& y = run.rawNt;
    const std::vector<Eigen::Vector3d> first(y.begin(),
                                             y.begin() + static_cast<long>(y.size() / 2));
    const std::vector<Eigen::Vector3d> second(y.begin() + static_cast<long>(y.size() / 2), y.end());
    // The field each half is fitted to is the whole recording's, so that only the model differs.
    const auto [a, b] = fitPair(first, second, model, run.result.fit.fieldNt);
    return zScores(a, b, white);
}

} // namespace uncertaintycheck
