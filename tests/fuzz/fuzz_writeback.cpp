// libFuzzer target: the rule that says a write-back is confirmed (EchoVerdict, which the writer
// of magbench-cli write and of the window both use). The fuzzer writes a device's side of the
// conversation: the echo of what was sent, of what was held before, of either with one number
// changed or missing, sample lines, line noise and its own raw bytes, in any order, cut into
// reads anywhere, through the real MotionCal decoder. After every read the verdict must equal
// "the latest Cal1: and the latest Cal2: both repeat what was sent"; an exact echo of the sent
// packet's line always repeats it, a changed number never does.
//
//   build-fuzz/bin/fuzz_writeback tests/fuzz/corpus/writeback -max_total_time=60

#include "FuzzSupport.h"

#include "device/CalibrationPacket.h"
#include "device/CalibrationWriter.h"
#include "device/MotionCalDecoder.h"

#include <QSet>

#include <optional>

using namespace magbench;
using fuzzsupport::require;

namespace {

/// A packet whose numbers come from the fuzzer (finite, within what the firmware prints).
CalibrationPacket packetFrom(const std::vector<std::uint8_t>& c, std::size_t at)
{
    CalibrationPacket p;
    auto v = [&](std::size_t i, double scale) {
        const int raw = static_cast<std::int8_t>(c[(at + i) % c.size()]);
        return static_cast<float>(raw * scale);
    };
    for (int i = 0; i < 3; ++i) {
        p.accelOffsets[i] = v(i, 0.01);
        p.gyroOffsets[i] = v(3 + i, 0.1);
        p.hardIron[i] = v(6 + i, 0.37);
    }
    p.field = 20.0f + std::abs(v(9, 0.3));
    for (int i = 0; i < 3; ++i)
        p.invW[i] = 1.0f + v(10 + i, 0.002);
    for (int i = 3; i < 6; ++i)
        p.invW[i] = v(10 + i, 0.0007);
    return p;
}

/// A line with number `index` moved by far more than its printed decimals, or dropped.
QByteArray changed(const CalibrationPacket& p, bool cal1, int index, bool drop)
{
    const QByteArray line = cal1 ? p.cal1Line() : p.cal2Line();
    QList<QByteArray> numbers = line.sliced(5, line.size() - 7).split(',');
    const int i = index % static_cast<int>(numbers.size());
    if (drop) {
        numbers.removeAt(i);
    } else {
        const double step = cal1 ? 0.01 : 0.001; // 20 × the tolerance of 3 / 4 decimals
        numbers[i] = CalibrationPacket::arduinoFloat(numbers[i].toDouble() + step, cal1 ? 3 : 4);
    }
    return line.first(5) + numbers.join(',') + "\r\n";
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const fuzzsupport::Input in(data, size, 32);
    const CalibrationPacket sent = packetFrom(in.choices, 0);
    const CalibrationPacket old = packetFrom(in.choices, 16);
    const bool oldDiffers1 = old.cal1Line() != sent.cal1Line();
    const bool oldDiffers2 = old.cal2Line() != sent.cal2Line();

    // The device's side: each payload byte an instruction, some followed by an argument.
    QByteArray stream;
    QSet<QString> mustNot; ///< lines that must never repeat what was sent
    const QByteArrayView ops = in.payload;
    for (qsizetype i = 0; i < ops.size(); ++i) {
        const auto op = static_cast<std::uint8_t>(ops[i]);
        const int arg = i + 1 < ops.size() ? static_cast<std::uint8_t>(ops[i + 1]) : 0;
        QByteArray line;
        switch (op % 12) {
        case 0:
            line = sent.cal1Line();
            break;
        case 1:
            line = sent.cal2Line();
            break;
        case 2:
            line = old.cal1Line();
            break;
        case 3:
            line = old.cal2Line();
            break;
        case 4:
        case 5:
        case 6:
        case 7:
            line = changed(sent, op % 2 == 0, arg, op % 12 >= 6);
            mustNot.insert(QString::fromLatin1(line.first(line.size() - 2)));
            ++i;
            break;
        case 8:
            line = "Raw:12,-3,4,100,200,-300,15,25,35\r\n";
            break;
        case 9: // line noise that never makes a line end
            line = QByteArray(1 + arg % 40, static_cast<char>(0x80 | (arg & 0x7f)));
            ++i;
            break;
        default: { // the fuzzer's own bytes up to a line end, as they come
            const qsizetype end = std::min<qsizetype>(ops.size(), i + 1 + arg % 64);
            line = QByteArray(ops.sliced(i + 1, end - i - 1).data(), end - i - 1) + "\r\n";
            i = end - 1;
            break;
        }
        }
        stream += line;
    }
    const QString sent1 = QString::fromLatin1(sent.cal1Line().chopped(2));
    const QString sent2 = QString::fromLatin1(sent.cal2Line().chopped(2));

    // Read in pieces cut where the fuzzer says; the verdict checked after each read.
    MotionCalDecoder decoder;
    EchoVerdict verdict(sent);
    std::optional<DeviceEvent> latest1, latest2;
    const qsizetype n = stream.size();
    std::vector<qsizetype> cuts;
    for (int k = 0; k < 6; ++k)
        cuts.push_back(n * in.choice(static_cast<std::size_t>(26 + k)) / 255);
    cuts.push_back(n);
    std::sort(cuts.begin(), cuts.end());
    qsizetype from = 0;
    for (const qsizetype to : cuts) {
        std::vector<DecodedSample> samples;
        std::vector<DeviceEvent> events;
        decoder.feed(QByteArrayView(stream).sliced(from, to - from), samples, events);
        from = to;
        for (const DeviceEvent& e : events) {
            const bool isCal =
                e.kind == DeviceEvent::Kind::Cal1 || e.kind == DeviceEvent::Kind::Cal2;
            require(verdict.hear(e) == isCal, "hear() takes exactly the Cal1:/Cal2: lines");
            if (e.kind == DeviceEvent::Kind::Cal1)
                latest1 = e;
            if (e.kind == DeviceEvent::Kind::Cal2)
                latest2 = e;
        }
        const bool expected = latest1 && latest2 && echoLineConfirms(sent, *latest1) &&
                              echoLineConfirms(sent, *latest2);
        require(verdict.confirmed() == expected,
                "confirmed exactly when the latest Cal1: and the latest Cal2: both match");
        const std::pair<const std::optional<DeviceEvent>*, const EchoVerdict::Line*> kinds[] = {
            {&latest1, &verdict.cal1()}, {&latest2, &verdict.cal2()}};
        for (const auto& [latest, line] : kinds) {
            if (!*latest)
                continue;
            const QString text = (*latest)->text;
            if (text == sent1 || text == sent2)
                require(line->matches, "an exact echo of what was sent repeats it");
            if (mustNot.contains(text))
                require(!line->matches, "a changed or missing number never repeats it");
        }
    }
    require(!verdict.confirmed() || (verdict.cal1().count > 0 && verdict.cal2().count > 0),
            "nothing confirmed without both lines");
    return 0;
}
