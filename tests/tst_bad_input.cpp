// Bad input through the real command line, as a table: each malformed recording, profile or
// flag with the exit code and the words its message must give. Every row also holds the
// invariants: no crash, no hang, one short message, no control byte on the terminal, no glog.
#include "TestSupport.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <functional>

namespace {

/// Placeholders in a row's arguments: {in} the row's own file, {good} a good recording,
/// {profile} a good profile, {dir} the temporary folder.
struct Row
{
    QByteArray input; ///< the row's file, written as {in}
    QStringList args;
    int code;
    QStringList words;
};

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

class TestBadInput : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QByteArray m_good;     ///< the good recording's bytes
    QJsonObject m_profile; ///< the good profile

    QString path(const QString& name) const { return m_dir.filePath(name); }

    testsupport::Run cli(const QStringList& args)
    {
        return testsupport::run(QStringLiteral(MAGBENCH_CLI), args, {}, 60000);
    }

    /// The good recording with one line replaced (line 1 is the header).
    QByteArray goodWithLine(int line, const QByteArray& text) const
    {
        QList<QByteArray> lines = m_good.split('\n');
        lines[line - 1] = text;
        return lines.join('\n');
    }

    /// The good recording with every number scaled.
    QByteArray goodScaled(double k) const
    {
        QList<QByteArray> lines = m_good.split('\n');
        QByteArray out = lines[0] + '\n';
        for (int i = 1; i < lines.size(); ++i) {
            if (lines[i].isEmpty())
                continue;
            QList<QByteArray> f = lines[i].split(',');
            for (int c = 1; c < f.size(); ++c)
                f[c] = QByteArray::number(f[c].toDouble() * k, 'g', 17);
            out += f.join(',') + '\n';
        }
        return out;
    }

    QByteArray profileWith(const std::function<void(QJsonObject&)>& change) const
    {
        QJsonObject o = m_profile;
        change(o);
        return QJsonDocument(o).toJson(QJsonDocument::Compact);
    }

    static void setIn(QJsonObject& o, const QString& group, const QString& key, const QJsonValue& v)
    {
        QJsonObject g = o[group].toObject();
        g[key] = v;
        o[group] = g;
    }

    static void addColumns()
    {
        QTest::addColumn<QByteArray>("input");
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("code");
        QTest::addColumn<QStringList>("words");
    }

    void addRow(const char* name, const Row& row)
    {
        QTest::newRow(name) << row.input << row.args << row.code << row.words;
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        auto r = cli({"simulate", "--trajectory", "tumble", "--samples", "1500", "--seed", "3",
                      "--out", path("good.csv")});
        QVERIFY2(r.code == 0, r.err.constData());
        m_good = readAll(path("good.csv"));
        r = cli({"calibrate", path("good.csv"), "--sensor-id", "S1", "--no-history", "--out",
                 path("good.json")});
        QVERIFY2(r.code == 0, r.err.constData());
        m_profile = QJsonDocument::fromJson(readAll(path("good.json"))).object();
        QVERIFY(m_profile.contains("correction"));
        QVERIFY(QDir().mkdir(path("folder")));
    }

