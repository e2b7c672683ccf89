#include "LiveTraces.h"

#ifdef __GLIBC__
#include <malloc.h>
#endif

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

LiveTraces::LiveTraces(std::size_t fullSamples, std::size_t historyPoints)
    : m_fullSamples(std::max<std::size_t>(fullSamples, 2 * kDecimation)),
      m_historyPoints(std::max<std::size_t>(historyPoints, 8))
{
}

void LiveTraces::clear()
{
    ++m_revision;
    m_history = 0;
    m_appended = 0;
    m_t.clear();
    for (PlotTrace& t : m_traces)
        t.clear();
    if (m_pending)
        m_pending->field.clear();
}

void LiveTraces::append(double t, const Eigen::Vector3d& nt)
{
    if (m_t.size() - m_history >= m_fullSamples)
        compact();
    const std::size_t i = m_t.size();
    ++m_revision;
    ++m_appended;
    m_t.push_back(m_t.empty() ? t : std::max(t, m_t.back())); // kept ascending for the search
    const auto b = static_cast<float>(nt.norm());
    m_traces[X].push(static_cast<float>(nt.x()));
    m_traces[Y].push(static_cast<float>(nt.y()));
    m_traces[Z].push(static_cast<float>(nt.z()));
    m_traces[Raw].push(b);
    if (m_correction) // a pending correction catches up in advance()
        pushCorrected(*m_correction, m_traces[Corrected], i);
}

LiveTraces::Axes LiveTraces::axes(std::size_t i) const
{
    return {m_traces[X].value(i), m_traces[Y].value(i), m_traces[Z].value(i)};
}

void LiveTraces::pushCorrected(const AffineModel& correction, PlotTrace& field, std::size_t i) const
{
    // The axes as kept (float), so computing again gives what appending gave.
    const Axes a = axes(i);
    field.push(static_cast<float>(correction.correct(Eigen::Vector3d(a[0], a[1], a[2])).norm()));
}

namespace {

/// Two of every `k` of the `count` points sample(0) … sample(count − 1), appended to `out` in
/// order: those of least and greatest raw |B| of each stretch (one when they are the same).
template <typename Sample>
void thinInto(const PlotTrace& raw, std::size_t count, std::size_t k, Sample sample,
              std::vector<std::size_t>& out)
{
    for (std::size_t b = 0; b < count; b += k) {
        const std::size_t e = std::min(count, b + k);
        std::size_t lo = b, hi = b;
        for (std::size_t j = b + 1; j < e; ++j) {
            if (raw.value(sample(j)) < raw.value(sample(lo)))
                lo = j;
            if (raw.value(sample(j)) > raw.value(sample(hi)))
                hi = j;
        }
        out.push_back(sample(std::min(lo, hi)));
        if (lo != hi)
            out.push_back(sample(std::max(lo, hi)));
    }
}

} // namespace

void LiveTraces::compact()
{
    // The older half of the whole samples becomes history; a history grown too long is
    // thinned by half again. Every point kept is a real sample with all its values.
    const std::size_t full = m_t.size() - m_history;
    const std::size_t cut = m_history + (full - m_fullSamples / 2);
    const PlotTrace& raw = m_traces[Raw];
    std::vector<std::size_t> keep;
    keep.reserve(m_history + 2 * (cut - m_history) / kDecimation + 2 + (m_t.size() - cut));
    for (std::size_t i = 0; i < m_history; ++i)
        keep.push_back(i);
    thinInto(
        raw, cut - m_history, kDecimation, [&](std::size_t j) { return m_history + j; }, keep);
    while (keep.size() > m_historyPoints) { // two of every four points
        std::vector<std::size_t> again;
        again.reserve(keep.size() / 2 + 2);
        thinInto(
            raw, keep.size(), 4, [&](std::size_t j) { return keep[j]; }, again);
        keep = std::move(again);
    }
    const std::size_t history = keep.size();
    for (std::size_t i = cut; i < m_t.size(); ++i)
        keep.push_back(i);

    PlotTrace::Times t;
    std::array<PlotTrace, kTraces> traces;
    const bool corrected = m_traces[Corrected].size() == m_t.size();
    for (const std::size_t i : keep) {
        t.push_back(m_t[i]);
        for (int k = 0; k < kTraces; ++k) {
            if (k != Corrected || corrected)
                traces[k].push(m_traces[k].value(i));
        }
    }
    m_t = std::move(t);
    m_traces = std::move(traces);
    m_history = history;
    if (m_pending) // computed again over what is kept now
        m_pending->field.clear();
    ++m_revision;
#ifdef __GLIBC__
    // The old arrays' pages go back to the system: freed, glibc would keep them in its heap, and
    // a bench streaming for days would hold the peak of every compaction.
    malloc_trim(0);
#endif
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
        return;
    }
    m_pending = Pending{*correction, {}};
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
        pushCorrected(p.correction, p.field, i);
    if (p.field.size() < m_t.size())
        return true;
    m_traces[Corrected] = std::move(p.field);
    m_correction = p.correction;
    m_pending.reset();
    ++m_revision;
    return false;
}

std::vector<QPointF> LiveTraces::decimate(Trace trace, double t0, double t1, int columns) const
{
    return m_traces[trace].decimate(m_t, t0, t1, columns);
}

ShakeFigure LiveTraces::shake(double t0, double t1, double stepDeg, int columns,
                              std::vector<QPointF>* raw, std::vector<QPointF>* corrected,
                              std::size_t maxSamples, std::size_t modelSamples) const
{
    raw->clear();
    corrected->clear();
    // Pairs are of neighbouring samples: the whole ones only, never the decimated history.
    std::size_t begin = std::max(m_history, m_t.lowerBound(0, m_t.size(), t0));
    const std::size_t end = m_t.upperBound(begin, m_t.size(), t1);
    if (end <= begin)
        return {};
    begin = std::max(begin, end > maxSamples ? end - maxSamples : 0);
    std::vector<Eigen::Vector3d> samples;
    samples.reserve(end - begin);
    for (std::size_t i = begin; i < end; ++i) {
        const Axes a = axes(i);
        samples.emplace_back(a[0], a[1], a[2]);
    }
    // The model from kShakeModelSamples of them, evenly spread (at most 49 coefficients), and
    // the pairs at as many: a few milliseconds, once a second, on the window's thread.
    std::vector<ShakePoint> series;
    const ShakeFigure figure =
        shake::attitude(samples, m_correction, stepDeg, &series, modelSamples);
    // The largest of each column, as the figure is the largest of all.
    // A pair at t1 belongs to the last column, as in PlotTrace::decimate.
    const double width = columns > 0 ? (t1 - t0) / columns : 0.0;
    auto columnOf = [&](double t) {
        return width > 0.0 ? std::min(columns - 1, static_cast<int>((t - t0) / width)) : 0;
    };
    std::size_t k = 0;
    while (k < series.size()) {
        const double t = m_t[begin + series[k].sample];
        const int column = columnOf(t);
        ShakePoint top = series[k];
        for (++k; k < series.size(); ++k) {
            if (columnOf(m_t[begin + series[k].sample]) != column)
                break;
            top.rawNt = std::max(top.rawNt, series[k].rawNt);
            top.correctedNt = std::max(top.correctedNt, series[k].correctedNt);
        }
        raw->emplace_back(t, top.rawNt);
        if (m_correction)
            corrected->emplace_back(t, top.correctedNt);
    }
    return figure;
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
