// Status codes: fixed numbers (they travel in telemetry) and a text for each.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "nsnt/status.h"

TEST(Status, CodesKeepTheirNumbers)
{
    // trace.csv and CAN carry the number; an inserted code would shift these.
    EXPECT_EQ(static_cast<int>(NSNT_ERR_GAIN), 9);
    EXPECT_EQ(static_cast<int>(NSNT_ERR_CAMERA_SILENT), 17);
    EXPECT_EQ(static_cast<int>(NSNT_ERR_WHEEL_PI), 18);
    EXPECT_EQ(static_cast<int>(NSNT_ERR_ESTIMATOR), 19);
    EXPECT_EQ(static_cast<int>(NSNT_ERR_STOP_RAMP), 20);
    EXPECT_EQ(static_cast<int>(NSNT_ERR_NO_WHEEL_LIMIT), 26);
    EXPECT_EQ(static_cast<int>(NSNT_ERR_Q_RANGE), 27);
    EXPECT_EQ(static_cast<int>(NSNT_ERR_Q_SATURATED), 28);
    EXPECT_EQ(static_cast<int>(NSNT_ERR_CORE_UNAVAILABLE), 29);
    EXPECT_EQ(static_cast<int>(NSNT_STATUS_COUNT), 30);
}

TEST(Status, EveryCodeHasItsOwnText)
{
    std::set<std::string> seen;
    for (int i = 0; i < NSNT_STATUS_COUNT; ++i) {
        const std::string text = nsnt_status_str(static_cast<nsnt_status_t>(i));
        EXPECT_NE(text, "unknown status") << "code " << i;
        EXPECT_TRUE(seen.insert(text).second) << "code " << i << " repeats \"" << text << "\"";
    }
    EXPECT_EQ(std::string(nsnt_status_str(NSNT_STATUS_COUNT)), "unknown status");
}
