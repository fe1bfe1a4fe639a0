# libFuzzer targets; configure with the "fuzz" preset (clang). `.ci/fuzz.sh` runs each for a fixed
# short time seeded with examples/ and the regression corpus (corpus_regressions/, which
# tests/fuzz/test_fuzz_regressions.cpp also replays in the cpu tier), with preset.dict as the dictionary.
add_executable(shadelab_fuzz_preset fuzz_preset.cpp)
target_compile_options(shadelab_fuzz_preset PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(shadelab_fuzz_preset PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(shadelab_fuzz_preset PRIVATE shadelab_model shadelab_warnings)
