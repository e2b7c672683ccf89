// libFuzzer target: every decoder, fed any bytes cut anywhere, must neither crash nor hang, must
// give the same samples fed whole and fed in pieces, and must only ever give finite samples.
//
//   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DMAGBENCH_FUZZ=ON
//   cmake --build build-fuzz --target fuzz_decoders && build-fuzz/bin/fuzz_decoders
//   -max_total_time=60

#include "device/Protocol.h"

#include <cstdint>
#include <cstdlib>

using namespace magbench;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size < 1)
        return 0;
    // The first byte picks the format and where the stream is cut.
    const auto protocols = protocol::all();
    const Protocol p = protocols[data[0] % protocols.size()];
    const QByteArrayView bytes(reinterpret_cast<const char*>(data + 1),
                               static_cast<qsizetype>(size - 1));
    const qsizetype cut = bytes.isEmpty() ? 0 : (data[0] / protocols.size()) % (bytes.size() + 1);

    std::vector<DecodedSample> whole, pieces;
    std::vector<DeviceEvent> e1, e2;
    makeDecoder(p)->feed(bytes, whole, e1);
    auto split = makeDecoder(p);
    split->feed(bytes.first(cut), pieces, e2);
    split->feed(bytes.sliced(cut), pieces, e2);

    if (whole.size() != pieces.size() || e1.size() != e2.size())
        std::abort();
    for (std::size_t i = 0; i < whole.size(); ++i) {
        if (whole[i].raw != pieces[i].raw || !whole[i].nt.allFinite() || !whole[i].raw.allFinite())
            std::abort();
    }
    (void)detectProtocol(bytes);
    return 0;
}
