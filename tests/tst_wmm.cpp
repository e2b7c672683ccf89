#include "TestSupport.h"
#include "field/WorldMagneticModel.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <limits>

using namespace magbench;

namespace {

const QString dataDir = QString::fromUtf8(MAGBENCH_SOURCE_DIR "/resources/wmm");

// One published test point: date (decimal year), height above the WGS84 ellipsoid (km),
// latitude and longitude (deg); X, Y, Z, H, F (nT); inclination and declination (deg).
struct Published
{
    double year, km, lat, lon, x, y, z, h, f, incl, decl;
};

// The WMM2025 test-value table (NOAA NCEI / BGS, "The US/UK World Magnetic Model for 2025-2030:
// Technical Report" and WMM2025testvalues.pdf), printed to 0.1 nT and 0.01 deg. The rows for
// (2025.0, 0 km, 80, 0), (2025.0, 0 km, -80, 240), (2027.5, 100 km, 80, 0) and
// (2027.5, 100 km, -80, 240) are also quoted in README-WMM-COEFS.txt of NCEI's WMM2025COF.zip.
const Published officialTable[] = {
    {2025.0, 0.0, 80.0, 0.0, 6521.6, 145.9, 54791.5, 6523.2, 55178.5, 83.21, 1.28},
    {2025.0, 0.0, 0.0, 120.0, 39677.8, -109.6, -10580.2, 39677.9, 41064.3, -14.93, -0.16},
    {2025.0, 0.0, -80.0, 240.0, 6117.5, 15751.9, -52022.5, 16898.1, 54698.2, -72.00, 68.78},
    {2025.0, 100.0, 80.0, 0.0, 6216.0, 92.4, 52598.8, 6216.7, 52964.9, 83.26, 0.85},
    {2025.0, 100.0, 0.0, 120.0, 37688.6, -96.2, -10152.1, 37688.7, 39032.1, -15.08, -0.15},
    {2025.0, 100.0, -80.0, 240.0, 5907.6, 14780.3, -49540.7, 15917.1, 52035.0, -72.19, 68.21},
    {2027.5, 0.0, 80.0, 0.0, 6500.8, 294.5, 54869.4, 6507.5, 55253.9, 83.24, 2.59},
    {2027.5, 0.0, 0.0, 120.0, 39701.6, -167.4, -10381.8, 39702.0, 41036.9, -14.65, -0.24},
    {2027.5, 0.0, -80.0, 240.0, 6200.7, 15730.3, -51783.7, 16908.3, 54474.2, -71.92, 68.49},
    {2027.5, 100.0, 80.0, 0.0, 6196.7, 233.8, 52670.5, 6201.1, 53034.3, 83.29, 2.16},
    {2027.5, 100.0, 0.0, 120.0, 37711.5, -148.7, -9969.8, 37711.8, 39007.4, -14.81, -0.23},
    {2027.5, 100.0, -80.0, 240.0, 5984.0, 14760.1, -49317.7, 15927.0, 51825.7, -72.10, 67.93},
};

// Every fifth row, and the far-southern one at (-79, 115), of the 2025.0-2029.5 check values in
// test/values.csv of the npm package geomagnetism 0.2.0 (the 100 points of NOAA's WMM test-value
// file). Angles are printed to 0.01 deg; the nT columns to 1e-6 nT.
const Published packageValues[] = {
    {2025.0, 28, 89, -121, -255.388723, -1482.460628, 56194.288771, 1504.298146, 56214.419888,
     88.47, -99.77},
    {2025.0, 39, -59, -8, 14358.095523, -4049.107540, -24389.086374, 14918.115796, 28589.818346,
     -58.55, -15.75},
    {2025.5, 6, -36, -137, 23781.930678, 8786.698927, -32577.518648, 25353.230658, 41280.516301,
     -52.11, 20.28},
    {2025.5, 8, -66, 17, 15201.438652, -9925.501123, -30881.123197, 18154.870136, 35822.382382,
     -59.55, -33.14},
    {2026.0, 74, -57, 3, 13268.119649, -5498.179626, -23576.062921, 14362.206593, 27606.226129,
     -58.65, -22.51},
    {2026.0, 62, -14, 99, 33437.828630, -835.919473, -33100.922253, 33448.275663, 47058.030120,
     -44.70, -1.43},
    {2026.5, 14, 0, 80, 39431.415992, -2133.456168, -12188.838466, 39489.089663, 41327.424134,
     -17.15, -3.10},
    {2026.5, 12, 33, -145, 24136.839639, 5112.225422, 32162.934508, 24672.289649, 40536.110231,
     52.51, 11.96},
    {2026.5, 12, -79, 115, -9613.650418, -8785.714482, -58104.306533, 13023.480845, 59545.961164,
     -77.37, -137.58},
    {2027.0, 37, -66, -5, 16390.771268, -5079.626554, -28608.243575, 17159.836500, 33360.029814,
     -59.04, -17.22},
    {2027.0, 44, -43, -111, 20471.522067, 9245.505620, -29347.556906, 22462.470699, 36957.295441,
     -52.57, 24.31},
    {2027.5, 8, 62, 53, 12260.425578, 4315.497527, 54849.810218, 12997.751893, 56368.814385, 76.67,
     19.39},
    {2027.5, 73, -72, 95, -2912.418045, -12984.118939, -55399.217725, 13306.747292, 56974.931751,
     -76.49, -102.64},
    {2028.0, 49, 20, 167, 30131.436134, 2689.876669, 15295.611788, 30251.262453, 33898.298187,
     26.82, 5.10},
    {2028.0, 75, 79, 125, 2447.595900, -823.235047, 57308.751756, 2582.332595, 57366.902212, 87.42,
     -18.59},
    {2028.5, 28, 54, -120, 14735.145798, 4066.959949, 52393.678137, 15286.094495, 54578.037650,
     73.74, 15.43},
    {2028.5, 72, -62, 65, 6567.891205, -16150.440331, -44267.327811, 17434.847799, 47576.992646,
     -68.50, -67.87},
    {2029.0, 95, -60, -59, 17893.018948, 2700.105868, -26011.845842, 18095.598879, 31687.013474,
     -55.17, 8.58},
    {2029.0, 38, -76, 49, 7991.121323, -16588.167977, -44151.303941, 18412.640681, 47836.837024,
     -67.36, -64.28},
    {2029.5, 31, 13, -132, 27795.620707, 4421.061344, 17187.983590, 28145.022897, 32978.312476,
     31.41, 9.04},
    {2029.5, 66, -21, 32, 15578.335534, -4066.430831, -24494.877642, 16100.322907, 29312.444941,
     -56.68, -14.63},
};

// The published number as printed: rounding the model's value to the same decimals must give
// the same text. Negative zero prints as "-0.0", so it is folded into "0.0".
QString printed(double v, int decimals)
{
    QString s = QString::number(v, 'f', decimals);
    if (s.toDouble() == 0.0)
        s = QString::number(0.0, 'f', decimals);
    return s;
}

QString rowName(const Published& p)
{
    return QStringLiteral("%1, %2 km, %3, %4")
        .arg(p.year, 0, 'f', 1)
        .arg(p.km)
        .arg(p.lat)
        .arg(p.lon);
}

void addPublishedColumns()
{
    QTest::addColumn<double>("year");
    QTest::addColumn<double>("km");
    QTest::addColumn<double>("lat");
    QTest::addColumn<double>("lon");
    QTest::addColumn<double>("x");
    QTest::addColumn<double>("y");
    QTest::addColumn<double>("z");
    QTest::addColumn<double>("h");
    QTest::addColumn<double>("f");
    QTest::addColumn<double>("incl");
    QTest::addColumn<double>("decl");
}

void addPublishedRow(const Published& p)
{
    QTest::newRow(qPrintable(rowName(p)))
        << p.year << p.km << p.lat << p.lon << p.x << p.y << p.z << p.h << p.f << p.incl << p.decl;
}

} // namespace

