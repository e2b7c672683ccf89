#include "CollectionSession.h"

#include "io/Language.h"

#include <Eigen/SVD>

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace magbench {

CollectionSession::CollectionSession(const CollectionOptions& options) : m_options(options)
{
    const double radius = options.calibration.fit.fieldNt.value_or(50000.0);
    m_spacingNt = 2.0 * radius * std::sin(0.5 * options.minSpacingDeg * std::numbers::pi / 180.0);
}

std::uint64_t CollectionSession::cubeKey(long long i, long long j, long long k) const
{
    // 21 bits a coordinate: ±10⁶ cubes of a few thousand nT is far beyond any sensor's range.
    auto part = [](long long v) { return static_cast<std::uint64_t>(v + (1 << 20)) & 0x1fffff; };
    return part(i) << 42 | part(j) << 21 | part(k);
}

const std::vector<GuidanceStep>& CollectionSession::steps()
{
    struct Source
    {
        const char* title;
        const char* instruction;
        double untilCoverage;
    };
    static const Source sources[] = {
        {QT_TRANSLATE_NOOP("collection", "Turn about the vertical"),
         QT_TRANSLATE_NOOP("collection", "Hold the sensor level and turn it slowly once around, "
                                         "like a compass on a table."),
         0.20},
        {QT_TRANSLATE_NOOP("collection", "Tip nose up and down"),
         QT_TRANSLATE_NOOP("collection",
                           "Now tip it slowly nose up, then nose down, at a few headings."),
         0.40},
        {QT_TRANSLATE_NOOP("collection", "Roll left and right"),
         QT_TRANSLATE_NOOP("collection",
                           "Roll it slowly onto its left side, then onto its right side."),
         0.60},
        {QT_TRANSLATE_NOOP("collection", "Tumble into the gaps"),
         QT_TRANSLATE_NOOP("collection", "Turn it freely into the directions still empty on the "
                                         "map, toward the red ring."),
         1.0},
    };
    return language::perLanguage<std::vector<GuidanceStep>>([] {
        std::vector<GuidanceStep> s;
        for (const Source& step : sources)
            s.push_back({QCoreApplication::translate("collection", step.title),
                         QCoreApplication::translate("collection", step.instruction),
                         step.untilCoverage, QString::fromUtf8(step.instruction)});
        return s;
    });
}

double CollectionSession::speedLimit() const
{
    return step().slowly() ? std::min(m_options.slowlyDegPerS, m_options.tooFastDegPerS)
                           : m_options.tooFastDegPerS;
}

Eigen::Vector3d CollectionSession::direction(const Eigen::Vector3d& nt) const
{
    // Before a fit a sphere through what was accepted stands in for the offset: rough, but it
    // puts the directions on the right side of the sphere, which is all coverage needs.
    if (m_fit && m_fit->ok)
        return m_fit->fit.correction.correct(nt);
    const Eigen::Vector3d d = nt - m_centre;
    return d.norm() > m_spacingNt ? d : nt; // a centre on top of the sample says nothing
}

bool CollectionSession::addSample(double t, const Eigen::Vector3d& nt)
{
    if (!nt.allFinite())
        return false;
    ++m_received;
    const Eigen::Vector3d d = direction(nt).normalized();

    // Motion: how fast the direction turns, and how much the corrected field jumps.
    const double dt = t - m_lastT;
    if (m_lastDirection && dt > 0.0) {
        const double angle = std::acos(std::clamp(d.dot(*m_lastDirection), -1.0, 1.0));
        const double rate = angle / dt * 180.0 / std::numbers::pi;
        const double a = std::min(1.0, dt / 0.3); // about 0.3 s of smoothing
        m_motion.rateDegPerS += a * (rate - m_motion.rateDegPerS);
        m_stillFor = m_motion.rateDegPerS < 3.0 ? m_stillFor + dt : 0.0;
    }
    const double field =
        (m_fit && m_fit->ok) ? m_fit->fit.correction.correct(nt).norm() : nt.norm();
    if (m_lastField) {
        const double a = std::min(1.0, std::max(dt, 0.0) / 0.3);
        m_motion.jitterNt += a * (std::abs(field - *m_lastField) - m_motion.jitterNt);
    }
    m_lastField = field;
    m_lastDirection = d;
    m_lastT = t;
    const double limit = speedLimit();
    m_motion.tooFast = m_motion.rateDegPerS > limit && !finished();
    if (m_motion.tooFast)
        m_motion.hint =
            step().slowly()
                ? QCoreApplication::translate("collection", "slow down: %1°/s is too fast for this "
                                                            "step (turn slowly, under %2°/s)")
                      .arg(m_motion.rateDegPerS, 0, 'f', 0)
                      .arg(limit, 0, 'f', 0)
                : QCoreApplication::translate("collection",
                                              "slow down: %1°/s is too fast for clean samples")
                      .arg(m_motion.rateDegPerS, 0, 'f', 0);
    else if (m_fit && m_motion.jitterNt > m_options.shakyNt) // raw |B| varies by design
        m_motion.hint = QCoreApplication::translate(
                            "collection", "hold it steadier: the field jumps %1 nT between samples")
                            .arg(m_motion.jitterNt, 0, 'f', 0);
    else if (m_stillFor > 2.0 && !finished())
        m_motion.hint = QCoreApplication::translate("collection", "keep turning");
    else
        m_motion.hint.clear();

    // Acceptance: far enough from every accepted sample, looked up in cubes of the spacing.
    const long long ci = static_cast<long long>(std::floor(nt.x() / m_spacingNt));
    const long long cj = static_cast<long long>(std::floor(nt.y() / m_spacingNt));
    const long long ck = static_cast<long long>(std::floor(nt.z() / m_spacingNt));
    for (long long i = ci - 1; i <= ci + 1; ++i) {
        for (long long j = cj - 1; j <= cj + 1; ++j) {
            for (long long k = ck - 1; k <= ck + 1; ++k) {
                const auto it = m_grid.find(cubeKey(i, j, k));
                if (it == m_grid.end())
                    continue;
                for (int index : it->second) {
                    if ((m_accepted[static_cast<std::size_t>(index)] - nt).norm() < m_spacingNt)
                        return false;
                }
            }
        }
    }
    m_grid[cubeKey(ci, cj, ck)].push_back(accepted());
    m_accepted.push_back(nt);
    m_sum += nt;
    // Before a fit the centre moves with every sample: recount now and then, cheaply.
    if (!m_fit && (accepted() < 64 || accepted() % 16 == 0))
        rebuildCoverage();
    else
        m_cells.add(d);
    advanceStep();
    return true;
}

void CollectionSession::advanceStep()
{
    while (m_step + 1 < static_cast<int>(steps().size()) && coverage() >= step().untilCoverage)
        ++m_step;
}

std::optional<Eigen::Vector3d> CollectionSession::nextDirection() const
{
    Eigen::Vector3d d;
    if (!m_cells.nextDirection(&d))
        return std::nullopt;
    return d;
}

bool CollectionSession::refitDue() const
{
    return accepted() >= 30 && accepted() - m_fittedAt >= m_options.refitEvery;
}

const CalibrationResult& CollectionSession::refit()
{
    setFit(calibrate(m_accepted, m_options.calibration));
    return *m_fit;
}

void CollectionSession::setFit(const CalibrationResult& result)
{
    m_fit = result;
    m_fittedAt = accepted();
    rebuildCoverage();
}

void CollectionSession::updateCentre()
{
    if (m_accepted.empty()) {
        m_centre.setZero();
        return;
    }
    m_centre = m_sum / accepted();
    if (accepted() < 8)
        return;
    // |y|² = 2·c·y + k is linear in the centre c: a closed-form sphere, in scaled units.
    const double scale = m_centre.norm() + m_spacingNt;
    Eigen::MatrixXd a(accepted(), 4);
    Eigen::VectorXd b(accepted());
    for (int i = 0; i < accepted(); ++i) {
        const Eigen::Vector3d y = m_accepted[static_cast<std::size_t>(i)] / scale;
        a.row(i) << 2.0 * y.x(), 2.0 * y.y(), 2.0 * y.z(), 1.0;
        b(i) = y.squaredNorm();
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
    // A cap too small to place a sphere leaves the mean, which is at least on the data's side.
    if (svd.singularValues()(3) < 1e-3 * svd.singularValues()(0))
        return;
    const Eigen::Vector4d x = svd.solve(b);
    if (x.allFinite())
        m_centre = scale * x.head<3>();
}

void CollectionSession::rebuildCoverage()
{
    if (!m_fit)
        updateCentre();
    // The fit (or, before one, the mean) changes every direction; the cells follow it.
    m_cells.clear();
    for (const auto& y : m_accepted)
        m_cells.add(direction(y));
    advanceStep();
}

} // namespace magbench
