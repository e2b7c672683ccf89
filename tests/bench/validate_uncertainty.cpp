// The validation table of docs/uncertainty.md: rms z of parameter differences between independent
// calibrations of the same sensor, with the white-noise σ and with the σ MagBench reports.
//   build/bin/validate_uncertainty [--pairs N]
#include "../UncertaintyCheck.h"

#include <QCoreApplication>

#include <cstdio>
#include <cstring>

using namespace uncertaintycheck;

int main(int argc, char* argv[])
{
    QCoreApplication app(argc, argv);
    int pairs = 20;
    for (int i = 1; i + 1 < argc; ++i) {
        if (std::strcmp(argv[i], "--pairs") == 0)
            pairs = std::atoi(argv[i + 1]);
    }
    std::printf("| case | model | z values | rms z, white-noise σ | rms z, reported σ |\n");
    std::printf("|---|---|---|---|---|\n");
    for (const Scenario& sc : scenarios()) {
        for (std::optional<ScalarModel> m :
             {std::optional(ScalarModel::Paper9), std::optional(ScalarModel::Offset),
              std::optional<ScalarModel>()}) {
            const auto white = scenarioZ(sc, pairs, true, m);
            const auto reported = scenarioZ(sc, pairs, false, m);
            std::printf("| %s, %d pairs | %s | %zu | %.2f | %.2f |\n", qPrintable(sc.name), pairs,
                        m ? qPrintable(scalarmodel::name(*m)) : "recommended", reported.size(),
                        rms(white), rms(reported));
        }
    }
    struct Real
    {
        const char* file;
        std::optional<ScalarModel> model;
    };
    for (const Real& r : {Real{"sunsided_set2_full_sphere_hmc5883l_gauss.csv", ScalarModel::Paper9},
                          Real{"ckexplorer_acc_mag_log_mag.csv", ScalarModel::Paper9},
                          Real{"phone_simorxb_mag_uncal_uT.csv", ScalarModel::Offset},
                          Real{"phone_simorxb_mag_uncal_uT.csv", ScalarModel::Paper9},
                          Real{"phone_simorxb_mag_uncal_uT.csv", std::nullopt}}) {
        const QString path = QStringLiteral(MAGBENCH_SOURCE_DIR "/tests/data/") + r.file;
        const auto white = splitZ(path, r.model, true);
        const auto reported = splitZ(path, r.model, false);
        std::printf("| %s, first half against second | %s | %zu | %.2f | %.2f |\n", r.file,
                    r.model ? qPrintable(scalarmodel::name(*r.model)) : "recommended",
                    reported.size(), rms(white), rms(reported));
    }
    return 0;
}
