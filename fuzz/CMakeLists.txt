# libFuzzer harnesses (the fuzz preset: clang, every library built with ASan, UBSan and coverage).
# `cmake --build --preset fuzz` builds only these and the core libraries they link; ctest runs each
# one briefly (run_fuzzer.sh, seeds from ../shared/data at run time plus fuzz/seeds/).
set(CHOROS_FUZZ_SECONDS 25 CACHE STRING "Seconds each fuzzer runs under ctest")

add_custom_target(fuzzers)
# choros_add_fuzzer(NAME LIBRARIES...): fuzz_NAME.cpp, its ctest entry Fuzz.NAME, part of `fuzzers`.
function(choros_add_fuzzer name)
  add_executable(fuzz_${name} fuzz_${name}.cpp fuzz_support.h)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN} choros_warnings)
  target_compile_options(fuzz_${name} PRIVATE -Werror)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzzers fuzz_${name})
  add_test(NAME Fuzz.${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh --seconds ${CHOROS_FUZZ_SECONDS} --fixed-seed
            --bin-dir $<TARGET_FILE_DIR:fuzz_${name}> --shared ${CHOROS_SHARED_DIR}
            --work-dir ${CMAKE_CURRENT_BINARY_DIR}/ctest ${name})
  # 77: the shared data is absent (nothing to seed from).
  set_tests_properties(Fuzz.${name} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS fuzz)
endfunction()

choros_add_fuzzer(bvh choros::io)
choros_add_fuzzer(project choros::project)
choros_add_fuzzer(audio choros::tempo)
choros_add_fuzzer(assimp choros::io)

# The long run: `cmake --build --preset fuzz --target fuzz_long` (every harness in turn, keeping its
# corpus in build-fuzz/fuzz/corpus/ for the next run; crash files in build-fuzz/fuzz/crashes/).
set(CHOROS_FUZZ_LONG_SECONDS 600 CACHE STRING "Seconds each fuzzer runs in the fuzz_long target")
add_custom_target(fuzz_long
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh --seconds ${CHOROS_FUZZ_LONG_SECONDS}
          --bin-dir $<TARGET_FILE_DIR:fuzz_bvh> --shared ${CHOROS_SHARED_DIR}
          --work-dir ${CMAKE_CURRENT_BINARY_DIR} all
  DEPENDS fuzzers USES_TERMINAL VERBATIM)
