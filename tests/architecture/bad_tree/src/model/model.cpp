#include "sinew/model/model.hpp"
#include "tools/peg_in_hole.hpp"
