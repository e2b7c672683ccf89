#include "GroupedRefits.h"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace magbench {

std::vector<GroupRefit> leaveGroupsOut(const Eigen::MatrixXd& j, const Eigen::VectorXd& r,
                                       const std::vector<int>& groupOf, int groups, int minSamples)
{
    const Eigen::Index p = j.cols();
    std::vector<Eigen::MatrixXd> h(static_cast<std::size_t>(groups), Eigen::MatrixXd::Zero(p, p));
    std::vector<Eigen::VectorXd> g(static_cast<std::size_t>(groups), Eigen::VectorXd::Zero(p));
    std::vector<int> count(static_cast<std::size_t>(groups), 0);
    Eigen::MatrixXd total = Eigen::MatrixXd::Zero(p, p);
    // Rows of a group gathered into one block, so that each JᵀJ is one matrix product.
    std::vector<std::vector<Eigen::Index>> rows(static_cast<std::size_t>(groups));
    for (Eigen::Index i = 0; i < j.rows(); ++i) {
        const int k = groupOf[static_cast<std::size_t>(i)];
        if (k >= 0 && k < groups)
            rows[static_cast<std::size_t>(k)].push_back(i);
    }
    for (int k = 0; k < groups; ++k) {
        const auto& idx = rows[static_cast<std::size_t>(k)];
        count[static_cast<std::size_t>(k)] = static_cast<int>(idx.size());
        if (idx.empty())
            continue;
        Eigen::MatrixXd jk(static_cast<Eigen::Index>(idx.size()), p);
        Eigen::VectorXd rk(static_cast<Eigen::Index>(idx.size()));
        for (std::size_t m = 0; m < idx.size(); ++m) {
            jk.row(static_cast<Eigen::Index>(m)) = j.row(idx[m]);
            rk(static_cast<Eigen::Index>(m)) = r(idx[m]);
        }
        h[static_cast<std::size_t>(k)].noalias() = jk.transpose() * jk;
        g[static_cast<std::size_t>(k)].noalias() = jk.transpose() * rk;
    }
    // Rows in no group stay in every fit.
    total.noalias() = j.transpose() * j;

    std::vector<GroupRefit> out;
    for (int k = 0; k < groups; ++k) {
        const auto kk = static_cast<std::size_t>(k);
        if (count[kk] < minSamples)
            continue;
        GroupRefit refit;
        refit.group = k;
        refit.samples = count[kk];
        // Scaled to unit diagonal, so that "cannot fix" means the same for nT and radians.
        const Eigen::MatrixXd a = total - h[kk];
        Eigen::VectorXd d = total.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
        const Eigen::MatrixXd scaled = d.asDiagonal() * a * d.asDiagonal();
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(scaled);
        const Eigen::VectorXd lambda = eig.eigenvalues();
        const double top = std::max(lambda.maxCoeff(), 1e-300);
        Eigen::VectorXd inverse = Eigen::VectorXd::Zero(p);
        refit.undeterminedShare = Eigen::VectorXd::Zero(p);
        for (Eigen::Index m = 0; m < p; ++m) {
            if (lambda(m) > 1e-10 * top) {
                inverse(m) = 1.0 / lambda(m);
            } else {
                refit.determined = false;
                refit.undeterminedShare =
                    refit.undeterminedShare.cwiseMax(eig.eigenvectors().col(m).cwiseAbs());
            }
        }
        const Eigen::MatrixXd& v = eig.eigenvectors();
        refit.delta = d.asDiagonal() *
                      (v * (inverse.asDiagonal() * (v.transpose() * (d.asDiagonal() * g[kk]))));
        out.push_back(std::move(refit));
    }
    return out;
}

Eigen::VectorXd jackknifeVariance(const std::vector<GroupRefit>& refits)
{
    std::vector<const GroupRefit*> used;
    for (const auto& r : refits) {
        if (r.determined)
            used.push_back(&r);
    }
    if (used.size() < 2)
        return {};
    const double n = static_cast<double>(used.size());
    Eigen::VectorXd mean = Eigen::VectorXd::Zero(used.front()->delta.size());
    for (const auto* r : used)
        mean += r->delta / n;
    Eigen::VectorXd var = Eigen::VectorXd::Zero(mean.size());
    for (const auto* r : used)
        var += (r->delta - mean).cwiseAbs2();
    return var * ((n - 1.0) / n);
}

std::vector<int> contiguousBlocks(int rows, int blocks)
{
    std::vector<int> out(static_cast<std::size_t>(std::max(rows, 0)));
    for (int i = 0; i < rows; ++i)
        out[static_cast<std::size_t>(i)] =
            static_cast<int>(static_cast<long long>(i) * blocks / std::max(rows, 1));
    return out;
}

} // namespace magbench
