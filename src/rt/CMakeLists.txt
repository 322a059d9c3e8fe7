# SPDX-License-Identifier: BSD-3-Clause
# The real-time layer (loop, timing, statistics, lock-free exchange); no robot math.
find_package(Threads REQUIRED)
sinew_add_layer(rt SOURCES histogram.cpp stats.cpp setup.cpp loop.cpp duration.cpp DEPS core PUBLIC_LIBS Threads::Threads)
