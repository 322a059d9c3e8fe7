# WBC QP benchmark: the .wbcqp loader and the timed runs (used by bench_qp, `sinew bench qp`
# and the tests), and the Google Benchmark binary bench_qp.
add_library(sinew_qp_bench STATIC wbcqp.cpp run.cpp)
target_include_directories(sinew_qp_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sinew_qp_bench PUBLIC sinew_qp PRIVATE sinew_flags)
target_compile_definitions(sinew_qp_bench PUBLIC SINEW_QP_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_executable(qp_smoke smoke.cpp)
target_link_libraries(qp_smoke PRIVATE sinew_qp_bench sinew_flags)
