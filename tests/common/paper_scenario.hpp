// paper_scenario.hpp - loads one of the paper's scenario files (scenarios/,
// NSNT_SCENARIO_DIR) for the closed-loop tests; a parse error fails the
// calling test and gives an empty scenario.
#ifndef NSNT_TESTS_PAPER_SCENARIO_HPP
#define NSNT_TESTS_PAPER_SCENARIO_HPP

#include <gtest/gtest.h>

#include <string>

#include "nsnt/sim/scenario.hpp"

namespace nsnt_test {

inline nsnt::sim::Scenario load_paper_scenario(const std::string &name)
{
    const nsnt::sim::ParseResult p = nsnt::sim::load_scenario(std::string(NSNT_SCENARIO_DIR) + "/" + name);
    if (!p.ok()) {
        ADD_FAILURE() << p.error.str();
        return {};
    }
    return *p.scenario;
}

} // namespace nsnt_test

#endif // NSNT_TESTS_PAPER_SCENARIO_HPP
