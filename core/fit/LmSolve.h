#pragma once

#include <QString>

#include <functional>

#include <ceres/problem.h>
#include <ceres/solver.h>

namespace magbench {

/// Levenberg–Marquardt as every MagBench fit runs it: dense normal equations, tight tolerances,
/// one thread, and a cancel hook polled between iterations. On failure returns false with a
/// message for the operator ("cancelled", or why the solver gave up).
bool solveLm(ceres::Problem& problem, int maxIterations, const std::function<bool()>& cancel,
             ceres::Solver::Summary* summary, QString* error);

} // namespace magbench
