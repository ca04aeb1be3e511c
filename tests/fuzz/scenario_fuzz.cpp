// scenario_fuzz.cpp - libFuzzer target: the scenario parser on arbitrary text.
//
// parse_scenario() promises never to throw for bad input (an escaping
// exception ends the process, which libFuzzer reports), to name the file in
// every refusal, and to accept only scenarios with a countable run: a rate in
// [kMinRateHz, kMaxRateHz] and 1 <= periods <= kMaxPeriods. The firmware's
// checks of the configurations it makes from an accepted scenario pass.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input.hpp"
#include "nsnt/sim/scenario.hpp"

namespace {
constexpr const char *kTarget = "scenario_fuzz";
constexpr const char *kFile = "fuzz.yaml";
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    using nsnt::fuzz::require;
    const std::string text(reinterpret_cast<const char *>(data), size);
    const nsnt::sim::ParseResult r = nsnt::sim::parse_scenario(text, kFile);
    if (!r.ok()) {
        require(r.error.file == kFile, kTarget, "a refusal names the file");
        require(!r.error.message.empty(), kTarget, "a refusal says why");
        require(r.error.line >= 0, kTarget, "a refusal's line is 0 or a line number");
        return 0;
    }
    const nsnt::sim::Scenario &s = *r.scenario;
    require(std::isfinite(s.duration_s) && s.duration_s > 0.0, kTarget, "an accepted duration is finite and > 0");
    require(s.rate_hz >= nsnt::sim::kMinRateHz && s.rate_hz <= nsnt::sim::kMaxRateHz, kTarget,
            "an accepted rate lies within [kMinRateHz, kMaxRateHz]");
    const long periods = nsnt::sim::period_count(s);
    require(periods >= 1 && static_cast<double>(periods) <= nsnt::sim::kMaxPeriods, kTarget,
            "an accepted run has 1 <= periods <= kMaxPeriods");
    require(s.initial_beta_rad.size() == s.vehicle.size(), kTarget, "beta(0) has one entry per trailer");
    const nsnt_controller_cfg_t controller = nsnt::sim::controller_cfg(s);
    const nsnt_estimator_cfg_t estimator = nsnt::sim::estimator_cfg(s);
    const nsnt_wheel_pi_cfg_t wheel_pi = nsnt::sim::wheel_pi_cfg(s);
    require(nsnt_controller_cfg_check(&controller).status == NSNT_OK, kTarget,
            "nsnt_controller_cfg_check takes an accepted scenario's controller");
    require(nsnt_estimator_check(&estimator).status == NSNT_OK, kTarget,
            "nsnt_estimator_check takes an accepted scenario's estimator");
    require(nsnt_wheel_pi_check(&wheel_pi).status == NSNT_OK, kTarget,
            "nsnt_wheel_pi_check takes an accepted scenario's wheel loops");
    return 0;
}
