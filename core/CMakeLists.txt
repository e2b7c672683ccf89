# The engine: no widgets, no charts, ever.
add_library(magbench_core STATIC
    analysis/ShakeAnalysis.cpp analysis/ShakeAnalysis.h
    fit/Identifiability.cpp fit/Identifiability.h
    fit/LmSolve.cpp fit/LmSolve.h
    fit/ParameterAssessment.cpp fit/ParameterAssessment.h
    fit/ReferenceFit.cpp fit/ReferenceFit.h
    io/CsvTable.cpp io/CsvTable.h
    io/Recording.h
    io/RecordingCsv.cpp io/RecordingCsv.h
    model/AffineModel.cpp model/AffineModel.h
    model/PaperModel.cpp model/PaperModel.h
    model/PaperParams.cpp model/PaperParams.h
    paper/PaperReproduction.cpp paper/PaperReproduction.h
    sim/EarthField.cpp sim/EarthField.h
    sim/Simulator.cpp sim/Simulator.h
    sim/Trajectory.cpp sim/Trajectory.h
)
target_include_directories(magbench_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(magbench_core PUBLIC Qt6::Core Eigen3::Eigen Ceres::ceres)
target_compile_definitions(magbench_core PUBLIC QT_NO_KEYWORDS MAGBENCH_VERSION="${PROJECT_VERSION}")
target_compile_options(magbench_core PRIVATE -Wall -Wextra)
