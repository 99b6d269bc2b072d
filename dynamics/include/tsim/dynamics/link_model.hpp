#pragma once
// A link's constants in the scalar the tasks compute with: everything about link i that does not
// change from sample to sample, so the tasks never recompute it (cos/sin of the twist, n_i, J_i, and
// for a prismatic joint its whole local rotation).
#include <cmath>
#include <cstddef>
#include <vector>

#include "tsim/dynamics/joint_constants.hpp"
#include "tsim/dynamics/robot.hpp"
#include "tsim/dynamics/scalar_types.hpp"

namespace tsim::dynamics {

template <class S>
struct LinkModel : JointConstants<S> {
    S mass{};
    Vec3<S> first_moment;          // n_i
    Mat3<S> pseudo_inertia;        // J_i
    // Prismatic joint only: {i-1}R_i and the first two entries of {i-1}p_i do not depend on q_i.
    Mat3<S> fixed_rotation;
    S fixed_px{}, fixed_py{};
};

template <class S>
struct RobotModel {
    std::vector<LinkModel<S>> links;
    Vec3<S> gravity;

    std::size_t joints() const noexcept { return links.size(); }
};

template <class S>
LinkModel<S> make_link_model(const Link& link) {
    LinkModel<S> m;
    static_cast<JointConstants<S>&>(m) = joint_constants<S>(link);
    const double ca = std::cos(link.dh.alpha), sa = std::sin(link.dh.alpha);
    m.mass = S(link.mass);
    m.first_moment = first_moment(link).template cast<S>();
    m.pseudo_inertia = pseudo_inertia(link).template cast<S>();
    const double ct = std::cos(link.dh.theta), st = std::sin(link.dh.theta);
    Eigen::Matrix3d r;
    r << ct, -ca * st, sa * st, st, ca * ct, -sa * ct, 0, sa, ca;
    m.fixed_rotation = r.cast<S>();
    m.fixed_px = S(link.dh.a * ct);
    m.fixed_py = S(link.dh.a * st);
    return m;
}

template <class S>
RobotModel<S> make_robot_model(const Robot& robot) {
    RobotModel<S> m;
    m.links.reserve(robot.links.size());
    for (const Link& link : robot.links) m.links.push_back(make_link_model<S>(link));
    m.gravity = robot.gravity.cast<S>();
    return m;
}

}  // namespace tsim::dynamics
