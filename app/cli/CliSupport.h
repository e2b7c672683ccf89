#pragma once

#include "HelpText.h"

#include "analysis/AttitudeShake.h"
#include "fit/ReferenceFit.h"
#include "io/DisplayUnits.h"

namespace magbench {
struct CalibrationResult;
struct InputUnits;
struct GateThresholds;
} // namespace magbench

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QJsonObject>
#include <QString>
#include <QTextStream>

#include <memory>
#include <optional>

/// What the subcommands of magbench-cli share: output streams, errors, option parsing, tables.
namespace cli {

constexpr int kDataError = 1;   ///< the input could not be used
constexpr int kUsageError = 2;  ///< the command line was wrong
constexpr int kGatesFailed = 3; ///< a calibration ran, but a quality gate failed

/// The application object for a command line: a QGuiApplication for the commands that draw
/// (report; on the offscreen platform unless QT_QPA_PLATFORM says otherwise), else a
/// QCoreApplication.
std::unique_ptr<QCoreApplication> makeApplication(int& argc, char** argv);

QTextStream& out();
QTextStream& err();

/// Prints "magbench-cli: message" on stderr as one line and returns the exit code.
int fail(const QString& message, int code = kDataError);

/// A command's options and arguments: QCommandLineParser, which also keeps what it is told, for
/// a help laid out by the terminal's columns in Chinese (helptext::help); English is Qt's own.
class Parser : public QCommandLineParser
{
public:
    bool addOption(const QCommandLineOption& option);
    bool addOptions(const QList<QCommandLineOption>& options);
    void addPositionalArgument(const QString& name, const QString& description,
                               const QString& syntax = QString());
    QCommandLineOption addHelpOption();
    /// The help of `program` ("magbench-cli COMMAND").
    QString helpText(const QString& program) const;

private:
    QList<QCommandLineOption> m_options;
    QList<helptext::Argument> m_arguments;
};

/// Parses the arguments; on a parse error prints it and sets *exitCode. Handles --help.
bool parse(Parser& parser, const QStringList& args, int* exitCode);

/// A number option; an error message when it is given but not a finite number, or out of range.
std::optional<double> numberOption(const QCommandLineParser& parser, const QString& name,
                                   double fallback, QString* error, double min = -1e300,
                                   double max = 1e300);
/// `count` comma-separated finite numbers, each with |v| ≤ `maxAbs`.
std::optional<std::vector<double>> parseNumbers(const QString& text, int count, QString* error,
                                                double maxAbs = 1e300);
/// "X,Y,Z" as three finite numbers, each with |v| ≤ `maxAbs`.
std::optional<Eigen::Vector3d> parseTriple(const QString& text, QString* error,
                                           double maxAbs = 1e300);

/// The output guard (magbench::outputRefusal) for the file `--flag` names, with what a command
/// knows: the files it reads, the history databases (the default one and --history), --force.
/// Empty when it may be written. `path`: a file the flag leads to (a page in --png-dir).
QString outputRefusal(const QCommandLineParser& parser, const QString& flag,
                      const QStringList& inputs, const QString& path = {});
/// --sensor-type TYPE (with --range NT for a type whose range is the user's), as calibrate and
/// line take it: the gates of the type, from `generic`, and what they are in words (*basis);
/// *typeId empty and the generic gates when it is not given. False with *error when the type is
/// not in the catalogue or its range is missing.
bool sensorTypeGates(const QCommandLineParser& parser, magbench::GateThresholds* gates,
                     QString* basis, QString* typeId, QString* error);

/// --force of the commands that write a file: an existing profile there may be replaced.
QCommandLineOption replaceProfileOption();

/// Sensor errors from "paper", "random" (realistic, from the seed) or a JSON file with alpha …
/// qz_nT.
std::optional<magbench::PaperParams> loadParams(const QString& spec, std::uint64_t seed,
                                                QString* error);

/// The columns `text` takes on a terminal: two for each Chinese (East Asian wide) character.
int displayWidth(const QString& text);
/// `text` padded with spaces to `width` terminal columns (on the left when `right`), never cut.
QString padded(const QString& text, int width, bool right = false);

/// Prints a JSON object, indented, on stdout.
void printJson(const QJsonObject& object);

/// A table of parameters ± σ in natural units, optionally beside given and printed values.
QString formatParameters(const magbench::ParameterAssessment& a,
                         const std::vector<double>* given = nullptr,
                         const std::vector<double>* printed = nullptr);
/// The correlation matrix of the fitted, determined parameters.
QString formatCorrelation(const magbench::ParameterAssessment& a);
/// The shake figure as the JSON object `shake` (in nT), as calibrate --json and shake --json
/// print it.
/// `inSample`: the correction was fitted to these very samples, so its figure is optimistic
/// (docs/shake-error.md); said as "in_sample" beside a corrected figure.
QJsonObject shakeJson(const magbench::ShakeFigure& figure, bool inSample);
/// The shake figure in a line or two, fields in `unit`.
QString shakeText(const magbench::ShakeFigure& figure, magbench::DisplayUnit unit, bool inSample);
/// A number as a QTextStream prints it by default (6 significant digits).
QString streamed(double v);
/// The identifiability verdict and its advice, in a line or three.
QString formatVerdict(const magbench::ParameterAssessment& a);

/// The technician's summary of a calibration: units, reference, ladder, parameters ± σ,
/// correlations, correction, gates and the verdict.
QString calibrationSummary(const QString& source, const magbench::CalibrationResult& result,
                           const magbench::InputUnits& units, const QString& fieldSource);

/// A readable table of a reference-fit report: each parameter ± σ, optionally beside given and
/// printed values, then the residual and the identifiability verdict with its advice.
QString formatFit(const magbench::ReferenceFitReport& report,
                  const magbench::PaperParams* given = nullptr,
                  const magbench::PaperParams* printed = nullptr);

} // namespace cli
