// What the window plots: min/max decimation, and the session-long traces that decimate an hour
// as fast as a minute while giving exactly the same points.
#include "analysis/ChunkedArray.h"
#include "analysis/Decimation.h"
#include "analysis/LiveTraces.h"
#include "sim/Simulator.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <random>

using namespace magbench;

namespace {

/// The first index where the two differ (the shorter one's size if one is a prefix); -1 if equal.
long firstDifference(const std::vector<QPointF>& a, const std::vector<QPointF>& b)
{
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
        if (a[i].x() != b[i].x() || a[i].y() != b[i].y())
            return static_cast<long>(i);
    }
    return a.size() == b.size() ? -1 : static_cast<long>(std::min(a.size(), b.size()));
}

bool samePoints(const std::vector<QPointF>& a, const std::vector<QPointF>& b)
{
    return firstDifference(a, b) < 0;
}

} // namespace

class TestLiveTraces : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void decimationKeepsTheExtremesOfEachColumnInTimeOrder()
    {
        // Ten samples, two columns of five: the first falls then rises, the second is flat but
        // for one spike.
        const std::vector<double> t{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
        const std::vector<double> y{5, 3, 1, 4, 9, 2, 2, 7, 2, 2};
        const auto out = decimateMinMax(t, y, 0.0, 9.0, 2);
        // Column 0 is [0, 4.5): minimum 1 at t=2 before maximum 9 at t=4. Column 1 takes the
        // rest: the first 2 at t=5, then 7 at t=7.
        const std::vector<QPointF> want{{2, 1}, {4, 9}, {5, 2}, {7, 7}};
        QVERIFY(samePoints(out, want));
    }

    void decimationPassesFewSamplesThroughAndSkipsEmptyColumns()
    {
        const std::vector<double> t{0, 1, 2}, y{3, 1, 2};
        QVERIFY(samePoints(decimateMinMax(t, y, 0.0, 2.0, 100), {{0, 3}, {1, 1}, {2, 2}}));
        QVERIFY(decimateMinMax(t, y, 5.0, 9.0, 10).empty()); // nothing in the window
        QVERIFY(decimateMinMax(t, y, 2.0, 1.0, 10).empty()); // an empty window
        QVERIFY(decimateMinMax(t, y, 0.0, 2.0, 0).empty());  // no columns

        // Samples at both ends of a wide window: the columns between are empty and skipped.
        std::vector<double> ts, ys;
        for (double start : {0.0, 100.0}) {
            for (int i = 0; i < 10; ++i) {
                ts.push_back(start + i * 0.01);
                ys.push_back(i);
            }
        }
        const auto out = decimateMinMax(ts, ys, 0.0, 100.1, 4);
        QVERIFY(out.size() <= 4);
        QVERIFY(out.front().x() < 1.0 && out.back().x() > 99.0);
    }

    void traceDecimatesExactlyAsAPlainScan_data()
    {
        QTest::addColumn<int>("samples");
        QTest::addColumn<int>("levels");    // few levels: many ties between extremes
        QTest::addColumn<bool>("plateaus"); // a slow wave in steps: an extreme held for blocks
        QTest::newRow("a few blocks") << 3000 << 0 << false;
        QTest::newRow("ties") << 5000 << 4 << false;
        QTest::newRow("plateaus") << 60000 << 12 << true;
        QTest::newRow("many blocks") << 200000 << 0 << false;
        QTest::newRow("less than a block") << 100 << 0 << false;
    }

    void traceDecimatesExactlyAsAPlainScan()
    {
        QFETCH(int, samples);
        QFETCH(int, levels);
        QFETCH(bool, plateaus);
        std::mt19937_64 rng(static_cast<std::uint64_t>(samples) * 7 + levels);
        std::uniform_real_distribution<double> value(-1000.0, 1000.0), gap(0.0, 2e-3);
        std::uniform_int_distribution<int> level(0, std::max(levels - 1, 0));
        std::vector<double> t, y;
        PlotTrace::Times times;
        PlotTrace trace;
        double now = 0.0;
        for (int i = 0; i < samples; ++i) {
            now += (i % 977 == 0) ? 0.5 : gap(rng); // now and then a pause: empty columns
            const auto v =
                static_cast<float>(plateaus ? std::round(levels * std::sin(i * 2.0 * M_PI / 7000.0))
                                            : (levels ? level(rng) : value(rng)));
            t.push_back(now);
            times.push_back(now);
            y.push_back(v);
            trace.push(v);
        }
        QCOMPARE(trace.size(), t.size());
        std::uniform_real_distribution<double> at(-0.1 * now, 1.1 * now);
        std::uniform_int_distribution<int> columns(1, 1500);
        for (int k = 0; k < 200; ++k) {
            double t0 = at(rng), t1 = at(rng);
            if (k == 0) { // the whole trace
                t0 = t.front();
                t1 = t.back();
            }
            const int c = columns(rng);
            const auto want = decimateMinMax(t, y, t0, t1, c);
            const auto got = trace.decimate(times, t0, t1, c);
            const long d = firstDifference(got, want);
            if (d >= 0)
                QFAIL(qPrintable(QStringLiteral("window [%1, %2] in %3 columns: %4 points, a "
                                                "plain scan gives %5; they differ from point %6")
                                     .arg(t0)
                                     .arg(t1)
                                     .arg(c)
                                     .arg(got.size())
                                     .arg(want.size())
                                     .arg(d)));
            QVERIFY(got.size() <= static_cast<std::size_t>(2 * c));
        }
    }

    void chunkedArrayKeepsItsElementsAndSearchesLikeTheStandard()
    {
        // Small chunks (8 elements), so a few hundred elements cross many chunk boundaries.
        ChunkedArray<double, 3> a;
        QVERIFY(a.empty());
        std::vector<double> v;
        std::mt19937_64 rng(11);
        std::uniform_int_distribution<int> step(0, 2); // repeats: equal runs for the bounds
        double x = 0.0;
        for (int i = 0; i < 8 * 40 + 5; ++i) {
            x += step(rng);
            a.push_back(x);
            v.push_back(x);
        }
        QCOMPARE(a.size(), v.size());
        for (std::size_t i = 0; i < v.size(); ++i)
            QCOMPARE(a[i], v[i]);
        QCOMPARE(a.front(), v.front());
        QCOMPARE(a.back(), v.back());
        std::uniform_int_distribution<std::size_t> index(0, v.size());
        for (int k = 0; k < 2000; ++k) {
            std::size_t b = index(rng), e = index(rng);
            if (b > e)
                std::swap(b, e);
            const double q = std::uniform_real_distribution<double>(-1.0, x + 1.0)(rng);
            const double value = k % 2 ? q : std::round(q); // present values half the time
            const auto first = v.begin() + static_cast<long>(b),
                       last = v.begin() + static_cast<long>(e);
            QCOMPARE(a.lowerBound(b, e, value),
                     static_cast<std::size_t>(std::lower_bound(first, last, value) - v.begin()));
            QCOMPARE(a.upperBound(b, e, value),
                     static_cast<std::size_t>(std::upper_bound(first, last, value) - v.begin()));
        }
        a[3] = -7.0;
        QCOMPARE(a[3], -7.0);
        a.clear();
        QVERIFY(a.empty());
        a.push_back(1.5);
        QCOMPARE(a.size(), std::size_t(1));
        QCOMPARE(a.back(), 1.5);
    }

    void tracesHoldMagnitudeAndAxes()
    {
        LiveTraces traces;
        QVERIFY(traces.empty());
        const std::vector<Eigen::Vector3d> nt{{30000, 0, 40000}, {0, 48000, 14000}, {3, 4, 0}};
        for (std::size_t i = 0; i < nt.size(); ++i)
            traces.append(static_cast<double>(i), nt[i]);
        QCOMPARE(traces.size(), std::size_t(3));
        const auto raw = traces.decimate(LiveTraces::Raw, 0.0, 2.0, 10);
        QCOMPARE(raw.size(), std::size_t(3));
        QCOMPARE(raw[0].y(), 50000.0);
        QCOMPARE(raw[1].y(), 50000.0);
        QCOMPARE(raw[2].y(), 5.0);
        QCOMPARE(traces.decimate(LiveTraces::Y, 0.0, 2.0, 10)[1].y(), 48000.0);
        // No correction, no corrected trace, no rms.
        QVERIFY(!traces.corrected());
        QVERIFY(traces.decimate(LiveTraces::Corrected, 0.0, 2.0, 10).empty());
        QVERIFY(std::isnan(traces.correctedRms(50000.0, 0.0, 2.0)));
    }

    void aNewCorrectionRecomputesWhatAppendingGives()
    {
        std::mt19937_64 rng(5);
        std::normal_distribution<double> n(0.0, 30000.0);
        const AffineModel first(Eigen::Matrix3d::Identity() * 1.1, Eigen::Vector3d(100, -50, 20));
        Eigen::Matrix3d m;
        m << 0.98, 0.01, 0.0, 0.0, 1.03, -0.02, 0.0, 0.0, 0.97;
        const AffineModel second(m, Eigen::Vector3d(-300, 120, 80));

        LiveTraces live, later;
        live.setCorrection(first);
        std::vector<Eigen::Vector3d> nt;
        for (int i = 0; i < 2000; ++i) {
            nt.emplace_back(n(rng), n(rng), n(rng));
            live.append(i * 1e-3, nt.back());
            later.append(i * 1e-3, nt.back());
            if (i == 999)
                live.setCorrection(second); // a refit half way
        }
        later.setCorrection(second);
        QVERIFY(samePoints(live.decimate(LiveTraces::Corrected, 0.0, 2.0, 5000),
                           later.decimate(LiveTraces::Corrected, 0.0, 2.0, 5000)));
        // And it is the correction's magnitude.
        const auto cor = live.decimate(LiveTraces::Corrected, 0.0, 2.0, 5000);
        QCOMPARE(cor.size(), nt.size());
        for (std::size_t i = 0; i < nt.size(); i += 97) {
            const double want = second.correct(nt[i].cast<float>().cast<double>()).norm();
            QVERIFY(std::abs(cor[i].y() - want) <= 1e-6 * want);
        }
        // The rms against a reference, over a part of the time.
        double sum2 = 0.0;
        int count = 0;
        for (const QPointF& p : cor) {
            if (p.x() >= 0.5 && p.x() <= 1.0) {
                sum2 += (p.y() - 50000.0) * (p.y() - 50000.0);
                ++count;
            }
        }
        QCOMPARE(live.correctedRms(50000.0, 0.5, 1.0), std::sqrt(sum2 / count));
        // Taking the correction away empties the corrected trace.
        live.setCorrection(std::nullopt);
        QVERIFY(live.decimate(LiveTraces::Corrected, 0.0, 2.0, 100).empty());
    }

    void aLongSessionIsBoundedAndItsHistoryIsRealSamples()
    {
        // Small limits so that the history is decimated and thinned again many times.
        const std::size_t full = 1000, history = 200, total = 100000;
        const AffineModel first(Eigen::Matrix3d::Identity() * 1.1, Eigen::Vector3d(100, -50, 20));
        Eigen::Matrix3d m;
        m << 0.98, 0.01, 0.0, 0.0, 1.03, -0.02, 0.0, 0.0, 0.97;
        const AffineModel second(m, Eigen::Vector3d(-300, 120, 80));
        std::mt19937_64 rng(9);
        std::normal_distribution<double> n(0.0, 2000.0);
        std::vector<Eigen::Vector3d> nt;
        LiveTraces live(full, history);
        live.setCorrection(first);
        for (std::size_t i = 0; i < total; ++i) {
            const double a = 1e-3 * static_cast<double>(i);
            nt.emplace_back(30000 * std::cos(a) + n(rng), 30000 * std::sin(a) + n(rng), 20000.0);
            if (i == 12345)
                nt.back() *= 3.0; // one spike, long past
            live.append(1e-3 * static_cast<double>(i), nt.back());
            QVERIFY(live.size() <= full + history + 1);
        }
        QCOMPARE(live.appended(), total);
        QVERIFY(live.history() > 0 && live.history() <= history);
        const auto raw = live.decimate(LiveTraces::Raw, 0.0, 1e3, 1 << 20);
        const auto cor = live.decimate(LiveTraces::Corrected, 0.0, 1e3, 1 << 20);
        QCOMPARE(raw.size(), live.size());
        QCOMPARE(cor.size(), live.size());
        auto sampleAt = [&](double t) { return static_cast<std::size_t>(std::lround(t * 1e3)); };
        auto kept = [](const Eigen::Vector3d& v) { return v.cast<float>().cast<double>(); };
        for (std::size_t j = 0; j < raw.size(); ++j) {
            // Each point is a real sample, raw and corrected |B| both that sample's.
            const std::size_t i = sampleAt(raw[j].x());
            QCOMPARE(raw[j].y(), static_cast<double>(static_cast<float>(nt[i].norm())));
            QCOMPARE(cor[j].x(), raw[j].x());
            if (j > 0)
                QVERIFY(raw[j].x() > raw[j - 1].x());
            // To a float's rounding of |B| (computed here and there: a last bit may differ);
            // another sample would be hundreds of nT off.
            const double b = first.correct(kept(nt[i])).norm();
            QVERIFY(std::abs(cor[j].y() - b) <= 1e-6 * b);
        }
        // The samples since the last decimation are all there, and the spike in the history.
        for (std::size_t k = 1; k <= full / 2; ++k)
            QCOMPARE(sampleAt(raw[raw.size() - k].x()), total - k);
        const double spike = static_cast<float>(nt[12345].norm());
        QVERIFY(
            std::any_of(raw.begin(), raw.end(), [&](const QPointF& p) { return p.y() == spike; }));
        // A new correction over what is kept gives what appending with it would have.
        live.setCorrection(second);
        while (live.advance()) {
        }
        const auto again = live.decimate(LiveTraces::Corrected, 0.0, 1e3, 1 << 20);
        QCOMPARE(again.size(), live.size());
        for (std::size_t j = 0; j < again.size(); ++j) {
            QCOMPARE(again[j].x(), raw[j].x());
            const double b = second.correct(kept(nt[sampleAt(again[j].x())])).norm();
            QVERIFY(std::abs(again[j].y() - b) <= 1e-6 * b);
        }
    }

    void aLongSessionTakesANewCorrectionAStepAtATime()
    {
        const AffineModel a(Eigen::Matrix3d::Identity(), Eigen::Vector3d(1000, 0, 0));
        const AffineModel b(Eigen::Matrix3d::Identity() * 0.9, Eigen::Vector3d(0, 0, 0));
        const auto n = LiveTraces::kStep + LiveTraces::kStep / 2;
        LiveTraces traces, reference;
        traces.setCorrection(a);
        reference.setCorrection(b);
        auto sample = [](std::size_t i) {
            return Eigen::Vector3d(40000.0 + static_cast<double>(i % 1000), 20000.0, -10000.0);
        };
        for (std::size_t i = 0; i < n; ++i)
            traces.append(i * 1e-3, sample(i));
        traces.setCorrection(b);
        QVERIFY(traces.updating());
        QVERIFY(traces.corrected());
        // Until it is done, the corrected trace is the previous correction's, all of them.
        const double tEnd = (n - 1) * 1e-3;
        const auto before = traces.decimate(LiveTraces::Corrected, tEnd - 0.1, tEnd, 1000);
        QCOMPARE(before.back().y(),
                 static_cast<double>(static_cast<float>(
                     a.correct(sample(n - 1).cast<float>().cast<double>()).norm())));
        traces.setCorrection(b); // asked again while under way: nothing starts over
        QVERIFY(traces.advance(LiveTraces::kStep));
        // Samples keep coming meanwhile; the step that ends it takes them too.
        for (std::size_t i = n; i < n + 500; ++i)
            traces.append(i * 1e-3, sample(i));
        QVERIFY(!traces.advance(LiveTraces::kStep));
        QVERIFY(!traces.updating());
        QVERIFY(!traces.advance());
        for (std::size_t i = 0; i < n + 500; ++i)
            reference.append(i * 1e-3, sample(i));
        const double t1 = (n + 499) * 1e-3;
        QVERIFY(samePoints(traces.decimate(LiveTraces::Corrected, 0.0, t1, 3000),
                           reference.decimate(LiveTraces::Corrected, 0.0, t1, 3000)));
        QVERIFY(samePoints(traces.decimate(LiveTraces::Corrected, t1 - 0.2, t1, 3000),
                           reference.decimate(LiveTraces::Corrected, t1 - 0.2, t1, 3000)));
        // No correction stops one under way and empties the corrected trace.
        traces.setCorrection(a);
        QVERIFY(traces.updating());
        traces.setCorrection(std::nullopt);
        QVERIFY(!traces.updating() && !traces.corrected());
        QVERIFY(traces.decimate(LiveTraces::Corrected, 0.0, t1, 100).empty());
    }

    void shakeIsTheAttitudeFigureOfTheWholeSamples()
    {
        // A hand turning the sensor (tst_attitude_shake's motion), the true correction set.
        SimulatorConfig c;
        c.params = PaperParams::paperTrue();
        c.noiseNt = 1.0;
        c.seed = 3;
        c.rateHz = 100.0;
        const Recording rec = Simulator(c).run(trajectory::tumble(6000, 100.0, 3));
        const AffineModel truth = PaperModel(c.params).toAffine();
        auto kept = [](const std::vector<Eigen::Vector3d>& v, std::size_t from) {
            std::vector<Eigen::Vector3d> out;
            for (std::size_t i = from; i < v.size(); ++i)
                out.push_back(v[i].cast<float>().cast<double>()); // as the traces store them
            return out;
        };
        auto relative = [](double a, double b) { return std::abs(a - b) <= 1e-6 * std::abs(b); };

        LiveTraces traces;
        for (std::size_t i = 0; i < rec.output.size(); ++i)
            traces.append(rec.time[i], rec.output[i]);
        traces.setCorrection(truth);
        QVERIFY(traces.corrected() && !traces.updating());
        const double t0 = rec.time.front(), t1 = rec.time.back();
        const int columns = 100;
        std::vector<QPointF> raw, cor;
        const ShakeFigure got = traces.shake(t0, t1, 1.0, columns, &raw, &cor);
        const ShakeFigure want = shake::attitude(kept(rec.output, 0), truth, 1.0, nullptr,
                                                 LiveTraces::kShakeModelSamples);
        QVERIFY(want.valid() && want.correctedNt);
        QCOMPARE(got.pairs, want.pairs);
        QVERIFY2(relative(got.rawNt, want.rawNt),
                 qPrintable(QString("%1 vs %2").arg(got.rawNt).arg(want.rawNt)));
        QVERIFY(got.correctedNt);
        QVERIFY2(relative(*got.correctedNt, *want.correctedNt),
                 qPrintable(QString("%1 vs %2").arg(*got.correctedNt).arg(*want.correctedNt)));
        // The points: one per column at most, in time order, the largest the figure.
        QVERIFY(!raw.empty() && !cor.empty());
        QCOMPARE(cor.size(), raw.size());
        QVERIFY(raw.size() <= static_cast<std::size_t>(columns));
        const double width = (t1 - t0) / columns;
        auto column = [&](double x) { return std::min(columns - 1, int((x - t0) / width)); };
        double top = 0.0, topCorrected = 0.0;
        for (std::size_t j = 0; j < raw.size(); ++j) {
            QVERIFY(raw[j].x() >= t0 && raw[j].x() <= t1);
            QCOMPARE(cor[j].x(), raw[j].x());
            if (j > 0)
                QVERIFY2(column(raw[j].x()) > column(raw[j - 1].x()),
                         qPrintable(QString("points %1 and %2 share a column").arg(j - 1).arg(j)));
            top = std::max(top, raw[j].y());
            topCorrected = std::max(topCorrected, cor[j].y());
        }
        QCOMPARE(top, got.rawNt);
        QCOMPARE(topCorrected, *got.correctedNt);

        // Small limits: most of the session becomes decimated history, which has no pairs.
        LiveTraces small(1000, 200);
        for (std::size_t i = 0; i < rec.output.size(); ++i)
            small.append(rec.time[i], rec.output[i]);
        small.setCorrection(truth);
        QVERIFY(small.history() > 0);
        const auto points = small.decimate(LiveTraces::Raw, t0, t1, 1 << 20);
        QCOMPARE(points.size(), small.size());
        const double historyEnd = points[small.history() - 1].x();
        const ShakeFigure none = small.shake(t0, historyEnd, 1.0, columns, &raw, &cor);
        QCOMPARE(none.pairs, std::size_t(0));
        QVERIFY(!none.valid() && raw.empty() && cor.empty());
        // Over everything, the figure is that of the whole samples alone.
        const std::size_t whole = small.size() - small.history();
        const ShakeFigure all = small.shake(t0, t1, 1.0, columns, &raw, &cor);
        const ShakeFigure wholeOnly =
            shake::attitude(kept(rec.output, rec.output.size() - whole), truth, 1.0, nullptr,
                            LiveTraces::kShakeModelSamples);
        QVERIFY(wholeOnly.valid());
        QCOMPARE(all.pairs, wholeOnly.pairs);
        QVERIFY(relative(all.rawNt, wholeOnly.rawNt));
        QVERIFY(relative(*all.correctedNt, *wholeOnly.correctedNt));
        QVERIFY(raw.front().x() > historyEnd);
    }

    void timesStayAscending()
    {
        LiveTraces traces;
        traces.append(1.0, {1, 0, 0});
        traces.append(0.5, {2, 0, 0}); // a clock that stepped back
        traces.append(2.0, {3, 0, 0});
        QCOMPARE(traces.firstTime(), 1.0);
        QCOMPARE(traces.lastTime(), 2.0);
        const auto raw = traces.decimate(LiveTraces::Raw, 0.0, 3.0, 10);
        QCOMPARE(raw.size(), std::size_t(3));
        QCOMPARE(raw[1].x(), 1.0);
        traces.clear();
        QVERIFY(traces.empty());
        QVERIFY(traces.decimate(LiveTraces::Raw, 0.0, 3.0, 10).empty());
    }
};

QTEST_GUILESS_MAIN(TestLiveTraces)
#include "tst_live_traces.moc"
