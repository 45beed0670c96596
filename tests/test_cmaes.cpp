// CMA-ES (Hansen's tutorial, arXiv:1604.00772) through the ask/tell interface: the evolution strategies' tests
// (strategy_tests.hpp) for cmaes.
#include "strategy_tests.hpp"

namespace evonav::testing::strategies {

INSTANTIATE_TEST_SUITE_P(Cmaes, Strategy, ::testing::Values("cmaes"));

}  // namespace evonav::testing::strategies