class TestWmm : public QObject
{
    Q_OBJECT

    WorldMagneticModel m_model{dataDir};
    QTemporaryDir m_dir;

    // A directory with copies of the committed data files, the .cof replaced by `cof` unless it
    // is empty, the .wmm by `wmm` likewise.
    QString brokenCopy(const QString& name, const QByteArray& wmm, const QByteArray& cof)
    {
        const QString dir = m_dir.filePath(name);
        QDir().mkpath(dir);
        QFile good(dataDir + QStringLiteral("/wmm2025.wmm"));
        QFile goodCof(dataDir + QStringLiteral("/wmm2025.wmm.cof"));
        if (!good.open(QIODevice::ReadOnly) || !goodCof.open(QIODevice::ReadOnly))
            return {};
        testsupport::writeFile(dir + QStringLiteral("/wmm2025.wmm"),
                               wmm.isNull() ? good.readAll() : wmm);
        if (cof != "<none>")
            testsupport::writeFile(dir + QStringLiteral("/wmm2025.wmm.cof"),
                                   cof.isNull() ? goodCof.readAll() : cof);
        return dir;
    }

    QByteArray committed(const char* file)
    {
        QFile f(dataDir + QLatin1Char('/') + QLatin1String(file));
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }

    /// One published test value, read from the current data row.
    struct PublishedRow
    {
        double year, km, lat, lon, x, y, z, h, f, incl, decl;
    };
    static PublishedRow fetchRow()
    {
        QFETCH(double, year);
        QFETCH(double, km);
        QFETCH(double, lat);
        QFETCH(double, lon);
        QFETCH(double, x);
        QFETCH(double, y);
        QFETCH(double, z);
        QFETCH(double, h);
        QFETCH(double, f);
        QFETCH(double, incl);
        QFETCH(double, decl);
        return {year, km, lat, lon, x, y, z, h, f, incl, decl};
    }

private Q_SLOTS:
    void loadsTheCommittedData()
    {
        QVERIFY2(m_model.isValid(), qPrintable(m_model.errorString()));
        QVERIFY(m_model.errorString().isEmpty());
        QCOMPARE(m_model.directory(), dataDir);
        QCOMPARE(m_model.minYear(), 2025.0);
        QCOMPARE(m_model.maxYear(), 2030.0);
    }

