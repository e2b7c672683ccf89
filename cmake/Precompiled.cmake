# Precompiled headers: every C++ file of MagBench parses Qt's and Eigen's headers, which is most of
# its compile time (a test's file: 5 of its 7 s). Each library and program precompiles them once;
# the test suites share two precompiled sets (tests/CMakeLists.txt). What is precompiled never
# depends on the QT_*_LIB macros that differ between targets (QTest does, so it is not here), and
# every file still includes what it uses: a build with -DMAGBENCH_PCH=OFF must compile too.
option(MAGBENCH_PCH "Precompile Qt's and Eigen's headers" ON)

set(MAGBENCH_PCH_CORE
    <algorithm> <cmath> <functional> <limits> <memory> <optional> <vector>
    <QByteArray> <QCoreApplication> <QDir> <QFile> <QFileInfo> <QJsonArray> <QJsonDocument>
    <QJsonObject> <QString> <QStringList>
    <Eigen/Core> <Eigen/Dense>)
set(MAGBENCH_PCH_WIDGETS ${MAGBENCH_PCH_CORE}
    <QAction> <QComboBox> <QDialog> <QHBoxLayout> <QLabel> <QLineEdit> <QMessageBox>
    <QPushButton> <QTableWidget> <QVBoxLayout> <QWidget>)

# magbench_pch(TARGET CORE|WIDGETS): TARGET precompiles that set for itself.
function(magbench_pch target set)
    if(MAGBENCH_PCH)
        target_precompile_headers(${target} PRIVATE ${MAGBENCH_PCH_${set}})
    endif()
endfunction()

# magbench_pch_reuse(TARGET DONOR): TARGET uses DONOR's precompiled headers. The donor's compile
# definitions must be a subset of TARGET's, with the same values (clang refuses a difference).
function(magbench_pch_reuse target donor)
    if(MAGBENCH_PCH)
        target_precompile_headers(${target} REUSE_FROM ${donor})
    endif()
endfunction()
