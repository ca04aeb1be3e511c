// vehicle_test.cpp - parameter checks: A1 and A3 are errors naming the
// trailer, A2 a warning, N within 1..NSNT_MAX_TRAILERS.
#include <gtest/gtest.h>

#include <cmath>

extern "C" {
#include "nsnt/vehicle.h"
}

namespace {

nsnt_chain_t table1_ea()
{
    nsnt_chain_t c{};
    c.n_trailers = 3;
    for (int i = 0; i < 3; ++i)
        c.L_m[i] = 0.229f;
    c.Lh_m[0] = 0.048f;
    c.Lh_m[1] = 0.048f;
    c.Lh_m[2] = 0.032f;
    return c;
}

TEST(VehicleCheck, TableIVehiclesPassAndEBWarnsAboutA2)
{
    const nsnt_chain_t ea = table1_ea();
    nsnt_check_t r = nsnt_chain_check(&ea);
    EXPECT_EQ(r.status, NSNT_OK);
    EXPECT_EQ(r.warnings, NSNT_WARN_NONE);

    nsnt_chain_t eb = table1_ea();
    eb.Lh_m[2] = -0.008f;
    r = nsnt_chain_check(&eb);
    EXPECT_EQ(r.status, NSNT_OK);
    EXPECT_EQ(r.warnings, NSNT_WARN_A2_MIXED_SIGNS);

    nsnt_chain_t ec = table1_ea();
    for (int i = 0; i < 3; ++i)
        ec.Lh_m[i] = -0.008f;
    r = nsnt_chain_check(&ec);
    EXPECT_EQ(r.status, NSNT_OK);
    EXPECT_EQ(r.warnings, NSNT_WARN_NONE);
}

TEST(VehicleCheck, A1ZeroOffsetIsAnErrorNamingTheTrailer)
{
    nsnt_chain_t c = table1_ea();
    c.Lh_m[1] = 0.0f;
    const nsnt_check_t r = nsnt_chain_check(&c);
    EXPECT_EQ(r.status, NSNT_ERR_A1_ZERO_OFFSET);
    EXPECT_EQ(r.trailer_index, 2u);
    c.Lh_m[1] = -0.0f;
    EXPECT_EQ(nsnt_chain_check(&c).status, NSNT_ERR_A1_ZERO_OFFSET);
}

TEST(VehicleCheck, A3NegativeOffsetLongerThanTheTrailerIsAnError)
{
    nsnt_chain_t c = table1_ea();
    c.Lh_m[2] = -0.229f; // |Lh| = L: the joint would sit on the axle ahead
    nsnt_check_t r = nsnt_chain_check(&c);
    EXPECT_EQ(r.status, NSNT_ERR_A3_OFFSET_TOO_LONG);
    EXPECT_EQ(r.trailer_index, 3u);
    c.Lh_m[2] = -0.228f;
    r = nsnt_chain_check(&c);
    EXPECT_EQ(r.status, NSNT_OK);
    c.Lh_m[2] = 0.5f; // a long positive offset is mechanically fine
    EXPECT_EQ(nsnt_chain_check(&c).status, NSNT_OK);
}

TEST(VehicleCheck, CountLengthAndFinitenessAreChecked)
{
    nsnt_chain_t c = table1_ea();
    c.n_trailers = 0;
    EXPECT_EQ(nsnt_chain_check(&c).status, NSNT_ERR_N_RANGE);
    c.n_trailers = NSNT_MAX_TRAILERS + 1;
    EXPECT_EQ(nsnt_chain_check(&c).status, NSNT_ERR_N_RANGE);
    c = table1_ea();
    c.L_m[0] = 0.0f;
    nsnt_check_t r = nsnt_chain_check(&c);
    EXPECT_EQ(r.status, NSNT_ERR_LENGTH);
    EXPECT_EQ(r.trailer_index, 1u);
    c = table1_ea();
    c.Lh_m[2] = NAN;
    r = nsnt_chain_check(&c);
    EXPECT_EQ(r.status, NSNT_ERR_NONFINITE);
    EXPECT_EQ(r.trailer_index, 3u);
    EXPECT_EQ(nsnt_chain_check(nullptr).status, NSNT_ERR_NULL);

    nsnt_chain_t full{};
    full.n_trailers = NSNT_MAX_TRAILERS;
    for (int i = 0; i < NSNT_MAX_TRAILERS; ++i) {
        full.L_m[i] = 0.3f;
        full.Lh_m[i] = 0.15f;
    }
    EXPECT_EQ(nsnt_chain_check(&full).status, NSNT_OK);
}

TEST(TractorCheck, RadiusTrackAndLimitAreChecked)
{
    nsnt_tractor_t t{0.05f, 0.3f, 10.0f};
    EXPECT_EQ(nsnt_tractor_check(&t).status, NSNT_OK);
    t.max_wheel_speed_radps = 0.0f; // scaling off: allowed
    EXPECT_EQ(nsnt_tractor_check(&t).status, NSNT_OK);
    t.max_wheel_speed_radps = -1.0f;
    EXPECT_EQ(nsnt_tractor_check(&t).status, NSNT_ERR_TRACTOR);
    t = {0.0f, 0.3f, 10.0f};
    EXPECT_EQ(nsnt_tractor_check(&t).status, NSNT_ERR_TRACTOR);
    t = {0.05f, INFINITY, 10.0f};
    EXPECT_EQ(nsnt_tractor_check(&t).status, NSNT_ERR_NONFINITE);
}

TEST(TractorCheck, AVehicleNeedsAWheelLimit)
{
    nsnt_tractor_t t{0.05f, 0.3f, 10.0f};
    EXPECT_EQ(nsnt_tractor_check_limited(&t).status, NSNT_OK);
    t.max_wheel_speed_radps = 0.0f; // no limit: the ideal SIL only
    EXPECT_EQ(nsnt_tractor_check_limited(&t).status, NSNT_ERR_NO_WHEEL_LIMIT);
    t = {0.0f, 0.3f, 10.0f};
    EXPECT_EQ(nsnt_tractor_check_limited(&t).status, NSNT_ERR_TRACTOR) << "the plain check comes first";
}

} // namespace
