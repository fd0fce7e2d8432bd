# libFuzzer target (clang only): configure a separate build with
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DVLMFIG_FUZZ=ON
# and run fuzz/run_fuzzer.sh build-fuzz SECONDS.
add_executable(case_reader_fuzzer case_reader_fuzzer.cpp)
target_link_libraries(case_reader_fuzzer PRIVATE vlmfig::vlmfig)
target_compile_options(case_reader_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(case_reader_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
