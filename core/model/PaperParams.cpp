#include "PaperParams.h"

#include <cmath>
#include <numbers>
#include <random>

#include <QCoreApplication>

namespace magbench {

std::array<double, PaperParams::Count> PaperParams::toArray() const
{
    return {alpha, beta, gamma, kx, ky, kz, offset.x(), offset.y(), offset.z()};
}

PaperParams PaperParams::fromArray(const double* v)
{
    PaperParams p;
    p.alpha = v[Alpha];
    p.beta = v[Beta];
    p.gamma = v[Gamma];
    p.kx = v[Kx];
    p.ky = v[Ky];
    p.kz = v[Kz];
    p.offset = Eigen::Vector3d(v[Qx], v[Qy], v[Qz]);
    return p;
}

const std::array<QString, PaperParams::Count>& PaperParams::names()
{
    static const std::array<QString, Count> n = {"alpha", "beta",  "gamma", "kx",   "ky",
                                                 "kz",    "qx_nT", "qy_nT", "qz_nT"};
    return n;
}

std::optional<int> PaperParams::indexOf(const QString& name)
{
    for (int i = 0; i < Count; ++i) {
        if (names()[i] == name)
            return i;
    }
    return std::nullopt;
}

PaperParams PaperParams::paperTrue()
{
    // Section 2 of the paper: 1.35°, 2.05°, 1.07° written in radians as the paper gives them.
    const std::array<double, Count> v = {0.023562, 0.035779, 0.018675, 0.912, 1.122,
                                         1.109,    147.0,    99.7,     119.7};
    return fromArray(v.data());
}

PaperParams PaperParams::random(std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    const double deg3 = 3.0 * std::numbers::pi / 180.0;
    std::uniform_real_distribution<double> angle(-deg3, deg3), scale(0.8, 1.2), offset(-2000, 2000);
    std::array<double, Count> v{};
    for (int i = 0; i < 3; ++i)
        v[i] = angle(rng);
    for (int i = 3; i < 6; ++i)
        v[i] = scale(rng);
    for (int i = 6; i < 9; ++i)
        v[i] = offset(rng);
    return fromArray(v.data());
}

PaperParams PaperParams::paperTable1()
{
    const std::array<double, Count> v = {0.02356, 0.03578, 0.01868, 0.912, 1.122,
                                         1.10901, 147.0,   99.7,    119.5};
    return fromArray(v.data());
}

QJsonObject PaperParams::toJson() const
{
    QJsonObject o;
    const auto values = toArray();
    for (int i = 0; i < Count; ++i)
        o.insert(names()[i], values[i]);
    return o;
}

std::optional<PaperParams> PaperParams::fromJson(const QJsonObject& object, QString* error)
{
    std::array<double, Count> values{};
    for (int i = 0; i < Count; ++i) {
        const QJsonValue v = object.value(names()[i]);
        if (!v.isDouble() || !std::isfinite(v.toDouble())) {
            if (error)
                *error = QCoreApplication::translate(
                             "paper", "parameter \"%1\" is missing or not a finite number")
                             .arg(names()[i]);
            return std::nullopt;
        }
        values[i] = v.toDouble();
    }
    PaperParams p = fromArray(values.data());
    if (p.kx <= 0.0 || p.ky <= 0.0 || p.kz <= 0.0) {
        if (error)
            *error =
                QCoreApplication::translate("paper", "sensitivities kx, ky, kz must be positive");
        return std::nullopt;
    }
    return p;
}

} // namespace magbench
