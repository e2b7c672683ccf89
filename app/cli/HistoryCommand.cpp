#include "CliSupport.h"
#include "Commands.h"

#include "history/CalibrationHistory.h"
#include "profile/CalibrationProfile.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <cmath>
#include <map>

namespace cli {

using namespace magbench;

namespace {

QJsonValue jsonNumber(double v)
{
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

QString text(double v, int precision = 10)
{
    return std::isfinite(v) ? QString::number(v, 'g', precision) : QStringLiteral("—");
}

QString timeText(const QDateTime& t)
{
    return t.toUTC().toString(Qt::ISODate);
}

QString passedText(const std::optional<bool>& passed)
{
    return passed ? (*passed ? QStringLiteral("PASS") : QStringLiteral("FAIL"))
                  : QStringLiteral("—");
}

/// A plain text table: the first column left-aligned, the others right-aligned.
QString table(const QStringList& header, const QList<QStringList>& rows)
{
    QList<int> width;
    for (const QString& h : header)
        width << h.size();
    for (const QStringList& row : rows)
        for (int c = 0; c < row.size() && c < width.size(); ++c)
            width[c] = std::max(width[c], int(row[c].size()));
    auto line = [&](const QStringList& cells) {
        QString s;
        for (int c = 0; c < cells.size(); ++c) {
            if (c > 0)
                s += QStringLiteral("  ");
            s += c == 0 ? cells[c].leftJustified(width[c]) : cells[c].rightJustified(width[c]);
        }
        return s.trimmed() + QLatin1Char('\n');
    };
    QString s = line(header);
    for (const QStringList& row : rows)
        s += line(row);
    return s;
}

std::optional<qint64> idArgument(const QString& value, QString* error)
{
    bool ok = false;
    const qint64 id = value.toLongLong(&ok);
    if (!ok || id <= 0) {
        *error =
            QStringLiteral("\"%1\" is not a calibration id (a positive whole number)").arg(value);
        return std::nullopt;
    }
    return id;
}

int sensors(const CalibrationHistory& h, bool json)
{
    QString error;
    const auto list = h.sensors(&error);
    if (!list)
        return fail(error);
    if (json) {
        QJsonArray a;
        for (const auto& s : *list)
            a.append(QJsonObject{{"sensor_id", s.sensorId},
                                 {"calibrations", s.calibrations},
                                 {"last", timeText(s.last)}});
        printJson({{"database", h.description()}, {"sensors", a}});
        return 0;
    }
    if (list->empty()) {
        out() << "no calibrations in the " << h.description() << Qt::endl;
        return 0;
    }
    QList<QStringList> rows;
    for (const auto& s : *list)
        rows << QStringList{s.sensorId, QString::number(s.calibrations), timeText(s.last)};
    out() << table({"sensor", "calibrations", "last"}, rows) << Qt::flush;
    return 0;
}

int list(const CalibrationHistory& h, const QString& sensorId, bool json)
{
    QString error;
    const auto entries = h.list(sensorId, &error);
    if (!entries)
        return fail(error);
    if (json) {
        QJsonArray a;
        for (const auto& e : *entries)
            a.append(QJsonObject{
                {"id", e.id},
                {"created", timeText(e.created)},
                {"operator", e.operatorName},
                {"model", e.model},
                {"passed", e.passed ? QJsonValue(*e.passed) : QJsonValue(QJsonValue::Null)},
                {"residual_rms_nT", jsonNumber(e.residualRmsNt)}});
        printJson({{"sensor_id", sensorId}, {"calibrations", a}});
        return 0;
    }
    if (entries->empty())
        return fail(QStringLiteral("no calibrations of sensor \"%1\" in the %2")
                        .arg(sensorId, h.description()));
    QList<QStringList> rows;
    for (const auto& e : *entries)
        rows << QStringList{QString::number(e.id), timeText(e.created),      e.model,
                            passedText(e.passed),  text(e.residualRmsNt, 4), e.operatorName};
    out() << table({"id", "created", "model", "verdict", "residual_nT", "operator"}, rows)
          << Qt::flush;
    return 0;
}

int show(const CalibrationHistory& h, qint64 id, bool json)
{
    QString error;
    const auto p = h.profile(id, &error);
    if (!p)
        return fail(error);
    if (json) { // the profile itself, as `calibrate --out` writes it
        printJson(p->toJson());
        return 0;
    }
    const QJsonObject q = p->quality;
    out() << "calibration " << id << " of sensor " << p->sensorId << "\n"
          << "  created    " << timeText(p->created) << "\n"
          << "  operator   " << (p->operatorName.isEmpty() ? "—" : p->operatorName) << "\n"
          << "  model      " << p->model << "\n"
          << "  verdict    "
          << passedText(q.value("passed").isBool() ? std::optional<bool>(q.value("passed").toBool())
                                                   : std::nullopt)
          << "\n"
          << "  residual   " << text(q.value("residual_rms_nT").toDouble(std::nan("")), 4)
          << " nT rms\n"
          << "  reference  " << text(p->referenceFieldNt, 8) << " nT (" << p->referenceSource
          << ")\n"
          << "  units      " << p->inputUnits << " (" << text(p->inputNtPerUnit) << " nT each)\n";
    if (!p->recording.isEmpty())
        out() << "  recording  " << p->recording << "\n";
    QList<QStringList> rows;
    for (int i = 0; i < p->parameterNames.size(); ++i)
        rows << QStringList{p->parameterNames[i], text(p->parameters[i]), text(p->sigma[i], 3)};
    out() << "\n" << table({"parameter", "value", "sigma"}, rows);
    const auto& m = p->correction.matrix();
    const auto& b = p->correction.offset();
    out() << "\ncorrection B = matrix * (raw_nT - offset_nT)\n";
    for (int r = 0; r < 3; ++r)
        out() << "  [" << text(m(r, 0)) << ", " << text(m(r, 1)) << ", " << text(m(r, 2))
              << "]   offset " << text(b[r], 8) << " nT\n";
    out() << Qt::flush;
    return 0;
}

int compare(const CalibrationHistory& h, qint64 a, qint64 b, bool json)
{
    QString error;
    const auto changes = h.compare(a, b, &error);
    if (!changes)
        return fail(error);
    if (json) {
        QJsonArray rows;
        for (const auto& c : *changes)
            rows.append(QJsonObject{{"name", c.name},
                                    {"a", jsonNumber(c.a)},
                                    {"sigma_a", jsonNumber(c.sigmaA)},
                                    {"b", jsonNumber(c.b)},
                                    {"sigma_b", jsonNumber(c.sigmaB)},
                                    {"change", jsonNumber(c.change)},
                                    {"change_sigmas", jsonNumber(c.changeSigmas)}});
        printJson({{"a", a}, {"b", b}, {"parameters", rows}});
        return 0;
    }
    if (changes->empty())
        return fail(
            QStringLiteral("calibrations %1 and %2 have no parameter in common").arg(a).arg(b));
    QList<QStringList> rows;
    for (const auto& c : *changes)
        rows << QStringList{c.name,
                            text(c.a),
                            text(c.sigmaA, 3),
                            text(c.b),
                            text(c.sigmaB, 3),
                            text(c.change, 4),
                            std::isfinite(c.changeSigmas)
                                ? QString::number(c.changeSigmas, 'f', 2) + QStringLiteral(" σ")
                                : QStringLiteral("—")};
    out() << "calibration " << b << " against " << a << " (change in units of sqrt(σa² + σb²)):\n"
          << table({"parameter", "a", "σa", "b", "σb", "b−a", "change"}, rows) << Qt::flush;
    return 0;
}

int drift(const CalibrationHistory& h, const QString& sensorId, const QString& name, bool json)
{
    QString error;
    const auto points = h.drift(sensorId, name, &error);
    if (!points)
        return fail(error);
    if (points->empty()) {
        const auto names = h.parameterNames(sensorId, &error);
        if (!names)
            return fail(error);
        if (names->isEmpty())
            return fail(QStringLiteral("no calibrations of sensor \"%1\" in the %2")
                            .arg(sensorId, h.description()));
        return fail(QStringLiteral("no calibration of sensor \"%1\" has a parameter \"%2\"; its "
                                   "parameters: %3")
                        .arg(sensorId, name, names->join(", ")));
    }
    if (json) {
        QJsonArray a;
        for (const auto& p : *points)
            a.append(QJsonObject{{"id", p.id},
                                 {"created", timeText(p.created)},
                                 {"value", jsonNumber(p.value)},
                                 {"sigma", jsonNumber(p.sigma)}});
        printJson({{"sensor_id", sensorId}, {"parameter", name}, {"points", a}});
        return 0;
    }
    QList<QStringList> rows;
    const double first = points->front().value;
    for (const auto& p : *points)
        rows << QStringList{QString::number(p.id), timeText(p.created), text(p.value),
                            text(p.sigma, 3), text(p.value - first, 4)};
    out() << name << " of " << sensorId << ", oldest first:\n"
          << table({"id", "created", "value", "sigma", "since first"}, rows) << Qt::flush;
    return 0;
}

} // namespace

int runHistory(const QStringList& args)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "The calibration history database.\n"
        "  sensors                every sensor, with its number of calibrations and the last\n"
        "  list SENSOR            a sensor's calibrations, oldest first\n"
        "  show ID                one stored calibration (--json: the profile itself)\n"
        "  compare ID1 ID2        the change of every parameter from ID1 to ID2, in σ\n"
        "  drift SENSOR PARAM     one parameter of a sensor over time\n"
        "  add PROFILE.json       store a profile that calibrate --out wrote"));
    parser.addPositionalArgument("ACTION", "sensors, list, show, compare, drift or add.");
    parser.addOptions({
        {"db",
         QStringLiteral("The database: an SQLite file (default %1) or "
                        "postgresql://user[:password]@host:port/dbname[?host=/socket/dir&…].")
             .arg(CalibrationHistory::defaultPath()),
         "SPEC"},
        {"json", "One JSON object on stdout."},
    });
    // "-1" would be taken for an option; as an id it gets the id's own message.
    for (const QString& a : args.mid(1)) {
        bool number = false;
        a.toLongLong(&number);
        if (number && a.startsWith(QLatin1Char('-'))) {
            QString error;
            idArgument(a, &error);
            return fail(error, kUsageError);
        }
    }
    int code = 0;
    if (!parse(parser, args, &code))
        return code;
    const QStringList pos = parser.positionalArguments();
    if (pos.isEmpty())
        return fail(QStringLiteral("history needs an action: sensors, list, show, compare, drift "
                                   "or add (see --help)"),
                    kUsageError);
    const QString action = pos[0];
    const QStringList rest = pos.mid(1);
    const std::map<QString, int> arity = {{"sensors", 0}, {"list", 1},  {"show", 1},
                                          {"compare", 2}, {"drift", 2}, {"add", 1}};
    const auto it = arity.find(action);
    if (it == arity.end())
        return fail(QStringLiteral("unknown history action \"%1\": sensors, list, show, compare, "
                                   "drift or add")
                        .arg(action),
                    kUsageError);
    if (rest.size() != it->second) {
        static const std::map<QString, QString> usage = {{"sensors", "history sensors"},
                                                         {"list", "history list SENSOR"},
                                                         {"show", "history show ID"},
                                                         {"compare", "history compare ID1 ID2"},
                                                         {"drift", "history drift SENSOR PARAM"},
                                                         {"add", "history add PROFILE.json"}};
        return fail(
            QStringLiteral("usage: magbench-cli %1 [--db SPEC] [--json]").arg(usage.at(action)),
            kUsageError);
    }

    QString error;
    std::optional<qint64> idA, idB;
    if (action == "show" || action == "compare") {
        idA = idArgument(rest[0], &error);
        if (idA && action == "compare")
            idB = idArgument(rest[1], &error);
        if (!idA || (action == "compare" && !idB))
            return fail(error, kUsageError);
    }
    std::optional<CalibrationProfile> profile;
    if (action == "add") { // the file first: a bad one should not create a database
        profile = CalibrationProfile::load(rest[0], &error);
        if (!profile)
            return fail(error);
    }

    CalibrationHistory history;
    if (!history.open(parser.value("db"), &error))
        return fail(error);
    const bool json = parser.isSet("json");
    if (action == "sensors")
        return sensors(history, json);
    if (action == "list")
        return list(history, rest[0], json);
    if (action == "show")
        return show(history, *idA, json);
    if (action == "compare")
        return compare(history, *idA, *idB, json);
    if (action == "drift")
        return drift(history, rest[0], rest[1], json);

    const auto id = history.add(*profile, &error);
    if (!id)
        return fail(QStringLiteral("%1: %2").arg(rest[0], error));
    if (json)
        printJson({{"id", *id}, {"sensor_id", profile->sensorId}});
    else
        out() << "added calibration " << *id << " of sensor " << profile->sensorId << " to the "
              << history.description() << Qt::endl;
    return 0;
}

} // namespace cli
