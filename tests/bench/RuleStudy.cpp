#include "RuleStudy.h"

#include "calibration/ModelChoice.h"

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

/// The model by the least cross-validated error, each region alike; then its balanced weighting
/// only when the paired regions show it better than the equal one by more than k standard errors.
int equalUnlessBalancedWins(const std::vector<LadderRow>& l, double k)
{
    const int best = argmin(l, balancedHeldOut);
    if (best < 0)
        return best;
    const ScalarModel model = l[static_cast<std::size_t>(best)].model == ScalarModel::Affine12
                                  ? ScalarModel::Paper9
                                  : l[static_cast<std::size_t>(best)].model;
    int equal = -1, balanced = -1;
    for (int i = 0; i < static_cast<int>(l.size()); ++i) {
        const LadderRow& r = l[static_cast<std::size_t>(i)];
        if (r.model != model || !usable(r))
            continue;
        (r.weighting == SampleWeighting::Equal ? equal : balanced) = i;
    }
    if (equal < 0)
        return balanced >= 0 ? balanced : best;
    if (balanced < 0)
        return equal;
    const PairedDifference d =
        pairedDifference(l[static_cast<std::size_t>(balanced)], l[static_cast<std::size_t>(equal)]);
    return d.regions >= 2 && -d.mean > k * d.standardError ? balanced : equal;
}

double meanFinite(const std::vector<double>& v)
{
    double sum = 0.0;
    int k = 0;
    for (double x : v)
        if (std::isfinite(x)) {
            sum += x;
            ++k;
        }
    return k ? sum / k : std::numeric_limits<double>::quiet_NaN();
}

double stretchHeldOut(const LadderRow& r)
{
    const double v = meanFinite(r.heldOutStretchMse);
    return std::isfinite(v) ? v : std::numeric_limits<double>::infinity();
}

/// Paired over the stretches: mean of (a − b) and its standard error.
std::pair<double, double> pairedStretches(const LadderRow& a, const LadderRow& b)
{
    std::vector<double> d;
    for (std::size_t k = 0; k < a.heldOutStretchMse.size() && k < b.heldOutStretchMse.size(); ++k)
        if (std::isfinite(a.heldOutStretchMse[k]) && std::isfinite(b.heldOutStretchMse[k]))
            d.push_back(a.heldOutStretchMse[k] - b.heldOutStretchMse[k]);
    if (d.size() < 2)
        return {0.0, std::numeric_limits<double>::infinity()};
    double m = 0.0;
    for (double x : d)
        m += x / static_cast<double>(d.size());
    double ss = 0.0;
    for (double x : d)
        ss += (x - m) * (x - m);
    return {m, std::sqrt(ss / static_cast<double>(d.size() - 1) / static_cast<double>(d.size()))};
}

/// The model by the regions (each alike), then its weighting by the stretches in time: the
/// balanced one only when it predicts the stretches better by more than k standard errors
/// (k < 0: whichever predicts them better).
int modelByRegionsWeightingByTime(const std::vector<LadderRow>& l, double k)
{
    const int best = argmin(l, balancedHeldOut);
    if (best < 0)
        return best;
    const ScalarModel model = l[static_cast<std::size_t>(best)].model == ScalarModel::Affine12
                                  ? ScalarModel::Paper9
                                  : l[static_cast<std::size_t>(best)].model;
    int equal = -1, balanced = -1;
    for (int i = 0; i < static_cast<int>(l.size()); ++i) {
        const LadderRow& r = l[static_cast<std::size_t>(i)];
        if (r.model != model || !usable(r))
            continue;
        (r.weighting == SampleWeighting::Equal ? equal : balanced) = i;
    }
    if (equal < 0)
        return balanced >= 0 ? balanced : best;
    if (balanced < 0)
        return equal;
    const auto [m, se] =
        pairedStretches(l[static_cast<std::size_t>(balanced)], l[static_cast<std::size_t>(equal)]);
    if (k < 0)
        return m < 0 ? balanced : equal;
    return -m > k * se ? balanced : equal;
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

} // namespace realpairs
