#include "phy/path_loss.hpp"

#include <gtest/gtest.h>

namespace gremlins::phy {
namespace {

TEST(PathLoss, LogDistanceSlopeIsTenNPerDecade) {
  const RadioParams r;
  EXPECT_NEAR(path_loss_db(r, 10) - path_loss_db(r, 1), 10 * r.path_loss_exponent, 1e-9);
  EXPECT_DOUBLE_EQ(path_loss_db(r, 0.1), r.reference_loss_db);
}

TEST(PathLoss, DistanceForSnrInvertsSnr) {
  const RadioParams r;
  for (double s : {5.0, 20.0, 40.0}) EXPECT_NEAR(snr_db(r, distance_for_snr_db(r, s)), s, 1e-9);
  EXPECT_NEAR(received_power_dbm(r, range_m(r)), r.sensitivity_dbm, 1e-9);
}

}  // namespace
}  // namespace gremlins::phy