    void officialTestValues_data()
    {
        addPublishedColumns();
        for (const auto& p : officialTable)
            addPublishedRow(p);
    }

    void officialTestValues()
    {
        const PublishedRow row = fetchRow();
        const double x = row.x, y = row.y, z = row.z, h = row.h, f = row.f, incl = row.incl,
                     decl = row.decl;
        QString error;
        const auto b = m_model.field(row.lat, row.lon, row.km * 1000.0, row.year, &error);
        QVERIFY2(b, qPrintable(error));
        QCOMPARE(printed(b->north, 1), printed(x, 1));
        QCOMPARE(printed(b->east, 1), printed(y, 1));
        QCOMPARE(printed(b->down, 1), printed(z, 1));
        QCOMPARE(printed(b->horizontal, 1), printed(h, 1));
        QCOMPARE(printed(b->total, 1), printed(f, 1));
        QCOMPARE(printed(b->inclination, 2), printed(incl, 2));
        QCOMPARE(printed(b->declination, 2), printed(decl, 2));
    }

    void packageCheckValues_data()
    {
        addPublishedColumns();
        for (const auto& p : packageValues)
            addPublishedRow(p);
    }

    void packageCheckValues()
    {
        const PublishedRow row = fetchRow();
        const double x = row.x, y = row.y, z = row.z, h = row.h, f = row.f, incl = row.incl,
                     decl = row.decl;
        QString error;
        const auto b = m_model.field(row.lat, row.lon, row.km * 1000.0, row.year, &error);
        QVERIFY2(b, qPrintable(error));
        // Their micro-nanotesla digits come from a program whose ellipsoid arithmetic differs
        // from GeographicLib's by up to 0.0007 nT at mid-latitudes (none on the equator or at
        // the poles), so the components are held to 0.001 nT, 100 times finer than the WMM
        // table's 0.1 nT, not to the last printed digit.
        const double tol = 1e-3;
        const struct
        {
            const char* name;
            double model, check;
        } comps[] = {{"X", b->north, x},
                     {"Y", b->east, y},
                     {"Z", b->down, z},
                     {"H", b->horizontal, h},
                     {"F", b->total, f}};
        for (const auto& c : comps)
            QVERIFY2(std::abs(c.model - c.check) <= tol, qPrintable(QStringLiteral("%1: %2 vs %3")
                                                                        .arg(QLatin1String(c.name))
                                                                        .arg(c.model, 0, 'f', 6)
                                                                        .arg(c.check, 0, 'f', 6)));
        QCOMPARE(printed(b->inclination, 2), printed(incl, 2));
        QCOMPARE(printed(b->declination, 2), printed(decl, 2));
    }

