#include "narrow.hpp"
namespace sinew::contact::detail {
void gjk_epa_pair(const Posed&, const Posed&, double, Manifold&) noexcept {}
}
