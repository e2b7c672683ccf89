#include "CliSupport.h"

#include <QJsonDocument>

#include <cmath>
#include <cstdio>

namespace cli {

using magbench::PaperParams;

QTextStream& out()
{
    static QTextStream s(stdout);
    return s;
}

QTextStream& err()
{
    static QTextStream s(stderr);
    return s;
}

int fail(const QString& message, int code)
{
    out().flush();
    err() << "magbench-cli: " << message << Qt::endl;
    return code;
}

bool parse(QCommandLineParser& parser, const QStringList& args, int* exitCode)
{
    parser.addHelpOption();
    if (!parser.parse(args)) {
        *exitCode = fail(parser.errorText(), kUsageError);
        return false;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        out() << parser.helpText() << Qt::flush;
        *exitCode = 0;
        return false;
    }
    return true;
}

std::optional<double> numberOption(const QCommandLineParser& parser, const QString& name,
                                   double fallback, QString* error, double min, double max)
{
    if (!parser.isSet(name))
        return fallback;
    bool ok = false;
    const QString text = parser.value(name);
    const double v = text.toDouble(&ok);
    if (!ok || !std::isfinite(v)) {
        *error = QStringLiteral("--%1 \"%2\" is not a number").arg(name, text);
        return std::nullopt;
    }
    if (v < min || v > max) {
        *error =
            QStringLiteral("--%1 %2 is out of range (%3 to %4)").arg(name, text).arg(min).arg(max);
        return std::nullopt;
    }
    return v;
}

std::optional<Eigen::Vector3d> parseTriple(const QString& text, QString* error)
{
    const QStringList parts = text.split(QLatin1Char(','));
    Eigen::Vector3d v;
    bool good = parts.size() == 3;
    for (int i = 0; good && i < 3; ++i) {
        v[i] = parts[i].trimmed().toDouble(&good);
        good = good && std::isfinite(v[i]);
    }
    if (!good) {
        *error = QStringLiteral("\"%1\" is not three numbers X,Y,Z").arg(text);
        return std::nullopt;
    }
    return v;
}

void printJson(const QJsonObject& object)
{
    out() << QJsonDocument(object).toJson(QJsonDocument::Indented) << Qt::flush;
}

namespace {

QString number(double v, int precision)
{
    return std::isfinite(v) ? QString::number(v, 'g', precision) : QStringLiteral("—");
}

} // namespace

QString formatFit(const magbench::ReferenceFitReport& r, const PaperParams* given,
                  const PaperParams* printed)
{
    QString text;
    QTextStream s(&text);
    s.setFieldAlignment(QTextStream::AlignLeft);
    s << "  " << qSetFieldWidth(8) << "param" << qSetFieldWidth(6) << "unit";
    if (given)
        s << qSetFieldWidth(12) << "given";
    s << qSetFieldWidth(38) << "estimate ± σ";
    if (printed)
        s << qSetFieldWidth(12) << "paper";
    s << qSetFieldWidth(0) << "\n";

    const auto values = r.params.toArray();
    const auto givenValues = given ? given->toArray() : decltype(values){};
    const auto printedValues = printed ? printed->toArray() : decltype(values){};
    for (int i = 0; i < PaperParams::Count; ++i) {
        QString estimate;
        if (r.held[i])
            estimate = number(values[i], 10) + QStringLiteral("  (held)");
        else if (!r.determined[i])
            estimate = QStringLiteral("undetermined");
        else
            estimate = number(values[i], 10) + QStringLiteral(" ± ") + number(r.sigma[i], 2);
        const QString unit = i <= PaperParams::Gamma ? "rad" : i <= PaperParams::Kz ? "1" : "nT";
        s << "  " << qSetFieldWidth(8) << PaperParams::names()[i] << qSetFieldWidth(6) << unit;
        if (given)
            s << qSetFieldWidth(12) << number(givenValues[i], 8);
        s << qSetFieldWidth(38) << estimate;
        if (printed)
            s << qSetFieldWidth(12) << number(printedValues[i], 8);
        s << qSetFieldWidth(0) << "\n";
    }
    s << "  residual rms " << number(r.residualRms, 3) << " nT over " << r.samples << " samples, "
      << r.iterations << " iterations\n";
    if (r.wellDetermined) {
        s << "  identifiable: yes (rank " << r.identifiability.rank << " of "
          << r.identifiability.freeCount << ", largest correlation "
          << number(r.maxAbsCorrelation, 4) << ")\n";
    } else if (r.identifiability.identifiable) {
        s << "  identifiable: barely (rank " << r.identifiability.rank << " of "
          << r.identifiability.freeCount << ", largest correlation "
          << QString::number(r.maxAbsCorrelation, 'f', 6)
          << "; mind the large σ)\n  advice: " << r.advice << "\n";
    } else {
        s << "  identifiable: NO (rank " << r.identifiability.rank << " of "
          << r.identifiability.freeCount << "); undetermined: " << r.undeterminedNames.join(", ")
          << "\n  advice: " << r.advice << "\n";
    }
    return text;
}

} // namespace cli
