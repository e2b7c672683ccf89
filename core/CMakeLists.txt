# The engine: no widgets, no charts, ever.
set(CMAKE_AUTOMOC ON)
add_library(magbench_core STATIC
    analysis/AttitudeShake.cpp analysis/AttitudeShake.h
    analysis/CloudPoints.cpp analysis/CloudPoints.h
    analysis/Decimation.cpp analysis/Decimation.h
    analysis/EqualAreaGrid.cpp analysis/EqualAreaGrid.h
    analysis/ChunkedArray.h
    analysis/LiveTraces.cpp analysis/LiveTraces.h
    analysis/OrientationRegions.cpp analysis/OrientationRegions.h
    analysis/QualityGates.cpp analysis/QualityGates.h
    analysis/ShakeAnalysis.cpp analysis/ShakeAnalysis.h
    analysis/SphereCoverage.cpp analysis/SphereCoverage.h
    calibration/BenchController.cpp calibration/BenchController.h
    calibration/Calibration.cpp calibration/Calibration.h
    calibration/ModelChoice.cpp calibration/ModelChoice.h
    calibration/Verification.cpp calibration/Verification.h
    calibration/RecordingCalibration.cpp calibration/RecordingCalibration.h
    calibration/CalibrationSession.cpp calibration/CalibrationSession.h
    calibration/CollectionSession.cpp calibration/CollectionSession.h
    calibration/SensorTypes.cpp calibration/SensorTypes.h
    calibration/AsFound.cpp calibration/AsFound.h
    calibration/UncertaintyBudget.cpp calibration/UncertaintyBudget.h
    calibration/LineShift.cpp calibration/LineShift.h
    device/AutopilotParams.cpp device/AutopilotParams.h
    device/CalibrationPacket.cpp device/CalibrationPacket.h
    device/CalibrationWriter.cpp device/CalibrationWriter.h
    device/DeviceSession.cpp device/DeviceSession.h
    device/Hmr2300Commands.cpp device/Hmr2300Commands.h
    device/Hmr2300Decoder.cpp device/Hmr2300Decoder.h
    device/LineSplitter.cpp device/LineSplitter.h
    device/Mavlink.cpp device/Mavlink.h device/MavlinkTable.inc
    device/MavlinkDecoder.cpp device/MavlinkDecoder.h
    device/MotionCalDecoder.cpp device/MotionCalDecoder.h
    device/ParameterWriter.cpp device/ParameterWriter.h
    device/Protocol.cpp device/Protocol.h
    device/Recorder.cpp device/Recorder.h
    device/SerialLink.cpp device/SerialLink.h
    device/SerialSettings.h
    device/SerialWorker.cpp device/SerialWorker.h
    device/TextDecoder.cpp device/TextDecoder.h
    device/VehicleCompass.cpp device/VehicleCompass.h
    device/VehicleLink.cpp device/VehicleLink.h
    device/VehicleWritePlan.cpp device/VehicleWritePlan.h
    export/FirmwareExport.cpp export/FirmwareExport.h
    field/ReferenceField.cpp field/ReferenceField.h
    field/WorldMagneticModel.cpp field/WorldMagneticModel.h
    fit/AffineNormals.cpp fit/AffineNormals.h
    fit/EllipsoidFit.cpp fit/EllipsoidFit.h
    fit/GroupedRefits.cpp fit/GroupedRefits.h
    fit/Identifiability.cpp fit/Identifiability.h
    fit/LmSolve.cpp fit/LmSolve.h
    fit/ParameterAssessment.cpp fit/ParameterAssessment.h
    fit/ParameterText.cpp fit/ParameterText.h
    fit/ReferenceFit.cpp fit/ReferenceFit.h
    history/CalibrationHistory.cpp history/CalibrationHistory.h
    history/BenchHistory.cpp history/BenchHistory.h
    history/HistoryConnection.cpp
    history/HistorySchema.cpp history/HistoryConnection.h
    history/SessionStore.cpp history/SessionStore.h
    history/HistoryStats.cpp history/HistoryStats.h history/HistoryDue.cpp history/HistoryDistributions.cpp history/HistoryStatsSql.h
    fit/SampleWeights.cpp fit/SampleWeights.h
    fit/ScalarFit.cpp fit/ScalarFit.h
    fit/ScalarModels.h
    fit/ScalarSolver.h
    io/AtomicFile.cpp io/AtomicFile.h
    io/OutputGuard.cpp io/OutputGuard.h
    io/AxisNames.cpp io/AxisNames.h
    io/CsvTable.cpp io/CsvTable.h
    io/DisplayUnits.cpp io/DisplayUnits.h
    io/Language.cpp io/Language.h
    io/Limits.h
    io/Recording.h
    io/SafeText.cpp io/SafeText.h
    io/Units.cpp io/Units.h
    io/RecordingCsv.cpp io/RecordingCsv.h
    model/AffineModel.cpp model/AffineModel.h
    model/PaperModel.cpp model/PaperModel.h
    model/PaperParams.cpp model/PaperParams.h
    paper/PaperFigures.cpp paper/PaperFigures.h
    paper/PaperReproduction.cpp paper/PaperReproduction.h
    profile/CalibrationProfile.cpp profile/CalibrationProfile.h
    sim/DeviceResponder.cpp sim/DeviceResponder.h
    sim/EarthField.cpp sim/EarthField.h
    sim/MavlinkVehicle.cpp sim/MavlinkVehicle.h
    sim/VehicleParameters.cpp sim/VehicleParameters.h
    sim/PseudoTerminal.cpp sim/PseudoTerminal.h
    sim/Simulator.cpp sim/Simulator.h
    sim/Trajectory.cpp sim/Trajectory.h
    sim/TumbleMotion.cpp sim/TumbleMotion.h
    sim/VirtualDevice.cpp sim/VirtualDevice.h
)
target_include_directories(magbench_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The sensor-type catalogue, built in (docs/sensor-types.md).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/resources/sensor-types.json)
file(READ ${PROJECT_SOURCE_DIR}/resources/sensor-types.json MAGBENCH_SENSOR_TYPES_JSON)
configure_file(calibration/SensorTypesData.h.in
    ${CMAKE_CURRENT_BINARY_DIR}/generated/SensorTypesData.h @ONLY)
