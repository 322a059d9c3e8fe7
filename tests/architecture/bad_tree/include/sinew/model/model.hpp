#pragma once
#include "sinew/dynamics/rnea.hpp"
