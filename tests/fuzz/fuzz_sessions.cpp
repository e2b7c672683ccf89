// libFuzzer target: the sessions folder's reader. Any bytes as a session's manifest (session.json)
// and recording (session.csv): listing, finding, marking saved and pruning never crash, list only
// folders of the store, never remove an unsaved session, and a session marked saved is listed as
// saved; the recording's rows read back as the session's samples, or give a message.
//
//   build-fuzz/bin/fuzz_sessions tests/fuzz/corpus/sessions -max_total_time=60

#include "FuzzSupport.h"

#include "calibration/CalibrationSession.h"
#include "history/SessionStore.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>

using namespace magbench;
using fuzzsupport::require;

namespace {

void write(const QString& path, QByteArrayView bytes)
{
    QFile f(path);
    if (f.open(QIODevice::WriteOnly | QIODevice::Truncate))
        f.write(bytes.data(), bytes.size());
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static QTemporaryDir dir;
    const fuzzsupport::Input in(data, size, 3);
    // The payload split in two where the fuzzer says: the manifest, then the recording.
    const qsizetype cut = in.payload.empty() ? 0 : (in.choices[0] * in.payload.size()) / 255;
    const QByteArrayView manifest = in.payload.first(cut), csv = in.payload.sliced(cut);
    const QString root = dir.filePath(QStringLiteral("store"));
    QDir(root).removeRecursively();
    QDir().mkpath(root + QStringLiteral("/s1"));
    const QString folder = root + QStringLiteral("/s1");
    write(folder + QStringLiteral("/session.json"), manifest);
    write(folder + QStringLiteral("/session.csv"), csv);

    const SessionStore store(root);
    const auto listed = store.list();
    require(listed.size() <= 1, "a session listed that is not a folder of the store");
    for (const StoredSession& s : listed)
        require(s.csvPath.endsWith(QStringLiteral("/session.csv")), "a recording elsewhere");
    const auto found = store.find(folder + QStringLiteral("/session.csv"));
    require(found.has_value() == !listed.empty(), "found and listed disagree");
    QString error;
    if (found && (in.choices[1] & 1)) {
        const bool marked = store.markSaved(found->csvPath, dir.filePath("p.json"), "SN", &error);
        require(!marked || store.find(found->csvPath)->saved(), "marked saved, listed unsaved");
    }
    const bool savedNow = found && store.find(found->csvPath) && store.find(found->csvPath)->saved();
    const PruneResult pruned = store.prune(1 + in.choices[2]);
    if (!savedNow)
        require(QDir(folder).exists() || listed.empty(), "an unsaved session was removed");
    // The recording read back as a live session's samples, its rows cut where it finished.
    if (QFile::exists(folder + QStringLiteral("/session.csv"))) {
        CalibrationSession live = CalibrationSession::live(
            CalibrationSession::Source::Port, QStringLiteral("p"), CollectionOptions{},
            folder + QStringLiteral("/session.csv"));
        live.finish(false, 1 + in.choices[2]);
        if (const auto samples = live.samples(0, &error))
            require(samples->size() <= 1 + in.choices[2], "more samples than it finished with");
        else
            require(!error.isEmpty(), "no samples and no message");
    }
    (void)pruned;
    return 0;
}
