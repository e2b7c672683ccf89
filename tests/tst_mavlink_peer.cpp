// MagBench's MAVLink codec (core/device/Mavlink.h) against an independent one: node-mavlink with
// mavlink-mappings' minimal and common dialects, run by node as tests/mavlink-peer/peer.mjs
// (issue 25). For each of the 14 messages MagBench has a struct for (SCALED_IMU, SCALED_IMU2 and
// SCALED_IMU3 share one), random instances over the fields' whole ranges, random sender and
// sequence, as v1 and v2 frames:
//   (a) MagBench encodes, node-mavlink decodes: every field equal (floats to their bits);
//   (b) node-mavlink encodes the same fields: its bytes equal MagBench's encodeFrame byte for
//       byte, and MagBench's Parser and parse() read them back to the same struct; all of a
//       message's node frames are also fed to one Parser as one stream cut at random points.
// node-mavlink's two known departures from the specification and its float limit are spelled out
// in MavlinkPeerSupport.h (nodeFrameFor, throughJs) and counted in the table.
#include "MavlinkPeerSupport.h"
#include "MavlinkPeerTraits.h"

#include <QFileInfo>
#include <QStandardPaths>
#include <QTest>

using namespace magbench::mavlink;
using namespace mavlinkpeer;

namespace {

constexpr int kInstances = 1000; // random instances per message, each sent as v1 and as v2

/// What one message's run counted: frames checked in each direction and version, and how many
/// met each of node-mavlink's known differences.
struct Row
{
    QString name;
    int toNode[2] = {0, 0};   ///< (a) MagBench -> node, v1 / v2
    int fromNode[2] = {0, 0}; ///< (b) node -> MagBench (bytes and Parser), v1 / v2
    int stream = 0;           ///< node's frames read back from one stream cut at random
    int v1Extensions = 0, v2Empty = 0, signallingNan = 0;
    int failed = 0;
};

struct Case
{
    std::uint8_t sysid, compid, seq;
    int version;
};

QString hexOf(const QByteArray& b)
{
    return QString::fromLatin1(b.toHex(' '));
}

template <class M>
void checkMessage(Peer& peer, const char* name, std::uint32_t id, std::uint64_t seed, Row& row,
                  QStringList& failures)
{
    using T = Traits<M>;
    row.name = QString::fromLatin1(name);
    auto fail = [&](const QString& what) {
        ++row.failed;
        if (failures.size() < 40)
            failures << QStringLiteral("%1: %2").arg(row.name, what);
    };
    const MessageInfo* info = messageInfo(id);
    if (!info) {
        fail(QStringLiteral("messageInfo(%1) is null").arg(id));
        return;
    }
    if (QString::fromLatin1(info->name) != row.name)
        fail(QStringLiteral("messageInfo(%1) names it %2").arg(id).arg(info->name));

    Gen g(seed), zero(0, true);
    std::vector<M> messages;
    std::vector<Case> cases;
    for (int i = 0; i <= kInstances; ++i) {
        const M m = i == 0 ? T::random(zero, id) : T::random(g, id); // the first: all zeros
        for (int version : {1, 2}) {
            if (version == 1 && id > 255)
                continue;
            messages.push_back(m);
            cases.push_back({g.integer<std::uint8_t>(), g.integer<std::uint8_t>(),
                             g.integer<std::uint8_t>(), version});
        }
    }

    std::vector<QJsonObject> requests;
    std::vector<QByteArray> ours;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Case& c = cases[i];
        ours.push_back(encodeFrame(frameOf(messages[i], c.sysid, c.compid, c.seq, c.version)));
        requests.push_back({{"op", "decode"}, {"hex", QString::fromLatin1(ours.back().toHex())}});
        requests.push_back({{"op", "encode"},
                            {"message", row.name},
                            {"fields", T::json(messages[i])},
                            {"sysid", c.sysid},
                            {"compid", c.compid},
                            {"seq", c.seq},
                            {"version", c.version}});
    }
    std::vector<QJsonObject> answers;
    QString error;
    if (!peer.ask(requests, answers, &error)) {
        fail(error);
        return;
    }

