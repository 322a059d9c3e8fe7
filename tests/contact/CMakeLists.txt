# Tests of the contact layer (collision, friction cones, contact solvers).
sinew_add_test(test_collision_pairs test_collision_pairs.cpp LIBS sinew_contact)
sinew_add_test(test_collision_gjk test_collision_gjk.cpp LIBS sinew_contact)
sinew_add_test(test_collision_world test_collision_world.cpp ../common/alloc_counter.cpp LIBS sinew_contact)
target_include_directories(test_collision_world PRIVATE ../common)
# contact solvers (problem assembly, convex, PGS, Lemke)
sinew_add_test(test_contact_scenarios test_contact_scenarios.cpp LIBS sinew_contact)