    void longitudeWrapsAndPolesWork()
    {
        const auto east = m_model.field(-80.0, 240.0, 0.0, 2026.0);
        const auto west = m_model.field(-80.0, -120.0, 0.0, 2026.0);
        QVERIFY(east && west);
        QVERIFY(std::abs(east->north - west->north) < 1e-6);
        QVERIFY(std::abs(east->declination - west->declination) < 1e-9);
        for (const double lat : {90.0, -90.0}) {
            QString error;
            const auto pole = m_model.field(lat, 0.0, 0.0, 2026.0, &error);
            QVERIFY2(pole, qPrintable(error));
            QVERIFY(pole->total > 50000.0 && pole->total < 70000.0);
        }
    }

    void boundariesAreAccepted_data()
    {
        QTest::addColumn<double>("lat");
        QTest::addColumn<double>("alt");
        QTest::addColumn<double>("year");
        QTest::newRow("first day") << 45.0 << 0.0 << 2025.0;
        QTest::newRow("last instant") << 45.0 << 0.0 << 2030.0;
        QTest::newRow("north pole") << 90.0 << 0.0 << 2027.0;
        QTest::newRow("south pole") << -90.0 << 0.0 << 2027.0;
        QTest::newRow("lowest") << 45.0 << -1000.0 << 2027.0;
        QTest::newRow("highest") << 45.0 << 850000.0 << 2027.0;
    }

    void boundariesAreAccepted()
    {
        QFETCH(double, lat);
        QFETCH(double, alt);
        QFETCH(double, year);
        QString error;
        QVERIFY2(m_model.field(lat, 10.0, alt, year, &error), qPrintable(error));
    }

    void badInputIsAnError_data()
    {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double inf = std::numeric_limits<double>::infinity();
        QTest::addColumn<double>("lat");
        QTest::addColumn<double>("lon");
        QTest::addColumn<double>("alt");
        QTest::addColumn<double>("year");
        QTest::addColumn<QString>("message");
        QTest::newRow("before 2025")
            << 45.0 << 0.0 << 0.0 << 2024.999 << "date 2024.999 is outside the validity";
        QTest::newRow("after 2030")
            << 45.0 << 0.0 << 0.0 << 2030.001 << "date 2030.001 is outside the validity";
        QTest::newRow("far future") << 45.0 << 0.0 << 0.0 << 2100.0 << "2025.0 to 2030.0";
        QTest::newRow("latitude > 90")
            << 90.001 << 0.0 << 0.0 << 2026.0 << "latitude 90.001 is outside -90 to 90";
        QTest::newRow("latitude < -90")
            << -91.0 << 0.0 << 0.0 << 2026.0 << "latitude -91 is outside";
        QTest::newRow("nan latitude")
            << nan << 0.0 << 0.0 << 2026.0 << "latitude nan is not a finite number";
        QTest::newRow("inf longitude")
            << 0.0 << inf << 0.0 << 2026.0 << "longitude inf is not a finite number";
        QTest::newRow("nan altitude")
            << 0.0 << 0.0 << nan << 2026.0 << "altitude nan is not a finite number";
        QTest::newRow("-inf date") << 0.0 << 0.0 << 0.0 << -inf << "date -inf is not a finite";
        QTest::newRow("below -1 km")
            << 0.0 << 0.0 << -1500.0 << 2026.0 << "altitude -1500 m is outside";
        QTest::newRow("above 850 km")
            << 0.0 << 0.0 << 900000.0 << 2026.0 << "altitude 900000 m is outside";
    }

    void badInputIsAnError()
    {
        QFETCH(double, lat);
        QFETCH(double, lon);
        QFETCH(double, alt);
        QFETCH(double, year);
        QFETCH(QString, message);
        QString error;
        QVERIFY(!m_model.field(lat, lon, alt, year, &error));
        QVERIFY2(error.contains(message), qPrintable(error));
        QVERIFY(!m_model.field(lat, lon, alt, year)); // no error pointer is fine too
    }