    QByteArray stream;
    std::vector<M> streamed;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Case& c = cases[i];
        const M& m = messages[i];
        const int v = c.version - 1;
        const QString which = QStringLiteral("v%1 #%2 sys %3 comp %4 seq %5")
                                  .arg(c.version)
                                  .arg(i / 2)
                                  .arg(c.sysid)
                                  .arg(c.compid)
                                  .arg(c.seq);
        if (!fieldDiff(T::json(m), T::json(T::js(m))).isEmpty()) { // a signalling NaN in it
            ++row.signallingNan;
            // node-mavlink cannot witness that MagBench keeps a signalling NaN's bits (it quiets
            // them itself, see throughJs), so that much is checked against the struct alone.
            if (m.payload() == T::js(m).payload() || !(T::parse(id, m.payload()) == m))
                fail(which + QStringLiteral(": a signalling NaN lost its bits in MagBench's "
                                            "payload() or parse()"));
        }

        // (a) MagBench's frame, read by node-mavlink.
        const QJsonObject& a = answers[2 * i];
        const QByteArray& mine = ours[i];
        if (mine.isEmpty()) {
            fail(which + QStringLiteral(": encodeFrame() returned nothing"));
        } else if (a.contains(QStringLiteral("error"))) {
            fail(which + QStringLiteral(": node-mavlink could not read MagBench's frame (%1): %2")
                             .arg(a.value(QStringLiteral("error")).toString(), hexOf(mine)));
        } else {
            const M expected = T::js(c.version == 1 ? T::v1(m) : m);
            QStringList d =
                fieldDiff(T::json(expected), a.value(QStringLiteral("fields")).toObject());
            const QJsonObject header{
                {"message", row.name},
                {"sysid", c.sysid},
                {"compid", c.compid},
                {"seq", c.seq},
                {"version", c.version},
                {"payloadLength", static_cast<int>(static_cast<std::uint8_t>(mine[1]))},
                {"incompatFlags", 0},
                {"compatFlags", 0}};
            for (auto it = header.begin(); it != header.end(); ++it)
                if (!sameValue(it.value(), a.value(it.key())))
                    d << QStringLiteral("%1: %2 ≠ %3")
                             .arg(it.key(), shown(it.value()), shown(a.value(it.key())));
            if (d.isEmpty())
                ++row.toNode[v];
            else
                fail(which + QStringLiteral(": MagBench -> node-mavlink: ") +
                     d.join(QStringLiteral("; ")) + QStringLiteral(" (frame %1)").arg(hexOf(mine)));
        }

