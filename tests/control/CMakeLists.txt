sinew_add_test(test_control test_joint_example.cpp test_pid.cpp test_tuning.cpp test_trajectory.cpp test_foc.cpp test_joint_plant.cpp LIBS sinew_control)
sinew_add_test(test_control_allocation test_control_allocation.cpp ../common/alloc_counter.cpp LIBS sinew_control)
target_include_directories(test_control_allocation PRIVATE ../common)
