add_executable(magbench main.cpp)
target_link_libraries(magbench PRIVATE magbench_ui)