        // (b) node-mavlink's frame of the same fields: bytes, then MagBench's Parser.
        const QJsonObject& b = answers[2 * i + 1];
        if (b.contains(QStringLiteral("error"))) {
            fail(which + QStringLiteral(": node-mavlink could not encode: ") +
                 b.value(QStringLiteral("error")).toString());
            continue;
        }
        const QByteArray theirs =
            QByteArray::fromHex(b.value(QStringLiteral("hex")).toString().toLatin1());
        const M back = T::js(m); // what node-mavlink's frame holds
        int quirk = NoQuirk;
        const QByteArray expectedBytes =
            nodeFrameFor(encodeFrame(frameOf(back, c.sysid, c.compid, c.seq, c.version)),
                         back.payload(), &quirk);
        row.v1Extensions += quirk == V1Extensions;
        row.v2Empty += quirk == V2EmptyPayload;
        QStringList d;
        if (theirs != expectedBytes)
            d << QStringLiteral("bytes differ: node-mavlink %1, expected %2")
                     .arg(hexOf(theirs), hexOf(expectedBytes));
        Parser parser;
        std::vector<Frame> frames;
        parser.feed(theirs, frames);
        if (frames.size() != 1) {
            d << QStringLiteral("MagBench's Parser read %1 frames from node-mavlink's %2 (bad CRC "
                                "%3, unknown ids %4, skipped %5, pending %6)")
                     .arg(frames.size())
                     .arg(hexOf(theirs))
                     .arg(parser.badCrc())
                     .arg(parser.unknownIds())
                     .arg(parser.skippedBytes())
                     .arg(parser.pending());
        } else {
            const Frame& f = frames[0];
            if (f.version != c.version || f.systemId != c.sysid || f.componentId != c.compid ||
                f.sequence != c.seq || f.messageId != id || f.incompatFlags != 0)
                d << QStringLiteral("Parser's header: v%1 sys %2 comp %3 seq %4 id %5 incompat %6")
                         .arg(f.version)
                         .arg(f.systemId)
                         .arg(f.componentId)
                         .arg(f.sequence)
                         .arg(f.messageId)
                         .arg(f.incompatFlags);
            if (f.payload != back.payload())
                d << QStringLiteral("Parser's payload %1, expected %2 (zero-filled)")
                         .arg(hexOf(f.payload), hexOf(back.payload()));
            const M parsed = T::parse(id, f.payload);
            if (!(parsed == back))
                d << QStringLiteral("parse(): ") +
                         fieldDiff(T::json(back), T::json(parsed)).join(QStringLiteral("; "));
        }
        if (d.isEmpty()) {
            ++row.fromNode[v];
            stream += theirs;
            streamed.push_back(back);
        } else {
            fail(which + QStringLiteral(": node-mavlink -> MagBench: ") +
                 d.join(QStringLiteral("; ")));
        }
    }

    // node-mavlink's frames, those read singly, back to back through one Parser in random pieces.
    Gen cuts(seed ^ 0x5eedULL);
    Parser parser;
    std::vector<Frame> frames;
    for (qsizetype at = 0; at < stream.size();) {
        const qsizetype n = std::min<qsizetype>(stream.size() - at, 1 + cuts.below(40));
        parser.feed(QByteArrayView(stream).sliced(at, n), frames);
        at += n;
    }
    if (frames.size() != streamed.size() || parser.pending() != 0 || parser.skippedBytes() != 0) {
        fail(QStringLiteral("one stream of %1 node-mavlink frames: the Parser returned %2 "
                            "(pending %3, skipped %4, bad CRC %5)")
                 .arg(streamed.size())
                 .arg(frames.size())
                 .arg(parser.pending())
                 .arg(parser.skippedBytes())
                 .arg(parser.badCrc()));
    } else {
        for (std::size_t i = 0; i < frames.size(); ++i) {
            if (T::parse(id, frames[i].payload) == streamed[i])
                ++row.stream;
            else
                fail(QStringLiteral("stream frame %1 parsed differently").arg(i));
        }
    }
}

QString peerDir()
{
    return QStringLiteral(MAGBENCH_MAVLINK_PEER_DIR);
}

QString nodeProgram()
{
    const QString configured = QStringLiteral(MAGBENCH_NODE);
    if (QFileInfo(configured).isExecutable())
        return configured;
    for (const char* n : {"node", "nodejs"}) {
        const QString found = QStandardPaths::findExecutable(QString::fromLatin1(n));
        if (!found.isEmpty())
            return found;
    }
    return {};
}

} // namespace

class TestMavlinkPeer : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void everyMessageBothWays();
};

