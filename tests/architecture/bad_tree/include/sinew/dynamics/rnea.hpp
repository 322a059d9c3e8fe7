#pragma once
#include <cstdio>
#include "sinew/model/model.hpp"
inline void report() { std::printf("hello\n"); }
