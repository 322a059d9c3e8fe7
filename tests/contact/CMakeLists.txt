# Tests of the contact layer (collision, friction cones, contact solvers).
sinew_add_test(test_collision_pairs test_collision_pairs.cpp LIBS sinew_contact)
sinew_add_test(test_collision_gjk test_collision_gjk.cpp LIBS sinew_contact)
