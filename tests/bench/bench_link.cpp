// End to end over a pty: the simulated magnetometer writes samples at a fixed rate, the real serial
// stack (SerialLink in its thread, DeviceSession decoding) receives them. Prints the count sent and
// received and the delay from write to decoded sample. Not a test: it measures.
//
//   bench_link [--protocol motioncal] [--rate 1000] [--seconds 60]

#include "device/DeviceSession.h"
#include "sim/PseudoTerminal.h"
#include "sim/VirtualDevice.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QTimer>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fcntl.h>
#include <poll.h>
#include <thread>
#include <unistd.h>

using namespace magbench;

namespace {

std::int64_t nowNs()
{
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

/// The same stream through a bare pty, read by a plain thread: what the kernel alone costs.
int rawPtyFloor(double rate, double seconds)
{
    PseudoTerminal pty;
    const int n = static_cast<int>(rate * seconds);
    std::vector<std::int64_t> written(n), read(n);
    const int fd = ::open(qPrintable(pty.slavePath()), O_RDWR | O_NOCTTY);
    std::thread reader([&] {
        char buf[4096];
        int k = 0;
        while (k < n) {
            pollfd p{fd, POLLIN, 0};
            if (poll(&p, 1, 1000) <= 0)
                break;
            const ssize_t got = ::read(fd, buf, sizeof buf);
            const std::int64_t now = nowNs();
            for (ssize_t i = 0; i < got && k < n; ++i)
                if (buf[i] == '\n')
                    read[k++] = now;
        }
    });
    auto next = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i) {
        next += std::chrono::nanoseconds(static_cast<std::int64_t>(1e9 / rate));
        std::this_thread::sleep_until(next);
        written[i] = nowNs();
        pty.writeAll("Raw:0,0,8192,0,0,0,200,-150,400\r\n");
    }
    reader.join();
    ::close(fd);
    std::vector<double> d;
    for (int i = 0; i < n; ++i)
        d.push_back(static_cast<double>(read[i] - written[i]) * 1e-6);
    std::sort(d.begin(), d.end());
    std::printf("bare pty, %.0f lines/s for %.0f s: p50 %.3f ms, p99 %.3f ms, p99.9 %.3f ms, max "
                "%.3f ms\n",
                rate, seconds, d[n / 2], d[static_cast<std::size_t>(0.99 * (n - 1))],
                d[static_cast<std::size_t>(0.999 * (n - 1))], d.back());
    return 0;
}

} // namespace

int main(int argc, char* argv[])
{
    QCoreApplication app(argc, argv);
    QCommandLineParser parser;
    parser.addOptions(
        {{"protocol", "Wire format.", "P", "motioncal"},
         {"rate", "Samples per second.", "HZ", "1000"},
         {"seconds", "How long.", "S", "60"},
         {"dump", "Write every sample's delays (index, decoded ms, read ms).", "FILE"},
         {"raw-pty", "Measure the bare pty instead: write lines, read them with "
                     "poll()/read(), no Qt, no decoder: the floor of this machine."}});
    parser.process(app);
    const auto protocol = protocol::fromName(parser.value("protocol"));
    if (!protocol) {
        std::fprintf(stderr, "unknown protocol\n");
        return 2;
    }
    const double rate = parser.value("rate").toDouble();
    const double seconds = parser.value("seconds").toDouble();
    if (parser.isSet("raw-pty"))
        return rawPtyFloor(rate, seconds);

    VirtualDeviceConfig c;
    c.protocol = *protocol;
    c.rateHz = rate;
    c.maxSamples = static_cast<long long>(rate * seconds);
    c.keepSent = true;
    c.sensor.noiseNt = 20;
    VirtualDevice device(c);
    if (!device.isOpen()) {
        std::fprintf(stderr, "%s\n", qPrintable(device.errorString()));
        return 1;
    }
    DeviceSession session;
    SessionOptions o;
    o.serial.port = device.path();
    o.protocol = *protocol;
    QString error;
    if (!session.start(o, &error)) {
        std::fprintf(stderr, "%s\n", qPrintable(error));
        return 1;
    }
    // When each sample reaches the caller's thread, decoded: what a plot or a fit would see.
    std::vector<qint64> deliveredNs;
    QObject::connect(&session, &DeviceSession::samplesAdded, [&](int count) {
        const qint64 now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                               std::chrono::steady_clock::now().time_since_epoch())
                               .count();
        deliveredNs.insert(deliveredNs.end(), static_cast<std::size_t>(count), now);
    });
    std::atomic<bool> stop{false};
    std::thread streamer;
    QTimer::singleShot(300, [&] { // let the port open before the first sample
        streamer = std::thread([&] { device.run(stop); });
    });
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, [&] {
        if (static_cast<long long>(session.samples().size()) >= c.maxSamples)
            app.quit();
    });
    poll.start(50);
    QTimer::singleShot(static_cast<int>((seconds + 10) * 1000), &app, &QCoreApplication::quit);
    app.exec();
    stop.store(true);
    if (streamer.joinable())
        streamer.join();

    const auto sendTimes = device.sendTimesNs();
    const auto& got = session.samples();
    const std::size_t n = std::min(sendTimes.size(), deliveredNs.size());
    std::vector<double> delayMs, readMs;
    for (std::size_t i = 0; i < n; ++i) {
        delayMs.push_back(static_cast<double>(deliveredNs[i] - sendTimes[i]) * 1e-6);
        readMs.push_back(static_cast<double>(got[i].receivedNs - sendTimes[i]) * 1e-6);
    }
    if (!parser.value("dump").isEmpty()) {
        if (FILE* f = std::fopen(qPrintable(parser.value("dump")), "w")) {
            for (std::size_t i = 0; i < n; ++i)
                std::fprintf(f, "%zu %.3f %.3f\n", i, delayMs[i], readMs[i]);
            std::fclose(f);
        }
    }
    std::sort(delayMs.begin(), delayMs.end());
    std::sort(readMs.begin(), readMs.end());
    auto pct = [](const std::vector<double>& v, double q) {
        return v.empty() ? 0.0 : v[static_cast<std::size_t>(q * (v.size() - 1))];
    };
    std::printf("protocol %s, %.0f samples/s for %.0f s\n", qPrintable(protocol::name(*protocol)),
                rate, seconds);
    std::printf("sent %lld, received %zu, lost %lld, rejected %lld\n", device.samplesSent(),
                got.size(), device.samplesSent() - static_cast<long long>(got.size()),
                session.rejects().total());
    std::printf("delay write→decoded: p50 %.3f ms, p90 %.3f ms, p99 %.3f ms, p99.9 %.3f ms, max "
                "%.3f ms\n",
                pct(delayMs, 0.5), pct(delayMs, 0.9), pct(delayMs, 0.99), pct(delayMs, 0.999),
                pct(delayMs, 1.0));
    std::printf("  of which write→read in the port's thread: p50 %.3f ms, p99 %.3f ms\n",
                pct(readMs, 0.5), pct(readMs, 0.99));
    return device.samplesSent() == static_cast<long long>(got.size()) ? 0 : 1;
}
