// End to end over a pty: the simulated magnetometer writes samples at a fixed rate, the real serial
// stack (SerialLink in its thread, DeviceSession decoding) receives them. Prints the count sent and
// received and the delay from write to decoded sample. Not a test: it measures.
//
//   bench_link [--protocol motioncal] [--rate 1000] [--seconds 60]

#include "device/DeviceSession.h"
#include "sim/VirtualDevice.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <thread>

using namespace magbench;

int main(int argc, char* argv[])
{
    QCoreApplication app(argc, argv);
    QCommandLineParser parser;
    parser.addOptions({{"protocol", "Wire format.", "P", "motioncal"},
                       {"rate", "Samples per second.", "HZ", "1000"},
                       {"seconds", "How long.", "S", "60"}});
    parser.process(app);
    const auto protocol = protocol::fromName(parser.value("protocol"));
    if (!protocol) {
        std::fprintf(stderr, "unknown protocol\n");
        return 2;
    }
    const double rate = parser.value("rate").toDouble();
    const double seconds = parser.value("seconds").toDouble();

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
    const std::size_t n = std::min(sendTimes.size(), got.size());
    std::vector<double> delayMs;
    for (std::size_t i = 0; i < n; ++i)
        delayMs.push_back(static_cast<double>(got[i].receivedNs - sendTimes[i]) * 1e-6);
    std::sort(delayMs.begin(), delayMs.end());
    auto pct = [&](double q) {
        return delayMs.empty() ? 0.0 : delayMs[static_cast<std::size_t>(q * (delayMs.size() - 1))];
    };
    std::printf("protocol %s, %.0f samples/s for %.0f s\n", qPrintable(protocol::name(*protocol)),
                rate, seconds);
    std::printf("sent %lld, received %zu, lost %lld, rejected %lld\n", device.samplesSent(),
                got.size(), device.samplesSent() - static_cast<long long>(got.size()),
                session.rejects().total());
    std::printf("delay write→decoded: p50 %.3f ms, p99 %.3f ms, max %.3f ms\n", pct(0.5), pct(0.99),
                delayMs.empty() ? 0.0 : delayMs.back());
    return device.samplesSent() == static_cast<long long>(got.size()) ? 0 : 1;
}
