sinew_add_test(test_kinematics test_kinematics.cpp test_analysis.cpp test_sincos.cpp)
sinew_add_test(test_allocation test_allocation.cpp)
