// Accuracy on real recordings the fit has not seen: each calibration is fitted on one recording
// of a sensor and scored on another recording of the same sensor (or on the other half in time),
// MagBench's recommendation beside each of its own (model × weighting) and the peers' algorithms
// (tests/bench/peers) on the same samples. The score is the rms of |B|/F − 1 on the unseen
// recording, F its mean corrected |B| (the scale is free, as most recordings have no reference):
// per sample, and balanced over orientations (each of the 100 equal-area cells of the unseen
// recording's field directions counts the same).
//   build/bin/bench_real_accuracy [--data DIR] [--check] [--summary] [--study] [--study-peers]
//                                 [--only PAIR] [--baseline CLI]
// --baseline CLI: another build's magbench-cli scored beside them as "before" (its calibrate
// of the same samples), to see that a change is no worse on any pair.
// --summary: one compact table (docs/benchmarks.md); --study: the candidate rules of
// docs/model-selection.md, pair by pair; --study-peers: MagBench and the peers as candidates
// judged by the same orientation-held-out error (about 30 s more).
// --check: exit 1 when, on a pair that tests a calibration, the recommendation is behind the best
// peer by more than 0.5 % of that peer's figure and by more than twice the standard error of the
// gap (over the unseen recording's stretches and, refitting both without each stretch of the
// fitted one, over the fitted recording's): what CI runs.
#include "PairScore.h"
#include "RuleStudy.h"
#include "peers/Peers.h"

#include "calibration/Calibration.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <cmath>
#include <cstdio>
#include <cstring>

using namespace magbench;

int main(int argc, char* argv[])
{
    QCoreApplication app(argc, argv);
    QString data = QStringLiteral(MAGBENCH_SOURCE_DIR "/tests/data");
    bool check = false, study = false, studyPeers = false, brief = false;
    QString only, baseline;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--data") == 0 && i + 1 < argc)
            data = QString::fromLocal8Bit(argv[++i]);
        else if (std::strcmp(argv[i], "--check") == 0)
            check = true;
        else if (std::strcmp(argv[i], "--study") == 0)
            study = true;
        else if (std::strcmp(argv[i], "--study-peers") == 0)
            studyPeers = true;
        else if (std::strcmp(argv[i], "--summary") == 0)
            brief = true;
        else if (std::strcmp(argv[i], "--baseline") == 0 && i + 1 < argc)
            baseline = QString::fromLocal8Bit(argv[++i]);
        else if (std::strcmp(argv[i], "--only") == 0 && i + 1 < argc)
            only = QString::fromLocal8Bit(argv[++i]);
    }
    QString error;
    const auto pairs = realpairs::load(data + QStringLiteral("/real/pairs.csv"), &error);
    if (!pairs) {
        std::fprintf(stderr, "bench_real_accuracy: %s\n", qPrintable(error));
        return 2;
    }
    int behind = 0, significant = 0, scored = 0, counted = 0, ahead = 0;
    double logRatio = 0.0;
    std::vector<realpairs::Row> rows;
    for (const realpairs::Pair& pair : *pairs) {
        if (!only.isEmpty() && pair.name != only)
            continue;
        QElapsedTimer clock;
        clock.start();
        const auto row = realpairs::score(pair, data, &error, check, baseline);
        if (!row) {
            std::fprintf(stderr, "bench_real_accuracy: %s: %s\n", qPrintable(pair.name),
                         qPrintable(error));
            return 2;
        }
        std::fprintf(stderr, "%s: %.1f s\n", qPrintable(pair.name), clock.elapsed() / 1000.0);
        rows.push_back(*row);
        ++scored;
        if (!row->counts())
            continue;
        ++counted;
        if (row->behind())
            ++behind;
        else
            ++ahead;
        if (row->significantlyBehind())
            ++significant;
        if (const auto* best = row->bestPeer(); best && row->entry("magbench")->ok)
            logRatio += std::log(row->entry("magbench")->score.perSample / best->score.perSample);
    }
    std::printf("%s", qPrintable(brief ? realpairs::summary(rows) : realpairs::table(rows)));
    if (study)
        std::printf("%s", qPrintable(realpairs::studyRules(rows)));
    if (studyPeers)
        std::printf("%s", qPrintable(realpairs::studyCandidates(rows, data)));
    std::printf("\n%d pairs, %d of them testing a calibration (halves of one recording, or two "
                "recordings whose hard iron moved by at most %.0f %% of the field). On those the "
                "recommendation is at or ahead of the best peer (within 0.5 %% of its figure) on "
                "%d, behind on %d, of which significantly (by more than twice the standard error "
                "of the gap%s) on %d; its figure is %.4f of the best peer's (geometric mean).\n",
                scored, counted, 100.0 * realpairs::Row::kMostDrift, ahead, behind,
                check ? ", the fitted recording's and the unseen one's"
                      : " over the unseen recording",
                significant, counted > 0 ? std::exp(logRatio / counted) : 1.0);
    return check && significant > 0 ? 1 : 0;
}