    void badRecordings_data()
    {
        addColumns();
        const QStringList cal = {"calibrate", "{in}"};
        addRow("empty file", {"", cal, 1, {"no data rows"}});
        addRow("header only", {"t,x,y,z\n", cal, 1, {"no data rows (only the header t,x,y,z)"}});
        addRow("binary", {QByteArray("\x01\x02\x03\xfe,\x7f\n\x05\n"),
                          cal,
                          1,
                          {"line 1: not text", "this is not a recording"}});
        addRow("zeros", {QByteArray(70000, '\0'), cal, 1, {"line 1: a NUL byte"}});
        addRow("nul mid-file",
               {goodWithLine(40, QByteArray("1,2\0,3", 6)), cal, 1, {"line 40: a NUL byte"}});
        addRow("folder", {"", {"calibrate", "{dir}/folder"}, 1, {"is a folder, not a recording"}});
        addRow("missing", {"", {"calibrate", "{dir}/nothing.csv"}, 1, {"no such file"}});
        addRow("ragged", {goodWithLine(30, "1,2,3"),
                          cal,
                          1,
                          {"line 30: 3 values where 7 columns are expected"}});
        addRow("word", {goodWithLine(31, "1,2,abc,4,5,6,7"),
                        cal,
                        1,
                        {"line 31, column 3: \"abc\" is not a number"}});
        addRow("nan", {goodWithLine(32, "1,2,nan,4,5,6,7"),
                       cal,
                       1,
                       {"line 32, column 3: nan is not a usable value"}});
        addRow(
            "escape",
            {goodWithLine(33, "1,\x1b[2J,3,4,5,6,7"), cal, 1, {"line 33, column 2", "\\x1b[2J"}});
        addRow("1e300 among good rows",
               {goodWithLine(500, "5,20000,1e300,3000,1,1,1"),
                cal,
                1,
                {"line 500, column 3", "outside any magnetometer's range"}});
        addRow("all x1e-300",
               {goodScaled(1e-300), cal, 1, {"cannot guess the units", "give --units"}});
        addRow("all x1e-300 in nT", {goodScaled(1e-300),
                                     {"calibrate", "{in}", "--units", "nT"},
                                     1,
                                     {"median magnitude", "the units are wrong"}});
        addRow("identical samples", {"x,y,z\n" + QByteArray("20000,-3000,41000\n").repeated(500),
                                     cal,
                                     1,
                                     {"the samples do not move"}});
        addRow(
            "no axis names",
            {"a,b,c\n1,2,3\n", cal, 1, {"has no x, y, z columns", "names taken: x,y,z, mx,my,mz"}});
        addRow("two columns", {"1,2\n3,4\n", cal, 1, {"2 columns; x, y, z need three"}});
        addRow("endless line", {"x,y,z\n" + QByteArray(2 << 20, '5'),
                                cal,
                                1,
                                {"line 2: longer than 1 MiB without a line end"}});
        // Read, not refused: the same samples in other clothes.
        QByteArray cr = m_good;
        addRow("cr line ends", {cr.replace('\n', '\r'), cal, 0, {"PASS"}});
        QByteArray mag = m_good;
        addRow("mx,my,mz header", {mag.replace("t,x,y,z,", "time,mx,my,mz,"), cal, 0, {"PASS"}});
        QByteArray quoted = m_good;
        addRow("quoted header",
               {quoted.replace("t,x,y,z,", "\"t\",\"x\",\"y\",\"z\","), cal, 0, {"PASS"}});
        QByteArray utf16("\xff\xfe", 2);
        for (const char c : m_good) {
            utf16 += c;
            utf16 += '\0';
        }
        addRow("utf-16", {utf16, cal, 0, {"PASS"}});
        // apply reads recordings too.
        addRow("apply: binary", {QByteArray("\x01\x02\n"),
                                 {"apply", "{profile}", "{in}", "--out", "{dir}/o.csv"},
                                 1,
                                 {"not text"}});
    }

    void badRecordings() { checkRow(); }

    void badProfiles_data()
    {
        addColumns();
        struct Bad
        {
            const char* name;
            QByteArray json;
            QString words;
        };
        const QList<Bad> bad = {
            {"not json", "{", "not JSON"},
            {"array", "[1,2,3]", "not an object"},
            {"other format", profileWith([](QJsonObject& o) { o["format"] = "x"; }),
             "not a MagBench profile"},
            {"version 1e300", profileWith([](QJsonObject& o) { o["version"] = 1e300; }),
             "version 1e+300 is not supported"},
            {"units as text", profileWith([](QJsonObject& o) { o["input_units"] = "uT"; }),
             "input_units must be an object"},
            {"nT_per_unit as text",
             profileWith([](QJsonObject& o) { setIn(o, "input_units", "nT_per_unit", "100"); }),
             "input_units.nT_per_unit must be a number, not text"},
            {"nT_per_unit 1e300",
             profileWith([](QJsonObject& o) { setIn(o, "input_units", "nT_per_unit", 1e300); }),
             "input_units.nT_per_unit must be a number from 0.001"},
            {"offset 1e308", profileWith([](QJsonObject& o) {
                 setIn(o, "correction", "offset_nT", QJsonArray{1e308, 0, 0});
             }),
             "beyond any magnetometer's range"},
            {"matrix diag 1e300", profileWith([](QJsonObject& o) {
                 setIn(o, "correction", "matrix",
                       QJsonArray{QJsonArray{1e300, 0, 0}, QJsonArray{0, 1e300, 0},
                                  QJsonArray{0, 0, 1e300}});
             }),
             "outside 0.001 … 1000"},
            {"singular matrix", profileWith([](QJsonObject& o) {
                 setIn(o, "correction", "matrix",
                       QJsonArray{QJsonArray{1, 1, 0}, QJsonArray{1, 1, 0}, QJsonArray{0, 0, 1}});
             }),
             "singular"},
            {"two rows", profileWith([](QJsonObject& o) {
                 setIn(o, "correction", "matrix",
                       QJsonArray{QJsonArray{1, 0, 0}, QJsonArray{0, 1, 0}});
             }),
             "3 rows of 3 finite numbers"},
            {"no correction", profileWith([](QJsonObject& o) { o.remove("correction"); }),
             "correction"},
            {"negative field", profileWith([](QJsonObject& o) { o["reference_field_nT"] = -5; }),
             "reference_field_nT must be a number from"},
            {"escape in id", profileWith([](QJsonObject& o) {
                 o["sensor"] = QJsonObject{{"id", "a\x1b[2Jb"}};
             }),
             "sensor.id holds control characters"},
        };
        // Each bad profile through every command that reads one.
        const QList<QPair<const char*, QStringList>> commands = {
            {"apply", {"apply", "{in}", "{good}", "--out", "{dir}/o.csv"}},
            {"export c-header", {"export", "{in}", "--format", "c-header", "--out", "{dir}/o.h"}},
            {"export motioncal",
             {"export", "{in}", "--format", "motioncal", "--out", "{dir}/o.bin"}},
            {"history add", {"history", "add", "{in}", "--db", "{dir}/h.sqlite"}},
        };
        for (const Bad& b : bad) {
            for (const auto& [command, args] : commands)
                addRow(qPrintable(QStringLiteral("%1: %2").arg(command, b.name)),
                       {b.json, args, 1, {b.words}});
        }
    }

