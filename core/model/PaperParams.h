#pragma once

#include <Eigen/Core>

#include <QJsonObject>
#include <QString>

#include <array>
#include <cstdint>
#include <optional>

namespace magbench {

/// The nine error parameters of the paper's model Y = C·P·B + Q (angles in rad, offsets in nT).
struct PaperParams
{
    static constexpr int Count = 9;
    enum Index { Alpha, Beta, Gamma, Kx, Ky, Kz, Qx, Qy, Qz };

    double alpha = 0.0; ///< y1 axis tilt towards z, in the yoz plane (rad)
    double beta = 0.0;  ///< x1 axis angle with the xoz plane (rad)
    double gamma = 0.0; ///< x1 axis angle with the xoy plane (rad)
    double kx = 1.0, ky = 1.0, kz = 1.0;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero(); ///< zero offset Q (nT)

    /// Parameters in Index order.
    std::array<double, Count> toArray() const;
    /// Builds parameters from Count values in Index order.
    static PaperParams fromArray(const double* values);

    /// The stable machine names used in JSON and reports ("alpha", …, "qz_nT").
    static const std::array<QString, Count>& names();
    /// Index of a machine name, or nothing.
    static std::optional<int> indexOf(const QString& name);

    /// The parameters of the paper's section-2 simulation.
    static PaperParams paperTrue();
    /// Realistic errors drawn from a seed: scales 0.8–1.2, angles within ±3°, offsets ±2000 nT.
    static PaperParams random(std::uint64_t seed);
    /// The rounded estimates the paper printed in its Table 1.
    static PaperParams paperTable1();

    QJsonObject toJson() const;
    /// Reads parameters written by toJson(); a missing or non-finite key gives an error message.
    static std::optional<PaperParams> fromJson(const QJsonObject& object, QString* error);
};

} // namespace magbench
