# libFuzzer targets; need clang (-DCMAKE_CXX_COMPILER=clang++ -DMAGBENCH_FUZZ=ON). ./run.sh fuzz
# builds and runs them, each on its seed corpus in tests/fuzz/corpus/NAME.
foreach(harness fuzz_decoders fuzz_receivers fuzz_csv fuzz_profile fuzz_sessions
        fuzz_writeback)
    add_executable(${harness} ${harness}.cpp FuzzSupport.h)
    target_compile_options(${harness} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${harness} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${harness} PRIVATE magbench_core)
endforeach()
