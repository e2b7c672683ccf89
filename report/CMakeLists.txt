# The calibration certificate: pages drawn with QPainter, as PDF or images. Qt Gui, never Widgets.
find_package(Qt6 REQUIRED COMPONENTS Gui)
add_library(magbench_report STATIC
    Certificate.cpp Certificate.h
    CertificateBudget.cpp CertificateBudget.h
    CertificateCanvas.cpp CertificateCanvas.h
    CertificateMeasurements.cpp
    CertificatePages.cpp CertificatePages.h
    CertificatePlots.cpp CertificatePlots.h
    CoverageMap.cpp CoverageMap.h
)
target_include_directories(magbench_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(magbench_report PUBLIC magbench_core Qt6::Gui)
target_compile_options(magbench_report PRIVATE -Wall -Wextra)
magbench_pch(magbench_report CORE)
magbench_translations(magbench_report report)
