#pragma once

#include "AttitudeShake.h"
#include "ChunkedArray.h"
#include "model/AffineModel.h"

#include <Eigen/Core>

#include <QPointF>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace magbench {

/// The values of one plotted quantity, append-only, with the minimum and maximum of every block
/// of samples kept beside them: decimating N samples into C columns then costs
/// O(C·block + N/block), so an hour at 1 000 samples/s decimates about as fast as a minute.
/// The times are the caller's (ascending, one per value), shared by every trace of a stream.
/// decimate() gives exactly what decimateMinMax gives for the same (float-stored) values.
class PlotTrace
{
public:
    static constexpr std::size_t kBlock = 256;

    using Times = ChunkedArray<double>;

    void clear();
    void push(float value);

    std::size_t size() const { return m_v.size(); }
    float value(std::size_t i) const { return m_v[i]; }

    /// At most two points per column between t0 and t1, the extremes in time order.
    std::vector<QPointF> decimate(const Times& times, double t0, double t1, int columns) const;

private:
    struct Extremes
    {
        std::uint32_t lo = 0, hi = 0; ///< indices of the block's minimum and maximum
    };
    /// The first index of the smallest and of the largest value in [begin, end).
    void extremes(std::size_t begin, std::size_t end, std::size_t* lo, std::size_t* hi) const;

    ChunkedArray<float> m_v;
    std::vector<Extremes> m_blocks; ///< small: 8 bytes per kBlock samples
};

/// What the window plots of a stream of samples, for the whole session: raw and corrected |B|
/// and the raw axes (float), each sample's time (double), and the minimum and maximum of every
/// block of each trace: about 28 bytes a sample. The shake plot is computed from the kept axes
/// when drawn (shake()), not kept. Memory is bounded: the last fullSamples() samples are kept
/// whole, everything before them as a decimated history of at most historyPoints() points (real
/// samples: those of least and greatest raw |B| of each stretch). With the defaults at most
/// about 89 MB (2 M whole samples, 59 MB; 1 M points of history, 30 MB), 13 MB more while a new
/// correction is computed, however long the bench streams (a compaction holds a second copy of
/// what it keeps for a moment); at 1 000 samples/s the last 17 to 35 minutes are whole, at
/// 200 samples/s the last 1.5 to 3 h.
class LiveTraces
{
public:
    enum Trace { Raw, Corrected, X, Y, Z, kTraces };

    /// Samples kept whole before the older half of them is decimated into the history.
    static constexpr std::size_t kFullSamples = std::size_t(1) << 21;
    /// Points of decimated history kept before it is decimated again (by half).
    static constexpr std::size_t kHistoryPoints = std::size_t(1) << 20;
    /// Samples of a stretch that become two points of history.
    static constexpr std::size_t kDecimation = 32;

    explicit LiveTraces(std::size_t fullSamples = kFullSamples,
                        std::size_t historyPoints = kHistoryPoints);

    void clear();
    /// A time before the last one appended is taken as the last one (times stay ascending).
    void append(double t, const Eigen::Vector3d& nt);
    /// Samples a step of advance() corrects: a few milliseconds' work.
    static constexpr std::size_t kStep = 100'000;

    /// The correction of the corrected trace (nT in, nT out); none empties it. A different
    /// one is computed over everything kept: at once for up to kStep samples, else a step at a
    /// time in advance(), the trace showing the previous correction until it is done.
    void setCorrection(const std::optional<AffineModel>& correction);
    /// Takes the next step of a new correction; false when there is nothing (more) to do.
    bool advance(std::size_t samples = kStep);
    /// The corrected trace shows a correction (perhaps the previous one, while updating()).
    bool corrected() const { return m_correction.has_value(); }
    bool updating() const { return m_pending.has_value(); }

    /// Points kept: the history's, then every sample since.
    std::size_t size() const { return m_t.size(); }
    /// How many of the first size() points are decimated history.
    std::size_t history() const { return m_history; }
    /// Every sample appended since clear(), kept or decimated.
    std::size_t appended() const { return m_appended; }
    bool empty() const { return m_t.empty(); }
    /// Changes whenever what decimate() gives may change (a sample, a correction, a clear):
    /// a plot drawn at one revision need not be drawn again until it moves.
    std::uint64_t revision() const { return m_revision; }
    double firstTime() const { return m_t.front(); }
    double lastTime() const { return m_t.back(); }

    std::vector<QPointF> decimate(Trace trace, double t0, double t1, int columns) const;
    /// The paper's shake error (shake::attitude) of the whole samples in [t0, t1] (at most the
    /// last kShakeSamples of them), raw and with the correction; as points, one per column with
    /// pairs: the largest shake of its pairs, at the later sample of its first pair. A few tens
    /// of milliseconds for the most.
    static constexpr std::size_t kShakeSamples = std::size_t(1) << 17;
    /// Samples its model is fitted to, evenly spread, and the pairs read at.
    static constexpr std::size_t kShakeModelSamples = 8'000;
    /// A recording shown whole passes its own limits (all of it, and shake::kModelSamples) so
    /// that the window gives the figure its certificate and the CLI give.
    ShakeFigure shake(double t0, double t1, double stepDeg, int columns, std::vector<QPointF>* raw,
                      std::vector<QPointF>* corrected, std::size_t maxSamples = kShakeSamples,
                      std::size_t modelSamples = kShakeModelSamples) const;
    /// The rms of corrected |B| − reference over [t0, t1] (nT); NaN without a correction or
    /// without samples there.
    double correctedRms(double reference, double t0, double t1) const;

private:
    /// A correction being computed over what is kept, a step at a time.
    struct Pending
    {
        AffineModel correction;
        PlotTrace field;
    };
    using Axes = std::array<float, 3>;
    /// Appends point i's corrected |B|.
    void pushCorrected(const AffineModel& correction, PlotTrace& field, std::size_t i) const;
    Axes axes(std::size_t i) const;
    /// The older half of the whole samples into the history, the history halved if too long.
    void compact();

    std::size_t m_fullSamples, m_historyPoints;
    std::size_t m_history = 0; ///< points [0, m_history) are decimated history
    std::size_t m_appended = 0;
    PlotTrace::Times m_t;
    std::array<PlotTrace, kTraces> m_traces;
    std::optional<AffineModel> m_correction;
    std::optional<Pending> m_pending;
    std::uint64_t m_revision = 0;
};

} // namespace magbench
