#include "CliSupport.h"
#include "Commands.h"

#include "io/RecordingCsv.h"
#include "sim/Simulator.h"

#include <numbers>

namespace cli {
using namespace magbench;

int runSimulate(const QStringList& args)
{
    Parser parser;
    parser.setApplicationDescription(QCoreApplication::translate(
        "cli::simulate", "Writes a simulated recording: header t,x,y,z,ref_x,ref_y,ref_z, the raw "
                         "output and the true field in nT."));
    parser.addOptions({
        {"trajectory",
         QCoreApplication::translate("cli::simulate", "sweep, shake, sphere, yaw, tumble (a hand "
                                                      "turning it) or partial (a hand that reaches "
                                                      "only --coverage of the sphere)."),
         QCoreApplication::translate("cli::simulate", "NAME"), "sphere"},
        {"samples",
         QCoreApplication::translate("cli::simulate",
                                     "Orientations for shake, sphere, yaw, tumble and partial."),
         "N", "1000"},
        {"coverage",
         QCoreApplication::translate("cli::simulate",
                                     "The share of the sphere a partial trajectory reaches (0–1)."),
         QCoreApplication::translate("cli::simulate", "SHARE"), "0.25"},
        {"disturbance",
         QCoreApplication::translate(
             "cli::simulate",
             "A slow disturbance of the field: AR(1) per axis with this standard deviation (nT)."),
         "NT", "0"},
        {"disturbance-tau",
         QCoreApplication::translate("cli::simulate", "Its correlation time (s)."), "S", "10"},
        {"drift",
         QCoreApplication::translate(
             "cli::simulate", "The field's magnitude drifts by this much per second (nT/s)."),
         "NT_PER_S", "0"},
        {"step",
         QCoreApplication::translate("cli::simulate",
                                     "Sweep step in degrees (the sweep runs from 1° to 361°)."),
         "DEG", "1"},
        {"noise",
         QCoreApplication::translate("cli::simulate",
                                     "Gaussian noise per axis (nT, standard deviation)."),
         "NT", "0"},
        {"lsb",
         QCoreApplication::translate("cli::simulate",
                                     "Quantisation step of the output (nT); 0 for none."),
         "NT", "0"},
        {"seed",
         QCoreApplication::translate("cli::simulate", "Seed of the random orientations and noise."),
         "S", "1"},
        {"params",
         QCoreApplication::translate("cli::simulate",
                                     "paper, random, or a JSON file with alpha … qz_nT."),
         "paper|random|FILE", "paper"},
        {"field", QCoreApplication::translate("cli::simulate", "Field magnitude (nT)."), "NT",
         "50000"},
        {"inclination",
         QCoreApplication::translate("cli::simulate", "Field inclination (degrees)."), "DEG", "43"},
        {"declination",
         QCoreApplication::translate("cli::simulate", "Field declination (degrees)."), "DEG", "0"},
        {"rate",
         QCoreApplication::translate("cli::simulate", "Sample rate for the time column (Hz)."),
         "HZ", "10"},
        {"exact-angle", QCoreApplication::translate(
                            "cli::simulate", "Use the exact-angle projection (paper eq. 1).")},
        {"out", QCoreApplication::translate("cli::simulate", "The CSV file to write."), "FILE"},
        replaceProfileOption(),
    });
    int code = 0;
    if (!parse(parser, args, &code))
        return code;
    if (!parser.isSet("out"))
        return fail(QCoreApplication::translate("cli::simulate", "simulate needs --out FILE.csv"),
                    kUsageError);
    {
        QStringList inputs;
        if (parser.value("params") != QLatin1String("paper") &&
            parser.value("params") != QLatin1String("random"))
            inputs << parser.value("params");
        if (const QString why = outputRefusal(parser, "out", inputs); !why.isEmpty())
            return fail(why, kUsageError);
    }
    const auto kind = trajectory::kindFromName(parser.value("trajectory"));
    if (!kind)
        return fail(QCoreApplication::translate(
                        "cli::simulate",
                        "--trajectory \"%1\": use sweep, shake, sphere, yaw, tumble or "
                        "partial")
                        .arg(parser.value("trajectory")),
                    kUsageError);

    QString error;
    const double deg = std::numbers::pi / 180.0;
    const auto samples = numberOption(parser, "samples", 1000, &error, 1, 1e8);
    const auto step = numberOption(parser, "step", 1, &error, 1e-6, 360);
    const auto noise = numberOption(parser, "noise", 0, &error, 0, 1e7);
    const auto lsb = numberOption(parser, "lsb", 0, &error, 0, 1e7);
    const auto seed = numberOption(parser, "seed", 1, &error, 0, 9e15);
    const auto field = numberOption(parser, "field", 50000, &error, 1e-3, 1e9);
    const auto incl = numberOption(parser, "inclination", 43, &error, -90, 90);
    const auto decl = numberOption(parser, "declination", 0, &error, -360, 360);
    const auto rate = numberOption(parser, "rate", 10, &error, 1e-6, 1e7);
    const auto coverage = numberOption(parser, "coverage", 0.25, &error, 1e-4, 1);
    const auto disturbance = numberOption(parser, "disturbance", 0, &error, 0, 1e7);
    const auto tau = numberOption(parser, "disturbance-tau", 10, &error, 1e-6, 1e9);
    const auto drift = numberOption(parser, "drift", 0, &error, -1e6, 1e6);
    if (!error.isEmpty())
        return fail(error, kUsageError);
    const auto params =
        loadParams(parser.value("params"), static_cast<std::uint64_t>(*seed), &error);
    if (!params)
        return fail(error);

    SimulatorConfig config;
    config.field = {*field, *incl * deg, *decl * deg};
    config.params = *params;
    config.projection =
        parser.isSet("exact-angle") ? Projection::ExactAngle : Projection::SmallAngle;
    config.noiseNt = *noise;
    config.lsbNt = *lsb;
    config.seed = static_cast<std::uint64_t>(*seed);
    config.rateHz = *rate;
    config.disturbanceNt = *disturbance;
    config.disturbanceTauS = *tau;
    config.fieldDriftNtPerS = *drift;

    const int n = static_cast<int>(*samples);
    Trajectory t;
    switch (*kind) {
    case trajectory::Kind::Sweep:
        t = trajectory::sweep(1.0, *step);
        break;
    case trajectory::Kind::Shake:
        t = trajectory::shake(1.0, 2.0, n);
        break;
    case trajectory::Kind::Sphere:
        t = trajectory::sphere(n, config.seed);
        break;
    case trajectory::Kind::Yaw:
        t = trajectory::yaw(n);
        break;
    case trajectory::Kind::Tumble:
        t = trajectory::tumble(n, config.rateHz, config.seed);
        break;
    case trajectory::Kind::Partial:
        t = trajectory::partial(n, *coverage, config.rateHz, config.seed,
                                config.field.worldVector());
        break;
    }
    const Recording rec = Simulator(config).run(t);
    if (!recordingcsv::write(parser.value("out"), rec, &error))
        return fail(error);
    err() << QCoreApplication::translate("cli::simulate", "wrote %1 samples to %2")
                 .arg(rec.size())
                 .arg(parser.value("out"))
          << Qt::endl;
    return 0;
}

} // namespace cli
