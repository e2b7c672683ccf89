#pragma once

// Candidate rules for choosing a rung of the ladder, scored on the real pairs
// (bench_real_accuracy --study): the evidence behind docs/model-selection.md.

#include "PairScore.h"

#include <QString>

#include <vector>

namespace realpairs {

/// Prints, for each rule, which rung it picks on each pair and how that rung predicts the
/// unseen recording, against the best rung and the best peer.
QString studyRules(const std::vector<Row>& rows);

/// MagBench's recommendation and each peer as the candidates, each judged on the fitted
/// recording the way the ladder's rungs are (each orientation region left out in turn, here by
/// a real refit, the regions alike); the one with the least error picked and scored on the
/// unseen recording: can the recording itself tell which algorithm will predict the next one?
QString studyCandidates(const std::vector<Row>& rows, const QString& dataDir);

} // namespace realpairs
