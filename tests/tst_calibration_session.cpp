// The session object without a window: the sessions folder (flight recorder), "unsaved" as one
// property, a failed connect that changes nothing, and the samples a finished session's figures
// are of — what the window and `magbench-cli demo` both drive.
#include "calibration/BenchController.h"
#include "calibration/CalibrationSession.h"
#include "history/SessionStore.h"
#include "io/RecordingCsv.h"
#include "sim/Simulator.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace magbench;

namespace {

void writeFile(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(bytes);
}

CollectionOptions knownField()
{
    CollectionOptions o;
    o.calibration.fit.fieldNt = 50000.0;
    return o;
}

} // namespace

class TestCalibrationSession : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;

private Q_SLOTS:
    void theStoreKeepsEverySessionAndPrunesOnlySavedOnes()
    {
        const SessionStore store(m_dir.filePath("prune"));
        QString error;
        const QDateTime t0 = QDateTime::fromString("2026-12-01T10:00:00Z", Qt::ISODate);
        QStringList csv;
        for (int i = 0; i < 4; ++i) {
            csv << store.create(i == 3 ? "simulated" : "/dev/ttyUSB0", t0.addSecs(60 * i), &error);
            QVERIFY2(!csv.back().isEmpty(), qPrintable(error));
            writeFile(csv.back(), QByteArray(100000, 'x')); // 100 kB each
        }
        // Two in the same second get folders of their own.
        const QString twin = store.create("simulated", t0, &error);
        QVERIFY(!twin.isEmpty() &&
                QFileInfo(twin).absolutePath() != QFileInfo(csv[0]).absolutePath());
        QVERIFY(QDir(QFileInfo(twin).absolutePath()).removeRecursively());

        auto sessions = store.list();
        QCOMPARE(sessions.size(), std::size_t(4));
        QCOMPARE(sessions.front().csvPath, csv[3]); // newest first
        QCOMPARE(sessions.front().source, QString("simulated"));
        QVERIFY(!sessions.front().saved());
        QVERIFY(sessions.front().bytes >= 100000);
        // Sessions 0 and 2 saved; 0 is the oldest.
        QVERIFY(store.markSaved(csv[0], m_dir.filePath("a.json"), "SN-1", &error));
        QVERIFY(store.markSaved(csv[2], m_dir.filePath("c.json"), "SN-3", &error));
        QCOMPARE(store.find(csv[2])->sensorId, QString("SN-3"));
        QVERIFY(store.find(csv[2])->saved());
        QVERIFY(!store.find(m_dir.filePath("elsewhere/session.csv")));
        // A limit of 250 kB: the oldest saved goes first, then the next saved; no unsaved one.
        PruneResult r = store.prune(250000, csv[3]);
        QVERIFY2(r.removed.size() == 2,
                 qPrintable(r.removed.join(" ") + " " + QString::number(r.totalBytes)));
        QCOMPARE(r.removed[0], QFileInfo(csv[0]).absolutePath());
        QCOMPARE(r.removed[1], QFileInfo(csv[2]).absolutePath());
        QVERIFY(QFile::exists(csv[1]) && QFile::exists(csv[3]));
        QCOMPARE(r.unsavedOverLimit, 0);
        QVERIFY(r.totalBytes <= 250000);
        // Nothing more to remove, however low the limit: said, as one unsaved session over it
        // (3 is the one being recorded).
        r = store.prune(1, csv[3]);
        QVERIFY(r.removed.isEmpty());
        QCOMPARE(r.unsavedOverLimit, 1);
        QVERIFY(QFile::exists(csv[1]));
        // remove() takes only a session of the store.
        StoredSession outside;
        outside.folder = m_dir.path();
        QVERIFY(!store.remove(outside, &error));
        QVERIFY(error.contains("not a session of the store"));
        QVERIFY(QDir(m_dir.path()).exists());
        QVERIFY2(store.remove(*store.find(csv[1]), &error), qPrintable(error));
        QVERIFY(!QFile::exists(csv[1]));
    }

    void aChecksumCoversTheBytesItSays()
    {
        const QString path = m_dir.filePath("sum.csv");
        writeFile(path, "t,x,y,z\n1,2,3,4\n5,6,7,8\n");
        QString error;
        const QString whole = fileSha256(path, -1, &error);
        QCOMPARE(whole, QString::fromLatin1(QCryptographicHash::hash("t,x,y,z\n1,2,3,4\n5,6,7,8\n",
                                                                     QCryptographicHash::Sha256)
                                                .toHex()));
        QCOMPARE(fileSha256(path, 16, &error),
                 QString::fromLatin1(
                     QCryptographicHash::hash("t,x,y,z\n1,2,3,4\n", QCryptographicHash::Sha256)
                         .toHex()));
        QVERIFY(fileSha256(path, 1000, &error).isEmpty());
        QVERIFY(error.contains("shorter"));
        QVERIFY(fileSha256(m_dir.filePath("none.csv"), -1, &error).isEmpty());
    }

    void unsavedIsOneProperty()
    {
        CalibrationSession none;
        QVERIFY(!none.unsaved());
        CalibrationSession live = CalibrationSession::live(
            CalibrationSession::Source::Port, "/dev/ttyUSB0", knownField(), "/x/session.csv");
        QVERIFY(!live.unsaved()); // nothing collected yet
        live.collection().addSample(0.0, Eigen::Vector3d(50000, 0, 0));
        QVERIFY(live.unsaved()); // a collection, not a calibration
        QVERIFY(live.unsavedText().contains("no calibration yet"));
        QVERIFY2(live.unsavedText().contains("session folder"), qPrintable(live.unsavedText()));
        live.markSaved("/p.json", "SN-1");
        QVERIFY(!live.unsaved());
        live.calibrationChanged(); // a refit after the save: that one is not saved
        QVERIFY(live.unsaved());
        QVERIFY(!live.writtenUnsaved());
        WriteBackResult nothing; // not sent (the link went first): nothing changed
        nothing.message = "Not written";
        live.markWritten("/dev/ttyUSB0", nothing);
        QVERIFY(!live.writtenUnsaved());
        QVERIFY(live.lastWrite() && !live.lastWrite()->confirmed);
        WriteBackResult confirmed;
        confirmed.confirmed = true;
        confirmed.attempts = 1;
        confirmed.message = "Confirmed";
        live.markWritten("/dev/ttyUSB0", confirmed);
        QVERIFY(live.writtenUnsaved());
        QVERIFY2(live.unsavedText().contains("written into the device on /dev/ttyUSB0"),
                 qPrintable(live.unsavedText()));
        live.markSaved("/p2.json", "SN-1");
        QVERIFY(!live.writtenUnsaved());
        QCOMPARE(live.savedPath(), QString("/p2.json"));
        // A live session whose raw data could not be recorded says it is gone with it.
        CalibrationSession bare =
            CalibrationSession::live(CalibrationSession::Source::Port, "p", knownField(), {});
        bare.collection().addSample(0.0, Eigen::Vector3d(50000, 0, 0));
        QVERIFY(bare.unsavedText().contains("not recorded"));
        QString error;
        QVERIFY(!bare.samples(1, &error));
        QVERIFY(error.contains("not recorded"));
    }

    void aPortThatIsNotThereChangesNothing()
    {
        BenchController bench(knownField());
        bench.setSessionStore(m_dir.filePath("none"), 0);
        VirtualDeviceConfig c = BenchController::simulatedBench(500.0, 4.0);
        QString error;
        QVERIFY2(bench.connectSimulated(c, &error), qPrintable(error));
        QTRY_VERIFY_WITH_TIMEOUT(bench.collection().accepted() > 40, 20000);
        QVERIFY(bench.finishNow());
        const CalibrationResult* before = bench.work().result();
        QVERIFY(before);
        const int accepted = bench.collection().accepted();
        const QString recording = bench.work().recordingPath();
        QSignalSpy started(&bench, &BenchController::sessionStarted);
        for (const QString port : {QString("/dev/ttyUSB-magbench-none"), QString("ttyNone0"),
                                   QString(""), m_dir.path()}) {
            SessionOptions o;
            o.serial.port = port;
            QVERIFY(!bench.connectPort(o, &error));
            QVERIFY2(error.contains("no such port") || error.contains("No port given") ||
                         error.contains("not a port"),
                     qPrintable(error));
        }
        QCOMPARE(started.count(), 0);
        QCOMPARE(bench.work().result(), before); // the same session, the same fit
        QCOMPARE(bench.collection().accepted(), accepted);
        QCOMPARE(bench.work().recordingPath(), recording);
        QCOMPARE(bench.source(), BenchController::Source::Simulated);
        QCOMPARE(bench.sessionStore()->list().size(), std::size_t(1)); // no folder for nothing
    }

    void aFinishedSessionIsItsRecordedSamples()
    {
        BenchController bench(knownField());
        const QString root = m_dir.filePath("kept");
        bench.setSessionStore(root, 0);
        QString error;
        QVERIFY2(bench.connectSimulated(BenchController::simulatedBench(500.0, 4.0), &error),
                 qPrintable(error));
        const QString first = bench.work().recordingPath();
        QVERIFY2(first.startsWith(root) && first.endsWith("/session.csv"), qPrintable(first));
        QCOMPARE(bench.work().origin(), CalibrationSession::Origin::Live);
        QTRY_VERIFY_WITH_TIMEOUT(bench.stopped(), 90000); // every gate passes
        QVERIFY(bench.work().final() && !bench.work().finishedOnRequest());
        QVERIFY(bench.work().unsaved());
        const long long atFinish = *bench.work().recordedAtFinish();
        QVERIFY(atFinish > 100);
        QTest::qWait(500); // the stream goes on after the finish; the recording too
        const long long now = bench.recordedNow();
        QVERIFY(now > atFinish);
        // Its figures are of the rows up to the finish, as the file has them.
        const auto samples = bench.work().samples(now, &error);
        QVERIFY2(samples, qPrintable(error));
        QCOMPARE(samples->size(), static_cast<int>(atFinish));
        QCOMPARE(samples->time.size(), std::size_t(atFinish));
        const auto file = recordingcsv::read(first, recordingcsv::Reference::Optional, &error);
        QVERIFY(file && file->size() >= now);
        QCOMPARE(samples->output[10], file->output[10]);
        // The profile names them by checksum: the header and those rows.
        auto profile = bench.work().profile("SN-7", "A. Technician", "given", &error);
        QVERIFY2(profile, qPrintable(error));
        QVERIFY2(bench.work().sealRecording(&*profile, now, &error), qPrintable(error));
        QCOMPARE(profile->recording, first);
        QCOMPARE(profile->recordingSamples, atFinish);
        QCOMPARE(profile->recordingSha256, fileSha256(first, profile->recordingBytes, &error));
        QFile csv(first);
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QByteArray head = csv.read(profile->recordingBytes);
        QCOMPARE(head.count('\n'), static_cast<qsizetype>(atFinish + 1));
        // It survives a save and a load.
        const QString path = m_dir.filePath("sealed.json");
        QVERIFY(profile->save(path, &error));
        const auto loaded = CalibrationProfile::load(path, &error);
        QVERIFY2(loaded, qPrintable(error));
        QCOMPARE(loaded->recordingSha256, profile->recordingSha256);
        QCOMPARE(loaded->recordingBytes, profile->recordingBytes);
        QCOMPARE(loaded->recordingSamples, atFinish);
        // A restart is a new session: a folder of its own, the last one's file complete.
        bench.restartCollection();
        const QString second = bench.work().recordingPath();
        QVERIFY(second != first && second.startsWith(root));
        QTRY_VERIFY_WITH_TIMEOUT(QFileInfo(second).size() > 100, 5000);
        const qint64 closed = QFileInfo(first).size();
        QTest::qWait(400);
        QCOMPARE(QFileInfo(first).size(), closed);
        QCOMPARE(SessionStore(root).list().size(), std::size_t(2));
        QVERIFY(QFile::exists(first + ".bytes"));
    }

    void aBadChecksumOrCountIsRefusedOnLoad()
    {
        SimulatorConfig c;
        const Recording sphere = Simulator(c).run(trajectory::sphere(400, 5));
        const CalibrationResult fit = calibrate(sphere.output, knownField().calibration);
        QVERIFY(fit.ok);
        const CalibrationProfile p =
            CalibrationProfile::fromCalibration(fit, InputUnits{}, "SN-1", "given");
        QString error;
        QJsonObject o = p.toJson();
        QVERIFY2(CalibrationProfile::fromJson(o, &error), qPrintable(error));
        o["recording_sha256"] = "not-a-checksum";
        QVERIFY(!CalibrationProfile::fromJson(o, &error));
        QVERIFY2(error.contains("recording_sha256"), qPrintable(error));
        o["recording_sha256"] = QString(64, 'a');
        o["recording_bytes"] = -5;
        QVERIFY(!CalibrationProfile::fromJson(o, &error));
        QVERIFY2(error.contains("recording_bytes"), qPrintable(error));
        o["recording_bytes"] = 1.11111e40; // found by fuzz_profile: no integer holds it
        QVERIFY(!CalibrationProfile::fromJson(o, &error));
        QVERIFY2(error.contains("recording_bytes"), qPrintable(error));
    }
};

QTEST_MAIN(TestCalibrationSession)
#include "tst_calibration_session.moc"
