#pragma once

#include "device/LineSplitter.h"
#include "device/Protocol.h"

#include <array>
#include <string>
#include <vector>

namespace magbench {

/// Decodes a Honeywell HMR2300 in either output mode (150 counts per µT).
///
/// ASCII: CR-terminated lines of 27 characters, three 7-character fields at [0:7], [9:16] and
/// [18:25] with sign and thousands comma; other printable lines holding a letter ("OK",
/// "BINARY_ON", the *ddQ setup line) are replies. Binary: 7-byte frames, big-endian int16 x, y,
/// z, then 0x0D. Data bytes can be 0x0D too, so the decoder locks on only where four
/// consecutive frames end in 0x0D (or one, right after a reply, where a frame must start), and
/// relocks the same way after a frame that does not. A reply line ("ASCII_ON\r") is recognised
/// in binary mode too, so that a mode switch can be confirmed.
class Hmr2300Decoder : public Decoder
{
public:
    /// `protocol` is Protocol::Hmr2300Ascii or Protocol::Hmr2300Binary.
    explicit Hmr2300Decoder(Protocol protocol = Protocol::Hmr2300Ascii);

    Protocol protocol() const override { return m_protocol; }
    void feed(QByteArrayView bytes, std::vector<DecodedSample>& samples,
              std::vector<DeviceEvent>& events) override;

    /// Parses a 27-character ASCII reading into counts; else says why not ("bad field", "out of
    /// range").
    static bool parseAsciiReading(QByteArrayView line, Eigen::Vector3d& counts,
                                  QString* reason = nullptr);

private:
    enum class Reply { No, Yes, NeedMore };

    void decodeLine(QByteArrayView line, std::vector<DecodedSample>& samples,
                    std::vector<DeviceEvent>& events);
    /// Decodes what it can decide about; returns the bytes used. The rest waits for more input.
    qsizetype decodeFrames(QByteArrayView data, std::vector<DecodedSample>& samples,
                           std::vector<DeviceEvent>& events);
    /// Watches a locked frame; returns by how many bytes to move if the phase proves fake.
    int watchPhase(const unsigned char* frame);
    /// Whether a reply line opens `data`; `length` includes its CR.
    static Reply replyAt(QByteArrayView data, qsizetype& length);

    Protocol m_protocol;
    LineSplitter m_lines;  // ASCII mode
    std::string m_pending; // binary mode: undecided bytes kept for the next chunk (< 100)
    bool m_locked = false;
    bool m_atBoundary = false; // just after a reply: a frame, if any, starts here
    bool m_inGarbage = false;  // counting a run of bad bytes as one reject
    struct ColumnWatch         // per byte column of the locked frames
    {
        std::array<double, 7> changes{}; // decayed count of changes from frame to frame
        std::array<int, 7> endRun{};     // frames in a row with 0x0D in this column
        std::array<unsigned char, 7> last{};
        int frames = 0;
    };
    ColumnWatch m_columns;
};

} // namespace magbench
