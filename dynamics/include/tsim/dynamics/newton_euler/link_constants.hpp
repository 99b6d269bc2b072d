#pragma once
// A link's constants for the recursive Newton-Euler tasks (dynamics/README.md, "Newton-Euler"), in
// the scalar the tasks compute with. Newton-Euler needs the mass, the centre of mass s_i and the
// inertia I_ci about it (Luh, Walker & Paul 1980, eqs. for F_i and N_i), not the Lagrangian's first
// moment and pseudo-inertia, so it has its own constants, built from the same Robot.
#include <cmath>
#include <cstddef>
#include <vector>

#include "tsim/dynamics/joint_constants.hpp"
#include "tsim/dynamics/robot.hpp"
#include "tsim/dynamics/scalar_types.hpp"

namespace tsim::dynamics::newton_euler {

template <class S>
struct LinkConstants : JointConstants<S> {
    S cos_theta{}, sin_theta{};     // prismatic only: the fixed angle of {i-1}R_i
    // p*_i = {i}R_{i-1} {i-1}p_i = (a, d sin alpha, d cos alpha): the origin of frame i seen from frame
    // i-1's origin, in frame i's axes. A constant for a revolute joint (prismatic: d varies with q).
    Vec3<S> origin;
    S mass{};
    Vec3<S> com;                    // s_i: centre of mass from frame i's origin, frame i axes
    Mat3<S> inertia;                // I_ci: about the centre of mass, frame i axes
};

template <class S>
struct Model {
    std::vector<LinkConstants<S>> links;
    Vec3<S> gravity;  // base frame

    std::size_t joints() const noexcept { return links.size(); }
};

template <class S>
LinkConstants<S> make_link_constants(const Link& link) {
    LinkConstants<S> m;
    static_cast<JointConstants<S>&>(m) = joint_constants<S>(link);
    const double ca = std::cos(link.dh.alpha), sa = std::sin(link.dh.alpha);
    m.cos_theta = S(std::cos(link.dh.theta));
    m.sin_theta = S(std::sin(link.dh.theta));
    m.origin = Vec3<S>(S(link.dh.a), S(link.dh.d * sa), S(link.dh.d * ca));
    m.mass = S(link.mass);
    m.com = link.com.cast<S>();
    m.inertia = link.inertia.cast<S>();
    return m;
}

template <class S>
Model<S> make_model(const Robot& robot) {
    Model<S> m;
    m.links.reserve(robot.links.size());
    for (const Link& link : robot.links) m.links.push_back(make_link_constants<S>(link));
    m.gravity = robot.gravity.cast<S>();
    return m;
}

}  // namespace tsim::dynamics::newton_euler