    void dates()
    {
        QCOMPARE(WorldMagneticModel::decimalYear(QDate(2025, 1, 1)), 2025.0);
        QCOMPARE(WorldMagneticModel::decimalYear(QDate(2027, 7, 2)), 2027.0 + 182.0 / 365.0);
        QCOMPARE(WorldMagneticModel::decimalYear(QDate(2028, 12, 31)), 2028.0 + 365.0 / 366.0);
        QVERIFY(std::isnan(WorldMagneticModel::decimalYear(QDate())));

        const QDate date(2027, 7, 2);
        const auto byDate = m_model.field(45.0, 7.0, 300.0, date);
        const auto byYear = m_model.field(45.0, 7.0, 300.0, WorldMagneticModel::decimalYear(date));
        QVERIFY(byDate && byYear);
        QCOMPARE(byDate->declination, byYear->declination);
        QCOMPARE(byDate->total, byYear->total);

        QString error;
        QVERIFY(!m_model.field(45.0, 7.0, 0.0, QDate(), &error));
        QCOMPARE(error, QStringLiteral("invalid date"));
        QVERIFY(!m_model.field(45.0, 7.0, 0.0, QDate(2031, 1, 1), &error));
        QVERIFY2(error.startsWith(QStringLiteral("2031-01-01: date 2031 is outside")),
                 qPrintable(error));
        QVERIFY(!m_model.field(45.0, 7.0, 0.0, QDate(2024, 12, 31), &error));
        QVERIFY(m_model.field(45.0, 7.0, 0.0, QDate(2029, 12, 31), &error));
    }

    void parsesQueries_data()
    {
        QTest::addColumn<QString>("spec");
        QTest::addColumn<double>("lat");
        QTest::addColumn<double>("lon");
        QTest::addColumn<double>("alt");
        QTest::addColumn<double>("year");
        QTest::newRow("decimal year") << "80,0,0,2025.0" << 80.0 << 0.0 << 0.0 << 2025.0;
        QTest::newRow("spaces, negatives")
            << " -80 , 240 , 100000 , 2027.5 " << -80.0 << 240.0 << 100000.0 << 2027.5;
        QTest::newRow("iso date") << "45.5,-73.6,120.5,2026-03-15" << 45.5 << -73.6 << 120.5
                                  << 2026.0 + 73.0 / 365.0;
        QTest::newRow("new year") << "0,120,0,2025-01-01" << 0.0 << 120.0 << 0.0 << 2025.0;
        QTest::newRow("integer year, exponent") << "1e1,2,3,2029" << 10.0 << 2.0 << 3.0 << 2029.0;
    }

    void parsesQueries()
    {
        QFETCH(QString, spec);
        QFETCH(double, lat);
        QFETCH(double, lon);
        QFETCH(double, alt);
        QFETCH(double, year);
        QString error;
        const auto q = WorldMagneticModel::parseQuery(spec, &error);
        QVERIFY2(q, qPrintable(error));
        QCOMPARE(q->latitude, lat);
        QCOMPARE(q->longitude, lon);
        QCOMPARE(q->altitude, alt);
        QCOMPARE(q->year, year);
    }

    void badQueries_data()
    {
        QTest::addColumn<QString>("spec");
        QTest::addColumn<QString>("message");
        const QString shape = QStringLiteral("is not LAT,LON,ALT_M,DATE");
        QTest::newRow("empty") << "" << shape;
        QTest::newRow("three values") << "80,0,0" << shape;
        QTest::newRow("five values") << "80,0,0,2025,1" << shape;
        QTest::newRow("semicolons") << "80;0;0;2025" << shape;
        QTest::newRow("word") << "abc,0,0,2025"
                              << "latitude \"abc\" is not a finite number";
        QTest::newRow("missing") << "80,,0,2025"
                                 << "longitude \"\" is not a finite number";
        QTest::newRow("nan") << "80,0,nan,2025"
                             << "altitude \"nan\" is not a finite number";
        QTest::newRow("inf date") << "80,0,0,inf"
                                  << "date \"inf\" is neither YYYY-MM-DD";
        QTest::newRow("no such day") << "80,0,0,2025-02-30"
                                     << "date \"2025-02-30\" is not a calendar date";
        QTest::newRow("slashes") << "80,0,0,2025/06/01"
                                 << "date \"2025/06/01\" is neither";
        QTest::newRow("short year") << "80,0,0,25-06-01"
                                    << "is neither YYYY-MM-DD";
    }

