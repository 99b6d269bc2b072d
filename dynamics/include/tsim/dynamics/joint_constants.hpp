#pragma once
// What every algorithm's task keeps of its link's Denavit–Hartenberg row (robot.hpp), in the scalar
// it computes with: the joint's type, a, d and theta, and the cosine and sine of the twist alpha,
// taken once so that no task computes them per sample. The Lagrangian's LinkModel and
// Newton–Euler's LinkConstants add their own constants to these.
#include <cmath>

#include "tsim/dynamics/robot.hpp"

namespace tsim::dynamics {

template <class S>
struct JointConstants {
    JointType joint = JointType::revolute;
    S a{}, d{}, theta{};  // theta: the angle offset of a revolute joint's q; d: the offset of a prismatic one's
    S cos_alpha{}, sin_alpha{};
};

// The cosine and sine are taken in double, then rounded to S.
template <class S>
JointConstants<S> joint_constants(const Link& link) {
    JointConstants<S> c;
    c.joint = link.joint;
    c.a = S(link.dh.a);
    c.d = S(link.dh.d);
    c.theta = S(link.dh.theta);
    c.cos_alpha = S(std::cos(link.dh.alpha));
    c.sin_alpha = S(std::sin(link.dh.alpha));
    return c;
}

}  // namespace tsim::dynamics
