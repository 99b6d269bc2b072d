// The torque error summary of tsim torques and tsim sweep on hand-derived samples.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "tsim/dynamics/torque_error.hpp"

using tsim::dynamics::TorqueError;

TEST_CASE("torque error: absolute max and RMS over every joint and sample, relative per sample") {
    TorqueError e;
    // Sample 1: differences (3, 4) against exact (0, 10): |diff| = 5, |exact| = 10, relative 0.5.
    const std::vector<double> exact1{0, 10}, tau1{3, 14};
    // Sample 2: difference (0, -1) against exact (3, 4): |diff| = 1, |exact| = 5, relative 0.2.
    const std::vector<double> exact2{3, 4}, tau2{3, 3};
    e.add(tau1, exact1);
    e.add(tau2, exact2);
    // Hand-derived: max |diff| = 4; RMS over 4 values = sqrt((9 + 16 + 0 + 1) / 4);
    // relative max 0.5, RMS sqrt((0.25 + 0.04) / 2). Tolerance: a few ulps of the operations.
    CHECK(e.max_abs() == 4);
    CHECK(e.rms_abs() == Approx(std::sqrt(26.0 / 4)).epsilon(1e-15));
    CHECK(e.max_rel() == Approx(0.5).epsilon(1e-15));
    CHECK(e.rms_rel() == Approx(std::sqrt(0.29 / 2)).epsilon(1e-15));
}

TEST_CASE("torque error: a sample whose exact torques are all zero has no relative error") {
    TorqueError e;
    const std::vector<double> zero{0, 0}, tau{1, 0};
    e.add(tau, zero);
    CHECK(e.max_abs() == 1);
    CHECK(e.rms_abs() == Approx(std::sqrt(0.5)).epsilon(1e-15));
    CHECK(e.max_rel() == 0);
    CHECK(e.rms_rel() == 0);  // no sample counted, not a division by zero
}
