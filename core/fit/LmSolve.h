#pragma once

#include "io/Language.h"

#include <functional>

#include <ceres/problem.h>
#include <ceres/solver.h>

namespace magbench {

/// Ceres' log (glog) initialised once and silenced: a fit's troubles reach the operator in
/// MagBench's own words (the error of solveLm, the assessment's verdict), never as glog lines on
/// stderr or log files in /tmp. Called by every fit and covariance; idempotent and thread-safe.
void quietCeresLog();

/// Levenberg–Marquardt as every MagBench fit runs it: dense normal equations, tight tolerances,
/// one thread, and a cancel hook polled between iterations. On failure returns false with a
/// message for the operator ("cancelled", or why the solver gave up), shown and in English.
bool solveLm(ceres::Problem& problem, int maxIterations, const std::function<bool()>& cancel,
             ceres::Solver::Summary* summary, language::Text* error);

} // namespace magbench