    void badProfiles() { checkRow(); }

    void badFlags_data()
    {
        addColumns();
        const QStringList cal = {"calibrate", "{good}"};
        auto with = [&](QStringList more) { return cal + more; };
        addRow("units bogus", {"", with({"--units", "bogus"}), 2, {"--units", "\"bogus\""}});
        addRow("units counts 1e300",
               {"", with({"--units", "counts:1e300"}), 2, {"no magnetometer's", "0.001 to 1e+07"}});
        addRow("units counts 0", {"", with({"--units", "counts:0"}), 2, {"counts:0"}});
        addRow("field column empty",
               {"", with({"--field", "column:"}), 2, {"needs the column's name"}});
        addRow("field column missing",
               {"", with({"--field", "column:nope"}), 1, {"has no column \"nope\""}});
        addRow("field range reversed",
               {"", with({"--field-range", "67000,22000"}), 2, {"0 < MIN < MAX"}});
        addRow(
            "field range words",
            {"", with({"--field-range", "low,high"}), 2, {"--field-range", "is not two numbers"}});
        addRow("field range three",
               {"", with({"--field-range", "1,2,3"}), 2, {"is not two numbers"}});
        addRow("field 1e300", {"", with({"--field", "1e300"}), 2, {"no magnetometer's field"}});
        addRow("field -1", {"", with({"--field", "-1"}), 2, {"give a field in nT"}});
        addRow("fix-offset 1e300",
               {"", with({"--fix-offset", "1e300,0,0"}), 2, {"--fix-offset", "out of range"}});
        addRow("fix-offset two",
               {"", with({"--fix-offset", "1,2"}), 2, {"is not three numbers X,Y,Z"}});
        addRow(
            "min-coverage 2",
            {"", with({"--min-coverage", "2"}), 2, {"--min-coverage 2 is out of range (0 to 1)"}});
        addRow("max-rms word",
               {"", with({"--max-rms", "x"}), 2, {"--max-rms \"x\" is not a number"}});
        addRow("model bogus", {"", with({"--model", "bogus"}), 2, {"--model \"bogus\""}});
        addRow("robust bogus", {"", with({"--robust", "x"}), 2, {"--robust \"x\""}});
        addRow("sensor id with CR",
               {"", with({"--sensor-id", "a\rb"}), 2, {"--sensor-id holds a control character"}});
        addRow(
            "operator with ESC",
            {"", with({"--operator", "a\x1b[2Jb"}), 2, {"--operator holds a control character"}});
        addRow("out is the input",
               {"", with({"--out", "{good}"}), 2, {"is the input", "it would be replaced"}});
        addRow("two files", {"", with({"{good}"}), 2, {"exactly one FILE.csv"}});
        addRow("unknown option", {"", with({"--bogus"}), 2, {"Unknown option 'bogus'"}});
        addRow("apply out is the recording",
               {"", {"apply", "{profile}", "{good}", "--out", "{good}"}, 2, {"is the input"}});
        addRow("apply out is the profile",
               {"", {"apply", "{profile}", "{good}", "--out", "{profile}"}, 2, {"is the input"}});
        addRow("apply units bogus",
               {"",
                {"apply", "{profile}", "{good}", "--out", "{dir}/o.csv", "--units", "x"},
                2,
                {"--units"}});
        addRow("export out is the profile",
               {"",
                {"export", "{profile}", "--format", "json", "--out", "{profile}"},
                2,
                {"is the input"}});
        addRow("export format bogus", {"",
                                       {"export", "{profile}", "--format", "x", "--out", "{dir}/o"},
                                       2,
                                       {"--format must be one of"}});
        addRow("history show -1", {"",
                                   {"history", "show", "-1", "--db", "{dir}/h.sqlite"},
                                   2,
                                   {"\"-1\" is not a calibration id"}});
        addRow("history show word", {"",
                                     {"history", "show", "x", "--db", "{dir}/h.sqlite"},
                                     2,
                                     {"\"x\" is not a calibration id"}});
        addRow("record seconds huge",
               {"",
                {"record", "--port", "/dev/null", "--out", "{dir}/r.csv", "--seconds", "2200000"},
                2,
                {"--seconds 2200000 is out of range"}});
        addRow("unknown command",
               {"", {"calibrat"}, 2, {"unknown command \"calibrat\"", "usage:"}});
    }

