#include "Identifiability.h"

#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>

namespace magbench {

Eigen::MatrixXd CompressedJacobian::unscaledR() const
{
    return r * columnNorms.asDiagonal();
}

namespace identifiability {

CompressedJacobian compress(Eigen::MatrixXd scaled)
{
    CompressedJacobian c;
    const Eigen::Index n = scaled.cols();
    c.rows = scaled.rows();
    c.columnNorms = Eigen::VectorXd::Zero(n);
    for (Eigen::Index col = 0; col < n; ++col) {
        c.columnNorms(col) = scaled.col(col).norm();
        if (c.columnNorms(col) > 0.0)
            scaled.col(col) /= c.columnNorms(col);
    }
    if (scaled.rows() >= n) {
        Eigen::HouseholderQR<Eigen::Ref<Eigen::MatrixXd>> qr(scaled); // in place
        c.r = qr.matrixQR().topRows(n).triangularView<Eigen::Upper>();
    } else {
        c.r = scaled;
    }
    return c;
}

Identifiability analyze(const Eigen::MatrixXd& jacobian, double tolerance)
{
    return analyze(compress(jacobian), tolerance);
}

Identifiability analyze(const CompressedJacobian& c, double tolerance)
{
    Identifiability id;
    const int n = static_cast<int>(c.r.cols());
    id.freeCount = n;
    if (n == 0)
        return id;
    const Eigen::MatrixXd& r = c.r;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(r, Eigen::ComputeFullV);
    const Eigen::VectorXd s = svd.singularValues();
    const Eigen::MatrixXd& v = svd.matrixV();
    const double smax = s.size() > 0 ? s(0) : 0.0;

    // A problem with fewer residuals than parameters has at least n − rows null directions.
    Eigen::VectorXd rel = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < s.size(); ++i)
        rel(i) = smax > 0.0 ? s(i) / smax : 0.0;
    id.singularValues.assign(rel.data(), rel.data() + n);
    id.rank = static_cast<int>(std::count_if(id.singularValues.begin(), id.singularValues.end(),
                                             [&](double x) { return x > tolerance; }));
    id.reciprocalCondition = rel(n - 1);
    id.identifiable = id.rank == n;
    if (id.identifiable)
        return id;

    // Projector onto the null space: a parameter is undetermined when its unit vector leaves a
    // trace there, and two parameters are confounded when the projector couples them.
    const Eigen::MatrixXd nullBasis = v.rightCols(n - id.rank);
    const Eigen::MatrixXd projector = nullBasis * nullBasis.transpose();
    const double couple = 1e-6;
    std::vector<int> group(n, -1);
    for (int i = 0; i < n; ++i) {
        if (projector(i, i) > couple)
            id.undetermined.push_back(i);
    }
    for (int i : id.undetermined) {
        if (group[i] >= 0)
            continue;
        group[i] = static_cast<int>(id.groups.size());
        std::vector<int> members{i};
        // Grow the group through every coupling, so chains of confounded parameters end up
        // together.
        for (std::size_t k = 0; k < members.size(); ++k) {
            for (int j : id.undetermined) {
                if (group[j] < 0 && std::abs(projector(members[k], j)) > couple) {
                    group[j] = group[i];
                    members.push_back(j);
                }
            }
        }
        std::sort(members.begin(), members.end());
        id.groups.push_back(members);
    }
    return id;
}

} // namespace identifiability
} // namespace magbench
