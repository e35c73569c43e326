#include "bodyfollow/bench/kdl_reference.hpp"

#include <kdl/frames.hpp>

namespace bodyfollow::bench {
namespace {

KDL::Frame to_kdl(const kinematics::Pose& X) {
  const Eigen::Matrix3d& R = X.linear();
  const Eigen::Vector3d& p = X.translation();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                  R(2, 1), R(2, 2)),
                    KDL::Vector(p.x(), p.y(), p.z()));
}

}  // namespace

KDL::Chain make_kdl_chain(const kinematics::RobotModel& model, std::string_view root,
                          std::string_view tip) {
  KDL::Chain chain;
  for (const int index : model.path(root, tip)) {
    const kinematics::JointInfo& j = model.joints()[static_cast<std::size_t>(index)];
    const KDL::Frame X_PJ = to_kdl(j.X_PJ);
    // KDL joints take origin and axis in the parent frame; the segment's tip is the joint frame.
    const KDL::Vector axis_P = X_PJ.M * KDL::Vector(j.axis.x(), j.axis.y(), j.axis.z());
    KDL::Joint joint(j.name, KDL::Joint::None);
    switch (j.type) {
      case kinematics::JointType::revolute:
      case kinematics::JointType::continuous:
        joint = KDL::Joint(j.name, X_PJ.p, axis_P, KDL::Joint::RotAxis);
        break;
      case kinematics::JointType::prismatic:
        joint = KDL::Joint(j.name, X_PJ.p, axis_P, KDL::Joint::TransAxis);
        break;
      case kinematics::JointType::fixed:
        break;
    }
    chain.addSegment(KDL::Segment(j.child_link, joint, X_PJ));
  }
  return chain;
}

}  // namespace bodyfollow::bench
