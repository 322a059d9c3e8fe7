# SPDX-License-Identifier: BSD-3-Clause
# Fuzz targets (fuzz/README.md).
#
#  fuzz_urdf         libFuzzer target for load_urdf_string and the kinematics on what it loads.
#                    Clang only, and only with SINEW_BUILD_FUZZ=ON. The sinew library in this build
#                    is then compiled with -fsanitize=fuzzer-no-link as well, so libFuzzer sees the
#                    loader's coverage (urdfdom and tinyxml are Debian binaries: not instrumented).
#                    Use a build directory of its own for it, with SINEW_SANITIZE=ON.
#  fuzz_urdf_replay  the same target with a small main() instead of libFuzzer: runs every file of
#                    the seed corpus once. Any compiler; ctest `fuzz_urdf_corpus_replay`.

set(SINEW_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

add_executable(fuzz_urdf_replay fuzz_urdf.cpp replay_main.cpp)
target_link_libraries(fuzz_urdf_replay PRIVATE sinew sinew_flags)

if(SINEW_BUILD_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(fuzz_urdf fuzz_urdf.cpp)
  target_link_libraries(fuzz_urdf PRIVATE sinew sinew_flags)
  target_compile_options(fuzz_urdf PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_urdf PRIVATE -fsanitize=fuzzer)
  # Coverage feedback from the library under test (this build's copy of it).
  target_compile_options(sinew_model PRIVATE -fsanitize=fuzzer-no-link)
  if(NOT SINEW_SANITIZE)
    message(STATUS "fuzz_urdf: SINEW_SANITIZE is OFF, so no ASan/UBSan; configure with -DSINEW_SANITIZE=ON to fuzz")
  endif()
  # `ninja fuzz_urdf_run`: 10 minutes with the dictionary into a scratch corpus (README.md).
  add_custom_target(fuzz_urdf_run
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/corpus-work
    COMMAND $<TARGET_FILE:fuzz_urdf> -max_total_time=600 -max_len=8192 -timeout=10
            -dict=${CMAKE_CURRENT_SOURCE_DIR}/urdf.dict ${CMAKE_CURRENT_BINARY_DIR}/corpus-work ${SINEW_FUZZ_CORPUS}
    DEPENDS fuzz_urdf USES_TERMINAL)
elseif(SINEW_BUILD_FUZZ)
  message(STATUS "fuzz_urdf (libFuzzer) needs clang; building only fuzz_urdf_replay with ${CMAKE_CXX_COMPILER_ID}")
endif()

if(SINEW_BUILD_TESTS)
  add_test(NAME fuzz_urdf_corpus_replay COMMAND fuzz_urdf_replay ${SINEW_FUZZ_CORPUS})
  set_tests_properties(fuzz_urdf_corpus_replay PROPERTIES TIMEOUT 120 LABELS fuzz)
endif()