    void badFlags() { checkRow(); }

    void aFailNeverReplacesAPass()
    {
        // No calibration replaces a profile unasked (issue 23: a passing one by a FAIL least of
        // all): refused with the reason before anything runs; --force replaces it.
        const QString target = path("pass.json");
        QVERIFY(QFile::copy(path("good.json"), target));
        const QByteArray before = readAll(target);
        const QStringList failing = {"calibrate",    path("good.csv"), "--min-samples", "100000",
                                     "--no-history", "--out",          target};
        auto r = cli(failing);
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("is an existing calibration profile") && r.err.contains("--force"),
                 r.err.constData());
        QCOMPARE(readAll(target), before);
        r = cli(failing + QStringList{"--force"});
        QCOMPARE(r.code, 3);
        QVERIFY(readAll(target) != before);
        QVERIFY(readAll(target).contains("\"passed\":false") ||
                readAll(target).contains("\"passed\": false"));
        // A failing profile is not replaced unasked either.
        const QByteArray failed = readAll(target);
        r = cli(failing);
        QCOMPARE(r.code, 2);
        QCOMPARE(readAll(target), failed);
    }

private:
    void checkRow()
    {
        QFETCH(QByteArray, input);
        QFETCH(QStringList, args);
        QFETCH(int, code);
        QFETCH(QStringList, words);
        const QString in = path("in-" + QString::number(qHash(QTest::currentDataTag())));
        testsupport::writeFile(in, input);
        for (QString& a : args) {
            a.replace("{in}", in);
            a.replace("{good}", path("good.csv"));
            a.replace("{profile}", path("good.json"));
            a.replace("{dir}", m_dir.path());
        }
        const QByteArray goodBefore = readAll(path("good.csv"));
        const QByteArray profileBefore = readAll(path("good.json"));
        const auto r = cli(args);
        QVERIFY2(!r.crashed, "crashed or hung");
        const QByteArray said = r.out + r.err;
        QVERIFY2(r.code == code, qPrintable(QStringLiteral("exit %1, expected %2: %3")
                                                .arg(r.code)
                                                .arg(code)
                                                .arg(QString::fromUtf8(r.err))));
        for (const QString& w : words)
            QVERIFY2(
                said.contains(w.toUtf8()),
                qPrintable(QStringLiteral("\"%1\" not in: %2").arg(w, QString::fromUtf8(said))));
        for (const char c : said)
            QVERIFY2(static_cast<unsigned char>(c) >= 0x20 || c == '\n' || c == '\t',
                     "a control byte reached the terminal");
        QVERIFY2(!said.contains("InitGoogleLogging") && !said.contains("ParameterBlock") &&
                     !said.contains("ceres"),
                 "glog on the terminal");
        if (code != 0 && code != 3 && !r.err.contains("usage:"))
            QVERIFY2(r.err.count('\n') <= 2, r.err.constData()); // a message, not a screenful
        // The inputs are never touched.
        QCOMPARE(readAll(path("good.csv")), goodBefore);
        QCOMPARE(readAll(path("good.json")), profileBefore);
    }
};

QTEST_GUILESS_MAIN(TestBadInput)
#include "tst_bad_input.moc"
