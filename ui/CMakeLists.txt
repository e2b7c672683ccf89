# The widgets: they show and ask; the engine in core does the work.
find_package(Qt6 REQUIRED COMPONENTS Widgets Charts)
set(CMAKE_AUTOMOC ON)
add_library(magbench_ui STATIC
    BenchSettings.cpp BenchSettings.h BenchSettingsDialog.cpp
    HistorySettingsBox.cpp HistorySettingsBox.h
    CloudView.cpp CloudView.h
    ConnectionPanel.cpp ConnectionPanel.h
    CoveragePanel.cpp CoveragePanel.h
    ExportDialog.cpp ExportDialog.h
    StepPicture.cpp StepPicture.h
    GatesPanel.cpp GatesPanel.h
    HelpDialog.cpp HelpDialog.h
    HistoryPanel.cpp HistoryPanel.h ReadOnlyTable.h
    LivePlot.cpp LivePlot.h
    LinePanel.cpp LinePanel.h MainWindowLine.cpp MainWindowHistory.cpp
    MainWindow.cpp MainWindow.h MainWindowOutputs.cpp MainWindowSession.cpp MainWindowVerify.cpp MainWindowView.cpp MainWindowWork.cpp MainWindowActions.cpp MainWindowBench.cpp MainWindowVehicle.cpp
    SessionsDialog.cpp SessionsDialog.h
    StatisticsPanel.cpp StatisticsPanel.h StatisticsPlot.cpp StatisticsText.h
    PaperView.cpp PaperView.h
    MutedColour.h
    ResultPanel.cpp ResultPanel.h
    VerdictBanner.cpp VerdictBanner.h
)
target_include_directories(magbench_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(magbench_ui PUBLIC magbench_core magbench_report Qt6::Widgets PRIVATE Qt6::Charts)
target_compile_options(magbench_ui PRIVATE -Wall -Wextra)
magbench_pch(magbench_ui WIDGETS)
magbench_translations(magbench_ui ui)
