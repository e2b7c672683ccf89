add_executable(magbench main.cpp)
target_link_libraries(magbench PRIVATE magbench_ui)
magbench_translations(magbench gui)
