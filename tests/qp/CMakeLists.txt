sinew_add_test(test_qp test_solver.cpp test_hierarchy.cpp test_sequences.cpp LIBS sinew_qp sinew_qp_bench)
sinew_add_test(test_qp_allocation test_allocation.cpp ../common/alloc_counter.cpp LIBS sinew_qp sinew_qp_bench)
target_include_directories(test_qp_allocation PRIVATE ../common)
