# libFuzzer harnesses, built only with -DBUBBLEDEM_FUZZ=ON by tools/fuzz.sh (clang).
foreach(target config study mesh journal run)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(fuzz_${target} PRIVATE bubbledem_core bubbledem_render)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
