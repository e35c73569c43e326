#include "bodyfollow/kinematics/robot_model.hpp"
