#pragma once

#include "model/AffineModel.h"

#include <Eigen/Core>

#include <QString>

#include <optional>
#include <vector>

namespace magbench {

/// The total field as a smooth function of the field's direction in the sensor frame: real
/// spherical harmonics up to an even degree (the homogeneous monomials of that degree and the
/// one below, which span them on the unit sphere without redundancy), fitted by least squares.
/// It is what the sensor's errors make of |B| at each attitude; sensor noise, quantisation and
/// changes of the field in time, which do not depend on the attitude, are averaged out.
class FieldModel
{
public:
    static constexpr int kDegree = 6;

    explicit FieldModel(int degree = kDegree);

    /// One sample: its direction (any length but zero) and its total field (nT).
    void add(const Eigen::Vector3d& direction, double field);
    /// Solves the least squares for what was added, at the degree (6, 4 or 2) of least BIC
    /// among those the samples support; false when there were too few samples even for 2.
    bool solve();
    bool solved() const { return m_solved; }
    int degree() const { return m_degree; }
    std::size_t samples() const { return m_samples; }
    /// The model's field in this direction (solve() first).
    double operator()(const Eigen::Vector3d& direction) const;

private:
    /// The basis functions of a degree at a unit vector, into f ((degree + 1)² values).
    static void basis(const Eigen::Vector3d& unit, int degree, double* f);
    /// Folds the samples waiting into the normal equations, a block at a time (one matrix
    /// product instead of a rank-one update per sample).
    void flush();

    int m_maxDegree, m_degree;
    std::size_t m_samples = 0;
    double m_origin = 0.0; ///< the first sample's field: the fit is of the change from it
    double m_yy = 0.0;     ///< the sum of the squared changes
    // Normal equations of each degree tried, accumulated together.
    std::vector<Eigen::MatrixXd> m_ata;
    std::vector<Eigen::VectorXd> m_atb;
    std::vector<Eigen::Vector3d> m_pendingDirections; ///< unit vectors not yet folded in
    std::vector<double> m_pendingFields;              ///< their changes from m_origin
    Eigen::VectorXd m_coefficients;
    bool m_solved = false;
};

/// The shake error as the paper means it: the change of the total field between two attitudes a
/// step apart (1°, 2°, 5°) that the sensor's own errors cause, separated from noise.
struct ShakeFigure
{
    double stepDeg = 1.0;
    double rawNt = 0.0;                ///< the largest shake error of the raw output
    std::optional<double> correctedNt; ///< the same after the correction, when there is one
    std::optional<double> ratio;       ///< raw ÷ corrected
    double rawMedianNt = 0.0;          ///< the typical one (the median over the pairs)
    std::optional<double> correctedMedianNt;
    std::size_t pairs = 0;                         ///< pairs of samples a step apart
    double pairAngleMin = 0.0, pairAngleMax = 0.0; ///< their turns (degrees)
    int degree = 0;                                ///< of the field model
    bool valid() const { return pairs > 0; }
    /// Pairs enough for the figure (and a ratio) to mean something: the largest of a handful of
    /// pairs is one sample's noise.
    static constexpr std::size_t kMinPairs = 20;
    bool enoughPairs() const { return pairs >= kMinPairs; }
};

/// One pair's shake, at the later sample of the pair.
struct ShakePoint
{
    std::size_t sample = 0;
    double rawNt = 0.0, correctedNt = 0.0;
};

namespace shake {

/// The definition in one sentence, for the CLI's JSON and the docs: in English (JSON).
QString definition(double stepDeg);

/// Sample i's pair: the earlier sample the sensor had turned `stepDeg` from (the closest to it,
/// within ±25 %, at most kPairSearch samples and three steps of path back), and that turn. The turn
/// is measured from the field's direction about the axis it moves around near sample i: a turn
/// about an axis at an angle to the field moves its direction by less than the turn. None (sample
/// -1) where the sensor turns about the field itself (the axis within asin(kMinAcross) of it) or
/// too little.
constexpr int kPairSearch = 4096;
constexpr double kMinAcross = 0.3;
struct Pair
{
    int sample = -1;
    double turnDeg = 0.0;
};
Pair pairOf(const std::vector<Eigen::Vector3d>& directions, const std::vector<double>& path,
            std::size_t i, double stepDeg);
/// The path the directions travel, summed from the first (radians): pairOf's second argument.
std::vector<double> pathOf(const std::vector<Eigen::Vector3d>& directions);

/// The shake figure of a recording (raw output in nT), raw and, with a correction, corrected:
/// the field model of each fitted over the samples (at most kModelSamples of them, evenly
/// spread), then the largest model change between the samples of a pair. With a correction the
/// pairs are found, and their changes scaled to the exact step, in the corrected frame (true
/// angles); without, in the raw one, unscaled (the pair closest to the step).
constexpr std::size_t kModelSamples = 8000;
ShakeFigure attitude(const std::vector<Eigen::Vector3d>& rawNt,
                     const std::optional<AffineModel>& correction, double stepDeg,
                     std::vector<ShakePoint>* series = nullptr,
                     std::size_t modelSamples = kModelSamples);

} // namespace shake
} // namespace magbench
