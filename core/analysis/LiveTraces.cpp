#include "LiveTraces.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace magbench {

void PlotTrace::clear()
{
    m_v.clear();
    m_blocks.clear();
}

void PlotTrace::push(float value)
{
    const auto i = static_cast<std::uint32_t>(m_v.size());
    m_v.push_back(value);
    if (i % kBlock == 0) {
        m_blocks.push_back({i, i});
        return;
    }
    Extremes& e = m_blocks.back();
    if (value < m_v[e.lo])
        e.lo = i;
    if (value > m_v[e.hi])
        e.hi = i;
}

void PlotTrace::extremes(std::size_t begin, std::size_t end, std::size_t* lo, std::size_t* hi) const
{
    // Strict comparisons in index order, so the first index of an extreme wins, as a plain scan
    // finds it; a whole block contributes its own first extremes.
    *lo = *hi = begin;
    auto take = [&](std::size_t i) {
        if (m_v[i] < m_v[*lo])
            *lo = i;
        if (m_v[i] > m_v[*hi])
            *hi = i;
    };
    std::size_t i = begin + 1;
    for (; i < end && i % kBlock != 0; ++i)
        take(i);
    for (; i + kBlock <= end; i += kBlock) {
        const Extremes& e = m_blocks[i / kBlock];
        take(std::min(e.lo, e.hi));
        take(std::max(e.lo, e.hi));
    }
    for (; i < end; ++i)
        take(i);
}

std::vector<QPointF> PlotTrace::decimate(const Times& times, double t0, double t1,
                                         int columns) const
{
    std::vector<QPointF> out;
    const std::size_t n = std::min(times.size(), m_v.size());
    if (n == 0 || columns <= 0 || !(t1 > t0))
        return out;
    const std::size_t begin = times.lowerBound(0, n, t0);
    const std::size_t end = times.upperBound(begin, n, t1);
    if (end - begin <= static_cast<std::size_t>(2 * columns)) {
        for (std::size_t i = begin; i < end; ++i)
            out.emplace_back(times[i], m_v[i]);
        return out;
    }
    out.reserve(static_cast<std::size_t>(2 * columns));
    const double width = (t1 - t0) / columns;
    std::size_t i = begin;
    for (int c = 0; c < columns && i < end; ++c) {
        // The column's samples are those before its right edge; the last column takes the rest.
        const std::size_t stop =
            c == columns - 1 ? end : times.lowerBound(i, end, t0 + (c + 1) * width);
        if (stop == i)
            continue; // an empty column
        std::size_t lo = 0, hi = 0;
        extremes(i, stop, &lo, &hi);
        i = stop;
        if (lo == hi) {
            out.emplace_back(times[lo], m_v[lo]);
        } else {
            // In time order, so the line goes through both extremes as the data did.
            const std::size_t a = std::min(lo, hi), b = std::max(lo, hi);
            out.emplace_back(times[a], m_v[a]);
            out.emplace_back(times[b], m_v[b]);
        }
    }
    return out;
}

namespace {

bool sameModel(const AffineModel& a, const AffineModel& b)
{
    return a.matrix() == b.matrix() && a.offset() == b.offset();
}

} // namespace

void LiveTraces::clear()
{
    ++m_revision;
    m_t.clear();
    for (PlotTrace& t : m_traces)
        t.clear();
    if (m_pending) {
        m_pending->field.clear();
        m_pending->shake.clear();
    }
}

void LiveTraces::append(double t, const Eigen::Vector3d& nt)
{
    const std::size_t i = m_t.size();
    ++m_revision;
    m_t.push_back(m_t.empty() ? t : std::max(t, m_t.back())); // kept ascending for the search
    const auto b = static_cast<float>(nt.norm());
    m_traces[X].push(static_cast<float>(nt.x()));
    m_traces[Y].push(static_cast<float>(nt.y()));
    m_traces[Z].push(static_cast<float>(nt.z()));
    m_traces[ShakeRaw].push(i == 0 ? 0.0f : std::abs(b - m_traces[Raw].value(i - 1)));
    m_traces[Raw].push(b);
    if (m_correction) // a pending correction catches up in advance()
        pushCorrected(*m_correction, m_traces[Corrected], m_traces[ShakeCorrected], i);
}

void LiveTraces::pushCorrected(const AffineModel& correction, PlotTrace& field, PlotTrace& shake,
                               std::size_t i) const
{
    // The axes as kept (float), so computing again gives what appending gave.
    const Eigen::Vector3d nt(m_traces[X].value(i), m_traces[Y].value(i), m_traces[Z].value(i));
    const auto b = static_cast<float>(correction.correct(nt).norm());
    shake.push(i == 0 ? 0.0f : std::abs(b - field.value(i - 1)));
    field.push(b);
}

void LiveTraces::setCorrection(const std::optional<AffineModel>& correction)
{
    const AffineModel* latest = m_pending      ? &m_pending->correction
                                : m_correction ? &*m_correction
                                               : nullptr;
    if (correction ? latest && sameModel(*correction, *latest) : !latest)
        return;
    m_pending.reset();
    if (!correction) {
        m_correction.reset();
        ++m_revision;
        m_traces[Corrected].clear();
        m_traces[ShakeCorrected].clear();
        return;
    }
    m_pending = Pending{*correction, {}, {}};
    if (m_t.size() <= kStep)
        advance(kStep);
}

bool LiveTraces::advance(std::size_t samples)
{
    if (!m_pending)
        return false;
    Pending& p = *m_pending;
    const std::size_t end = std::min(m_t.size(), p.field.size() + samples);
    for (std::size_t i = p.field.size(); i < end; ++i)
        pushCorrected(p.correction, p.field, p.shake, i);
    if (p.field.size() < m_t.size())
        return true;
    m_traces[Corrected] = std::move(p.field);
    m_traces[ShakeCorrected] = std::move(p.shake);
    m_correction = p.correction;
    m_pending.reset();
    ++m_revision;
    return false;
}

std::vector<QPointF> LiveTraces::decimate(Trace trace, double t0, double t1, int columns) const
{
    return m_traces[trace].decimate(m_t, t0, t1, columns);
}

double LiveTraces::correctedRms(double reference, double t0, double t1) const
{
    const PlotTrace& c = m_traces[Corrected];
    double sum2 = 0.0;
    std::size_t n = 0;
    for (std::size_t i = m_t.lowerBound(0, m_t.size(), t0); i < c.size() && m_t[i] <= t1;
         ++i, ++n) {
        const double d = c.value(i) - reference;
        sum2 += d * d;
    }
    return n ? std::sqrt(sum2 / static_cast<double>(n)) : std::numeric_limits<double>::quiet_NaN();
}

} // namespace magbench
