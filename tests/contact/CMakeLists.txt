# Tests of the contact layer (collision, friction cones, contact solvers).