void TestMavlinkPeer::everyMessageBothWays()
{
    const char* install = "run ./run.sh build to install the MAVLink peer (tests/mavlink-peer)";
    const QString node = nodeProgram();
    if (node.isEmpty())
        QFAIL(qPrintable(QStringLiteral("node is not installed: ") + QLatin1String(install)));
    // The versions package.json pins must be the ones installed.
    QFile manifest(peerDir() + QStringLiteral("/package.json"));
    QVERIFY2(manifest.open(QIODevice::ReadOnly), qPrintable(manifest.fileName()));
    const QJsonObject pins = QJsonDocument::fromJson(manifest.readAll())
                                 .object()
                                 .value(QStringLiteral("dependencies"))
                                 .toObject();
    QStringList versions;
    for (const QString& package :
         {QStringLiteral("node-mavlink"), QStringLiteral("mavlink-mappings")}) {
        const QString have =
            installedVersion(peerDir() + QStringLiteral("/node_modules/") + package);
        const QString pinned = pins.value(package).toString();
        if (have.isEmpty() || have != pinned)
            QFAIL(
                qPrintable(QStringLiteral("%1 %2 is pinned, %3 is installed: %4")
                               .arg(package, pinned, have.isEmpty() ? QStringLiteral("none") : have,
                                    QLatin1String(install))));
        versions << package + QLatin1Char(' ') + have;
    }

    Peer peer;
    QString error;
    QVERIFY2(peer.start(node, peerDir(), &error), qPrintable(error));

    std::vector<Row> rows(14);
    QStringList failures;
    int r = 0;
    checkMessage<Heartbeat>(peer, "HEARTBEAT", kHeartbeat, 101, rows[r++], failures);
    checkMessage<ParamRequestRead>(peer, "PARAM_REQUEST_READ", kParamRequestRead, 102, rows[r++],
                                   failures);
    checkMessage<ParamRequestList>(peer, "PARAM_REQUEST_LIST", kParamRequestList, 103, rows[r++],
                                   failures);
    checkMessage<ParamValue>(peer, "PARAM_VALUE", kParamValue, 104, rows[r++], failures);
    checkMessage<ParamSet>(peer, "PARAM_SET", kParamSet, 105, rows[r++], failures);
    checkMessage<ScaledImu>(peer, "SCALED_IMU", kScaledImu, 106, rows[r++], failures);
    checkMessage<ScaledImu>(peer, "SCALED_IMU2", kScaledImu2, 107, rows[r++], failures);
    checkMessage<ScaledImu>(peer, "SCALED_IMU3", kScaledImu3, 108, rows[r++], failures);
    checkMessage<RawImu>(peer, "RAW_IMU", kRawImu, 109, rows[r++], failures);
    checkMessage<HighresImu>(peer, "HIGHRES_IMU", kHighresImu, 110, rows[r++], failures);
    checkMessage<RequestDataStream>(peer, "REQUEST_DATA_STREAM", kRequestDataStream, 111, rows[r++],
                                    failures);
    checkMessage<CommandLong>(peer, "COMMAND_LONG", kCommandLong, 112, rows[r++], failures);
    checkMessage<CommandAck>(peer, "COMMAND_ACK", kCommandAck, 113, rows[r++], failures);
    checkMessage<StatusText>(peer, "STATUSTEXT", kStatusText, 114, rows[r++], failures);

    qInfo("MagBench's MAVLink codec against %s (%d random instances per message + one all-zero, "
          "each as v1 and v2):",
          qPrintable(versions.join(QStringLiteral(", "))), kInstances);
    qInfo("%-20s %9s %9s %9s %9s %7s | %8s %8s %5s %6s", "message", "MB>node1", "MB>node2",
          "node>MB1", "node>MB2", "stream", "v1+ext", "v2 LEN0", "sNaN", "failed");
    Row total;
    for (const Row& row : rows) {
        qInfo("%-20s %9d %9d %9d %9d %7d | %8d %8d %5d %6d", qPrintable(row.name), row.toNode[0],
              row.toNode[1], row.fromNode[0], row.fromNode[1], row.stream, row.v1Extensions,
              row.v2Empty, row.signallingNan, row.failed);
        for (int v = 0; v < 2; ++v) {
            total.toNode[v] += row.toNode[v];
            total.fromNode[v] += row.fromNode[v];
        }
        total.stream += row.stream;
        total.v1Extensions += row.v1Extensions;
        total.v2Empty += row.v2Empty;
        total.signallingNan += row.signallingNan;
        total.failed += row.failed;
    }
    qInfo("%-20s %9d %9d %9d %9d %7d | %8d %8d %5d %6d", "total", total.toNode[0], total.toNode[1],
          total.fromNode[0], total.fromNode[1], total.stream, total.v1Extensions, total.v2Empty,
          total.signallingNan, total.failed);
    qInfo("frames among those that met a known difference (MavlinkPeerSupport.h): v1+ext, "
          "node-mavlink's v1 frame carries the extension fields; v2 LEN0, its all-zero v2 payload "
          "goes out with LEN 0; sNaN, a signalling NaN comes back quiet");
    QVERIFY2(failures.isEmpty(), qPrintable(failures.join(QLatin1Char('\n'))));
}

QTEST_GUILESS_MAIN(TestMavlinkPeer)
#include "tst_mavlink_peer.moc"
