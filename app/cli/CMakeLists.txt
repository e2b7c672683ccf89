add_executable(magbench-cli
    main.cpp
    CliSupport.cpp CliSupport.h
    PaperCommand.cpp
    SimulateCommand.cpp
    FitReferenceCommand.cpp
    CalibrateCommand.cpp
    ApplyCommand.cpp
    ReportCommand.cpp
    ExportCommand.cpp
    HistoryCommand.cpp
    HistoryQueue.cpp HistoryQueue.h
    TextTable.h
    HistoryStatsCommand.cpp HistoryStatsCommand.h
    ServeSimCommand.cpp
    RecordCommand.cpp
    PortsCommand.cpp
    DemoCommand.cpp
    VehicleCli.cpp VehicleCli.h
    WriteCommand.cpp
    ShakeCommand.cpp
    LineCommand.cpp
    Commands.h
)
target_link_libraries(magbench-cli PRIVATE magbench_core magbench_report)
target_compile_options(magbench-cli PRIVATE -Wall -Wextra)
magbench_pch(magbench-cli CORE)
magbench_translations(magbench-cli cli)
