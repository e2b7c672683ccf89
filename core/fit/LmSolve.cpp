#include "LmSolve.h"

#include <QCoreApplication>

#include <ceres/ceres.h>
#include <glog/logging.h>

#include <mutex>

namespace magbench {
namespace {

/// Stops the solver when the caller's cancel hook says so.
class CancelCallback : public ceres::IterationCallback
{
public:
    explicit CancelCallback(const std::function<bool()>& cancel) : m_cancel(cancel) {}
    ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override
    {
        return m_cancel && m_cancel() ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
    }

private:
    const std::function<bool()>& m_cancel;
};

/// Stops a crawl: when ten iterations together gain less than 1 % of the cost, the solver is
/// walking along a direction the data hardly fix (a turn about one axis, a small cap of
/// orientations), where it would otherwise spend its whole budget for nothing a technician would
/// see in the residual. A well-posed fit meets its tolerances in a few iterations first.
class StallCallback : public ceres::IterationCallback
{
public:
    ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override
    {
        if (s.step_is_successful || s.iteration == 0)
            m_costs.push_back(s.cost);
        constexpr std::size_t kWindow = 10;
        if (m_costs.size() > kWindow) {
            const double before = m_costs[m_costs.size() - 1 - kWindow], now = m_costs.back();
            if (before - now < 0.01 * now)
                return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
        }
        return ceres::SOLVER_CONTINUE;
    }

private:
    std::vector<double> m_costs;
};

} // namespace

void quietCeresLog()
{
    static std::once_flag once;
    std::call_once(once, [] {
        // Only a fatal check would print (and abort); nothing is written to files.
        FLAGS_logtostderr = true;
        FLAGS_minloglevel = google::GLOG_FATAL;
        FLAGS_stderrthreshold = google::GLOG_FATAL;
        if (!google::IsGoogleLoggingInitialized())
            google::InitGoogleLogging("magbench");
    });
}

bool solveLm(ceres::Problem& problem, int maxIterations, const std::function<bool()>& cancel,
             ceres::Solver::Summary* summary, language::Text* error)
{
    quietCeresLog();
    ceres::Solver::Options so;
    so.minimizer_type = ceres::TRUST_REGION;
    so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    so.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
    so.max_num_iterations = maxIterations;
    so.function_tolerance = 1e-12;
    so.gradient_tolerance = 1e-12;
    so.parameter_tolerance = 1e-12;
    so.num_threads = 1;
    so.logging_type = ceres::SILENT;
    CancelCallback callback(cancel);
    if (cancel)
        so.callbacks.push_back(&callback);
    StallCallback stall;
    so.callbacks.push_back(&stall);
    ceres::Solve(so, &problem, summary);
    if (summary->termination_type == ceres::USER_FAILURE) {
        *error = language::Text::of("fit", QT_TRANSLATE_NOOP("fit", "cancelled"));
        return false;
    }
    if (!summary->IsSolutionUsable()) {
        // Ceres' own message stays as Ceres wrote it.
        *error = language::Text::of("fit", QT_TRANSLATE_NOOP("fit", "the fit did not converge: %1"))
                     .arg(QString::fromStdString(summary->message));
        return false;
    }
    return true;
}

} // namespace magbench
