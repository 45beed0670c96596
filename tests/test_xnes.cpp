// xNES (Glasmachers et al., GECCO 2010) through the ask/tell interface: the evolution strategies' tests
// (strategy_tests.hpp) for xnes.
#include "strategy_tests.hpp"

namespace evonav::testing::strategies {

INSTANTIATE_TEST_SUITE_P(Xnes, Strategy, ::testing::Values("xnes"));

}  // namespace evonav::testing::strategies
