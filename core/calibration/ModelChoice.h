#pragma once

#include "Calibration.h"
#include "io/Language.h"

#include <vector>

namespace magbench {

/// The rule that picks a rung of the ladder (a model with a weighting), docs/model-selection.md:
/// among the rungs that converged, are determined and give a plausible solution, the model whose
/// cross-validated prediction of the orientation regions left out is best, each region counting
/// alike (paper9 standing for affine12 of the same weighting, the same family to a scalar fit);
/// then its equal weights unless the balanced ones predict the regions better by more than the
/// standard error of the paired differences. On the real pairs of tests/data/real this beat the
/// one- and two-standard-error rules on the model, which prefer smaller models that predict
/// measurably worse, and left fewer pairs worse than before issue 21 than always taking the
/// better weighting.
struct ModelChoice
{
    std::size_t row = 0;        ///< into the ladder
    bool byOrientation = false; ///< false: no rung could be checked by orientation
    language::Text reason;
};

ModelChoice chooseModel(const std::vector<LadderRow>& ladder);

/// Paired comparison of two rungs over the regions both left out: the mean of the differences
/// of their held-out mean squares (a − b) and its standard error; count 0 when none is shared.
struct PairedDifference
{
    double mean = 0.0, standardError = 0.0;
    int regions = 0;
    int aBetter = 0; ///< regions where a predicts better
};
PairedDifference pairedDifference(const LadderRow& a, const LadderRow& b);
/// The same over any two sets of held-out errors paired by index (the stretches in time, say);
/// `regions` counts the pairs where both are finite.
PairedDifference pairedDifference(const std::vector<double>& a, const std::vector<double>& b);

/// The mean of the finite values (held-out errors of the groups left out); NaN when none is.
double meanOfFinite(const std::vector<double>& values);

/// The mean over the regions left out of a rung's held-out mean square (relative); NaN if none.
double balancedHeldOut(const LadderRow& row);

/// "paper9 with orientation-balanced weights": the model and weighting of a calibration as the
/// window, the CLI and the certificate say it.
language::Text rungText(ScalarModel model, SampleWeighting weighting);

/// What a calibration from part of the sphere can claim: how well it predicts the orientations
/// recorded (each region of them left out in turn), and that outside them it is undetermined,
/// naming the regions of field directions no sample visited. Empty when every region holds
/// samples.
language::Text orientationScope(const ScalarFitReport& fit);
/// The same from what a profile keeps: the regions (orientationregion) without a sample and the
/// rms the orientations recorded are predicted to (NaN when none could be left out).
language::Text orientationScope(const std::vector<int>& emptyRegions, double insideNt);
/// The regions of a fit that hold no sample.
std::vector<int> emptyRegions(const ScalarFitReport& fit);
/// The rms (nT) a fit predicts the orientation regions left out to, each region alike; NaN when
/// none could be.
double insideRms(const ScalarFitReport& fit);

/// "equal weights (every reading alike)", "orientation-balanced weights (…)": for a profile's
/// weighting name, as the certificate states it.
language::Text weightingDescription(SampleWeighting weighting);

} // namespace magbench
