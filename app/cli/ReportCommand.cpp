#include "CliSupport.h"
#include "Commands.h"

#include "Certificate.h"
#include "io/RecordingCsv.h"
#include "profile/CalibrationProfile.h"

#include <QDir>
#include <QFileInfo>

namespace cli {

using namespace magbench;

int runReport(const QStringList& args)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Writes the calibration certificate of a profile as an A4 PDF: the "
                       "parameters ± σ, the gates and the verdict, and, with the recording, the "
                       "total field, the shake error and the coverage map."));
    parser.addPositionalArgument("PROFILE.json", "A calibration profile (magbench-cli calibrate "
                                                 "--out).");
    parser.addOptions({
        {"pdf", "Write the certificate here.", "FILE.pdf"},
        {"recording",
         "The recording the profile came from (default: the profile's own, when that file "
         "exists).",
         "FILE.csv"},
        {"png-dir", "Also write each page as an image (page-1.png, …) into this folder.", "DIR"},
        {"dpi", "Resolution of the page images.", "DPI", "150"},
    });
    int code = 0;
    if (!parse(parser, args, &code))
        return code;
    const QStringList files = parser.positionalArguments();
    if (files.size() != 1)
        return fail(QStringLiteral("report needs exactly one PROFILE.json"), kUsageError);
    if (!parser.isSet("pdf") && !parser.isSet("png-dir"))
        return fail(QStringLiteral("report needs --pdf FILE.pdf (or --png-dir DIR)"), kUsageError);
    QString error;
    const auto dpi = numberOption(parser, "dpi", 150, &error, 24, 600);
    if (!dpi)
        return fail(error, kUsageError);

    const auto profile = CalibrationProfile::load(files[0], &error);
    if (!profile)
        return fail(error);
    CertificateInput input;
    input.profile = *profile;

    // The samples: the recording asked for must be read; the profile's own only when it is there.
    const bool asked = parser.isSet("recording");
    const QString recording = asked ? parser.value("recording") : profile->recording;
    input.ownSamples = QFileInfo(recording).canonicalFilePath() ==
                       QFileInfo(profile->recording).canonicalFilePath();
    if (!recording.isEmpty() && (asked || QFileInfo::exists(recording))) {
        const auto rec = recordingcsv::read(recording, recordingcsv::Reference::Optional, &error);
        if (!rec)
            return fail(error);
        input.t = rec->time;
        input.rawNt.reserve(rec->output.size());
        for (const auto& v : rec->output)
            input.rawNt.push_back(v * profile->inputNtPerUnit);
        const int total = profile->quality.value("samples_total").toInt(-1);
        if (total >= 0 && total != rec->size())
            err() << "magbench-cli: note: " << recording << " has " << rec->size()
                  << " samples, the profile was made from " << total << Qt::endl;
    } else {
        err() << "magbench-cli: note: "
              << (recording.isEmpty() ? QStringLiteral("the profile names no recording")
                                      : QStringLiteral("recording %1 not found").arg(recording))
              << "; the certificate says \"recording not available: plots omitted\"" << Qt::endl;
    }

    if (parser.isSet("pdf")) {
        if (!writeCertificatePdf(input, parser.value("pdf"), &error))
            return fail(error);
        out() << "Certificate written to " << parser.value("pdf") << " (" << kCertificatePages
              << " pages" << (input.hasSamples() ? "" : ", without plots") << ")\n";
    }
    if (parser.isSet("png-dir")) {
        const QString dir = parser.value("png-dir");
        if (!QDir().mkpath(dir))
            return fail(QStringLiteral("--png-dir %1: cannot be created").arg(dir));
        const auto pages = renderCertificatePages(input, static_cast<int>(*dpi));
        for (std::size_t i = 0; i < pages.size(); ++i) {
            const QString path = QDir(dir).filePath(QStringLiteral("page-%1.png").arg(i + 1));
            if (!pages[i].save(path, "PNG"))
                return fail(QStringLiteral("%1: cannot be written").arg(path));
            out() << "Page " << i + 1 << " written to " << path << "\n";
        }
    }
    out() << Qt::flush;
    return 0;
}

} // namespace cli
