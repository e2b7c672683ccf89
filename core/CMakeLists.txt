# The engine: no widgets, no charts, ever.
add_library(magbench_core STATIC
    analysis/QualityGates.cpp analysis/QualityGates.h
    analysis/ShakeAnalysis.cpp analysis/ShakeAnalysis.h
    analysis/SphereCoverage.cpp analysis/SphereCoverage.h
    calibration/Calibration.cpp calibration/Calibration.h
    fit/EllipsoidFit.cpp fit/EllipsoidFit.h
    fit/Identifiability.cpp fit/Identifiability.h
    fit/LmSolve.cpp fit/LmSolve.h
    fit/ParameterAssessment.cpp fit/ParameterAssessment.h
    fit/ReferenceFit.cpp fit/ReferenceFit.h
    fit/ScalarFit.cpp fit/ScalarFit.h
    io/CsvTable.cpp io/CsvTable.h
    io/Recording.h
    io/Units.cpp io/Units.h
    io/RecordingCsv.cpp io/RecordingCsv.h
    model/AffineModel.cpp model/AffineModel.h
    model/PaperModel.cpp model/PaperModel.h
    model/PaperParams.cpp model/PaperParams.h
    paper/PaperReproduction.cpp paper/PaperReproduction.h
    profile/CalibrationProfile.cpp profile/CalibrationProfile.h
    sim/EarthField.cpp sim/EarthField.h
    sim/Simulator.cpp sim/Simulator.h
    sim/Trajectory.cpp sim/Trajectory.h
)
target_include_directories(magbench_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(magbench_core PUBLIC Qt6::Core Eigen3::Eigen Ceres::ceres)
target_compile_definitions(magbench_core PUBLIC QT_NO_KEYWORDS MAGBENCH_VERSION="${PROJECT_VERSION}")
target_compile_options(magbench_core PRIVATE -Wall -Wextra)