target_include_directories(magbench_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(magbench_core PUBLIC Qt6::Core Qt6::SerialPort Qt6::Sql Eigen3::Eigen Ceres::ceres)
target_link_libraries(magbench_core PRIVATE GeographicLib::GeographicLib)
magbench_pch(magbench_core CORE)

# The model data next to the executables (build/share/magbench/wmm), where the programs look.
set(MAGBENCH_WMM_FILES
    ${PROJECT_SOURCE_DIR}/resources/wmm/wmm2025.wmm
    ${PROJECT_SOURCE_DIR}/resources/wmm/wmm2025.wmm.cof)
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/share/magbench/wmm/wmm2025.wmm.cof
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/share/magbench/wmm
    COMMAND ${CMAKE_COMMAND} -E copy ${MAGBENCH_WMM_FILES} ${CMAKE_BINARY_DIR}/share/magbench/wmm/
    DEPENDS ${MAGBENCH_WMM_FILES}
    COMMENT "Copying the WMM2025 data")
add_custom_target(magbench_wmm_data ALL DEPENDS ${CMAKE_BINARY_DIR}/share/magbench/wmm/wmm2025.wmm.cof)
add_dependencies(magbench_core magbench_wmm_data)
target_compile_definitions(magbench_core PUBLIC QT_NO_KEYWORDS MAGBENCH_VERSION="${PROJECT_VERSION}")
target_compile_options(magbench_core PRIVATE -Wall -Wextra)
magbench_translations(magbench_core core)
