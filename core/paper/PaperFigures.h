#pragma once

#include "PaperReproduction.h"

#include <QString>

#include <vector>

namespace magbench {

/// One line of the side-by-side comparison: a figure as MagBench computes it and as the paper
/// printed it, both as text.
struct PaperFigure
{
    /// "Raw output", "Corrected with the paper's rounded Table-1 estimates", "Corrected with
    /// MagBench's own estimates": in the language shown, QCoreApplication::translate("paper", …)
    /// of those.
    QString section;
    QString figure;
    QString ours;
    QString printed;
};

/// The reproduction as rows, for the command line's table and the window's paper view alike.
std::vector<PaperFigure> paperFigures(const PaperReproduction& r);

/// The 1° sweep as curves: φ (deg), raw |Y|, and |B| corrected with the paper's rounded
/// estimates and with MagBench's own (nT).
struct PaperSweep
{
    std::vector<double> phiDeg, raw, correctedPaper, correctedOwn;
};
PaperSweep paperSweep(const PaperParams& ownEstimates);

} // namespace magbench
