# libFuzzer targets; need clang (-DCMAKE_CXX_COMPILER=clang++ -DMAGBENCH_FUZZ=ON).
add_executable(fuzz_decoders fuzz_decoders.cpp)
target_compile_options(fuzz_decoders PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_decoders PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_decoders PRIVATE magbench_core)

add_executable(fuzz_csv fuzz_csv.cpp)
target_compile_options(fuzz_csv PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_csv PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_csv PRIVATE magbench_core)
