# SPDX-License-Identifier: BSD-3-Clause
# WBC QP benchmark: the timed runs over a .wbcqp sequence (used by bench_qp, `sinew bench qp` and
# the tests; the reader is sinew_wbcqp of apps/tools), and the Google Benchmark binary bench_qp.
add_library(sinew_qp_bench STATIC run.cpp)
target_include_directories(sinew_qp_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sinew_qp_bench PUBLIC sinew_qp sinew_wbcqp PRIVATE sinew_flags)
target_compile_definitions(sinew_qp_bench PUBLIC SINEW_QP_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

find_package(benchmark QUIET)
if(SINEW_BUILD_BENCH AND benchmark_FOUND)
  add_executable(bench_qp bench_qp.cpp)
  target_link_libraries(bench_qp PRIVATE sinew_qp_bench sinew_flags benchmark::benchmark)
elseif(SINEW_BUILD_BENCH)
  message(STATUS "sinew: bench_qp not built (Google Benchmark not found)")
endif()
