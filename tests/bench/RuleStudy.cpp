#include "RuleStudy.h"

#include "analysis/OrientationRegions.h"
#include "calibration/ModelChoice.h"
#include "fit/EllipsoidFit.h"
#include "peers/Peers.h"

#include <QTextStream>

#include <cmath>
#include <functional>
#include <limits>

using namespace magbench;

namespace realpairs {
namespace {

using Rule = std::function<int(const std::vector<LadderRow>&)>;

bool usable(const LadderRow& r)
{
    return r.ok && r.converged && r.identifiable && r.plausible && std::isfinite(r.heldOutRms) &&
           std::isfinite(balancedHeldOut(r));
}

double pooled(const LadderRow& r)
{
    return r.heldOutRms / r.fieldNt;
}

int argmin(const std::vector<LadderRow>& l, const std::function<double(const LadderRow&)>& f)
{
    int best = -1;
    for (int i = 0; i < static_cast<int>(l.size()); ++i) {
        if (usable(l[static_cast<std::size_t>(i)]) &&
            (best < 0 || f(l[static_cast<std::size_t>(i)]) < f(l[static_cast<std::size_t>(best)])))
            best = i;
    }
    return best;
}

/// The simplest model (then the better of its weightings) whose paired difference against the
/// best is within `k` standard errors; the same model's other weighting when `k` < 0 only by CV.
int paired(const std::vector<LadderRow>& l, double k)
{
    const int best = argmin(l, balancedHeldOut);
    if (best < 0)
        return best;
    int chosen = best;
    for (int i = 0; i < static_cast<int>(l.size()); ++i) {
        const LadderRow& r = l[static_cast<std::size_t>(i)];
        if (!usable(r) || r.model >= l[static_cast<std::size_t>(chosen)].model)
            continue;
        const PairedDifference d = pairedDifference(r, l[static_cast<std::size_t>(best)]);
        if (d.regions >= 2 && d.mean <= k * d.standardError)
            chosen = i;
    }
    // The better weighting of the chosen model.
    for (int i = 0; i < static_cast<int>(l.size()); ++i) {
        const LadderRow& r = l[static_cast<std::size_t>(i)];
        if (usable(r) && r.model == l[static_cast<std::size_t>(chosen)].model &&
            balancedHeldOut(r) < balancedHeldOut(l[static_cast<std::size_t>(chosen)]))
            chosen = i;
    }
    return chosen;
}

/// The model of the rung with the least cross-validated error, each region alike (paper9 for
/// affine12), and its two weightings' rungs (-1 where one is not usable).
struct BestModel
{
    int best = -1, equal = -1, balanced = -1;
};
BestModel bestModel(const std::vector<LadderRow>& l)
{
    BestModel b;
    b.best = argmin(l, balancedHeldOut);
    if (b.best < 0)
        return b;
    const ScalarModel model = l[static_cast<std::size_t>(b.best)].model == ScalarModel::Affine12
                                  ? ScalarModel::Paper9
                                  : l[static_cast<std::size_t>(b.best)].model;
    for (int i = 0; i < static_cast<int>(l.size()); ++i) {
        const LadderRow& r = l[static_cast<std::size_t>(i)];
        if (r.model != model || !usable(r))
            continue;
        (r.weighting == SampleWeighting::Equal ? b.equal : b.balanced) = i;
    }
    return b;
}

/// That model with its balanced weighting when `balancedWins` says so of the two rungs, else
/// its equal one.
int weightingOf(const std::vector<LadderRow>& l,
                const std::function<bool(const LadderRow& balanced, const LadderRow& equal)>&
                    balancedWins)
{
    const BestModel b = bestModel(l);
    if (b.best < 0)
        return b.best;
    if (b.equal < 0)
        return b.balanced >= 0 ? b.balanced : b.best;
    if (b.balanced < 0)
        return b.equal;
    return balancedWins(l[static_cast<std::size_t>(b.balanced)], l[static_cast<std::size_t>(b.equal)])
               ? b.balanced
               : b.equal;
}

/// The model by the least cross-validated error, each region alike; then its balanced weighting
/// only when the paired regions show it better than the equal one by more than k standard errors.
int equalUnlessBalancedWins(const std::vector<LadderRow>& l, double k)
{
    return weightingOf(l, [k](const LadderRow& balanced, const LadderRow& equal) {
        const PairedDifference d = pairedDifference(balanced, equal);
        return d.regions >= 2 && -d.mean > k * d.standardError;
    });
}

double stretchHeldOut(const LadderRow& r)
{
    const double v = meanOfFinite(r.heldOutStretchMse);
    return std::isfinite(v) ? v : std::numeric_limits<double>::infinity();
}

/// The model by the regions (each alike), then its weighting by the stretches in time: the
/// balanced one only when it predicts the stretches better by more than k standard errors
/// (k < 0: whichever predicts them better).
int modelByRegionsWeightingByTime(const std::vector<LadderRow>& l, double k)
{
    return weightingOf(l, [k](const LadderRow& balanced, const LadderRow& equal) {
        const PairedDifference d =
            pairedDifference(balanced.heldOutStretchMse, equal.heldOutStretchMse);
        return d.regions >= 2 && (k < 0 ? d.mean < 0 : -d.mean > k * d.standardError);
    });
}

/// Both by the stretches in time.
int byTime(const std::vector<LadderRow>& l)
{
    return argmin(l, stretchHeldOut);
}

/// By the sum of the two cross-validated errors (regions each alike, stretches).
int byBoth(const std::vector<LadderRow>& l)
{
    return argmin(l, [](const LadderRow& r) { return balancedHeldOut(r) + stretchHeldOut(r); });
}

/// The rule before issue 21: equal weights only; the best by the pooled held-out residual, then
/// the simplest model within 5 % of it.
int withinFivePercent(const std::vector<LadderRow>& l)
{
    int best = -1;
    for (int i = 0; i < static_cast<int>(l.size()); ++i) {
        const LadderRow& r = l[static_cast<std::size_t>(i)];
        if (usable(r) && r.weighting == SampleWeighting::Equal &&
            (best < 0 || pooled(r) < pooled(l[static_cast<std::size_t>(best)])))
            best = i;
    }
    if (best < 0)
        return best;
    for (int i = 0; i < static_cast<int>(l.size()); ++i) {
        const LadderRow& r = l[static_cast<std::size_t>(i)];
        if (usable(r) && r.weighting == SampleWeighting::Equal &&
            pooled(r) <= 1.05 * pooled(l[static_cast<std::size_t>(best)]))
            return i;
    }
    return best;
}

/// Equal weights only, the least cross-validated error each region alike.
int equalOnly(const std::vector<LadderRow>& l)
{
    return argmin(l, [](const LadderRow& r) {
        return r.weighting == SampleWeighting::Equal ? balancedHeldOut(r)
                                                     : std::numeric_limits<double>::infinity();
    });
}

} // namespace

QString studyRules(const std::vector<Row>& rows)
{
    const std::vector<std::pair<QString, Rule>> rules = {
        {"before issue 21 (equal, simplest within 5 %)", withinFivePercent},
        {"equal weights only, min CV", equalOnly},
        {"min balanced CV", [](const auto& l) { return argmin(l, balancedHeldOut); }},
        {"min pooled CV", [](const auto& l) { return argmin(l, pooled); }},
        {"paired 1 SE", [](const auto& l) { return paired(l, 1.0); }},
        {"paired 2 SE", [](const auto& l) { return paired(l, 2.0); }},
        {"paired 0 SE", [](const auto& l) { return paired(l, 0.0); }},
        {"equal unless balanced wins by 1 SE",
         [](const auto& l) { return equalUnlessBalancedWins(l, 1.0); }},
        {"equal unless balanced wins by 2 SE",
         [](const auto& l) { return equalUnlessBalancedWins(l, 2.0); }},
        {"model by regions, weighting by time (better)",
         [](const auto& l) { return modelByRegionsWeightingByTime(l, -1.0); }},
        {"model by regions, weighting by time (1 SE)",
         [](const auto& l) { return modelByRegionsWeightingByTime(l, 1.0); }},
        {"both by time", byTime},
        {"by regions + time", byBoth},
        {"production", [](const auto& l) { return static_cast<int>(chooseModel(l).row); }},
    };
    QString out;
    QTextStream s(&out);
    s << "\nRules (rung picked; its score on the unseen recording; × best peer):\n\n| pair |";
    for (const auto& r : rules)
        s << ' ' << r.first << " |";
    s << " best rung |\n|---|";
    for (std::size_t k = 0; k <= rules.size(); ++k)
        s << "---|";
    s << "\n";
    std::vector<double> logRatio(rules.size(), 0.0);
    std::vector<int> ahead(rules.size(), 0), worse(rules.size(), 0);
    int counted = 0;
    for (const Row& row : rows) {
        const Entry* peer = row.bestPeer();
        if (!peer || row.ladder.empty())
            continue;
        const bool counts = row.counts();
        s << "| " << row.pair.name << (counts ? "" : " (drift)") << " |";
        auto scoreOf = [&](int i) {
            if (i < 0)
                return std::numeric_limits<double>::quiet_NaN();
            const LadderRow& r = row.ladder[static_cast<std::size_t>(i)];
            const Entry* e = row.entry(scalarmodel::name(r.model) + QLatin1Char('/') +
                                       sampleweighting::name(r.weighting).left(3));
            return e && e->ok ? e->score.perSample : std::numeric_limits<double>::quiet_NaN();
        };
        for (std::size_t k = 0; k < rules.size(); ++k) {
            const int i = rules[k].second(row.ladder);
            const double v = scoreOf(i);
            const double ratio = v / peer->score.perSample;
            s << ' '
              << (i >= 0
                      ? scalarmodel::name(row.ladder[static_cast<std::size_t>(i)].model) + "/" +
                            sampleweighting::name(row.ladder[static_cast<std::size_t>(i)].weighting)
                                .left(3)
                      : QStringLiteral("—"))
              << ' ' << QString::number(100.0 * v, 'f', 3) << " (" << QString::number(ratio, 'f', 3)
              << ") |";
            if (counts && std::isfinite(ratio)) {
                logRatio[k] += std::log(ratio);
                if (ratio <= 1.005)
                    ++ahead[k];
            }
            // Against another build's choice (--baseline), on every pair.
            if (const Entry* before = row.entry(QStringLiteral("before"));
                before && before->ok && v > 1.005 * before->score.perSample)
                ++worse[k];
        }
        double bestRung = std::numeric_limits<double>::infinity();
        for (int i = 0; i < static_cast<int>(row.ladder.size()); ++i)
            if (std::isfinite(scoreOf(i)))
                bestRung = std::min(bestRung, scoreOf(i));
        s << ' ' << QString::number(100.0 * bestRung, 'f', 3) << " ("
          << QString::number(bestRung / peer->score.perSample, 'f', 3) << ") |\n";
        if (counts)
            ++counted;
    }
    s << "\nOn the " << counted << " pairs that count: ";
    for (std::size_t k = 0; k < rules.size(); ++k)
        s << rules[k].first << ": at or ahead of the best peer on " << ahead[k]
          << ", geometric mean ratio " << QString::number(std::exp(logRatio[k] / counted), 'f', 4)
          << ", worse than --baseline on " << worse[k] << " of all pairs; ";
    s << "\n";
    return out;
}

namespace {

using Candidate =
    std::function<std::optional<AffineModel>(const std::vector<Eigen::Vector3d>&)>;

std::vector<std::pair<QString, Candidate>> candidates()
{
    std::vector<std::pair<QString, Candidate>> all;
    all.emplace_back(QStringLiteral("magbench"),
                     [](const std::vector<Eigen::Vector3d>& y) -> std::optional<AffineModel> {
                         const CalibrationResult c = calibrate(y, CalibrationOptions{});
                         return c.ok ? std::optional<AffineModel>(c.fit.correction) : std::nullopt;
                     });
    for (const peers::Peer& p : peers::all()) {
        const auto fit = p.fit;
        all.emplace_back(QString::fromStdString(p.name),
                         [fit](const std::vector<Eigen::Vector3d>& y) -> std::optional<AffineModel> {
                             const auto c = fit(y);
                             return c ? std::optional<AffineModel>(AffineModel(c->a, c->b))
                                      : std::nullopt;
                         });
    }
    return all;
}

/// The mean over the regions left out of the mean of (|B|/F − 1)² over the region's samples, F
/// the mean |B| of the samples the candidate was fitted to; +∞ when a refit fails.
double regionCv(const Candidate& fit, const std::vector<Eigen::Vector3d>& y)
{
    const auto ellipsoid = fitEllipsoid(y);
    if (!ellipsoid)
        return std::numeric_limits<double>::infinity();
    const std::vector<int> region = orientationregion::ofSamples(y, ellipsoid->center);
    const std::size_t least = std::max<std::size_t>(10, y.size() / 200); // as the ladder
    double sum = 0.0;
    int regions = 0;
    for (int k = 0; k < orientationregion::kRegions; ++k) {
        std::vector<Eigen::Vector3d> kept, out;
        for (std::size_t i = 0; i < y.size(); ++i)
            (region[i] == k ? out : kept).push_back(y[i]);
        if (out.size() < least)
            continue;
        const auto m = fit(kept);
        if (!m)
            return std::numeric_limits<double>::infinity();
        double field = 0.0, mse = 0.0;
        for (const auto& v : kept)
            field += m->correct(v).norm() / static_cast<double>(kept.size());
        for (const auto& v : out)
            mse += std::pow(m->correct(v).norm() / field - 1.0, 2) / static_cast<double>(out.size());
        sum += mse;
        ++regions;
    }
    return regions > 0 ? sum / regions : std::numeric_limits<double>::infinity();
}

} // namespace

QString studyCandidates(const std::vector<Row>& rows, const QString& dataDir)
{
    const auto all = candidates();
    QString out;
    QTextStream s(&out);
    s << "\nAlgorithms as candidates (each region of the fitted recording left out by a real "
         "refit; the least error picked; its score on the unseen recording, × best peer):\n\n"
         "| pair | picked | its score | × best peer | MagBench × best peer |";
    for (const auto& c : all)
        s << " CV " << c.first << " |";
    s << "\n|---|---|---:|---:|---:|";
    for (std::size_t k = 0; k < all.size(); ++k)
        s << "---:|";
    s << "\n";
    int counted = 0, pickedAhead = 0, mineAhead = 0;
    double pickedLog = 0.0, mineLog = 0.0;
    for (const Row& row : rows) {
        QString error;
        const auto fit = samples(dataDir, row.pair.fit, row.pair.units, &error);
        const Entry* best = row.bestPeer();
        const Entry* mine = row.entry(QStringLiteral("magbench"));
        if (!fit || !best || !mine || !mine->ok)
            continue;
        std::vector<double> cv;
        std::size_t pick = 0;
        for (std::size_t c = 0; c < all.size(); ++c) {
            cv.push_back(regionCv(all[c].second, *fit));
            if (cv[c] < cv[pick])
                pick = c;
        }
        const Entry* picked = row.entry(all[pick].first);
        if (!picked || !picked->ok)
            continue;
        const double rp = picked->score.perSample / best->score.perSample;
        const double rm = mine->score.perSample / best->score.perSample;
        s << "| " << row.pair.name << (row.counts() ? "" : " (drift)") << " | " << all[pick].first
          << " | " << QString::number(100.0 * picked->score.perSample, 'f', 3) << " | "
          << QString::number(rp, 'f', 3) << " | " << QString::number(rm, 'f', 3) << " |";
        for (double v : cv)
            s << ' ' << QString::number(v, 'e', 2) << " |";
        s << "\n";
        if (row.counts()) {
            ++counted;
            pickedLog += std::log(rp);
            mineLog += std::log(rm);
            pickedAhead += rp <= 1.005;
            mineAhead += rm <= 1.005;
        }
    }
    if (counted > 0)
        s << "\nOn the " << counted << " pairs that count: the algorithm picked is at or ahead of "
          << "the best peer on " << pickedAhead << ", × " << QString::number(std::exp(pickedLog / counted), 'f', 4)
          << " (geometric mean); MagBench's recommendation on " << mineAhead << ", × "
          << QString::number(std::exp(mineLog / counted), 'f', 4) << ".\n";
    return out;
}

} // namespace realpairs
