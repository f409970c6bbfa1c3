// Tangled from lit/mechanics.nw by notangle; do not edit: edit lit/mechanics.nw and run make tangle.
#line 103 "lit/mechanics.nw"
// verimob/mobile_names.hpp — the names of MOBILE / SMARTMOBILE (TMo...) for Verimob's elements.
#pragma once
#include "verimob/mechanics.hpp"

namespace verimob {
template <class T> using TMoFrame = Frame<T>;
template <class T> using TMoVector = Vector3<T>;
template <class T> using TMoMatrix = Matrix3<T>;
template <class T> using TMoAngularVariable = AngularVariable<T>;
template <class T> using TMoLinearVariable = LinearVariable<T>;
template <class T> using TMoElementaryJoint = ElementaryJoint<T>;
template <class T> using TMoRigidLink = RigidLink<T>;
template <class T> using TMoMassElement = MassElement<T>;
template <class T> using TMoSpringDamper = SpringDamper<T>;
template <class T> using TMoJointForce = JointForce<T>;
template <class T> using TMoPointForce = PointForce<T>;
template <class T> using TMoSphericalJoint = SphericalJoint<T>;
template <class T> using TMoDoubleRevoluteJoint = DoubleRevoluteJoint<T>;
template <class T> using TMoMapChain = MapChain<T>;
template <class T> using TMoVariableList = VariableList<T>;
template <class T> using TMoMechanicalSystem = MechanicalSystem<T>;
inline constexpr Axis xAxis = Axis::x;
inline constexpr Axis yAxis = Axis::y;
inline constexpr Axis zAxis = Axis::z;
// <<Give MOBILE's double-precision names>>
#line 141 "lit/mechanics.nw"
using MoReal = double;
using MoFrame = Frame<double>;
using MoVector = Vector3<double>;
using MoMatrix = Matrix3<double>;
using MoAngularVariable = AngularVariable<double>;
using MoLinearVariable = LinearVariable<double>;
using MoElementaryJoint = ElementaryJoint<double>;
using MoSphericalJoint = SphericalJoint<double>;
using MoDoubleRevoluteJoint = DoubleRevoluteJoint<double>;
using MoRigidLink = RigidLink<double>;
using MoMassElement = MassElement<double>;
using MoSpringDamper = SpringDamper<double>;
using MoJointForce = JointForce<double>;
using MoPointForce = PointForce<double>;
using MoMapChain = MapChain<double>;
using MoVariableList = VariableList<double>;
using MoMechanicalSystem = MechanicalSystem<double>;
#line 128 "lit/mechanics.nw"
}  // namespace verimob