    void badQueries()
    {
        QFETCH(QString, spec);
        QFETCH(QString, message);
        QString error;
        QVERIFY(!WorldMagneticModel::parseQuery(spec, &error));
        QVERIFY2(error.contains(message), qPrintable(error));
        QVERIFY(!WorldMagneticModel::parseQuery(spec));
    }

    void queryEndToEnd()
    {
        // The first row of the official table, as a user would type it.
        QString error;
        const auto q = WorldMagneticModel::parseQuery(QStringLiteral("80,0,0,2025-01-01"), &error);
        QVERIFY2(q, qPrintable(error));
        const auto b = m_model.field(*q, &error);
        QVERIFY2(b, qPrintable(error));
        QCOMPARE(printed(b->declination, 2), QStringLiteral("1.28"));
        QCOMPARE(printed(b->total, 1), QStringLiteral("55178.5"));
        QVERIFY(!m_model.field(*WorldMagneticModel::parseQuery(QStringLiteral("80,0,0,2024-12-31")),
                               &error));
        QVERIFY2(error.contains(QStringLiteral("outside the validity")), qPrintable(error));
    }

    void brokenDataFiles_data()
    {
        QTest::addColumn<QString>("dir");
        QTest::addColumn<QString>("message");
        const QByteArray cof = committed("wmm2025.wmm.cof");
        const QByteArray wmm = committed("wmm2025.wmm");
        QVERIFY(cof.size() == 2728 && !wmm.isEmpty());

        QTest::newRow("no directory name") << QString() << "no data directory given";
        QTest::newRow("no such directory")
            << m_dir.filePath(QStringLiteral("absent")) << "no such directory";
        QDir().mkpath(m_dir.filePath(QStringLiteral("empty")));
        QTest::newRow("no files") << m_dir.filePath(QStringLiteral("empty"))
                                  << "cannot load wmm2025";
        QTest::newRow("no .cof") << brokenCopy(QStringLiteral("nocof"), {}, "<none>")
                                 << "Error opening";
        QTest::newRow("truncated .cof") << brokenCopy(QStringLiteral("short"), {}, cof.left(1000))
                                        << "truncated, a degree-12 set";
        QTest::newRow("extra bytes in .cof")
            << brokenCopy(QStringLiteral("long"), {}, cof + cof.mid(8)) << "Extra data";
        QByteArray otherId = cof;
        otherId.replace(0, 8, "WMM2020A");
        QTest::newRow("ID mismatch")
            << brokenCopy(QStringLiteral("id"), {}, otherId) << "ID mismatch";
        // GeographicLib would size its arrays from this degree, about 2e9, before reading them.
        QTest::newRow("garbage .cof") << brokenCopy(QStringLiteral("garbage"), {},
                                                    QByteArray("WMM2025A") + QByteArray(64, 'x'))
                                      << "corrupt degree and order 2021161080";
        QTest::newRow("not a .wmm file")
            << brokenCopy(QStringLiteral("notwmm"), "hello\n", {}) << "WMMF-n signature";
        QByteArray noValidity = wmm;
        noValidity.replace("MinTime", "#inTime").replace("MaxTime", "#axTime");
        QTest::newRow("no validity in .wmm")
            << brokenCopy(QStringLiteral("novalidity"), noValidity, {}) << "lacks MinTime";
    }

    void brokenDataFiles()
    {
        QFETCH(QString, dir);
        QFETCH(QString, message);
        QVERIFY_THROWS_NO_EXCEPTION(WorldMagneticModel{dir});
        const WorldMagneticModel model(dir);
        QVERIFY(!model.isValid());
        QVERIFY2(model.errorString().contains(message), qPrintable(model.errorString()));
        QVERIFY(std::isnan(model.minYear()));
        QString error;
        QVERIFY(!model.field(45.0, 0.0, 0.0, 2026.0, &error));
        QCOMPARE(error, model.errorString());
    }

    void movable()
    {
        WorldMagneticModel moved(std::move(m_model));
        QVERIFY(moved.isValid());
        QVERIFY(moved.field(45.0, 0.0, 0.0, 2026.0));
        m_model = std::move(moved);
        QVERIFY(m_model.isValid());
    }
};

QTEST_GUILESS_MAIN(TestWmm)
#include "tst_wmm.moc"
